#include "ScreenRectangle.h"

#include <algorithm>
#include <cmath>

namespace raystage
{
bool ProjectedBoxRectangle(const glm::dmat4& toClip, const double box[6], const int origin[2],
  const int size[2], PixelRectangle& rectangle)
{
  glm::dvec2 low(1e300), high(-1e300);
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(box[corner & 1], box[2 + ((corner >> 1) & 1)], box[4 + (corner >> 2)], 1.0);
    const glm::dvec4 clip = toClip * p;
    if (!(clip.w > 1e-12 * (std::abs(clip.x) + std::abs(clip.y) + std::abs(clip.z) + 1e-300)))
    {
      return false; // on or behind the eye plane (or not a number)
    }
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  // NDC [-1, 1] -> pixels of the viewport, one pixel of margin, clamped to it.
  const glm::dvec2 scale(0.5 * size[0], 0.5 * size[1]);
  const glm::dvec2 lowPixel = glm::floor((low + 1.0) * scale) - 1.0;
  const glm::dvec2 highPixel = glm::ceil((high + 1.0) * scale) + 1.0;
  const int x0 = static_cast<int>(std::max(0.0, std::min<double>(size[0], lowPixel.x)));
  const int y0 = static_cast<int>(std::max(0.0, std::min<double>(size[1], lowPixel.y)));
  const int x1 = static_cast<int>(std::max<double>(x0, std::min<double>(size[0], highPixel.x)));
  const int y1 = static_cast<int>(std::max<double>(y0, std::min<double>(size[1], highPixel.y)));
  rectangle.X = origin[0] + x0;
  rectangle.Y = origin[1] + y0;
  rectangle.Width = x1 - x0;
  rectangle.Height = y1 - y0;
  return true;
}
} // namespace raystage
