#include "ConvexProxy.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace raystage
{
namespace
{
// Points closer to a plane than this (in texture units) count as on it.
constexpr double PlaneEpsilon = 1e-12;

std::vector<glm::dvec3> ClipPolygon(
  const std::vector<glm::dvec3>& polygon, const Plane& plane, std::vector<glm::dvec3>& cutPoints)
{
  std::vector<glm::dvec3> kept;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i)
  {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % n];
    const double da = plane.Distance(a);
    const double db = plane.Distance(b);
    if (da >= -PlaneEpsilon)
    {
      kept.push_back(a);
      if (std::abs(da) <= PlaneEpsilon)
      {
        cutPoints.push_back(a);
      }
    }
    const bool crosses = (da > PlaneEpsilon && db < -PlaneEpsilon) ||
      (da < -PlaneEpsilon && db > PlaneEpsilon);
    if (crosses)
    {
      const glm::dvec3 p = a + (b - a) * (da / (da - db));
      kept.push_back(p);
      cutPoints.push_back(p);
    }
  }
  return kept;
}

// Orders the points of a planar convex polygon around their centroid,
// counter-clockwise seen from the side the normal points to.
std::vector<glm::dvec3> OrderAroundNormal(std::vector<glm::dvec3> points, const glm::dvec3& normal)
{
  glm::dvec3 center(0.0);
  for (const auto& p : points)
  {
    center += p;
  }
  center /= static_cast<double>(points.size());
  const glm::dvec3 n = glm::normalize(normal);
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(n, helper));
  const glm::dvec3 v = glm::cross(n, u);
  std::sort(points.begin(), points.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::dot(a - center, v), glm::dot(a - center, u)) <
      std::atan2(glm::dot(b - center, v), glm::dot(b - center, u));
  });
  // Drop duplicates (a vertex on the plane is reported by both of its faces).
  std::vector<glm::dvec3> unique;
  for (const auto& p : points)
  {
    if (unique.empty() || glm::distance(unique.back(), p) > 1e-9)
    {
      unique.push_back(p);
    }
  }
  while (unique.size() > 1 && glm::distance(unique.front(), unique.back()) <= 1e-9)
  {
    unique.pop_back();
  }
  return unique;
}

glm::dvec3 NewellNormal(const std::vector<glm::dvec3>& polygon)
{
  glm::dvec3 n(0.0);
  for (size_t i = 0; i < polygon.size(); ++i)
  {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % polygon.size()];
    n += glm::cross(a, b);
  }
  return n;
}

glm::dvec3 Centroid(const std::vector<glm::dvec3>& points)
{
  glm::dvec3 center(0.0);
  for (const auto& p : points)
  {
    center += p;
  }
  return center / static_cast<double>(points.size());
}

// The mean of all face vertices (a vertex counts once per face it is on).
glm::dvec3 CentroidOfFaceVertices(const std::vector<std::vector<glm::dvec3>>& faces)
{
  glm::dvec3 center(0.0);
  size_t count = 0;
  for (const auto& face : faces)
  {
    for (const auto& p : face)
    {
      center += p;
      ++count;
    }
  }
  return center / static_cast<double>(count);
}

// Gives each point an id in Points; points that agree to ~1e-12 share one, so
// the mesh is closed (shared vertices).
class SharedPointIndex
{
public:
  explicit SharedPointIndex(std::vector<glm::dvec3>& points)
    : Points(points)
  {
  }

  int IdOf(const glm::dvec3& p)
  {
    const std::array<double, 3> key = { std::round(p.x * 1e12), std::round(p.y * 1e12),
      std::round(p.z * 1e12) };
    auto it = this->Ids.find(key);
    if (it != this->Ids.end())
    {
      return it->second;
    }
    const int id = static_cast<int>(this->Points.size());
    this->Points.push_back(p);
    this->Ids.emplace(key, id);
    return id;
  }

private:
  std::vector<glm::dvec3>& Points;
  std::map<std::array<double, 3>, int> Ids;
};

// The ids of a face's corners with consecutive repeats (merged points) dropped.
std::vector<int> DistinctPointIds(const std::vector<glm::dvec3>& face, SharedPointIndex& index)
{
  std::vector<int> ids;
  for (const auto& p : face)
  {
    const int id = index.IdOf(p);
    if (ids.empty() || ids.back() != id)
    {
      ids.push_back(id);
    }
  }
  if (ids.size() > 1 && ids.front() == ids.back())
  {
    ids.pop_back();
  }
  return ids;
}

// Fans a convex polygon from its first corner; flips the winding when the
// polygon's corners run clockwise seen from outside.
void AppendTriangleFan(
  const std::vector<int>& ids, bool inward, std::vector<std::array<int, 3>>& triangles)
{
  for (size_t i = 1; i + 1 < ids.size(); ++i)
  {
    std::array<int, 3> tri = { ids[0], ids[i], ids[i + 1] };
    if (inward)
    {
      std::swap(tri[1], tri[2]);
    }
    triangles.push_back(tri);
  }
}
} // namespace

ConvexProxy::ConvexProxy()
{
  using V = glm::dvec3;
  // Unit cube, each face counter-clockwise seen from outside.
  this->Faces = {
    { V(0, 0, 0), V(0, 0, 1), V(0, 1, 1), V(0, 1, 0) }, // x = 0
    { V(1, 0, 0), V(1, 1, 0), V(1, 1, 1), V(1, 0, 1) }, // x = 1
    { V(0, 0, 0), V(1, 0, 0), V(1, 0, 1), V(0, 0, 1) }, // y = 0
    { V(0, 1, 0), V(0, 1, 1), V(1, 1, 1), V(1, 1, 0) }, // y = 1
    { V(0, 0, 0), V(0, 1, 0), V(1, 1, 0), V(1, 0, 0) }, // z = 0
    { V(0, 0, 1), V(1, 0, 1), V(1, 1, 1), V(0, 1, 1) }, // z = 1
  };
}

void ConvexProxy::Clip(const Plane& plane)
{
  if (glm::length(plane.Normal) == 0.0 || !std::isfinite(plane.Offset))
  {
    return; // a degenerate plane cuts nothing
  }
  bool removesSomething = false;
  for (const auto& face : this->Faces)
  {
    for (const auto& p : face)
    {
      removesSomething = removesSomething || plane.Distance(p) < -PlaneEpsilon;
    }
  }
  if (!removesSomething)
  {
    return; // the plane only touches the polyhedron: a cap would duplicate a face
  }
  std::vector<std::vector<glm::dvec3>> clipped;
  std::vector<glm::dvec3> cutPoints;
  for (const auto& face : this->Faces)
  {
    std::vector<glm::dvec3> kept = ClipPolygon(face, plane, cutPoints);
    if (kept.size() >= 3)
    {
      clipped.push_back(std::move(kept));
    }
  }
  if (cutPoints.size() >= 3)
  {
    // The cap faces away from the kept side: its outward normal is -plane normal.
    std::vector<glm::dvec3> cap = OrderAroundNormal(cutPoints, -plane.Normal);
    if (cap.size() >= 3 && glm::length(NewellNormal(cap)) > 1e-14)
    {
      clipped.push_back(std::move(cap));
    }
  }
  this->Faces = std::move(clipped);
  if (this->Faces.size() < 4)
  {
    this->Faces.clear(); // nothing with volume is left
  }
}

void ConvexProxy::Crop(const glm::dvec3& lo, const glm::dvec3& hi)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    glm::dvec3 n(0.0);
    n[axis] = 1.0;
    this->Clip(Plane{ n, -lo[axis] });
    this->Clip(Plane{ -n, hi[axis] });
  }
}

TriangleMesh ConvexProxy::Triangulate() const
{
  TriangleMesh mesh;
  if (this->Faces.empty())
  {
    return mesh;
  }
  const glm::dvec3 center = CentroidOfFaceVertices(this->Faces);
  SharedPointIndex index(mesh.Points);
  for (const auto& face : this->Faces)
  {
    const bool inward = glm::dot(NewellNormal(face), Centroid(face) - center) < 0.0;
    AppendTriangleFan(DistinctPointIds(face, index), inward, mesh.Triangles);
  }
  return mesh;
}

double SignedVolume(const TriangleMesh& mesh)
{
  double volume = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    volume += glm::dot(mesh.Points[t[0]], glm::cross(mesh.Points[t[1]], mesh.Points[t[2]]));
  }
  return volume / 6.0;
}

} // namespace raystage
