/**
 * @file RaystageVolumes.h
 * @brief Generated volumes (analytic, sparse, ParaView's Wavelet) and volume
 * files, for the tests, the demo and the bench.
 */
#ifndef RaystageVolumes_h
#define RaystageVolumes_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h" // VTK_FLOAT

#include <functional>
#include <string>

class vtkImageData;

namespace raystage_toolkit
{
/**
 * An n^3 image (the same origin and spacing on every axis) with one point
 * scalar array of scalarType named `name`, value f(i, j, k) at point (i, j, k).
 * Filled in parallel (vtkSMPTools): f must be safe to call from several threads.
 */
vtkSmartPointer<vtkImageData> MakeGrid(int n, double spacing, double origin, const char* name,
  const std::function<double(int, int, int)>& f, int scalarType = VTK_FLOAT);

/// As MakeGrid on a dims[0] x dims[1] x dims[2] grid.
vtkSmartPointer<vtkImageData> MakeGrid(const int dims[3], double spacing, double origin,
  const char* name, const std::function<double(int, int, int)>& f, int scalarType = VTK_FLOAT);

/**
 * Marschner-Lobb (fM = 6, alpha = 0.25) sampled at n^3 points on [-1,1]^3,
 * value * valueScale + valueShift (rounded for integral scalar types).
 */
vtkSmartPointer<vtkImageData> MakeMarschnerLobb(
  int n, int scalarType = VTK_FLOAT, double valueScale = 1.0, double valueShift = 0.0);

/// f sampled at n^3 points on [-1,1]^3 (float scalars "values"); f as for MakeGrid.
vtkSmartPointer<vtkImageData> MakeAnalyticVolume(
  int n, const std::function<double(const double x[3])>& f);

/**
 * n^3 float points (spacing 1, origin 0): 7 Gaussian blobs and a thin spherical
 * shell (peak 0.45), 0 elsewhere, the shapes scaled with n / 256. Under
 * MakeSparseProperty most 8^3 blocks are empty.
 */
vtkSmartPointer<vtkImageData> MakeSparseVolume(int n);

/**
 * The sparse volume on any dims[0] x dims[1] x dims[2] grid (spacing 1,
 * origin 0): the blobs at the same fractions of each axis, sized by the
 * shortest axis / 256, the shell an ellipsoid at 0.36 of each axis, as thick
 * as the n^3 shell of the shortest axis. Values in [0, 1] times valueScale
 * (rounded for integral scalar types: 255 for unsigned char fills its range).
 * For the big volumes of the bench (filled in parallel, no temporary copy).
 */
vtkSmartPointer<vtkImageData> MakeSparseBox(
  const int dims[3], int scalarType = VTK_FLOAT, double valueScale = 1.0);

/// ParaView's Wavelet source (vtkRTAnalyticSource, default parameters) at n^3 points: dense.
vtkSmartPointer<vtkImageData> MakeWaveletVolume(int n);

/**
 * A volume from a .vti, .mhd/.mha or legacy .vtk file (extension case
 * ignored), with a one-component point scalar array (the first array becomes
 * the scalars when none is active). nullptr when the file is missing,
 * unreadable or not such a 3D image; `error` (if given) then says why.
 */
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string* error = nullptr);

/// The shared real data folder (../shared/data next to the checkout), or "" if absent.
std::string SharedDataDirectory();

/// An n^3 image whose only point array is text (a vtkStringArray "names"): nothing numeric.
vtkSmartPointer<vtkImageData> MakeStringArrayOnlyImage(int n);

/**
 * The integer values of `shifted` (e.g. Marschner-Lobb in [0, 1000]) plus
 * `base`, added in integers (through a double, steps below 256 vanish at
 * 2^61), in an Array (vtkLongLongArray, vtkUnsignedLongLongArray, ...) named
 * "values" on the same grid.
 */
template <typename Array, typename T>
vtkSmartPointer<vtkImageData> AddIntegerBase(vtkImageData* shifted, T base)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(shifted);
  vtkDataArray* from = shifted->GetPointData()->GetScalars();
  vtkNew<Array> values;
  values->SetName("values");
  values->SetNumberOfTuples(from->GetNumberOfTuples());
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, base + static_cast<T>(static_cast<long long>(from->GetTuple1(i))));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}
} // namespace raystage_toolkit

#endif
