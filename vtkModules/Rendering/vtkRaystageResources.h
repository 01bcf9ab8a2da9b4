/**
 * @file    vtkRaystageResources.h
 * @brief   The GPU resources of vtkRaystageMapper, each knowing when it is stale.
 *
 * Each resource has Update(inputs) -> changed, Release(window) and Bind/Unbind
 * for the ray-traversal program (its textures and uniforms). Its dependencies
 * are its inputs: a resource made from another takes it as an argument and
 * compares that one's version (GetVersion changes at each rebuild), e.g. the
 * 2D table depends on the volume's data range, the pre-integration table on the
 * 1D table. Release makes the next Update rebuild.
 */
#ifndef vtkRaystageResources_h
#define vtkRaystageResources_h

#include "vtkNew.h"
#include "vtkRaystageVolumeUpload.h" // for vtkRaystageVolumeFormat
#include "vtkTextureObject.h"

#include <array>  // for std::array
#include <memory>
#include "vtkType.h"

#include <string>
#include <vector>

class vtkContourValues;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkRaystageBrickedVolume;
class vtkShaderProgram;
class vtkVolumeProperty;
class vtkWindow;

/// What every resource shares: a version, a texture, Bind/Unbind of the texture.
class vtkRaystageResource
{
public:
  vtkRaystageResource() = default;
  virtual ~vtkRaystageResource() = default;
  vtkRaystageResource(const vtkRaystageResource&) = delete;
  void operator=(const vtkRaystageResource&) = delete;

  /// Changes at each rebuild: what depends on this resource compares it.
  int GetVersion() const { return this->Version; }
  /// Rebuilds so far.
  int GetNumberOfUploads() const { return this->Version; }
  vtkTextureObject* GetTexture() { return this->Texture; }
  bool IsReady() const { return this->Texture->GetHandle() != 0; }

  /// Activates the texture and sets the sampler uniform `name` to its unit.
  void BindTexture(vtkShaderProgram* program, const char* name);
  void Unbind() { this->Texture->Deactivate(); }
  virtual void Release(vtkWindow* window);

protected:
  /// A linear, clamped texture made anew for the window.
  void ResetTexture(vtkOpenGLRenderWindow* window);

  int Version = 0;
  vtkNew<vtkTextureObject> Texture;
};

namespace raystage
{
struct BlockOccupancy;
struct BrickLayoutOptions;
}

/**
 * The scalars as a 3D texture in their own precision (vtkRaystageVolumeUpload):
 * the shader's value, texel * in_volumeScale + in_volumeShift, is the scalar
 * normalised to [0,1] over the finite data range. One texture, or, when raystage::BrickLayout cuts the volume into bricks (an
 * axis past GL_MAX_3D_TEXTURE_SIZE, over the byte budget, or a forced brick
 * size), an atlas of the resident bricks with a page table
 * (vtkRaystageBrickedVolume; the program then samples with parts/volume/bricked).
 */
class vtkRaystageVolumeTexture : public vtkRaystageResource
{
public:
  vtkRaystageVolumeTexture();
  ~vtkRaystageVolumeTexture() override;

  /**
   * Bricking settings for the next Update: the bytes the volume may take as
   * one texture (0: no budget) and the cells per brick to use at most (0:
   * automatic; forces bricking). A change makes the next Update lay out anew.
   */
  void SetBricking(double budgetBytes, int maximumBrickSize);
  /// More than one brick: the program must sample with parts/volume/bricked, after UpdateResidency.
  bool IsBricked() const;
  /**
   * Uploads the texels after an Update. Bricked volumes: makes resident the
   * bricks with a visible block of `occupancy` within two points
   * (raystage::ComputeResidentBricks), or every brick for nullptr, and uploads
   * what is new. A one-texture volume of at least SparseBrickingBytes is cut
   * into bricks (before its texture is uploaded, when it is new) once
   * `occupancy` leaves at most half of them resident: memory for what is
   * visible. It stays bricked until new data is uploaded. False with `error`
   * when the texture cannot be made.
   */
  bool UpdateResidency(
    vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy* occupancy, std::string& error);
  ///@{
  /// Texture bytes in use, bricks resident and bricks (1 and 1 for one texture).
  double GetResidentTextureBytes() const;
  int GetNumberOfResidentBricks() const;
  int GetNumberOfBricks() const;
  int GetNumberOfBrickUploads() const;
  ///@}

  /**
   * Prepares an upload of `scalars` (one component or, by mode/component, of
   * a vector) if they, their values, the mode or the shared range changed
   * since the last upload: range, format and brick layout, with the texels
   * left to UpdateResidency (so the block grid is built before the texture
   * takes its memory). The values are normalised over their own finite
   * range, or over the ranges of `shared` when given (all ranks' pieces of
   * one dataset: the value's, and each component's for components drawn
   * together). False with `error` set when there is no finite value.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkDataArray* scalars,
    int vectorMode, int component, const vtkRaystageSharedRanges* shared, bool& changed,
    std::string& error);

  const double* GetDataRange() const { return this->DataRange; }
  const int* GetDimensions() const { return this->Dimensions; }
  const vtkRaystageVolumeFormat& GetFormat() const { return this->Format; }

  /// in_volume, in_volumeDimensions, in_volumeScale/Shift (and the page table's when bricked).
  void Bind(vtkShaderProgram* program);
  void UnbindVolume();
  void Release(vtkWindow* window) override;

  /// One-texture volumes smaller than this stay one texture however sparse (bricks cost time).
  static constexpr double SparseBrickingBytes = 64.0 * 1024.0 * 1024.0;

private:
  /// Whether one texture is to be cut into bricks under `occupancy` (see UpdateResidency).
  bool IsWorthBricking(vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy);
  raystage::BrickLayoutOptions MakeBrickLayoutOptions(vtkOpenGLRenderWindow* window) const;
  /// Lays out the bricks; false when the volume is one texture (uploaded by Update itself).
  bool LayOutBricks(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode,
    int component);
  bool CreateSingleTexture(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode,
    int component);
  /// CreateSingleTexture of the prepared upload; false with `error` set.
  bool UploadSingleTexture(vtkOpenGLRenderWindow* window, std::string& error);
  // The range to normalise over (found or shared); false when there is no finite value.
  bool FindRange(vtkDataArray* scalars, int vectorMode, int component, const double* sharedRange,
    std::string& error);

  std::unique_ptr<vtkRaystageBrickedVolume> Bricks;
  double BudgetBytes = 0;
  int MaximumBrickSize = 0;
  double UploadedBudgetBytes = -1;
  int UploadedMaximumBrickSize = -1;
  vtkMTimeType UploadTime = 0;
  vtkDataArray* UploadedScalars = nullptr; // identity only
  int UploadedMode = -2;
  int UploadedVectorMode = -1;
  int UploadedComponent = -1;
  bool SparseBricked = false;        // cut into bricks by UpdateResidency, not by size
  bool SingleTexturePending = false; // prepared by Update, for UpdateResidency to upload
  std::array<size_t, 2> SparseChecked = { { 0, 0 } }; // occupancy IsWorthBricking last saw
  double DataRange[2] = { 0, 1 };
  bool SharedRange = false; // DataRange (and the component ranges) were given, not found
  vtkRaystageSharedRanges Shared; // what was given, when SharedRange
  int Dimensions[3] = { 0, 0, 0 };
  vtkRaystageVolumeFormat Format;
};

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

class vtkRaystageComponentTables;

/// The resources of one mapper, updated and bound as the configuration's modules need.
class vtkRaystageResourceSet
{
public:
  vtkRaystageResourceSet();
  ~vtkRaystageResourceSet();

  vtkRaystageVolumeTexture Volume;
  vtkRaystageTransferFunctionTable Table1D;
  vtkRaystageTransferFunction2DTable Table2D;
  vtkRaystagePreIntegrationTable PreIntegration;
  vtkRaystageGradientTexture Gradients;
  vtkRaystageIsoValueTable IsoValues;
  std::unique_ptr<vtkRaystageComponentTables> ComponentTables; ///< multi-component classifications

  /**
   * Updates what the modules need (vtkRaystageNeeds bits) beyond the volume and
   * the 1D table; false when one of them cannot be made.
   */
  bool UpdateForModules(vtkOpenGLRenderWindow* window, unsigned needs, vtkImageData* image,
    vtkVolumeProperty* property, const char* gradientArrayName, double preIntegrationStep,
    double unitDistance);

  /// Binds the volume, the 1D table and what `needs` asks for.
  void Bind(vtkShaderProgram* program, unsigned needs, vtkMatrix4x4* propMatrix);
  void Unbind(unsigned needs);
  void Release(vtkWindow* window);
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageResources.h
