# RaystageChecks: how a check is printed and counted (header only, plain C++; the
# core tests use it too).
add_library(RaystageChecks INTERFACE)
target_include_directories(RaystageChecks INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

# RaystageTestUtilities: the test-only helpers (error watching, baselines, test
# shaders, the shared real volumes, the CPU reference's view of a scene) over
# RaystageToolkit; built with BUILD_TESTING.
add_library(RaystageTestUtilities STATIC RaystageTestUtilities.cxx RaystageReferenceView.cxx)
target_include_directories(RaystageTestUtilities PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(RaystageTestUtilities PRIVATE
  "RAYSTAGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(RaystageTestUtilities
  PUBLIC RaystageToolkit RaystageChecks
  PRIVATE Raystage::Reference Raystage::ProxyGeometry VTK::FiltersSources VTK::IOImage VTK::vtksys)
