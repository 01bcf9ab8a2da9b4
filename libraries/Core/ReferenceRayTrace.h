/**
 * @file ReferenceRayTrace.h
 * @brief One ray of the mapper's discrete model, sample by sample, in double:
 * what the GPU ray trace (vtkRaystageMapper::TracePixel) is checked against.
 *
 * The reference renderer integrates the continuous model; this traces the
 * mapper's own lattice instead (samples at origin + (i + offset) * step for
 * firstStep <= i <= lastStep), classifies each sample with the reference
 * transfer function and composites front to back with the per-sample step
 * opacity 1 - exp(-sigma * w * stepWorld) (= 1 - (1 - a)^(w * stepWorld / u)), as
 * shaders/compositing/dvr.glsl with per-sample classification does; w is 1 but
 * for the first and last of the lattice's Steps (offset + 0.5 and 1.5 - offset,
 * the skeleton's rs_latticeWeight). Compare
 * then marks the first sample whose accumulated RGBA departs from another trace.
 *
 * Plain C++ (GLM): no VTK, no OpenGL.
 */
#ifndef RaystageReferenceRayTrace_h
#define RaystageReferenceRayTrace_h

#include "ReferenceRenderer.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace raystage
{
/// The sample lattice of one ray, as the mapper's shader laid it (texture space).
struct RayLattice
{
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Step{ 0.0 };
  double StepWorld = 0.0; ///< world length of one step
  double Offset = 0.5;    ///< the first sample's offset in steps
  int Steps = 0;          ///< the lattice's steps over the ray's line through the box (0: unknown)
  int FirstStep = 0;
  int LastStep = -1;
  /// Stop once the accumulated opacity reaches this (1 or more: never).
  double EarlyRayTermination = 1.0;
  /// The data range the mapper normalises values over (Value = (v - lo) / (hi - lo)).
  double DataRange[2] = { 0.0, 1.0 };
};

struct RayTraceSample
{
  int Index = 0;              ///< lattice index i
  glm::dvec3 Texture{ 0.0 };  ///< texture position
  double Value = 0.0;         ///< normalised to [0,1] over the data range
  double DataValue = 0.0;     ///< in data units
  glm::dvec4 Classified{ 0.0 }; ///< colour and the step's opacity
  glm::dvec4 Accumulated{ 0.0 }; ///< premultiplied RGBA after the sample
};

struct RayTrace
{
  std::vector<RayTraceSample> Samples;
  bool EndedEarly = false; ///< the accumulated opacity reached EarlyRayTermination
  std::string Error;       ///< non-empty when nothing could be traced
};

/// Traces the lattice through the volume (data values) with the transfer function.
RayTrace TraceReferenceRay(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const RayLattice& lattice);

/**
 * The first position k where the accumulated RGBA of `a` and `b` differ by more
 * than `tolerance` in any channel, or where one trace has a sample the other has
 * not; -1 when they agree. `largest` gets the largest difference over the
 * samples both have.
 */
int FirstDifferingSample(
  const std::vector<glm::dvec4>& a, const std::vector<glm::dvec4>& b, double tolerance,
  double* largest = nullptr);
} // namespace raystage

#endif
