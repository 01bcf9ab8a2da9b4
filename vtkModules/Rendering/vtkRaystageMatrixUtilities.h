/**
 * @file vtkRaystageMatrixUtilities.h
 * @brief Matrix helpers shared by the Raystage render passes.
 */
#ifndef vtkRaystageMatrixUtilities_h
#define vtkRaystageMatrixUtilities_h

#include "vtkMatrix4x4.h"

namespace vtkRaystageMatrixUtilities
{
/// vtkMatrix4x4 is row-major; GLSL reads uniforms column-major.
inline void ToColumnMajor(vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}
} // namespace vtkRaystageMatrixUtilities

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMatrixUtilities.h
