/**
 * @file    vtkRaystageStatisticsPass.h
 * @brief   The counting pass of vtkRaystageMapper: one draw into a float target, read back and summed.
 *
 * The frame's modules with the statistics output (shaders/output/statistics.glsl)
 * and the counting statistics module: it writes per pixel the samples taken,
 * those in blocks that can be visible, the texture reads and 1 where a ray was
 * cast; Run draws it off screen and adds them up.
 */
#ifndef vtkRaystageStatisticsPass_h
#define vtkRaystageStatisticsPass_h

#include "vtkRaystageFloatTarget.h"
#include "vtkRaystagePass.h"
#include "vtkType.h"

class vtkWindow;

class vtkRaystageStatisticsPass : public vtkRaystagePass
{
public:
  vtkRaystageStatisticsPass();
  ~vtkRaystageStatisticsPass() override;

  /// What the last Run counted.
  struct Counts
  {
    vtkIdType Rays = 0;
    vtkIdType Samples = 0;
    vtkIdType SamplesInNonEmptyBlocks = 0;
    vtkIdType TextureSamples = 0;
  };
  const Counts& GetCounts() const { return this->Last; }

  /// The frame's modules with the statistics output and the counting module.
  vtkRaystageShaderConfiguration Configure(const vtkRaystageFramePlan& plan) const override;
  void Run(const vtkRaystageFrame& frame) override;
  void Release(vtkWindow* window) override;

private:
  vtkRaystageFloatTarget Target;
  Counts Last;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStatisticsPass.h
