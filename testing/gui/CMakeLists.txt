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
add_test(NAME gui.TestRaystagePanel
  COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage
    "--test-directory=${gui_output}"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestRaystagePanelGUI.xml"
    --exit)
# Playback reports a failed event or comparison and goes on ("Success = true"
# regardless), so failures are recognised in its output.
set_tests_properties(gui.TestRaystagePanel PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>"
  PASS_REGULAR_EXPRESSION "is finished. Success =  true"
  FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;Unhandled error;ImageNotFound;Failed Image Test;Success =  false"
  TIMEOUT 300)

# The Raystage Inspector (issue 12): opened from the View menu on a Wavelet shown
# as Raystage, a capture, two thumbnails enlarged, Export into a fresh folder (its
# 18 files and a final colour EXR that is not black checked by CheckStageExports
# after the GUI run) and a picture of the panel compared with a baseline.
set(GUI_OUTPUT "${gui_output}")
set(INSPECTOR_EXPORT "${gui_output}/inspector-export")
configure_file(TestRaystageInspectorGUI.xml.in
  "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGUI.xml" @ONLY)
add_test(NAME gui.TestRaystageInspectorClean
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${INSPECTOR_EXPORT}")
set_tests_properties(gui.TestRaystageInspectorClean PROPERTIES
  FIXTURES_SETUP raystage_inspector_clean)
add_test(NAME gui.TestRaystageInspector
  COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage
    "--test-directory=${gui_output}"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorGUI.xml"
    --exit)
set_tests_properties(gui.TestRaystageInspector PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>"
  WORKING_DIRECTORY "${gui_output}"
  FIXTURES_REQUIRED raystage_inspector_clean
  FIXTURES_SETUP raystage_inspector_export
  PASS_REGULAR_EXPRESSION "is finished. Success =  true"
  FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;Unhandled error;ImageNotFound;Failed Image Test;Success =  false"
  TIMEOUT 300)
if (TARGET RaystageCoreTests)
  add_test(NAME gui.TestRaystageInspectorExport
    COMMAND RaystageCoreTests CheckStageExports "${INSPECTOR_EXPORT}")
  set_tests_properties(gui.TestRaystageInspectorExport PROPERTIES
    FIXTURES_REQUIRED raystage_inspector_export)
endif ()

# The Raystage Inspector on a real volume (issue 12): neghip.vti of ../shared/data loaded
# and shown as Raystage by InspectorRealDataScene.py; every stage captured, three enlarged
# (depth in the Depth channel), all exported (CheckStageExports) and a picture of the panel
# compared with its baseline. Not added where ../shared/data does not have the volume.
set(real_volume "${PROJECT_SOURCE_DIR}/../shared/data/neghip.vti")
if (EXISTS "${real_volume}")
  set(REAL_EXPORT "${gui_output}/inspector-real-export")
  configure_file(TestRaystageInspectorRealDataGUI.xml.in
    "${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorRealDataGUI.xml" @ONLY)
  add_test(NAME gui.TestRaystageInspectorRealDataClean
    COMMAND "${CMAKE_COMMAND}" -E rm -rf "${REAL_EXPORT}")
  set_tests_properties(gui.TestRaystageInspectorRealDataClean PROPERTIES
    FIXTURES_SETUP raystage_inspector_real_clean)
  add_test(NAME gui.TestRaystageInspectorRealData
    COMMAND "${PARAVIEW_EXECUTABLE}" --dr --plugins=Raystage
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/InspectorRealDataScene.py"
      "--test-directory=${gui_output}"
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestRaystageInspectorRealDataGUI.xml"
      --exit)
  set_tests_properties(gui.TestRaystageInspectorRealData PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:Raystage>;RAYSTAGE_REAL_VOLUME=${real_volume}"
    WORKING_DIRECTORY "${gui_output}"
    FIXTURES_REQUIRED raystage_inspector_real_clean
    FIXTURES_SETUP raystage_inspector_real_export
    PASS_REGULAR_EXPRESSION "is finished. Success =  true"
    FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;Unhandled error;ImageNotFound;Failed Image Test;Success =  false;Traceback"
    TIMEOUT 300)
  if (TARGET RaystageCoreTests)
    add_test(NAME gui.TestRaystageInspectorRealDataExport
      COMMAND RaystageCoreTests CheckStageExports "${REAL_EXPORT}")
    set_tests_properties(gui.TestRaystageInspectorRealDataExport PROPERTIES
      FIXTURES_REQUIRED raystage_inspector_real_export)
  endif ()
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
