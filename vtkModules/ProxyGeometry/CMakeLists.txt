vtk_module_add_module(Raystage::ProxyGeometry
  CLASSES vtkRaystageProxyGeometry)
vtk_module_link(Raystage::ProxyGeometry PRIVATE RaystageCore)
paraview_add_server_manager_xmls(XMLS "${RAYSTAGE_XML_DIR}/RaystageProxyGeometry.xml")
