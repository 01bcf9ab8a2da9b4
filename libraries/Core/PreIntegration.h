/**
 * @file PreIntegration.h
 * @brief Pre-integrated classification tables (Engel et al. 2001) for the
 * emission-absorption model Raystage's DVR uses.
 *
 * Plain C++ (GLM), no VTK or GL: the mapper uploads the table, the tests check
 * it against closed forms.
 */
#ifndef raystage_PreIntegration_h
#define raystage_PreIntegration_h

#include <glm/glm.hpp>

#include <vector>

namespace raystage
{
/**
 * A 1D transfer function sampled at evenly spaced values: colour (RGB, not
 * premultiplied) and opacity per unit distance (A), the form the GPU table holds.
 * Between entries it is linear, beyond the ends it clamps.
 */
struct TransferFunctionTable
{
  std::vector<glm::vec4> Entries;

  /// Linear interpolation at u in [0,1] (entry i sits at i / (size - 1)).
  glm::dvec4 Lookup(double u) const;
};

/**
 * Extinction coefficient per world unit of an opacity given per unitDistance:
 * a step of length d keeps 1 - alpha = (1 - a)^(d / unitDistance) = exp(-tau d).
 * Opacity 1 is capped just below 1, so tau stays finite.
 */
double ExtinctionFromOpacity(double opacity, double unitDistance);

/**
 * The pre-integration table: entry (front f, back b), f the row's fast index,
 * is the premultiplied RGBA of a ray segment of world length stepLength whose
 * value goes linearly from f / (size - 1) to b / (size - 1) (table coordinates),
 * integrated with the emission-absorption model (colour c(s) emitted with
 * extinction tau(s)). Each entry integrates finely enough to resolve every
 * transfer-function entry the segment crosses. Multithreaded.
 */
std::vector<glm::vec4> ComputePreIntegrationTable(
  const TransferFunctionTable& tf, int size, double stepLength, double unitDistance);

/// Premultiplied RGBA of one segment (what each table entry holds).
glm::dvec4 IntegrateSegment(const TransferFunctionTable& tf, double front, double back,
  double stepLength, double unitDistance, int subSteps);
} // namespace raystage

#endif
