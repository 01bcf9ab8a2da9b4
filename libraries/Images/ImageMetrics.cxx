#include "ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace raystage
{
ImageComparison CompareImages(const FloatImage& a, const FloatImage& b)
{
  ImageComparison result;
  if (a.IsEmpty() || b.IsEmpty() || !a.SameSize(b) || a.Pixels.size() != b.Pixels.size())
  {
    result.Error = "cannot compare a " + std::to_string(a.Width) + " x " +
      std::to_string(a.Height) + " image with a " + std::to_string(b.Width) + " x " +
      std::to_string(b.Height) + " one";
    return result;
  }
  double sum = 0.0;
  double maxAbs = 0.0;
  for (std::size_t i = 0; i < a.Pixels.size(); ++i)
  {
    const double d = static_cast<double>(a.Pixels[i]) - static_cast<double>(b.Pixels[i]);
    sum += d * d;
    maxAbs = std::max(maxAbs, std::abs(d));
  }
  result.Valid = true;
  result.RMSE = std::sqrt(sum / static_cast<double>(a.Pixels.size()));
  result.MaxAbsError = maxAbs;
  result.PSNR = result.RMSE > 0.0 ? 20.0 * std::log10(1.0 / result.RMSE)
                                  : std::numeric_limits<double>::infinity();
  return result;
}

double ImageRMSE(const FloatImage& a, const FloatImage& b)
{
  const ImageComparison c = CompareImages(a, b);
  return c.Valid ? c.RMSE : std::numeric_limits<double>::infinity();
}

FloatImage ErrorMap(const FloatImage& a, const FloatImage& b)
{
  if (a.IsEmpty() || !a.SameSize(b))
  {
    return FloatImage();
  }
  FloatImage map(a.Width, a.Height);
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      float e = 0.0f;
      for (int c = 0; c < 4; ++c)
      {
        e = std::max(e, std::abs(a.At(x, y)[c] - b.At(x, y)[c]));
      }
      float* out = map.At(x, y);
      out[0] = out[1] = out[2] = e;
      out[3] = 1.0f;
    }
  }
  return map;
}

namespace
{
unsigned char ToByte(double v)
{
  return static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v))));
}

// Black -> blue -> red -> yellow -> white at f = 0, 1/4, 1/2, 3/4, 1: monotone
// in brightness, so small errors stay dark and large ones stand out.
void Ramp(double f, unsigned char rgb[3])
{
  static const double stops[5][3] = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 }, { 1, 1, 0 },
    { 1, 1, 1 } };
  f = std::isfinite(f) ? std::min(1.0, std::max(0.0, f)) : 1.0;
  const double s = f * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double w = s - i;
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = ToByte((1.0 - w) * stops[i][c] + w * stops[i + 1][c]);
  }
}
} // namespace

std::vector<unsigned char> ErrorMapToRGB8(const FloatImage& errorMap, double fullScale)
{
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(errorMap.Width) * errorMap.Height);
  const double scale = fullScale > 0.0 ? 1.0 / fullScale : 0.0;
  for (std::size_t p = 0; p < rgb.size() / 3; ++p)
  {
    Ramp(errorMap.Pixels[4 * p] * scale, &rgb[3 * p]);
  }
  return rgb;
}

std::vector<unsigned char> ToRGB8(const FloatImage& image)
{
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(image.Width) * image.Height);
  for (std::size_t p = 0; p < rgb.size() / 3; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[3 * p + c] = ToByte(image.Pixels[4 * p + c]);
    }
  }
  return rgb;
}
} // namespace raystage
