/**
 * @file vtkRaystageMatrixUtilities.h
 * @brief Matrix helpers shared by the Raystage render passes.
 */
#ifndef vtkRaystageMatrixUtilities_h
#define vtkRaystageMatrixUtilities_h

#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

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

/**
 * The 3x3 inverse transpose of a matrix's linear part, column-major for GLSL,
 * scaled: what takes a gradient (a covector) from the matrix's input space to
 * its output space.
 */
inline void InverseTransposeLinear(vtkMatrix4x4* m, double scale, float out[9])
{
  vtkNew<vtkMatrix3x3> linear;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear->SetElement(r, c, m->GetElement(r, c));
    }
  }
  linear->Invert();
  linear->Transpose();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c * 3 + r] = static_cast<float>(scale * linear->GetElement(r, c));
    }
  }
}

/// The 3x3 linear part of a matrix, column-major for GLSL.
inline void LinearColumnMajor(vtkMatrix4x4* m, float out[9])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c * 3 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

/// The determinant of a matrix's linear part (< 0: it mirrors).
inline double LinearDeterminant(vtkMatrix4x4* m)
{
  return vtkMath::Determinant3x3(m->GetElement(0, 0), m->GetElement(0, 1), m->GetElement(0, 2),
    m->GetElement(1, 0), m->GetElement(1, 1), m->GetElement(1, 2), m->GetElement(2, 0),
    m->GetElement(2, 1), m->GetElement(2, 2));
}
} // namespace vtkRaystageMatrixUtilities

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMatrixUtilities.h
