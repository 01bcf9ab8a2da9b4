/**
 * @file ReferenceRenderer.h
 * @brief A double-precision CPU volume renderer: the ground truth the GPU
 * mapper (vtkRaystageMapper) is measured against.
 *
 * It integrates the same emission-absorption model as the mapper, but as the
 * continuous integral: extinction sigma(v) = -ln(1 - a(v)) / u for opacity a per
 * unit distance u, colour c(v), front to back, premultiplied, over transparent
 * black. Scalars are interpolated trilinearly in double; texture coordinate 0
 * and 1 are the first and last point centres.
 *
 * Quadrature: samples at both ends of each step, the optical depth of a step
 * integrated by the trapezoid rule and its emission weighted by extinction
 * (second order in the step). Every second sample is also a coarse ray at twice
 * the step, so each render yields the convergence figure for free.
 *
 * Plain C++ (GLM, std::thread): no VTK, no OpenGL.
 */
#ifndef RaystageReferenceRenderer_h
#define RaystageReferenceRenderer_h

#include "FloatImage.h"
#include "ProxyTriangles.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace raystage
{
/// Point scalars on a regular grid, x fastest; sampled in texture space [0,1]^3.
class ReferenceVolume
{
public:
  ReferenceVolume() = default;
  /// Non-finite values are replaced by the lowest finite one (as the GPU mapper does).
  ReferenceVolume(const glm::ivec3& dimensions, std::vector<double> values);

  template <class T>
  static ReferenceVolume FromValues(const glm::ivec3& dimensions, const T* values)
  {
    const std::size_t n = static_cast<std::size_t>(dimensions.x) * dimensions.y * dimensions.z;
    return ReferenceVolume(dimensions, std::vector<double>(values, values + n));
  }

  /// Dimensions of at least 1 and a value for every point.
  bool IsValid() const;
  const glm::ivec3& GetDimensions() const { return this->Dimensions; }
  double At(int i, int j, int k) const
  {
    return this->Values[(static_cast<std::size_t>(k) * this->Dimensions.y + j) * this->Dimensions.x + i];
  }
  /// Trilinear interpolation at index coordinates (0 .. dims-1 per axis, clamped).
  double SampleIndex(const glm::dvec3& index) const;
  /// Trilinear interpolation at texture coordinates t in [0,1]^3 (clamped).
  double SampleTexture(const glm::dvec3& t) const;

private:
  glm::ivec3 Dimensions{ 0, 0, 0 };
  std::vector<double> Values;
};

/**
 * Colour and opacity of a scalar value: a dense table of RGBA sampled uniformly
 * over [lo, hi] (entry 0 at lo, the last at hi), interpolated linearly and
 * clamped to the end entries outside. A is the opacity per unit distance.
 */
class ReferenceTransferFunction
{
public:
  ReferenceTransferFunction() = default;
  ReferenceTransferFunction(
    double lo, double hi, const std::vector<glm::dvec4>& rgba, double unitDistance);
  /// The same colour and opacity for every value.
  static ReferenceTransferFunction Constant(
    const glm::dvec3& color, double opacity, double unitDistance);

  bool IsValid() const { return !this->Table.empty(); }
  /// rgb = colour, a = extinction coefficient sigma (per world unit).
  glm::dvec4 ColorAndExtinction(double value) const;
  /// sigma for opacity a per unit distance u; a is clamped to [0, 1 - 1e-12].
  static double Extinction(double opacity, double unitDistance);

private:
  double Lo = 0.0;
  double Scale = 0.0; // (entries - 1) / (hi - lo)
  std::vector<glm::dvec4> Table; // rgb, sigma
};

/**
 * What a sample at index coordinates looks like: rgb colour, a = extinction per
 * world unit. A volume with a transfer function is one; several components
 * drawn together (ReferenceComponents.h) are another.
 */
class ReferenceClassifier
{
public:
  virtual ~ReferenceClassifier() = default;
  /// Points per axis of the sampled lattice.
  virtual glm::ivec3 GetDimensions() const = 0;
  /// "" when the classifier can be rendered, else why not.
  virtual std::string Check() const = 0;
  virtual glm::dvec4 Classify(const glm::dvec3& index) const = 0;
};

/// Image size and the projective map from a pixel's NDC to texture space.
struct ReferenceCamera
{
  int Width = 0;
  int Height = 0;
  /// inverse(worldToClip * textureToWorld); NDC z = -1 near, +1 far.
  glm::dmat4 ClipToTexture{ 1.0 };
  /// Texture coordinates to world (affine): gives world step lengths.
  glm::dmat4 TextureToWorld{ 1.0 };
  /**
   * A proxy geometry whose triangles the rays meet (positions in the texture
   * space ClipToTexture maps to): entry and exit are its interpolated texture
   * coordinates (ProxyRaySegment), as the rasterising stage of the mapper finds
   * them, and the ray marches straight between them in texture space. Null:
   * the box [0,1]^3.
   */
  std::shared_ptr<const ProxyTriangles> Proxy;

  /// The camera of a worldToClip matrix (e.g. VTK's composite projection at aspect W/H).
  static ReferenceCamera FromWorldToClip(
    int width, int height, const glm::dmat4& worldToClip, const glm::dmat4& textureToWorld);
};

struct ReferenceSettings
{
  /// Samples per voxel along the ray for the returned image (voxels measured in
  /// index space, as the mapper's SamplingRate).
  double SamplesPerVoxel = 8.0;
  /// Double SamplesPerVoxel until the convergence RMSE is below Tolerance.
  bool Automatic = false;
  double Tolerance = 1e-4;
  /// The cap of the automatic mode.
  double MaximumSamplesPerVoxel = 256.0;
  /// A ray stops once its transmittance is below this.
  double TransmittanceCutoff = 1e-7;
  /// 0: std::thread::hardware_concurrency().
  int Threads = 0;
};

struct ReferenceResult
{
  FloatImage Image;            ///< premultiplied linear RGBA, row 0 at the bottom
  double SamplesPerVoxel = 0.0; ///< of Image
  /// RMSE (all channels, all pixels) between Image and the image at half the
  /// samples per voxel: what halving the step changed.
  double ConvergenceRMSE = 0.0;
  bool Converged = false; ///< ConvergenceRMSE < Tolerance
  int Passes = 0;         ///< renders done (more than 1 in the automatic mode)
  double Seconds = 0.0;   ///< wall time of all passes
  std::string Error;      ///< non-empty when nothing could be rendered
};

/// Renders the volume; see ReferenceSettings for the step and the automatic mode.
ReferenceResult RenderReference(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const ReferenceCamera& camera,
  const ReferenceSettings& settings = ReferenceSettings());

/// Renders what the classifier gives, as the volume and transfer function above.
ReferenceResult RenderReference(const ReferenceClassifier& classifier,
  const ReferenceCamera& camera, const ReferenceSettings& settings = ReferenceSettings());

/**
 * The segment of the ray through pixel centre (px + 0.5, py + 0.5) inside the
 * texture box [0,1]^3, from the near plane (or box entry) to the far plane (or
 * box exit). False when the ray misses the box. With a proxy (camera.Proxy),
 * the segment between the texture coordinates where the ray meets it.
 */
bool ReferenceRaySegment(
  const ReferenceCamera& camera, int px, int py, glm::dvec3& entry, glm::dvec3& exit);

/**
 * Where the accumulated opacity 1 - exp(-optical depth) of the ray through pixel
 * centre (px + 0.5, py + 0.5) first reaches threshold (in (0, 1)): the texture
 * position, with the optical depth integrated as RenderReference does (trapezoid
 * steps at samplesPerVoxel) and interpolated linearly within the step that
 * crosses. False when the ray misses the box or never gets that opaque (and for a
 * threshold outside (0, 1) or a non-positive samplesPerVoxel).
 */
bool ReferenceOpacityCrossing(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const ReferenceCamera& camera, int px,
  int py, double threshold, double samplesPerVoxel, glm::dvec3& position);

/// Window depth (0 near plane, 1 far plane) of texture position t seen by the camera.
double ReferenceWindowDepth(const ReferenceCamera& camera, const glm::dvec3& t);
} // namespace raystage

#endif
