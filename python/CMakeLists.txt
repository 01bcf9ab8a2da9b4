# VTK Python wrapping of the Raystage VTK modules (issue 20): the `raystage`
# package in lib/python<X.Y>/site-packages of the build tree, importable by any
# Python that has ParaView's VTK (`vtkmodules`): pvpython, pvbatch, python3.
#
#   raystage/__init__.py       the pvpython helpers (plugin/raystage/__init__.py)
#   raystage/vtk.py            every wrapped class: from raystage.vtk import vtkRaystageMapper
#   raystage/Raystage<M>.so    one compiled module per VTK module, as vtkmodules has
#
# Raystage::ParaView (the representation and the proxies) is left out: what
# these modules offer works with no ParaView server manager.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development)
if (NOT COMMAND vtk_module_wrap_python)
  include(vtkModuleWrapPython)
endif ()

set(raystage_python_version "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
set(RAYSTAGE_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python${raystage_python_version}/site-packages"
  CACHE INTERNAL "The site-packages folder of the raystage Python package, under the build tree")
set(raystage_python_modules
  Raystage::Volume
  Raystage::ProxyGeometry
  Raystage::Filters
  Raystage::Rendering
  Raystage::Reference)

vtk_module_wrap_python(
  MODULES             ${raystage_python_modules}
  TARGET              Raystage::RaystagePython
  WRAPPED_MODULES     raystage_wrapped_modules
  PYTHON_PACKAGE      raystage
  MODULE_DESTINATION  "${RAYSTAGE_PYTHON_SITE}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/Raystage"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# The pure-Python files beside the compiled modules.
set(raystage_package_dir "${CMAKE_BINARY_DIR}/${RAYSTAGE_PYTHON_SITE}/raystage")
set(raystage_package_files)
foreach (source IN ITEMS
    "${PROJECT_SOURCE_DIR}/plugin/raystage/__init__.py"
    "${CMAKE_CURRENT_SOURCE_DIR}/raystage/vtk.py")
  get_filename_component(name "${source}" NAME)
  add_custom_command(
    OUTPUT  "${raystage_package_dir}/${name}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${source}" "${raystage_package_dir}/${name}"
    DEPENDS "${source}"
    COMMENT "Copying raystage/${name} into site-packages")
  list(APPEND raystage_package_files "${raystage_package_dir}/${name}")
endforeach ()
add_custom_target(RaystagePythonPackage ALL DEPENDS ${raystage_package_files})
install(FILES ${raystage_package_files} DESTINATION "${RAYSTAGE_PYTHON_SITE}/raystage"
  COMPONENT python)
