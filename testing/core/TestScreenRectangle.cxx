// The ray traversal's scissor rectangle without VTK or GL: a box in front of
// the camera gives the pixels of its corners' projection (one pixel of margin),
// clamped to the viewport and offset by its origin; a box outside the viewport
// an empty rectangle; a box around or behind the camera (a corner at w <= 0)
// no rectangle. Every pixel a ray through the box can reach lies inside.
#include "RaystageChecks.h"
#include "ScreenRectangle.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>

namespace
{
using namespace raystage;

using raystage_checks::Check;

// A camera at (0, 0, 5) looking down -z, 30 degrees, square viewport.
glm::dmat4 Camera(double x = 0.0)
{
  const glm::dmat4 projection = glm::perspective(glm::radians(30.0), 1.0, 0.1, 100.0);
  const glm::dmat4 view =
    glm::lookAt(glm::dvec3(x, 0, 5), glm::dvec3(x, 0, 0), glm::dvec3(0, 1, 0));
  return projection * view;
}

// Every point of a fine grid on the box's faces that projects into the viewport
// projects inside the rectangle.
bool HoldsTheBox(const glm::dmat4& m, const double box[6], const int origin[2], const int size[2],
  const PixelRectangle& r)
{
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      for (int face = 0; face < 6; ++face)
      {
        const double u = i / 20.0, v = j / 20.0;
        const int axis = face / 2;
        glm::dvec3 p;
        p[axis] = box[2 * axis + face % 2];
        p[(axis + 1) % 3] = glm::mix(box[2 * ((axis + 1) % 3)], box[2 * ((axis + 1) % 3) + 1], u);
        p[(axis + 2) % 3] = glm::mix(box[2 * ((axis + 2) % 3)], box[2 * ((axis + 2) % 3) + 1], v);
        const glm::dvec4 clip = m * glm::dvec4(p, 1.0);
        const double px = origin[0] + (clip.x / clip.w + 1.0) * 0.5 * size[0];
        const double py = origin[1] + (clip.y / clip.w + 1.0) * 0.5 * size[1];
        const bool inViewport = px >= origin[0] && px <= origin[0] + size[0] &&
          py >= origin[1] && py <= origin[1] + size[1];
        if (inViewport && (px < r.X || px > r.X + r.Width || py < r.Y || py > r.Y + r.Height))
        {
          return false;
        }
      }
  return true;
}
} // namespace

int TestScreenRectangle(int, char*[])
{
  int failures = 0;
  const double box[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  const int origin[2] = { 10, 20 }, size[2] = { 400, 400 };
  PixelRectangle r;
  const bool inFront = ProjectedBoxRectangle(Camera(), box, origin, size, r);
  std::printf("centred box: %d, rectangle %d %d %d x %d\n", inFront, r.X, r.Y, r.Width, r.Height);
  failures += Check(inFront && r.Width > 0 && r.Width < size[0] / 2 && r.Height == r.Width,
    "a centred box covers a centred square smaller than the viewport");
  failures += Check(r.X - origin[0] == size[0] - (r.X - origin[0] + r.Width), "centred in x");
  failures += Check(HoldsTheBox(Camera(), box, origin, size, r), "every face point inside");
  const bool shifted = ProjectedBoxRectangle(Camera(1.0), box, origin, size, r);
  failures += Check(shifted && HoldsTheBox(Camera(1.0), box, origin, size, r) &&
      r.X + r.Width < origin[0] + size[0] / 2 + 2,
    "a box to the camera's left: left of the centre, every face point inside");
  const bool outside = ProjectedBoxRectangle(Camera(20.0), box, origin, size, r);
  failures += Check(outside && (r.Width == 0 || r.Height == 0), "a box off screen: empty");
  const double around[6] = { -1, 1, -1, 1, 4, 6 }; // holds the eye at z = 5
  failures += Check(!ProjectedBoxRectangle(Camera(), around, origin, size, r),
    "a box around the camera: no rectangle (the whole viewport)");
  const double behind[6] = { -1, 1, -1, 1, 6, 8 };
  failures += Check(!ProjectedBoxRectangle(Camera(), behind, origin, size, r),
    "a box behind the camera: no rectangle");
  const double huge[6] = { -50, 50, -50, 50, -50, 0 };
  failures += Check(ProjectedBoxRectangle(Camera(), huge, origin, size, r) && r.X == origin[0] &&
      r.Y == origin[1] && r.Width == size[0] && r.Height == size[1],
    "a box larger than the view: clamped to the viewport");
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
