# The CPU reference renderer (RaystageCore) behind a VTK algorithm, and helpers
# that move float RGBA images between VTK, the framebuffer and the core.
vtk_module_add_module(Raystage::Reference
  CLASSES vtkRaystageReferenceRenderer
  HEADERS vtkRaystageReferenceUtilities.h
  SOURCES vtkRaystageReferenceUtilities.cxx)
# Public: vtkRaystageReferenceUtilities.h speaks raystage::FloatImage.
vtk_module_link(Raystage::Reference PUBLIC RaystageCore)
