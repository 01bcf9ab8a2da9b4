# VTK's own GPU ray-cast regression tests (Rendering/Volume/Testing/Cxx of a VTK
# source checkout the user gives) built against the installed ParaView VTK into
# ONE executable with a generated test driver, as VTK's vtk_test_cxx_executable
# does (create_test_sourcelist + vtkTestingRenderingDriver.cmake: the testing
# interactor that compares the window with -V at iren->Start()).
# Configured by run_conformance.py, not by the project's build:
#   -DVTK_TESTS_DIR=<vtk>/Rendering/Volume/Testing/Cxx -DCONFORMANCE_TESTS=TestA;TestB;...
cmake_minimum_required(VERSION 3.13)
project(RaystageConformance LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ParaView 5.11 REQUIRED)
if (NOT VTK_TESTS_DIR OR NOT CONFORMANCE_TESTS)
  message(FATAL_ERROR "VTK_TESTS_DIR and CONFORMANCE_TESTS are required")
endif ()

# create_test_sourcelist names a test's function after the path it is given: bare
# names to it, the checkout's files to the executable.
set(test_names)
set(test_sources)
foreach (test IN LISTS CONFORMANCE_TESTS)
  list(APPEND test_names "${test}.cxx")
  list(APPEND test_sources "${VTK_TESTS_DIR}/${test}.cxx")
endforeach ()

# The rendering driver of VTK's own test executables (vtkTestingObjectFactory,
# -V/-T/-D/-E parsed into vtkTestingInteractor).
set(DISABLE_FLOATING_POINT_EXCEPTIONS ON)
set(vtk_cmake_dir "${VTK_DIR}")
if (NOT EXISTS "${vtk_cmake_dir}/vtkTestingRenderingDriver.cmake")
  set(vtk_cmake_dir "${ParaView_DIR}/vtk")
endif ()
include("${vtk_cmake_dir}/vtkTestingRenderingDriver.cmake")
# Which mapper vtkGPUVolumeRayCastMapper::New() makes, printed before each test.
string(APPEND CMAKE_TESTDRIVER_BEFORE_TESTMAIN "\n    RaystageConformanceReportMapper();\n")
create_test_sourcelist(driver_sources RaystageConformanceTests.cxx ${test_names}
  EXTRA_INCLUDE RaystageConformanceDriver.h)
list(GET driver_sources 0 driver_source)

set(conformance_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::CommonSystem VTK::CommonTransforms VTK::CommonColor
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersSources
  VTK::FiltersModeling VTK::FiltersHybrid VTK::FiltersExtraction
  VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingHybrid VTK::ImagingSources VTK::ImagingMath
  VTK::IOCore VTK::IOImage VTK::IOLegacy VTK::IOXML VTK::IOExodus
  VTK::InteractionStyle VTK::RenderingCore VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::TestingCore VTK::TestingRendering VTK::vtksys)
add_executable(RaystageConformanceTests ${driver_source} ${test_sources})
target_include_directories(RaystageConformanceTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RaystageConformanceTests PRIVATE ${conformance_modules})
vtk_module_autoinit(TARGETS RaystageConformanceTests MODULES ${conformance_modules})
