// VTK-HeaderTest-Exclude: vtkRaystagePass.cxx
#include "vtkRaystagePass.h"

#include "vtkRaystageFramePlan.h"

vtkRaystageShaderConfiguration vtkRaystagePass::Configure(const vtkRaystageFramePlan& plan) const
{
  return plan.Config;
}
