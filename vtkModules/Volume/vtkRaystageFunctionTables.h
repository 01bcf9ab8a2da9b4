/**
 * @class   vtkRaystageFunctionTables
 * @brief   Tables of transfer functions over data ranges that doubles hold coarsely.
 *
 * vtkPiecewiseFunction::GetTable and vtkColorTransferFunction::GetTable place
 * their samples at lo + i (hi - lo) / (n - 1) in double: over 2e18 + [0, 1024]
 * those positions are multiples of 256 (the spacing of doubles there), and the
 * table is a staircase of five steps. Sample() gives the same table, but
 * where the doubles near the range are coarser than a thousandth of the
 * table's step it samples a copy of the function shifted by -lo over
 * [0, hi - lo] (exact: the nodes lie near lo). Elsewhere it is GetTable itself.
 * Used for vtkRaystageMapper's tables and the reference renderer's.
 */
#ifndef vtkRaystageFunctionTables_h
#define vtkRaystageFunctionTables_h

#include "RaystageVolumeModule.h" // for export macro

// Plain C++ API (no vtkObject): hidden from VTK's wrapping tools.
#ifndef __VTK_WRAP__

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class RAYSTAGEVOLUME_EXPORT vtkRaystageFunctionTables
{
public:
  ///@{
  /// n values (colours: 3n) of the function from lo to hi, as GetTable gives them.
  static void Sample(vtkPiecewiseFunction* function, double lo, double hi, int n, float* out);
  static void Sample(vtkPiecewiseFunction* function, double lo, double hi, int n, double* out);
  static void Sample(vtkColorTransferFunction* function, double lo, double hi, int n, float* out);
  static void Sample(vtkColorTransferFunction* function, double lo, double hi, int n, double* out);
  ///@}

  /// Whether doubles near [lo, hi] are coarser than a thousandth of the step of n samples.
  static bool SamplesRelative(double lo, double hi, int n);

  vtkRaystageFunctionTables() = delete;
};

#endif // __VTK_WRAP__
#endif
// VTK-HeaderTest-Exclude: vtkRaystageFunctionTables.h
