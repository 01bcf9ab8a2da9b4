vtk_module_add_module(Raystage::Filters
  CLASSES vtkRaystageGradient)
paraview_add_server_manager_xmls(XMLS "${RAYSTAGE_XML_DIR}/RaystageGradient.xml")
