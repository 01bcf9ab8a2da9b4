/**
 * @file ConvexProxy.h
 * @brief A convex polyhedron in volume texture space, cut by planes and capped.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. The proxy geometry stage starts from the
 * unit cube [0,1]^3 (texture space of the volume), cuts it with a crop box and
 * with clip planes, and closes every cut with a cap polygon, so the result stays a
 * closed convex mesh whose vertices are their own texture coordinates.
 */
#ifndef RaystageConvexProxy_h
#define RaystageConvexProxy_h

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace raystage
{

/// A plane n.x + d = 0; the half-space n.x + d >= 0 is kept.
struct Plane
{
  glm::dvec3 Normal;
  double Offset;

  double Distance(const glm::dvec3& p) const { return glm::dot(this->Normal, p) + this->Offset; }
};

/// A closed triangle mesh, each triangle counter-clockwise seen from outside.
struct TriangleMesh
{
  std::vector<glm::dvec3> Points;
  std::vector<std::array<int, 3>> Triangles;
};

class ConvexProxy
{
public:
  /// Starts as the unit cube [0,1]^3.
  ConvexProxy();

  /// Keeps the half-space plane.Distance(p) >= 0 and caps the cut.
  void Clip(const Plane& plane);

  /// Keeps the axis-aligned box [lo, hi] (six clips).
  void Crop(const glm::dvec3& lo, const glm::dvec3& hi);

  /// True once the clips have removed everything.
  bool IsEmpty() const { return this->Faces.empty(); }

  /// Fan-triangulated, outward-oriented, with shared vertices merged.
  TriangleMesh Triangulate() const;

  /// Each face is a convex polygon (at least three points).
  const std::vector<std::vector<glm::dvec3>>& GetFaces() const { return this->Faces; }

private:
  std::vector<std::vector<glm::dvec3>> Faces;
};

/// Signed volume of a closed mesh (positive when outward oriented).
double SignedVolume(const TriangleMesh& mesh);

} // namespace raystage

#endif
