#include "TightProxy.h"

#include <algorithm>
#include <limits>

namespace raystage
{
namespace
{
// Outward slack of every plane, in texture units: far below a voxel, far above rounding.
constexpr double PlanePadding = 1e-9;
// A plane that would cut off less than this (texture units) is left out: it would only add
// sliver faces (e.g. a diagonal plane grazing a corner of the padded box). Leaving a plane out
// only makes the proxy larger, so it stays conservative.
constexpr double NegligibleCut = 1e-7;

bool CutsOffMoreThan(const ConvexProxy& proxy, const Plane& plane, double depth)
{
  for (const auto& face : proxy.GetFaces())
  {
    for (const glm::dvec3& p : face)
    {
      if (plane.Distance(p) < -depth)
      {
        return true;
      }
    }
  }
  return false;
}
} // namespace

const std::array<glm::dvec3, 13>& KDopDirections()
{
  static const std::array<glm::dvec3, 13> directions = {
    glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1), // axes
    glm::dvec3(1, 1, 0), glm::dvec3(1, -1, 0), glm::dvec3(1, 0, 1), // face diagonals
    glm::dvec3(1, 0, -1), glm::dvec3(0, 1, 1), glm::dvec3(0, 1, -1),
    glm::dvec3(1, 1, 1), glm::dvec3(1, 1, -1), glm::dvec3(1, -1, 1), // space diagonals
    glm::dvec3(-1, 1, 1),
  };
  return directions;
}

std::vector<Plane> ComputeTightProxyPlanes(const BlockOccupancy& occupancy)
{
  const BlockLayout& layout = occupancy.Layout;
  // A direction d in voxel space is the normal d * (n - 1) in texture space
  // (voxel = t * (n - 1)); a flat axis keeps a unit weight so the normal stays non-zero.
  const glm::dvec3 voxelsPerTexture = glm::max(glm::dvec3(layout.PointDims - 1), glm::dvec3(1.0));
  std::array<glm::dvec3, 13> normals;
  std::array<double, 13> lowest;
  std::array<double, 13> highest;
  for (size_t k = 0; k < normals.size(); ++k)
  {
    normals[k] = glm::normalize(KDopDirections()[k] * voxelsPerTexture);
    lowest[k] = std::numeric_limits<double>::infinity();
    highest[k] = -std::numeric_limits<double>::infinity();
  }
  bool any = false;
  for (size_t index = 0; index < occupancy.Occupied.size(); ++index)
  {
    if (!occupancy.Occupied[index])
    {
      continue;
    }
    any = true;
    const glm::ivec3 block = layout.BlockOfIndex(index);
    const glm::dvec3 lo = layout.TextureMin(block);
    const glm::dvec3 hi = layout.TextureMax(block);
    for (size_t k = 0; k < normals.size(); ++k)
    {
      // Extremes of n.x over the block's box are at the corners picked by n's signs.
      const glm::dvec3& n = normals[k];
      const glm::dvec3 nearest(n.x >= 0 ? lo.x : hi.x, n.y >= 0 ? lo.y : hi.y, n.z >= 0 ? lo.z : hi.z);
      const glm::dvec3 farthest(n.x >= 0 ? hi.x : lo.x, n.y >= 0 ? hi.y : lo.y, n.z >= 0 ? hi.z : lo.z);
      lowest[k] = std::min(lowest[k], glm::dot(n, nearest));
      highest[k] = std::max(highest[k], glm::dot(n, farthest));
    }
  }
  std::vector<Plane> planes;
  if (!any)
  {
    return planes;
  }
  for (size_t k = 0; k < normals.size(); ++k)
  {
    planes.push_back(Plane{ normals[k], -lowest[k] + PlanePadding }); // n.x >= lowest
    planes.push_back(Plane{ -normals[k], highest[k] + PlanePadding }); // n.x <= highest
  }
  return planes;
}

ConvexProxy ComputeTightProxy(const BlockOccupancy& occupancy)
{
  ConvexProxy proxy;
  const std::vector<Plane> planes = ComputeTightProxyPlanes(occupancy);
  if (planes.empty())
  {
    proxy.Clip(Plane{ glm::dvec3(1, 0, 0), -2.0 }); // x >= 2 removes the whole cube
    return proxy;
  }
  for (const Plane& plane : planes)
  {
    if (CutsOffMoreThan(proxy, plane, NegligibleCut))
    {
      proxy.Clip(plane);
    }
  }
  return proxy;
}

} // namespace raystage
