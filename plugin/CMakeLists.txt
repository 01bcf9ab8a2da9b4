# The panel's Qt part (pqRaystagePanelInterface: hides, for Raystage, the shared
# display properties it does not read) where ParaView was built with Qt.
set(raystage_ui_interfaces)
set(raystage_ui_sources)
if (PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
  # The Raystage Inspector (issue 12): a dock, hidden until opened from the View menu;
  # pqRaystageInspector connects its parts (capture, thumbnails, enlarged stage, ray
  # trace, shader tab), each a class of its own in qt/.
  paraview_plugin_add_dock_window(
    CLASS_NAME pqRaystageInspector
    DOCK_AREA Right
    INTERFACES raystage_dock_interfaces
    SOURCES raystage_dock_sources)
  set(raystage_ui_interfaces pqRaystagePanelInterface ${raystage_dock_interfaces})
  set(raystage_ui_sources
    ${raystage_dock_sources}
    qt/pqRaystageInspector.cxx
    qt/pqRaystageInspector.h
    qt/pqRaystageDisplayUtilities.cxx
    qt/pqRaystageDisplayUtilities.h
    qt/pqRaystageRayTracer.cxx
    qt/pqRaystageRayTracer.h
    qt/pqRaystageShaderView.cxx
    qt/pqRaystageShaderView.h
    qt/pqRaystageStageCapture.cxx
    qt/pqRaystageStageCapture.h
    qt/pqRaystageStageGrid.cxx
    qt/pqRaystageStageGrid.h
    qt/pqRaystageStageImage.cxx
    qt/pqRaystageStageImage.h
    qt/pqRaystageStageView.cxx
    qt/pqRaystageStageView.h
    qt/pqRaystagePanelInterface.cxx
    qt/pqRaystagePanelInterface.h
    qt/pqRaystageHiddenPropertyDecorator.cxx
    qt/pqRaystageHiddenPropertyDecorator.h)
endif ()

paraview_add_plugin(Raystage
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES
    Raystage::Volume
    Raystage::ProxyGeometry
    Raystage::Filters
    Raystage::Rendering
    Raystage::ParaView
    Raystage::Reference
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Volume/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/ProxyGeometry/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/ParaView/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../vtkModules/Reference/vtk.module"
  # `import raystage` in pvpython/pvbatch once the plugin is loaded.
  PYTHON_MODULES raystage/__init__.py
  UI_INTERFACES ${raystage_ui_interfaces}
  SOURCES ${raystage_ui_sources}
  XML_DOCUMENTATION OFF)
if (PARAVIEW_USE_QT)
  target_include_directories(Raystage PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/qt")
  # The inspector: pqActiveObjects, pqObjectBuilder, and Core's StageView.
  target_link_libraries(Raystage PRIVATE ParaView::pqApplicationComponents ParaView::pqCore
    RaystageCore)
endif ()
