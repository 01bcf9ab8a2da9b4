#include "vtkRaystageFunctionTables.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
// A copy of the opacity function with every node moved by -lo (all read
// before any is moved: a moved node re-sorts the function).
void ShiftNodes(vtkPiecewiseFunction* function, double lo, vtkPiecewiseFunction* shifted)
{
  shifted->DeepCopy(function);
  std::vector<std::array<double, 4>> nodes(shifted->GetSize());
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    shifted->GetNodeValue(static_cast<int>(i), nodes[i].data());
  }
  shifted->RemoveAllPoints();
  for (const std::array<double, 4>& n : nodes)
  {
    shifted->AddPoint(n[0] - lo, n[1], n[2], n[3]);
  }
}

// A copy of the colour function with every node moved by -lo.
void ShiftNodes(vtkColorTransferFunction* function, double lo, vtkColorTransferFunction* shifted)
{
  shifted->DeepCopy(function);
  std::vector<std::array<double, 6>> nodes(shifted->GetSize());
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    shifted->GetNodeValue(static_cast<int>(i), nodes[i].data());
  }
  shifted->RemoveAllPoints();
  for (const std::array<double, 6>& n : nodes)
  {
    shifted->AddRGBPoint(n[0] - lo, n[1], n[2], n[3], n[4], n[5]);
  }
}

// GetTable over [lo, hi], through a copy shifted by -lo where doubles near lo are too coarse.
template <typename Function, typename Out>
void SampleFunction(Function* function, double lo, double hi, int n, Out* out)
{
  if (!vtkRaystageFunctionTables::SamplesRelative(lo, hi, n))
  {
    function->GetTable(lo, hi, n, out);
    return;
  }
  vtkNew<Function> shifted;
  ShiftNodes(function, lo, shifted);
  shifted->GetTable(0.0, hi - lo, n, out);
}
} // namespace

bool vtkRaystageFunctionTables::SamplesRelative(double lo, double hi, int n)
{
  const double largest = std::max(std::abs(lo), std::abs(hi));
  const double step = (hi - lo) / std::max(n - 1, 1);
  const double spacing = largest * std::numeric_limits<double>::epsilon();
  return std::isfinite(largest) && step > 0.0 && step < 1000.0 * spacing;
}

void vtkRaystageFunctionTables::Sample(
  vtkPiecewiseFunction* function, double lo, double hi, int n, float* out)
{
  SampleFunction(function, lo, hi, n, out);
}

void vtkRaystageFunctionTables::Sample(
  vtkPiecewiseFunction* function, double lo, double hi, int n, double* out)
{
  SampleFunction(function, lo, hi, n, out);
}

void vtkRaystageFunctionTables::Sample(
  vtkColorTransferFunction* function, double lo, double hi, int n, float* out)
{
  SampleFunction(function, lo, hi, n, out);
}

void vtkRaystageFunctionTables::Sample(
  vtkColorTransferFunction* function, double lo, double hi, int n, double* out)
{
  SampleFunction(function, lo, hi, n, out);
}
