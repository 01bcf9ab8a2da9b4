cmake_minimum_required(VERSION 3.13)
# C is needed: ParaView's FindHDF5 runs a C try_compile.
project(Raystage VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ParaView 5.11 REQUIRED)
find_package(glm REQUIRED)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Build the Raystage tests" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Plain C++ libraries (no VTK or GL): images and I/O, the math core. Unit tested on their own.
add_subdirectory(libraries/Images)
add_subdirectory(libraries/Core)

set(RAYSTAGE_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(RAYSTAGE_XML_DIR "${CMAKE_CURRENT_SOURCE_DIR}/xml")

set("_paraview_plugin_default_Raystage" ON)
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  REQUIRES_MODULES  required_modules)

foreach (module IN LISTS required_modules)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "Raystage needs the ParaView/VTK module ${module}")
  endif ()
endforeach ()

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS ${plugins})

# The object-factory override loadable through VTK_AUTOLOAD_PATH (build/lib/raystage-factory).
add_subdirectory(factory)

# What the bench, the demo and the tests share (plain CMake, always built).
add_subdirectory(libraries/Toolkit)
# The `raystage` VTK Python package (lib/python3.11/site-packages): the VTK modules
# wrapped for Python the VTK way, beside the client/server wrapping of the plugin.
add_subdirectory(python)
add_subdirectory(examples)
add_subdirectory(bench)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(testing)
endif ()
