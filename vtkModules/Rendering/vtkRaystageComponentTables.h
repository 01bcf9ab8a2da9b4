/**
 * @class   vtkRaystageComponentTables
 * @brief   The colour and opacity functions of a multi-component volume, one RGBA row per component.
 *
 * What shaders/classification/component_tables.glsl reads for the
 * multi-component classifications (dependent_rgba, luminance_alpha,
 * independent_components), built as vtkOpenGLGPUVolumeRayCastMapper reads
 * the property:
 *
 * - Row i holds the colour function and scalar opacity function of component
 *   i when the property's IndependentComponents is on, else those of
 *   component 0 for every row (dependent components have one pair of
 *   functions: colour of component 0, opacity of the last component). Each
 *   row spans both of its functions' ranges (beyond them the end values hold),
 *   as vtkRaystageTransferFunctionTable does for one component.
 * - in_componentToTable[i] maps component i's normalised value (over its own
 *   finite range, vtkRaystageVolumeFormat::ComponentRange) to row i's table
 *   coordinate.
 * - in_componentUnitDistance[i] is the property's scalar opacity unit
 *   distance of component i (1 where it is not a positive length): the stock
 *   mapper corrects the opacity read from component i with it, so the
 *   dependent modes use the opacity component's (3 for RGBA, 1 for
 *   luminance-alpha).
 * - in_componentWeight (the property's component weights) and
 *   in_numberOfComponents for independent components.
 * - in_directScale / in_directShift: the values the stock mapper reads four
 *   dependent components as, from the normalised ones. It does not normalise
 *   them: OpenGL's texel (8/16-bit over the type's maximum), a float as it is,
 *   the others (converted on the CPU) over their range; its opacity table over
 *   component 3's data range is read at that value.
 */
#ifndef vtkRaystageComponentTables_h
#define vtkRaystageComponentTables_h

#include "vtkRaystageResource.h" // for vtkRaystageResource

#include "vtkType.h" // for vtkMTimeType

#include <vector>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkVolumeProperty;
struct vtkRaystageVolumeFormat;

class vtkRaystageComponentTables : public vtkRaystageResource
{
public:
  static constexpr int Size = 4096; ///< entries per row
  static constexpr int Rows = 4;

  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  /// Rebuilds the rows if the property or its functions changed; returns whether it did.
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);

  /// The map of component i's normalised value to its row: u = n * out[0] + out[1].
  void ValueToTable(int row, const double componentRange[2], double out[2]) const;

  /**
   * in_componentTables, in_componentToTable, in_componentTableSize,
   * in_componentUnitDistance, in_componentWeight, in_numberOfComponents,
   * in_directScale, in_directShift.
   */
  void Bind(vtkShaderProgram* program, const vtkRaystageVolumeFormat& format);
  void Release(vtkWindow* window) override;

private:
  void BuildRow(int row, vtkVolumeProperty* property, int functions);

  vtkMTimeType BuildTime = 0;
  int BuiltIndependent = -1;
  double Range[Rows][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } };
  double UnitDistance[Rows] = { 1, 1, 1, 1 };
  double Weight[Rows] = { 1, 1, 1, 1 };
  std::vector<float> Table;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageComponentTables.h
