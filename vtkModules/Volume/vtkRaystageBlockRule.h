/**
 * @file    vtkRaystageBlockRule.h
 * @brief   How a classification tells the blocks that cannot be visible: the one list of rules.
 *
 * A classification module's record names its rule (vtkRaystageModule::BlockRule);
 * vtkRaystageVisibleBlocks classifies blocks by it, and empty-space skipping
 * skips only where the configuration has one.
 */
#ifndef vtkRaystageBlockRule_h
#define vtkRaystageBlockRule_h

enum class vtkRaystageBlockRule
{
  NotSkippable,  ///< no rule: blocks are never skipped
  Table1D,       ///< opacity of the 1D table over the block's value range
  PreIntegrated, ///< the same, dilated to the segments that touch the block
  Intensity,     ///< opacity = value: the block's maximum
  Table2D        ///< the 2D function over the block's value and gradient ranges
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageBlockRule.h
