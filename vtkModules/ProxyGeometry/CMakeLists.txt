# The proxy-geometry filter: the box of the volume, cut by a crop box and clip
# planes and capped, or the tight hull of the visible blocks.
vtk_module_add_module(Raystage::ProxyGeometry
  CLASSES vtkRaystageProxyGeometry)
vtk_module_link(Raystage::ProxyGeometry PRIVATE RaystageCore)
paraview_add_server_manager_xmls(XMLS "${RAYSTAGE_XML_DIR}/RaystageProxyGeometry.xml")
