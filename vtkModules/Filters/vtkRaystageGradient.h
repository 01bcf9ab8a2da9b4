/**
 * @class   vtkRaystageGradient
 * @brief   Gradient stage: the image plus a precomputed 3-component gradient point array.
 *
 * Image data in; the same image out (a shallow copy) with one more point array,
 * by default named "Gradient": a float 3-component array holding the gradient
 * of the chosen point scalars in world axes and in data units per world length.
 * Central differences are used in the interior and one-sided differences on the
 * boundary of the extent; each index-space difference is divided by the spacing
 * and the result is taken through the image's direction matrix (the inverse
 * transpose of direction * diag(spacing), i.e. plain rotation for an orthonormal
 * direction matrix). Along an axis with a single point the gradient is zero, so
 * 2D images work.
 *
 * The scalars are chosen with SetInputArrayToProcess(0, ...); by default the
 * active point scalars. Any numeric type with one component is accepted; a
 * multi-component, bit, cell-only or missing array, an empty image or a
 * singular index-to-world map is reported with vtkErrorMacro, and the output is
 * then the input passed through without the gradient array.
 *
 * With ComputeMagnitude on, a one-component float array "GradientMagnitude"
 * (MagnitudeArrayName()) with the length of the gradient is added too, e.g. for
 * 2D transfer functions.
 *
 * vtkRaystageMapper's "Precomputed" gradient mode reads the 3-component point
 * array named ResultArrayName instead of taking differences in the shader.
 * The work is multithreaded with vtkSMPTools.
 */
#ifndef vtkRaystageGradient_h
#define vtkRaystageGradient_h

#include "RaystageFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class RAYSTAGEFILTERS_EXPORT vtkRaystageGradient : public vtkImageAlgorithm
{
public:
  static vtkRaystageGradient* New();
  vtkTypeMacro(vtkRaystageGradient, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the 3-component gradient point array of the output. Default
   * "Gradient" (DefaultResultArrayName()); null or empty means the default.
   */
  vtkSetStringMacro(ResultArrayName);
  vtkGetStringMacro(ResultArrayName);
  ///@}

  ///@{
  /**
   * Also add a one-component float point array "GradientMagnitude" with the
   * length of the gradient. Default off.
   */
  vtkSetMacro(ComputeMagnitude, bool);
  vtkGetMacro(ComputeMagnitude, bool);
  vtkBooleanMacro(ComputeMagnitude, bool);
  ///@}

  /// The default name of the gradient array: "Gradient".
  static const char* DefaultResultArrayName() { return "Gradient"; }

  /// The name of the magnitude array added with ComputeMagnitude: "GradientMagnitude".
  static const char* MagnitudeArrayName() { return "GradientMagnitude"; }

protected:
  vtkRaystageGradient();
  ~vtkRaystageGradient() override;

  /// Asks for the requested extent grown by one point (within the whole
  /// extent), so the points of a piece get central differences where possible.
  int RequestUpdateExtent(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* ResultArrayName = nullptr;
  bool ComputeMagnitude = false;

private:
  vtkRaystageGradient(const vtkRaystageGradient&) = delete;
  void operator=(const vtkRaystageGradient&) = delete;
};

#endif
