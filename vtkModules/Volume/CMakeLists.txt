# The volume's data as every stage reads it, with no GL: the scalars to draw and
# their normalised values (vtkRaystageScalars), the blocks visible under a
# classification with their tight hull (vtkRaystageVisibleBlocks), and the
# transfer functions' tables over ranges that doubles hold coarsely
# (vtkRaystageFunctionTables). The mapper, the proxy-geometry filter, the
# reference renderer and the bench share them.
vtk_module_add_module(Raystage::Volume
  HEADERS vtkRaystageFunctionTables.h vtkRaystageScalars.h vtkRaystageVisibleBlocks.h
  # A lone enum class: VTK's Python wrapper generates code that does not compile for it.
  NOWRAP_HEADERS vtkRaystageBlockRule.h
  SOURCES vtkRaystageFunctionTables.cxx vtkRaystageScalars.cxx vtkRaystageVisibleBlocks.cxx)
# Public: vtkRaystageVisibleBlocks.h speaks raystage::BlockOccupancy.
vtk_module_link(Raystage::Volume PUBLIC RaystageCore)
