/**
 * @file RaystageProperties.h
 * @brief Volume properties (colour and opacity transfer functions) for the
 * generated and the read volumes.
 */
#ifndef RaystageProperties_h
#define RaystageProperties_h

#include "vtkSmartPointer.h"

#include <functional>
#include <string>

class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace raystage_toolkit
{
/// A property of these functions: linear interpolation, no shading.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double unitDistance);

/**
 * The tests' transfer function over [lo, hi]: blue-green-yellow-red, opacity 0
 * below 30% of the range rising to 0.9 at the top.
 */
vtkSmartPointer<vtkVolumeProperty> MakeProperty(double lo, double hi, double unitDistance);

/**
 * The transfer function of MakeSparseVolume(n): opacity 0 below 0.1, 0.12 at
 * the shell's peak (0.45), 0.7 at 1; blue shell, orange blobs; unit distance
 * 2 voxels (2 n / 256). valueScale: the volume's values were scaled by it
 * (MakeSparseBox's), so are the function's points.
 */
vtkSmartPointer<vtkVolumeProperty> MakeSparseProperty(int n, double valueScale = 1.0);

/**
 * ParaView's defaults for a new volume: "Cool to Warm" colours and a linear
 * opacity ramp from 0 to 1 over the scalar range, the approximate cell length
 * (diagonal / cube root of the number of cells) as scalar opacity unit
 * distance. `description` (if given) gets a sentence saying so, with the figures.
 */
vtkSmartPointer<vtkVolumeProperty> MakeParaViewLikeProperty(
  vtkImageData* image, std::string* description = nullptr);

/// Sets the RGBA of pixel (i, j) of a 2D transfer function (it comes in as 0, 0, 0, 0).
using TransferFunction2DFill = std::function<void(int i, int j, float rgba[4])>;

/**
 * A 2D transfer function (vtkVolumeProperty::SetTransferFunction2D): a
 * width x height image of float RGBA (value along x, gradient magnitude along
 * y), origin 0 and spacing 1 (set others on it), each pixel filled by `fill`.
 */
vtkSmartPointer<vtkImageData> MakeTransferFunction2D(
  int width, int height, const TransferFunction2DFill& fill);
/// Sets the RGBA at (value, gradient) in [0, 1]^2 of a unit-square 2D transfer function.
using UnitTransferFunction2DFill = std::function<void(double value, double gradient, double rgba[4])>;

/**
 * A 256 x 256 2D transfer function filled at its pixels' fractions of [0, 1]
 * on each axis, made for a gradient range of 0.1 (its spacing; origin and
 * spacing are read by no ray caster), set as the property's, in 2D mode.
 */
void SetUnitTransferFunction2D(vtkVolumeProperty* property, const UnitTransferFunction2DFill& fill);
} // namespace raystage_toolkit

#endif
