/**
 * @file AnalyticVolumes.h
 * @brief Analytic test fields, sampled by the tests, the demo and the benchmarks.
 *
 * Plain C++: no VTK, no OpenGL.
 */
#ifndef RaystageAnalyticVolumes_h
#define RaystageAnalyticVolumes_h

namespace raystage
{
/**
 * The Marschner-Lobb test signal (Marschner and Lobb 1994) at (x, y, z) in
 * [-1,1]^3, with values in [0,1]; fM = 6 and alpha = 0.25 are the standard choice.
 */
double MarschnerLobb(double x, double y, double z, double fM = 6.0, double alpha = 0.25);
} // namespace raystage

#endif
