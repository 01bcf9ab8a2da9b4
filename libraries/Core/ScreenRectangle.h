/**
 * @file ScreenRectangle.h
 * @brief The pixels a box can cover on screen: the ray traversal's fragments
 * outside them would only discard, so the mapper scissors them away.
 *
 * Plain C++ (GLM), no VTK or GL; unit-tested in core.TestScreenRectangle.
 */
#ifndef raystage_ScreenRectangle_h
#define raystage_ScreenRectangle_h

#include <glm/glm.hpp>

namespace raystage
{
/// A rectangle of window pixels: [X, X + Width) x [Y, Y + Height).
struct PixelRectangle
{
  int X = 0;
  int Y = 0;
  int Width = 0;
  int Height = 0;
};

/**
 * The smallest pixel rectangle of the viewport (origin, size) that holds the
 * projection of the box [box[0], box[1]] x [box[2], box[3]] x [box[4], box[5]]
 * under toClip (box coordinates to clip coordinates, column vectors), grown by
 * one pixel on each side against rounding. False when a corner lies on or
 * behind the eye plane (w <= 0: the box reaches around the camera, its
 * projection is unbounded): then the whole viewport is needed. An empty
 * rectangle (Width or Height 0) means the box is outside the viewport.
 */
bool ProjectedBoxRectangle(const glm::dmat4& toClip, const double box[6], const int origin[2],
  const int size[2], PixelRectangle& rectangle);
} // namespace raystage

#endif
