/**
 * @file ImageMetrics.h
 * @brief Error metrics between two float RGBA images (premultiplied linear, in
 * [0,1]) and an error map that can be saved as PNG.
 *
 * Plain C++: no VTK, no OpenGL.
 */
#ifndef RaystageImageMetrics_h
#define RaystageImageMetrics_h

#include "FloatImage.h"

#include <string>
#include <vector>

namespace raystage
{
/// How far two images are apart, over all 4 channels of all pixels.
struct ImageComparison
{
  bool Valid = false;      ///< false when the sizes differ or an image is empty
  std::string Error;       ///< why, when not valid
  double RMSE = 0.0;       ///< root mean square of the channel differences
  double MaxAbsError = 0.0; ///< largest absolute channel difference
  double PSNR = 0.0;       ///< 20 log10(1 / RMSE) in dB; +infinity for identical images
};

ImageComparison CompareImages(const FloatImage& a, const FloatImage& b);

/// Shorthand for CompareImages(a, b).RMSE (infinity when not comparable).
double ImageRMSE(const FloatImage& a, const FloatImage& b);

/**
 * Per pixel, the largest absolute difference over the 4 channels, stored in R,
 * G and B (A = 1). Empty when the sizes differ.
 */
FloatImage ErrorMap(const FloatImage& a, const FloatImage& b);

/**
 * An error map as 8-bit RGB (3 bytes a pixel, row 0 at the bottom like the
 * image) through a black-blue-red-yellow-white ramp; fullScale is the error that
 * maps to white (values above clamp).
 */
std::vector<unsigned char> ErrorMapToRGB8(const FloatImage& errorMap, double fullScale);

/// A premultiplied image over black as 8-bit RGB (3 bytes a pixel, rounded, clamped).
std::vector<unsigned char> ToRGB8(const FloatImage& image);
} // namespace raystage

#endif
