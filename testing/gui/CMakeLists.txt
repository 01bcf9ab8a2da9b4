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
