paraview_add_plugin(Raystage
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES
    Raystage::ProxyGeometry
    Raystage::Filters
    Raystage::Rendering
    Raystage::ParaView
    Raystage::Reference
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/ProxyGeometry/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/ParaView/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Reference/vtk.module"
  XML_DOCUMENTATION OFF)
