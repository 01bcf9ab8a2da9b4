// VTK-HeaderTest-Exclude: vtkRaystageStatisticsPass.cxx
#include "vtkRaystageStatisticsPass.h"

#include <vector>

vtkRaystageStatisticsPass::vtkRaystageStatisticsPass() = default;

vtkRaystageStatisticsPass::~vtkRaystageStatisticsPass() = default;

void vtkRaystageStatisticsPass::Run(vtkOpenGLRenderWindow* window, const int size[2],
  const std::function<void()>& draw, vtkIdType& rays, vtkIdType& samples,
  vtkIdType& samplesInNonEmptyBlocks, vtkIdType& textureSamples)
{
  std::vector<float> counts;
  this->Target.Draw(window, size, 0.0f, draw, counts);
  rays = samples = samplesInNonEmptyBlocks = textureSamples = 0;
  for (size_t i = 0; i < counts.size(); i += 4)
  {
    samples += static_cast<vtkIdType>(counts[i]);
    samplesInNonEmptyBlocks += static_cast<vtkIdType>(counts[i + 1]);
    textureSamples += static_cast<vtkIdType>(counts[i + 2]);
    rays += counts[i + 3] > 0.5f ? 1 : 0;
  }
}

void vtkRaystageStatisticsPass::Release(vtkWindow* window)
{
  this->Target.Release(window);
}
