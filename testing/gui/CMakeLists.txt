# The ParaView GUI driven through its panel by recorded Qt events (pqTestUtility
# XML playback): the plugin loaded at start-up, a Wavelet switched to Raystage in
# the representation toolbar, the Raystage group's and the hidden widgets
# checked, the unit distance typed into the panel (1, then 5) and the view
# compared with a baseline after each edit.
find_program(PARAVIEW_EXECUTABLE NAMES paraview)
if (NOT PARAVIEW_EXECUTABLE)
  return ()
endif ()
set(RAYSTAGE_BASELINES "${PROJECT_SOURCE_DIR}/testing/baselines")
configure_file(TestRaystagePanelGUI.xml.in
  "${CMAKE_CURRENT_BINARY_DIR}/TestRaystagePanelGUI.xml" @ONLY)
set(gui_output "${CMAKE_BINARY_DIR}/Testing/Temporary/gui")
file(MAKE_DIRECTORY "${gui_output}")
# Playback reports a failed event or comparison and goes on ("Success = true"
# regardless), so failures are recognised in its output.
set(playback_failures "event FAILED;Couldn't find object;Unhandled error;ImageNotFound;Failed Image Test;Success =  false")
add_test(NAME gui.TestRaystagePanel
  COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage
    "--test-directory=${gui_output}"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestRaystagePanelGUI.xml"
    --exit)
set_tests_properties(gui.TestRaystagePanel PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>"
  PASS_REGULAR_EXPRESSION "is finished. Success =  true"
  FAIL_REGULAR_EXPRESSION "${playback_failures}"
  TIMEOUT 300)

# An inspector playback: <name>Clean empties the export folder, <name> plays the
# events of `xml` in paraview (ARGS: more of its arguments, ENV: more environment,
# FAIL: more failure patterns) in ${gui_output}, and <name>Export checks what it
# exported (RaystageCoreTests CheckStageExports).
function (raystage_add_inspector_test name xml export)
  cmake_parse_arguments(PARSE_ARGV 3 extra "" "" "ARGS;ENV;FAIL")
  add_test(NAME ${name}Clean COMMAND "${CMAKE_COMMAND}" -E rm -rf "${export}")
  set_tests_properties(${name}Clean PROPERTIES FIXTURES_SETUP ${name}_clean)
  add_test(NAME ${name}
    COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage ${extra_ARGS}
      "--test-directory=${gui_output}" "--test-script=${xml}" --exit)
  set(environment "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>" ${extra_ENV})
  set(failures ${playback_failures} ${extra_FAIL})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${environment}"
    WORKING_DIRECTORY "${gui_output}"
    FIXTURES_REQUIRED ${name}_clean
    FIXTURES_SETUP ${name}_export
    PASS_REGULAR_EXPRESSION "is finished. Success =  true"
    FAIL_REGULAR_EXPRESSION "${failures}"
    TIMEOUT 300)
  if (TARGET RaystageCoreTests)
    add_test(NAME ${name}Export COMMAND RaystageCoreTests CheckStageExports "${export}")
    set_tests_properties(${name}Export PROPERTIES FIXTURES_REQUIRED ${name}_export)
  endif ()
endfunction ()

# The Raystage Inspector (issue 12): opened from the View menu on a Wavelet shown
# as Raystage, a capture, two thumbnails enlarged, Export into a fresh folder (its
# 18 files and a final colour EXR that is not black checked by CheckStageExports
# after the GUI run) and a picture of the panel compared with a baseline.
set(GUI_OUTPUT "${gui_output}")
set(INSPECTOR_EXPORT "${gui_output}/inspector-export")
configure_file(TestRaystageInspectorGUI.xml.in
  "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGUI.xml" @ONLY)
raystage_add_inspector_test(gui.TestRaystageInspector
  "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGUI.xml" "${INSPECTOR_EXPORT}")

# The Raystage Inspector on a real volume (issue 12): neghip.vti of ../shared/data loaded
# and shown as Raystage by InspectorRealDataScene.py; every stage captured, three enlarged
# (depth in the Depth channel), all exported (CheckStageExports) and a picture of the panel
# compared with its baseline. Not added where ../shared/data does not have the volume.
set(real_volume "${PROJECT_SOURCE_DIR}/../shared/data/neghip.vti")
if (EXISTS "${real_volume}")
  set(REAL_EXPORT "${gui_output}/inspector-real-export")
  configure_file(TestRaystageInspectorRealDataGUI.xml.in
    "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorRealDataGUI.xml" @ONLY)
  raystage_add_inspector_test(gui.TestRaystageInspectorRealData
    "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorRealDataGUI.xml" "${REAL_EXPORT}"
    ARGS "--script=${CMAKE_CURRENT_SOURCE_DIR}/InspectorRealDataScene.py"
    ENV "RAYSTAGE_REAL_VOLUME=${real_volume}"
    FAIL "Traceback")
else ()
  message(STATUS "gui.TestRaystageInspectorRealData: skipped (${real_volume} is absent)")
endif ()

# The Raystage Inspector in client/server (issue 12): the GUI connected to a pvserver of
# 1 and of 2 ranks (RunInspectorClientServer.py starts and always stops it), the stage
# images gathered on the client (9 of 9), exported there and compared with the
# server's StageExportDirectory files of the same capture (max abs difference 0).
find_program(PVSERVER_EXECUTABLE NAMES pvserver)
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)
find_package(Python3 COMPONENTS Interpreter)
if (PVSERVER_EXECUTABLE AND MPIEXEC_EXECUTABLE AND Python3_Interpreter_FOUND AND
    TARGET RaystageCoreTests)
  # The traced pixel's samples: on 2 ranks rank 0 traces the ray through its own piece.
  set(cs_trace_samples_1 14)
  set(cs_trace_samples_2 8)
  foreach (ranks IN ITEMS 1 2)
    set(CS_RANKS ${ranks})
    set(CS_TRACE_SAMPLES ${cs_trace_samples_${ranks}})
    set(cs_out "${gui_output}/inspector-cs-${ranks}")
    set(CS_CLIENT_EXPORT "${cs_out}/client-export")
    set(CS_CLIENT_EXPORT_NAME "client-export")
    configure_file(TestRaystageInspectorClientServerGUI.xml.in
      "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorClientServer${ranks}GUI.xml" @ONLY)
    add_test(NAME gui.TestRaystageInspectorClientServer${ranks}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunInspectorClientServer.py"
        --paraview "${PARAVIEW_EXECUTABLE}" --pvserver "${PVSERVER_EXECUTABLE}"
        --mpiexec "${MPIEXEC_EXECUTABLE}" --ranks ${ranks}
        --plugin "$<TARGET_FILE:Raystage>" --plugin-dir "$<TARGET_FILE_DIR:Raystage>"
        --xml "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorClientServer${ranks}GUI.xml"
        --scene "${CMAKE_CURRENT_SOURCE_DIR}/InspectorClientServerScene.py"
        --out "${cs_out}" --checker "$<TARGET_FILE:RaystageCoreTests>")
    set_tests_properties(gui.TestRaystageInspectorClientServer${ranks} PROPERTIES
      PASS_REGULAR_EXPRESSION "PASSED"
      FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError"
      TIMEOUT 300)
  endforeach ()

  # Issue 24: what the inspector gathers at 1292 x 577, before (RAYSTAGE_INSPECTOR_GATHER=full:
  # every stage as full floats at each capture) and now, in one run: bytes and milliseconds.
  set(cs_out "${gui_output}/inspector-cs-gather")
  set(CS_CLIENT_EXPORT "${cs_out}/client-export")
  set(CS_CLIENT_EXPORT_NAME "client-export")
  configure_file(TestRaystageInspectorGatherGUI.xml.in
    "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGatherGUI.xml" @ONLY)
  add_test(NAME gui.TestRaystageInspectorClientServerGather
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunInspectorClientServer.py"
      --paraview "${PARAVIEW_EXECUTABLE}" --pvserver "${PVSERVER_EXECUTABLE}"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --ranks 1 --measure
      --plugin "$<TARGET_FILE:Raystage>" --plugin-dir "$<TARGET_FILE_DIR:Raystage>"
      --xml "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGatherGUI.xml"
      --scene "${CMAKE_CURRENT_SOURCE_DIR}/InspectorGatherScene.py"
      --out "${cs_out}" --checker "$<TARGET_FILE:RaystageCoreTests>")
  set_tests_properties(gui.TestRaystageInspectorClientServerGather PROPERTIES
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError"
    TIMEOUT 600)
endif ()

# The Raystage Inspector fits the screen (issue 24, item 4): on an Xvfb screen of its own
# (1280x800, 1920x1080) with ParaView's main window as large as the screen, the inspector
# opened, a capture, the final colour enlarged and a pixel traced; RunInspectorScreenFit.py
# reads the main window's size all along (xwininfo) and fails the test if it ever grows
# past the screen (before the fix it grew to 1139 pixels). Per screen: the enlarged
# image's width and height (it takes the height the dock has: the least, 192, where the
# images scroll), the click in its middle and the traced ray's samples.
find_program(XVFB_EXECUTABLE NAMES Xvfb)
find_program(XWININFO_EXECUTABLE NAMES xwininfo)
if (XVFB_EXECUTABLE AND XWININFO_EXECUTABLE AND Python3_Interpreter_FOUND)
  set(fit_1280x800 388 192 194 96 14)
  set(fit_1920x1080 402 205 201 102 14)
  foreach (screen IN ITEMS 1280x800 1920x1080)
    set(FIT_SCREEN ${screen})
    list(GET fit_${screen} 0 FIT_ENLARGED_WIDTH)
    list(GET fit_${screen} 1 FIT_ENLARGED_HEIGHT)
    list(GET fit_${screen} 2 FIT_TRACE_X)
    list(GET fit_${screen} 3 FIT_TRACE_Y)
    list(GET fit_${screen} 4 FIT_TRACE_SAMPLES)
    configure_file(TestRaystageInspectorScreenFitGUI.xml.in
      "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorScreenFit${screen}GUI.xml" @ONLY)
    add_test(NAME gui.TestRaystageInspectorScreenFit${screen}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunInspectorScreenFit.py"
        --paraview "${PARAVIEW_EXECUTABLE}" --plugin-dir "$<TARGET_FILE_DIR:Raystage>"
        --xml "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorScreenFit${screen}GUI.xml"
        --screen ${screen} --out "${gui_output}/inspector-fit-${screen}"
        --xvfb "${XVFB_EXECUTABLE}" --xwininfo "${XWININFO_EXECUTABLE}")
    set_tests_properties(gui.TestRaystageInspectorScreenFit${screen} PROPERTIES
      PASS_REGULAR_EXPRESSION "PASSED"
      FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError"
      TIMEOUT 300)
  endforeach ()
endif ()

# Output Messages (issue 24): after OutputMessagesScene.py (the shadow settings set, a
# ClassificationShader with a typo, statistics and a capture asked for, four renders)
# the Output Messages window holds two rows, Raystage's warning and its error, each once:
# builtin, and connected to a pvserver of one rank (whose messages reach the client,
# where the client's own copy of the representation must not say them again).
set(OM_SESSION "builtin")
set(om_glsl "RAYSTAGE_TEST_GLSL=${PROJECT_SOURCE_DIR}/testing/glsl/classification_typo_line10.glsl")
configure_file(TestRaystageOutputMessagesGUI.xml.in
  "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageOutputMessagesGUI.xml" @ONLY)
add_test(NAME gui.TestRaystageOutputMessages
  COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage
    "--script=${CMAKE_CURRENT_SOURCE_DIR}/OutputMessagesScene.py"
    "--test-directory=${gui_output}"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestRaystageOutputMessagesGUI.xml"
    --exit)
set_tests_properties(gui.TestRaystageOutputMessages PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>;${om_glsl}"
  WORKING_DIRECTORY "${gui_output}"
  PASS_REGULAR_EXPRESSION "is finished. Success =  true"
  FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;Unhandled error;Success =  false;Traceback"
  TIMEOUT 300)
if (PVSERVER_EXECUTABLE AND MPIEXEC_EXECUTABLE AND Python3_Interpreter_FOUND)
  set(OM_SESSION "a pvserver of one rank")
  configure_file(TestRaystageOutputMessagesGUI.xml.in
    "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageOutputMessagesClientServerGUI.xml" @ONLY)
  add_test(NAME gui.TestRaystageOutputMessagesClientServer
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunInspectorClientServer.py"
      --paraview "${PARAVIEW_EXECUTABLE}" --pvserver "${PVSERVER_EXECUTABLE}"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --ranks 1
      --plugin "$<TARGET_FILE:Raystage>" --plugin-dir "$<TARGET_FILE_DIR:Raystage>"
      --xml "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageOutputMessagesClientServerGUI.xml"
      --scene "${CMAKE_CURRENT_SOURCE_DIR}/OutputMessagesScene.py"
      --out "${gui_output}/output-messages-cs")
  set_tests_properties(gui.TestRaystageOutputMessagesClientServer PROPERTIES
    ENVIRONMENT "${om_glsl}"
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError"
    TIMEOUT 300)
endif ()
