/**
 * @file AnalyticVolumes.h
 * @brief Analytic test fields, sampled by the tests, the demo and the benchmarks.
 *
 * Plain C++: no VTK, no OpenGL.
 */
#ifndef RaystageAnalyticVolumes_h
#define RaystageAnalyticVolumes_h

#include <glm/glm.hpp>

#include <vector>

namespace raystage
{
/**
 * The Marschner-Lobb test signal (Marschner and Lobb 1994) at (x, y, z) in
 * [-1,1]^3, with values in [0,1]; fM = 6 and alpha = 0.25 are the standard choice.
 */
double MarschnerLobb(double x, double y, double z, double fM = 6.0, double alpha = 0.25);

/**
 * Three gaussian blobs at x in [-1,1]^3, cut to exactly zero where they fall
 * below 1% (values in [0,1]): most 8^3 blocks of a sampling of it are empty.
 */
double ThreeBlobs(const double x[3]);

/// A gaussian blob of a sparse volume: centre in voxels, standard deviation in voxels, peak.
struct GaussianBlob
{
  glm::dvec3 Center;
  double Sigma;
  double Amplitude;
};

/**
 * A dims volume (x fastest), zero but for the blobs: their sum clamped to 1,
 * each cut off at 5 sigma (below 1e-5). Values in [0,1].
 */
std::vector<float> SampleGaussianBlobs(
  const glm::ivec3& dims, const std::vector<GaussianBlob>& blobs);
} // namespace raystage

#endif
