// VTK-HeaderTest-Exclude: vtkRaystageStatisticsPass.cxx
#include "vtkRaystageStatisticsPass.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageRayCaster.h"

#include <vector>

vtkRaystageStatisticsPass::vtkRaystageStatisticsPass() = default;
vtkRaystageStatisticsPass::~vtkRaystageStatisticsPass() = default;

vtkRaystageShaderConfiguration vtkRaystageStatisticsPass::Configure(
  const vtkRaystageFramePlan& plan) const
{
  vtkRaystageShaderConfiguration counting = plan.Config;
  counting.Set(vtkRaystageSlot::Output, vtkRaystageModules::Get(vtkRaystageModuleRole::StatisticsOutput));
  counting.Set(vtkRaystageSlot::Statistics, vtkRaystageModules::Get(vtkRaystageModuleRole::Counting));
  return counting;
}

void vtkRaystageStatisticsPass::Run(const vtkRaystageFrame& frame)
{
  const vtkRaystageShaderConfiguration counting = this->Configure(*frame.Plan);
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, counting, false);
  if (!program)
  {
    return;
  }
  std::vector<float> counts;
  this->Target.Draw(frame.Window, frame.Plan->Size, 0.0f,
    [&] { frame.RayCaster->Draw(frame, program, counting); }, counts);
  Counts& last = this->Last;
  last = Counts();
  for (size_t i = 0; i < counts.size(); i += 4)
  {
    last.Samples += static_cast<vtkIdType>(counts[i]);
    last.SamplesInNonEmptyBlocks += static_cast<vtkIdType>(counts[i + 1]);
    last.TextureSamples += static_cast<vtkIdType>(counts[i + 2]);
    last.Rays += counts[i + 3] > 0.5f ? 1 : 0;
  }
}

void vtkRaystageStatisticsPass::Release(vtkWindow* window)
{
  this->Target.Release(window);
}
