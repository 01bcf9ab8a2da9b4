# RaystageFactory: the library VTK's dynamic factory mechanism loads (it exports
# vtkLoad and vtkGetFactoryVersion), so that VTK_AUTOLOAD_PATH=<build>/lib/raystage-factory
# makes every vtkGPUVolumeRayCastMapper::New() of an unchanged VTK application a
# vtkRaystageMapper. Its own folder: VTK opens every shared library of the path.
add_library(RaystageFactory SHARED RaystageFactory.cxx)
target_link_libraries(RaystageFactory PRIVATE Raystage::Rendering VTK::CommonCore)
set_target_properties(RaystageFactory PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/raystage-factory")
