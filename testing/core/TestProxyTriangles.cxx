// The proxy as the rasterising stage draws it, without VTK or GL: the unit box
// is undeformed (positions stored as its texture coordinates); a translated and
// scaled box is deformed, affine, and its position -> texture fit inverts the
// move; a reversed winding is turned outwards; a ray through the moved box
// enters and leaves at the texture coordinates of the moved faces; from inside,
// the ray starts at the near point through the fit.
#include "ProxyTriangles.h"
#include "RaystageChecks.h"

#include <array>
#include <cmath>
#include <functional>

namespace
{
using namespace raystage;
using raystage_checks::Check;

// The 12 triangles of the unit box, outward: corners (texture coordinates) and
// positions moved by f.
void Box(const std::function<glm::dvec3(const glm::dvec3&)>& f, bool reversed,
  std::vector<double>& positions, std::vector<double>& textures)
{
  const int faces[6][4] = { { 0, 2, 6, 4 }, { 1, 5, 7, 3 }, { 0, 4, 5, 1 }, { 2, 3, 7, 6 },
    { 0, 1, 3, 2 }, { 4, 6, 7, 5 } };
  auto corner = [](int i) { return glm::dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1); };
  for (const auto& q : faces)
  {
    const std::array<int, 3> tris[2] = { { q[0], q[1], q[2] }, { q[0], q[2], q[3] } };
    for (const std::array<int, 3>& tri : tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        const glm::dvec3 t = corner(tri[reversed ? 2 - k : k]);
        const glm::dvec3 p = f(t);
        positions.insert(positions.end(), { p.x, p.y, p.z });
        textures.insert(textures.end(), { t.x, t.y, t.z });
      }
    }
  }
}

glm::dvec3 Moved(const glm::dvec3& t)
{
  return glm::dvec3(2.0, 0.5, 1.0) * t + glm::dvec3(0.3, -0.2, 0.1);
}

int CheckUndeformed()
{
  std::vector<double> p, t;
  Box([](const glm::dvec3& x) { return x + glm::dvec3(1e-7); }, false, p, t);
  const ProxyTriangles box = MakeProxyTriangles(p, t);
  bool equal = box.NumberOfTriangles() == 12;
  for (std::size_t i = 0; equal && i < box.Corners.size(); i += 6)
  {
    equal = box.Corners[i] == box.Corners[i + 3] && box.Corners[i + 1] == box.Corners[i + 4] &&
      box.Corners[i + 2] == box.Corners[i + 5];
  }
  return Check(!box.Deformed && box.Affine && equal,
    "unit box: undeformed, each position stored as its texture coordinate");
}

int CheckMovedBox()
{
  std::vector<double> p, t;
  Box(Moved, true, p, t); // reversed winding too
  const ProxyTriangles box = MakeProxyTriangles(p, t);
  const glm::dvec3 back(box.PositionToTexture * glm::dvec4(Moved(glm::dvec3(0.25, 0.5, 0.75)), 1.0));
  int failures = Check(box.Deformed && box.Affine, "moved box: deformed and affine");
  failures += Check(glm::length(back - glm::dvec3(0.25, 0.5, 0.75)) < 1e-9,
    "moved box: the fit takes positions back to texture coordinates");
  // A ray along +x through the moved box at texture (., 0.5, 0.25).
  const glm::dvec3 a = Moved(glm::dvec3(-1.0, 0.5, 0.25)), b = Moved(glm::dvec3(2.0, 0.5, 0.25));
  glm::dvec3 entry, exit;
  const bool hit = ProxyRaySegment(box, a, b, entry, exit);
  failures += Check(hit && glm::length(entry - glm::dvec3(0.0, 0.5, 0.25)) < 1e-6 &&
      glm::length(exit - glm::dvec3(1.0, 0.5, 0.25)) < 1e-6,
    "moved box: the ray enters at x = 0 and leaves at x = 1 (reversed winding turned outwards)");
  const glm::dvec3 inside = Moved(glm::dvec3(0.4, 0.5, 0.25));
  const bool capped = ProxyRaySegment(box, inside, b, entry, exit);
  failures += Check(capped && glm::length(entry - glm::dvec3(0.4, 0.5, 0.25)) < 1e-6,
    "moved box, from inside: the ray starts at the near point through the fit");
  failures += Check(!ProxyRaySegment(box, a + glm::dvec3(0, 5, 0), b + glm::dvec3(0, 5, 0),
                      entry, exit),
    "moved box: a ray beside it meets nothing");
  return failures;
}

int CheckBent()
{
  std::vector<double> p, t;
  Box([](const glm::dvec3& x) { return x + glm::dvec3(0.2 * std::sin(3.0 * x.y) * x.z, 0, 0); }, false,
    p, t);
  const ProxyTriangles box = MakeProxyTriangles(p, t);
  return Check(box.Deformed && !box.Affine, "bent box: deformed, not affine");
}
} // namespace

int TestProxyTriangles(int, char*[])
{
  return raystage_checks::RunChecks({ CheckUndeformed, CheckMovedBox, CheckBent }) == 0 ? 0 : 1;
}
