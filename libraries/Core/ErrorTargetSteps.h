/**
 * @file ErrorTargetSteps.h
 * @brief Step lengths per block that keep a ray's quadrature error within an error target.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. The GPU side (vtkRaystageStepLengths) uploads
 * the lengths as a texture; shaders/parts/step/adaptive.glsl takes them.
 *
 * The model (emission-absorption, per-sample or pre-integrated classification):
 * - The ray integrates, per channel, the emission q_c(v) = c_c(v) kappa(v) and the
 *   extinction kappa(v) = -ln(1 - a(v)) / unitDistance of the transfer function's colour
 *   c and opacity a (the table's entries, linear in between). The ray's premultiplied
 *   colour and opacity move by at most the sum of the two integrals' errors (colour <= 1,
 *   transmittance <= 1), so the model bounds the quadrature error of f = max_c q_c + kappa.
 * - Along a ray, f changes at most at S = L * G per voxel length, where L bounds |df/du|
 *   over the table coordinates the block's values reach (IntegrandBound, range maxima) and
 *   G bounds |dv/dsigma| (BuildBlockDifferenceBounds: the derivative of a trilinear
 *   interpolant along a unit direction of index space is bounded by the norm of the per-axis
 *   maxima of |forward differences| over the block's points and apron), in optical depth per
 *   voxel (times the world length of a voxel over the unit distance).
 * - A first-order bound (each step's error <= S H^2 / 2, its share Target * H / diagonal)
 *   holds for any point rule but asks for steps 100 to 10,000 times shorter than needed
 *   (measured: it is met at every fixed rate the bench runs), so the lengths come from the
 *   midpoint rule's second-order error instead: a step of H voxels sampled at its middle errs
 *   by (H^2 / 8) times the change of df/dsigma over it, modelled as S per block crossing.
 *   Within the target's share: H = sqrt(Calibration * Target / S), at most MaximumLength.
 *   Calibration is measured, not proved: about half the largest constant with which the
 *   volumes of testing/cxx/TestRaystageErrorTarget.cxx (Marschner-Lobb 41^3, the sparse
 *   volume at 64^3, jittered) kept RMSE <= target against the converged reference where the
 *   target lies above what the finest rate reaches (measured, constants 64, 512 and 4096:
 *   TF1D missed target 1 on Marschner-Lobb at 512 (1.08), pre-integration target 4 on the
 *   sparse volume at 4096 (4.35)). raystage-bench --error-targets measures it again.
 * - Where S is zero (a flat transfer function over the block's values, or constant values)
 *   the block's steps are MaximumLength. Where the model asks for less than the ray's finest
 *   step (a step in the transfer function) the ray takes its finest step: more samples,
 *   never fewer.
 * The opacity used for kappa is capped at OpacityCap (kappa finite where a = 1).
 */
#ifndef RaystageErrorTargetSteps_h
#define RaystageErrorTargetSteps_h

#include "BlockClassification.h"
#include "BlockMinMaxGrid.h"

#include <vector>

namespace raystage
{

/**
 * @brief Per block, the norm of the per-axis maxima of |v[p + e_a] - v[p]| over the block's
 * points and its one-point apron (normalised value per index step): a bound of the value's
 * derivative along any unit direction of index space anywhere within one voxel of the block.
 * NaN and Inf count as `nonFiniteValue`. Reads the volume a slab of block layers at a time.
 * @throws std::invalid_argument for an empty source or dimensions that do not match `layout`.
 */
std::vector<float> BuildBlockDifferenceBounds(const BlockMinMaxGrid::SlabSource& source,
  const BlockLayout& layout, float nonFiniteValue = 0.0f);

/// The same from the whole volume (float, x fastest).
std::vector<float> BuildBlockDifferenceBounds(
  const float* values, const BlockLayout& layout, float nonFiniteValue = 0.0f);

/**
 * @brief The bound L of |d(q_c + kappa)/du| of a 1D table (RGBA entries, colour not
 * premultiplied, opacity per unit distance, entries at u = k / (N - 1)) between any
 * two table coordinates, with kappa = -ln(1 - min(a, OpacityCap)) (per unit distance).
 */
class IntegrandBound
{
public:
  static constexpr double OpacityCap = 1.0 - 1.0 / 1024.0;

  /// @throws std::invalid_argument for fewer than 2 entries or a size not a multiple of 4.
  explicit IntegrandBound(const std::vector<float>& rgba);

  /// The bound over entries [span.First, span.Last] (0 when they are one entry).
  double Over(const EntrySpan& span) const;

  /// The bound on table interval k (between entries k and k + 1).
  double OnInterval(int k) const { return this->Intervals[k]; }
  int GetTableSize() const { return this->TableSize; }

private:
  int TableSize = 0;
  std::vector<double> Intervals;
  std::vector<std::vector<double>> SparseMax; // range-maximum table over Intervals
};

/// What ChooseStepLengths needs besides the grid and the table.
struct StepLengthOptions
{
  ///@{
  /// The model's constants (see the top of the file): per-sample (TF1D) classification, and
  /// pre-integrated (more accurate per step, the same samples).
  static constexpr double DefaultCalibration = 128.0;
  static constexpr double PreIntegratedCalibration = 512.0;
  ///@}

  /// The quadrature's share of the error target, in [0,1] units of the pixel (target/255).
  double Target = 1.0 / 255.0;
  /// World length of one voxel (the box's world diagonal over its diagonal in voxels) over the
  /// opacity unit distance.
  double VoxelOverUnit = 1.0;
  double Calibration = DefaultCalibration;
  /// The table coordinate of a normalised value (the shader's in_valueToTable).
  TableMapping Mapping;
  /// The longest step allowed, in index (voxel) lengths.
  double MaximumLength = 8.0;
};

/**
 * @brief Per block (the grid's order), the longest step (voxel lengths) the model allows:
 * min(MaximumLength, sqrt(Calibration * Target / S)), S = L G VoxelOverUnit with L from
 * `bound` over the block's value range (times the mapping's scale) and G from `differences`
 * (BuildBlockDifferenceBounds).
 * @throws std::invalid_argument when `differences` does not have one entry per block.
 */
std::vector<float> ChooseStepLengths(const BlockMinMaxGrid& grid,
  const std::vector<float>& differences, const IntegrandBound& bound,
  const StepLengthOptions& options);

/// How an error target (pixel units, target/255) is shared out.
struct ErrorBudget
{
  static constexpr double QuadratureShare = 0.5;  ///< the step lengths'
  static constexpr double TerminationShare = 0.25; ///< early ray termination's
  // The rest (0.25) is left for what the model does not bound (tables, rounding).

  /// The opacity at which rays end: the user's threshold or 1 - share * target if lower.
  static double Termination(double userThreshold, double target);
};

} // namespace raystage

#endif
