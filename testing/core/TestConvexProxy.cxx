// The proxy-geometry core without VTK or GL: cuts stay closed, outward
// oriented and of the expected volume.
#include "ConvexProxy.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace
{
// Closed and consistently oriented: every directed edge appears once and its
// reverse once.
bool IsClosedAndOriented(const raystage::TriangleMesh& mesh)
{
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      ++edges[{ t[i], t[(i + 1) % 3] }];
    }
  }
  for (const auto& e : edges)
  {
    if (e.second != 1 || edges.count({ e.first.second, e.first.first }) != 1)
    {
      return false;
    }
  }
  return !mesh.Triangles.empty();
}

int Check(const char* what, const raystage::ConvexProxy& proxy, double expectedVolume)
{
  const raystage::TriangleMesh mesh = proxy.Triangulate();
  const double volume = raystage::SignedVolume(mesh);
  const bool closed = IsClosedAndOriented(mesh);
  const bool ok = closed && std::abs(volume - expectedVolume) < 1e-9;
  std::printf("%s: %zu triangles, closed %d, volume %.12f (expected %.12f) %s\n", what,
    mesh.Triangles.size(), closed, volume, expectedVolume, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
} // namespace

int TestConvexProxy(int, char*[])
{
  int failures = 0;
  raystage::ConvexProxy cube;
  failures += Check("unit cube", cube, 1.0);

  raystage::ConvexProxy cropped;
  cropped.Crop({ 0.0, 0.1, 0.2 }, { 1.0, 0.6, 0.7 });
  failures += Check("crop box", cropped, 1.0 * 0.5 * 0.5);

  raystage::ConvexProxy touching; // planes on the faces remove nothing and add no cap
  touching.Crop({ 0, 0, 0 }, { 1, 1, 1 });
  failures += Check("crop box equal to the cube", touching, 1.0);

  raystage::ConvexProxy half; // x + y + z >= 1.5 keeps exactly half the cube
  half.Clip({ glm::dvec3(1, 1, 1), -1.5 });
  failures += Check("diagonal half", half, 0.5);

  raystage::ConvexProxy corner; // x + y + z <= 1: the corner tetrahedron, volume 1/6
  corner.Clip({ glm::dvec3(-1, -1, -1), 1.0 });
  failures += Check("corner tetrahedron", corner, 1.0 / 6.0);

  raystage::ConvexProxy both;
  both.Crop({ 0.25, 0.0, 0.0 }, { 1.0, 1.0, 1.0 });
  both.Clip({ glm::dvec3(0, 0, -1), 0.5 }); // z <= 0.5
  failures += Check("crop and clip", both, 0.75 * 0.5);

  raystage::ConvexProxy gone;
  gone.Clip({ glm::dvec3(1, 0, 0), -2.0 }); // x >= 2: nothing left
  const bool empty = gone.IsEmpty() && gone.Triangulate().Triangles.empty();
  std::printf("clip everything: empty %d %s\n", empty, empty ? "ok" : "FAILED");
  failures += empty ? 0 : 1;

  raystage::ConvexProxy degenerate; // a zero normal cuts nothing
  degenerate.Clip({ glm::dvec3(0, 0, 0), 1.0 });
  failures += Check("degenerate plane", degenerate, 1.0);
  return failures == 0 ? 0 : 1;
}
