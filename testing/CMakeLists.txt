# The test-only helpers (RaystageTestUtilities, over RaystageToolkit).
add_subdirectory(common)
# Plain C++ unit tests of libraries/Core and libraries/Images (no VTK, no GL).
add_subdirectory(core)
add_subdirectory(cxx)
add_subdirectory(python)
# The hostile-input suite (raystage-stress, run_stress.py).
add_subdirectory(stress)
# The ParaView GUI driven through its panel (recorded Qt events).
add_subdirectory(gui)

# raystage-bench: a smoke test, not a benchmark (one tiny run, then the files and
# the JSON keys are checked).
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND AND TARGET raystage-bench)
  add_test(NAME bench.Smoke
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/bench/check_bench_output.py"
            "$<TARGET_FILE:raystage-bench>" "${CMAKE_BINARY_DIR}/Testing/Temporary/bench-smoke")
  set_tests_properties(bench.Smoke PROPERTIES TIMEOUT 120)
  # The size rows (child processes) of a small size dataset with a ParaView preset (--tf).
  add_test(NAME bench.SizesPreset
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/bench/check_bench_sizes.py"
            "$<TARGET_FILE:raystage-bench>" "${PROJECT_SOURCE_DIR}/testing/data/bench-preset.json"
            "${CMAKE_BINARY_DIR}/Testing/Temporary/bench-sizes")
  set_tests_properties(bench.SizesPreset PROPERTIES TIMEOUT 120)
endif ()

# Small functions: no function body over 60 lines in the product code, the
# libraries, the bench, the examples and the tests.
if (Python3_Interpreter_FOUND)
  add_test(NAME style.FunctionLength
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check-function-length.py"
            "${PROJECT_SOURCE_DIR}/vtkModules" "${PROJECT_SOURCE_DIR}/libraries"
            "${PROJECT_SOURCE_DIR}/bench" "${PROJECT_SOURCE_DIR}/examples"
            "${PROJECT_SOURCE_DIR}/testing")
  # The architecture guard (scripts/check-architecture.py): file and function lengths,
  # data members per class, module names only in the records' table, include cycles and
  # layering, shader folders matching the records. The self-test shows it failing on a
  # temporary tree with one violation of each kind.
  add_test(NAME style.Architecture
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check-architecture.py"
            "${PROJECT_SOURCE_DIR}")
  add_test(NAME style.ArchitectureSelfTest
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check-architecture.py"
            --self-test)
endif ()
