/**
 * @file FloatImage.h
 * @brief A float RGBA image: what the reference renderer returns and what the
 * metrics and the EXR I/O work on.
 *
 * Plain C++: no VTK, no OpenGL.
 */
#ifndef RaystageFloatImage_h
#define RaystageFloatImage_h

#include <cstddef>
#include <vector>

namespace raystage
{
/**
 * Width x Height pixels of 4 floats (R, G, B, A), row 0 at the bottom (the VTK
 * and OpenGL convention). Volume renderings hold premultiplied linear RGBA in [0,1].
 */
struct FloatImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Pixels; ///< 4 * Width * Height values, x fastest

  FloatImage() = default;
  FloatImage(int width, int height)
    : Width(width)
    , Height(height)
    , Pixels(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f)
  {
  }

  bool IsEmpty() const { return this->Width <= 0 || this->Height <= 0; }
  bool SameSize(const FloatImage& other) const
  {
    return this->Width == other.Width && this->Height == other.Height;
  }
  /// The 4 channels of pixel (x, y).
  float* At(int x, int y)
  {
    return this->Pixels.data() + 4 * (static_cast<std::size_t>(y) * this->Width + x);
  }
  const float* At(int x, int y) const
  {
    return this->Pixels.data() + 4 * (static_cast<std::size_t>(y) * this->Width + x);
  }
};
} // namespace raystage

#endif
