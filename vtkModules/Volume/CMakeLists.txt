# The volume's data as every stage reads it, with no GL: the scalars to draw and
# their normalised values (vtkRaystageScalars), the blocks visible under a
# classification with their tight hull (vtkRaystageVisibleBlocks), and the
# transfer functions' tables over ranges that doubles hold coarsely
# (vtkRaystageFunctionTables). The mapper, the proxy-geometry filter, the
# reference renderer and the bench share them.
vtk_module_add_module(Raystage::Volume
  HEADERS vtkRaystageScalars.h vtkRaystageVisibleBlocks.h vtkRaystageFunctionTables.h
  SOURCES vtkRaystageScalars.cxx vtkRaystageVisibleBlocks.cxx vtkRaystageFunctionTables.cxx)
# Public: vtkRaystageVisibleBlocks.h speaks raystage::BlockOccupancy.
vtk_module_link(Raystage::Volume PUBLIC RaystageCore)
