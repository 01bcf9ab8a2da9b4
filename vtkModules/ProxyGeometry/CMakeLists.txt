# The proxy-geometry filter, and the GL-free paths it shares with the mapper, the
# reference renderer and the bench: scalars to normalised values
# (vtkRaystageScalars) and blocks to tight hull (vtkRaystageVisibleBlocks).
vtk_module_add_module(Raystage::ProxyGeometry
  CLASSES vtkRaystageProxyGeometry
  HEADERS vtkRaystageScalars.h vtkRaystageVisibleBlocks.h
  SOURCES vtkRaystageScalars.cxx vtkRaystageVisibleBlocks.cxx)
# Public: vtkRaystageVisibleBlocks.h speaks raystage::BlockOccupancy.
vtk_module_link(Raystage::ProxyGeometry PUBLIC RaystageCore)
paraview_add_server_manager_xmls(XMLS "${RAYSTAGE_XML_DIR}/RaystageProxyGeometry.xml")
