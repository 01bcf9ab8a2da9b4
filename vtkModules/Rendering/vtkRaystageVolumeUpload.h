/**
 * @class   vtkRaystageVolumeUpload
 * @brief   The scalars into a 3D texture in their own precision, a slab at a time.
 *
 * How vtkRaystageMapper's volume texture holds values (ChooseFormat) and how
 * they get there (UploadRegion), with no full-size copy on the CPU:
 *
 * - 8- and 16-bit integers, one component read, become normalised R8 / R16
 *   texels (signed ones shifted by the type's minimum), as many bytes per
 *   voxel as the input. Single-component arrays go to OpenGL straight from
 *   their memory; components of vectors through a slab buffer.
 * - Everything else (float, double, 32/64-bit integers, magnitudes) becomes
 *   R32F, normalised to [0,1] over the data range in double precision where
 *   the type needs it, 64-bit integers past 2^53 subtracted as integers first
 *   (vtkRaystageScalars::Normalisation, found once by ChooseFormat;
 *   vtkRaystageScalars::ReadNormalisedTuples), a slab of whole xy-layers at a time.
 *
 * The shader's value is texel * Scale + Shift: (v - range[0]) / (range[1] -
 * range[0]) for both (shaders/raycast.glsl, rs_sampleVolume). Regions let a
 * brick of the volume go to its own place in a larger texture.
 *
 * With the vector mode ALL_COMPONENTS an array of 2 to 4 components becomes
 * one RG / RGB / RGBA texture of the same texel types (8/16-bit in place,
 * the rest R32F-like, normalised on the CPU per component), each component
 * normalised over its own finite range by its ComponentScale/ComponentShift
 * (shaders/volume/components.glsl); Scale and Shift are component 0's. The
 * pieces of one dataset on several ranks normalise every component over the
 * ranges they share (vtkRaystageSharedRanges), so that equal values map to
 * equal texels on every rank.
 */
#ifndef vtkRaystageVolumeUpload_h
#define vtkRaystageVolumeUpload_h

#include "vtkRaystageScalars.h" // for vtkRaystageScalars::Normalisation
#include "vtkType.h"

class vtkDataArray;
class vtkTextureObject;

/// A volume texture's texel type and its map to normalised values.
struct vtkRaystageVolumeFormat
{
  int TexelType = VTK_FLOAT;  ///< VTK_UNSIGNED_CHAR (R8), VTK_UNSIGNED_SHORT (R16) or VTK_FLOAT (R32F)
  int BytesPerVoxel = 4;
  double Scale = 1.0;         ///< normalised value = texel * Scale + Shift
  double Shift = 0.0;
  double TypeMinimum = 0.0;   ///< subtracted from 8/16-bit values before they become texels
  int Components = 1;         ///< channels per texel: 1, or 2-4 for ALL_COMPONENTS
  double ComponentScale[4] = { 1, 1, 1, 1 }; ///< per channel: normalised = texel * scale + shift
  double ComponentShift[4] = { 0, 0, 0, 0 };
  double ComponentRange[4][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } }; ///< finite ranges
  int SourceType = VTK_FLOAT; ///< the scalars' own type (ALL_COMPONENTS)
  /// How R32F texels are normalised on the CPU (64-bit integers exactly), and per component.
  vtkRaystageScalars::Normalisation Normalisation;
  vtkRaystageScalars::Normalisation ComponentNormalisations[4];

  /// R32F texels are normalised on the CPU (Scale 1, Shift 0); 8/16-bit ones in the shader.
  bool IsNormalised() const { return this->TexelType == VTK_FLOAT; }
};

/**
 * The ranges the pieces of one dataset on several ranks are normalised over,
 * each the union of the ranks' finite ranges (vtkRaystageMapper shares them).
 */
struct vtkRaystageSharedRanges
{
  double Value[2] = { 0, 1 }; ///< the value read (one component or the magnitude)
  double Components[4][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } }; ///< components drawn together
  bool HasComponent[4] = { false, false, false, false }; ///< some rank has a finite value of it

  bool operator==(const vtkRaystageSharedRanges& other) const;
  bool operator!=(const vtkRaystageSharedRanges& other) const { return !(*this == other); }
};

/// Texel rows unpacked with alignment 1 while it lives; the context's alignment after
/// (other uploads rely on it: VTK sets 1, and a 4 there broke odd-width uploads).
class vtkRaystageUnpackAlignment
{
public:
  vtkRaystageUnpackAlignment();
  ~vtkRaystageUnpackAlignment();
  vtkRaystageUnpackAlignment(const vtkRaystageUnpackAlignment&) = delete;
  void operator=(const vtkRaystageUnpackAlignment&) = delete;

private:
  int Saved = 1;
};

class vtkRaystageVolumeUpload
{
public:
  /// The vector mode that uploads every component (2 to 4) as the channels of one texel.
  static constexpr int ALL_COMPONENTS = 2;

  /**
   * The texel format for reading `scalars` (vector mode, component as
   * vtkRaystageScalars) normalised over `range`. With ALL_COMPONENTS each
   * component is normalised over its own finite range, or over the shared
   * one where `shared` has it.
   */
  static vtkRaystageVolumeFormat ChooseFormat(vtkDataArray* scalars, int vectorMode,
    int vectorComponent, const double range[2], const vtkRaystageSharedRanges* shared = nullptr);

  /// Allocates `texture` (context set) as `size` texels of the format; false on failure.
  static bool Allocate(vtkTextureObject* texture, const vtkRaystageVolumeFormat& format,
    const int size[3]);

  /**
   * Writes the points first .. first + size - 1 of the volume (dimensions
   * `dims`, x fastest) into the allocated `texture` at texel `offset`.
   */
  static void UploadRegion(vtkTextureObject* texture, vtkDataArray* scalars, int vectorMode,
    int vectorComponent, const double range[2], const vtkRaystageVolumeFormat& format,
    const int dims[3], const int first[3], const int size[3], const int offset[3]);

  /**
   * The texels of tuples [first, first + count) into `out` (count texels of
   * the format's size): a row of a brick. R32F texels are normalised as the
   * format says (its Normalisation, found by ChooseFormat for `range`).
   */
  static void ReadTexels(vtkDataArray* scalars, int vectorMode, int vectorComponent,
    const double range[2], const vtkRaystageVolumeFormat& format, vtkIdType first,
    vtkIdType count, void* out);

  /// Whether UploadRegion sends the array's own memory (no conversion, no copy).
  static bool ReadsInPlace(vtkDataArray* scalars, const vtkRaystageVolumeFormat& format);

  /// The OpenGL pixel type of the format's texels (GL_UNSIGNED_BYTE, ...).
  static unsigned int GetPixelType(const vtkRaystageVolumeFormat& format);

  vtkRaystageVolumeUpload() = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageVolumeUpload.h
