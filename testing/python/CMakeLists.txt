# pvpython tests: load the built plugin and drive it as a user's script would.
find_program(PVPYTHON_EXECUTABLE NAMES pvpython REQUIRED)
set(python_tests
  TestRaystagePipeline
  TestRaystageVsStockVolume
  TestRaystageGradientFilter
  TestRaystageShaderModules
  TestRaystageShaderOverrides
  TestRaystageSpeedFeatures)
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary/python")
file(MAKE_DIRECTORY "${temporary}")
foreach (test IN LISTS python_tests)
  add_test(NAME python.${test}
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
      --plugin "$<TARGET_FILE:Raystage>"
      --baselines "${PROJECT_SOURCE_DIR}/testing/baselines"
      --temp "${temporary}")
  set_tests_properties(python.${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError;AssertionError")
endforeach ()
