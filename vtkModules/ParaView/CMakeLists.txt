vtk_module_add_module(Raystage::ParaView
  CLASSES
    vtkRaystageRayTraceTable
    vtkRaystageVolumeRepresentation
    vtkSMRaystageVolumeRepresentationProxy)
paraview_add_server_manager_xmls(XMLS
  "${RAYSTAGE_XML_DIR}/RaystageRepresentation.xml"
  "${RAYSTAGE_XML_DIR}/RaystageRayTrace.xml")
