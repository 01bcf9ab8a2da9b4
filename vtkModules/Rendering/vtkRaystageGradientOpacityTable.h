/**
 * @class   vtkRaystageGradientOpacityTable
 * @brief   The volume property's gradient opacity functions as a table, one row per component.
 *
 * What shaders/parts/gradient_opacity/table.glsl reads, built as
 * vtkOpenGLGPUVolumeRayCastMapper reads the property (vtkVolumeInputHelper::
 * UpdateGradientOpacityTransferFunction, vtkOpenGLVolumeGradientOpacityTable):
 * row i holds vtkVolumeProperty::GetGradientOpacity(i) (component 0's for one
 * component and for dependent components) over gradient magnitudes
 * [0, a quarter of component i's data range], the range the stock shader
 * normalises its gradient magnitude by; a disabled function
 * (SetDisableGradientOpacity) is the property's default, 1 everywhere, and a
 * component without a function has a row of 1 (stock reads an empty texture
 * there, which zeroes every component). Values are clamped to [0, 1]. The
 * stock mapper also multiplies each independent component's opacity by every
 * component's weight, which draws nothing once one weight is 0; Raystage does
 * not (the weights mix the components, as without gradient opacity).
 *
 * Bound with the stock gradient's cell step (n / (n - 1)^2 in texture space,
 * one stock texel cell) and the axis factors 2 * mean spacing / spacing that
 * turn normalised central differences into the table coordinate.
 */
#ifndef vtkRaystageGradientOpacityTable_h
#define vtkRaystageGradientOpacityTable_h

#include "vtkRaystageResource.h" // for vtkRaystageResource

#include "vtkType.h" // for vtkMTimeType

#include <vector> // for std::vector

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkVolumeProperty;

class vtkRaystageGradientOpacityTable : public vtkRaystageResource
{
public:
  static constexpr int Size = 1024; ///< entries per row
  static constexpr int Rows = 4;

  /**
   * Whether a volume of `components` drawn with this property has a gradient
   * opacity to apply: a 1D transfer function mode and a function set (not
   * disabled) for component 0, or for any component of independent ones.
   */
  static bool IsUsed(vtkVolumeProperty* property, int components);

  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  /**
   * Rebuilds the rows if the property, its functions or the ranges changed;
   * returns whether it did. ranges[i] is component i's data range.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property,
    const double ranges[Rows][2], int components);

  /// Row i's value at table coordinate u in [0, 1] (linear between entries), for tests.
  double Lookup(int row, double u) const;

  /// in_gradientOpacity, in_gradientOpacitySize, in_gradientOpacityCellStep, in_gradientOpacityAxes.
  void Bind(vtkShaderProgram* program, vtkImageData* image);
  void Release(vtkWindow* window) override;

private:
  void BuildRow(int row, vtkVolumeProperty* property, int function, const double range[2]);

  vtkMTimeType BuildTime = 0;
  int BuiltIndependent = -1;
  int BuiltComponents = 0;
  double BuiltRanges[Rows][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 } };
  std::vector<float> Table;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageGradientOpacityTable.h
