# raystage-stress: the hostile-input suite (issue 9). One case per process, run
# by run_stress.py with a timeout; `./raystage stress` runs all of them,
# ctest stress.Suite the quick ones.
set(stress_modules
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::FiltersCore VTK::CommonCore
  VTK::CommonDataModel VTK::RenderingCore VTK::RenderingVolume VTK::InteractionStyle
  VTK::RenderingFreeType)
add_executable(raystage-stress
  RaystageStress.cxx
  StressHarness.cxx
  StressCasesInput.cxx
  StressCasesGeometry.cxx
  StressCasesProperties.cxx)
target_link_libraries(raystage-stress PRIVATE
  RaystageToolkit Raystage::Rendering Raystage::ProxyGeometry Raystage::Volume ${stress_modules})
vtk_module_autoinit(TARGETS raystage-stress MODULES ${stress_modules} Raystage::Rendering)

find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME stress.Suite
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_stress.py"
            --exe "$<TARGET_FILE:raystage-stress>" --out "${CMAKE_BINARY_DIR}/stress-quick"
            --quick)
  set_tests_properties(stress.Suite PROPERTIES TIMEOUT 600)
endif ()
