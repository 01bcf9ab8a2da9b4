/**
 * @file    vtkRaystageStatisticsPass.h
 * @brief   The counting pass of vtkRaystageMapper: one draw into a float target, read back and summed.
 *
 * The statistics output (shaders/output/statistics.glsl) writes per pixel the
 * samples taken, those in blocks that can be visible, the texture reads and 1
 * where a ray was cast; Run draws it off screen and adds them up.
 */
#ifndef vtkRaystageStatisticsPass_h
#define vtkRaystageStatisticsPass_h

#include "vtkRaystageFloatTarget.h"
#include "vtkType.h"

#include <functional>

class vtkOpenGLRenderWindow;
class vtkWindow;

class vtkRaystageStatisticsPass
{
public:
  vtkRaystageStatisticsPass();
  ~vtkRaystageStatisticsPass();
  vtkRaystageStatisticsPass(const vtkRaystageStatisticsPass&) = delete;
  void operator=(const vtkRaystageStatisticsPass&) = delete;

  /// Runs `draw` into a size[0] x size[1] float target and sums what it wrote.
  void Run(vtkOpenGLRenderWindow* window, const int size[2], const std::function<void()>& draw,
    vtkIdType& rays, vtkIdType& samples, vtkIdType& samplesInNonEmptyBlocks,
    vtkIdType& textureSamples);

  void Release(vtkWindow* window);

private:
  vtkRaystageFloatTarget Target;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStatisticsPass.h
