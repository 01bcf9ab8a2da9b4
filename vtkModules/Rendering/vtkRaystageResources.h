/**
 * @file    vtkRaystageResources.h
 * @brief   The tables and textures of the ray traversal, each knowing when it is stale.
 *
 * The 1D table every frame reads, and the resources modules list in their
 * records (vtkRaystageModule::Resources): the 2D transfer function, the
 * pre-integration table, a precomputed gradient volume, the isosurface values.
 * Each is a vtkRaystageResource: Prepare(context) rebuilds it when what it was
 * made from changed (a resource made from another compares that one's
 * version), Bind/Unbind for the ray-traversal program, Release.
 */
#ifndef vtkRaystageResources_h
#define vtkRaystageResources_h

#include "vtkRaystageResource.h"

#include "vtkType.h" // for vtkMTimeType

#include <vector> // for std::vector

class vtkContourValues;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkVolumeProperty;
class vtkWindow;

/// The 1D colour and opacity transfer function as an RGBA table.
class vtkRaystageTransferFunctionTable : public vtkRaystageResource
{
public:
  static constexpr int Size = 4096;

  /// Rebuilds the table if the property or its functions changed; returns whether it did.
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);

  /// RGBA entries, as uploaded.
  const std::vector<float>& GetTable() const { return this->Table; }
  /// The map of a normalised value to the table coordinate: u = n * out[0] + out[1].
  void ValueToTable(const double dataRange[2], double out[2]) const;

  /// in_transferFunction1D, in_valueToTable, in_tableSize.
  void Bind(vtkShaderProgram* program, const double dataRange[2]);
  void Release(vtkWindow* window) override;

private:
  vtkMTimeType BuildTime = 0;
  double Range[2] = { 0, 1 };
  std::vector<float> Table;
};

/**
 * The property's 2D transfer function (value x gradient magnitude) as a
 * texture, as vtkOpenGLGPUVolumeRayCastMapper makes and reads it: resampled
 * (vtkImageResize) to at least 1024 texels a side, its whole extent looked up
 * at (normalised value, normalised gradient magnitude) in [0, 1]^2; the image's
 * origin and spacing are not read.
 */
class vtkRaystageTransferFunction2DTable : public vtkRaystageResource
{
public:
  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  /// Whether the property has an RGBA 2D transfer function to read.
  static bool IsAvailable(vtkVolumeProperty* property);

  /**
   * Rebuilds the texture and its axis mappings if the function or the volume
   * (its data range; `image` gives the spacing) changed; false if unavailable.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property, vtkImageData* image,
    const vtkRaystageVolumeTexture& volume);

  /// Opacity per texel (width x height, value fastest), for the block classification.
  const std::vector<float>& GetOpacity() const { return this->Opacity; }
  const int* GetSize() const { return this->Size; }
  const double* GetValueTo2D() const { return this->ValueTo2D; }
  const double* GetGradientTo2D() const { return this->GradientTo2D; }

  /// in_transferFunction2D, in_valueTo2D, in_gradientTo2D.
  void Bind(vtkShaderProgram* program);
  void Release(vtkWindow* window) override;

private:
  /// The texture size the stock mapper resamples an axis of n pixels to.
  static int StockTextureSize(vtkOpenGLRenderWindow* window, int n);
  /// The RGBA texels (clamped to [0, 1]) as the texture and the opacity table.
  void Upload(vtkOpenGLRenderWindow* window, vtkDataArray* rgba, int width, int height);
  /// The maps of the normalised value and of |grad f| to texture coordinates.
  void ComputeAxes(vtkImageData* image, const double dataRange[2]);

  vtkMTimeType BuildTime = 0;
  int VolumeVersion = -1;
  int Size[2] = { 0, 0 };
  double ValueTo2D[2] = { 1, 0 };
  double GradientTo2D[2] = { 1, 0 };
  std::vector<float> Opacity;
};

/// The pre-integration table of the 1D function for one step length.
class vtkRaystagePreIntegrationTable : public vtkRaystageResource
{
public:
  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  static constexpr int Size = 256;
  /// Straight pieces per ray step (pre_integrated.glsl): the table is made for step / this.
  static constexpr int PiecesPerStep = 2;

  /**
   * The step the table is made for: the world size of a voxel (the geometric
   * mean over the axes) over the sampling rate (the C++ twin of the step the
   * pre_integrated module rescales from).
   */
  static double NominalStep(vtkMatrix4x4* textureToWorld, const int dimensions[3], double rate);

  /// Rebuilds if the 1D table, the step or the unit distance changed.
  bool Update(vtkOpenGLRenderWindow* window, const vtkRaystageTransferFunctionTable& table,
    double step, double unitDistance);

  /// in_preIntegration, in_preIntegrationSize, in_preIntegrationStep.
  void Bind(vtkShaderProgram* program);
  void Release(vtkWindow* window) override;

private:
  int TableVersion = -1;
  double Step = 0;
  double UnitDistance = 0;
};

/// A precomputed 3-component gradient point array (RaystageGradient) as a texture.
class vtkRaystageGradientTexture : public vtkRaystageResource
{
public:
  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  /// The 3-component array of that name with one tuple per point, or nullptr.
  static vtkDataArray* FindArray(vtkImageData* image, const char* name);

  /// Uploads the array if it or its values changed; false if it is unusable.
  bool Update(vtkOpenGLRenderWindow* window, vtkImageData* image, const char* name);

  /// in_gradientVolume, in_precomputedToWorld (through the volume prop's matrix).
  void Bind(vtkShaderProgram* program, vtkMatrix4x4* propMatrix);
  void Release(vtkWindow* window) override;

private:
  vtkMTimeType UploadTime = 0;
  vtkDataArray* UploadedArray = nullptr; // identity only
};

/**
 * The property's isosurface values (ISO compositing), normalised like the
 * volume and sorted ascending, as a 1D float texture of one texel per value.
 */
class vtkRaystageIsoValueTable : public vtkRaystageResource
{
public:
  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  ///@}

  /**
   * Rebuilds if the property's values or the volume (its data range) changed;
   * returns whether it did. At most vtkRaystageModuleUniforms::MaxIsoValues
   * values are used, the first ones of the property's list.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property,
    const vtkRaystageVolumeTexture& volume);

  /// The values in the texture, and the property's values left out (beyond the limit).
  int GetNumberOfValues() const { return this->NumberOfValues; }
  int GetNumberOfIgnoredValues() const { return this->NumberOfIgnoredValues; }
  /**
   * True once for each list of values that had some left out (not again when
   * the same list is uploaded anew after a Release): when to warn.
   */
  bool TakeIgnoredValuesNotice();

  /// in_isoValues.
  void Bind(vtkShaderProgram* program);
  void Release(vtkWindow* window) override;

private:
  vtkMTimeType BuildTime = 0;
  int VolumeVersion = -1;
  int NumberOfValues = 0;
  int NumberOfIgnoredValues = 0;
  vtkContourValues* BuiltValues = nullptr; // identity only (another property's values)
  vtkMTimeType NoticeTime = 0;              // the values' time the last notice was for
  bool Notice = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageResources.h
