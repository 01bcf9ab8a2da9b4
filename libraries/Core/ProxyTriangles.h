/**
 * @file ProxyTriangles.h
 * @brief A proxy geometry as the rasterising entry/exit stage draws it: where
 * each corner is drawn and which texture coordinate it carries.
 *
 * A corner's position is given in the volume's texture space (the texture
 * coordinate the undeformed volume has at that place: its data position
 * through the inverse of texture -> data), its texture coordinate is what the
 * proxy's TextureCoordinates say. For the box of the volume, cut or not, the
 * two are equal; a proxy whose points were moved (translated, scaled, bent)
 * draws its texture coordinates somewhere else, and so draws the volume moved
 * (the Voreen design: keep the colours, change the vertex positions).
 *
 * Plain C++ (GLM), no VTK or GL; unit-tested in core.TestProxyTriangles.
 */
#ifndef raystage_ProxyTriangles_h
#define raystage_ProxyTriangles_h

#include <glm/glm.hpp>

#include <vector>

namespace raystage
{
struct ProxyTriangles
{
  /// Floats per corner in Corners: position (3), then texture coordinate (3).
  static constexpr int FloatsPerCorner = 6;
  /// Three corners per triangle, counter-clockwise seen from outside (in position space).
  std::vector<float> Corners;
  /// Some position is not its texture coordinate (beyond Tolerance).
  bool Deformed = false;
  /// Every texture coordinate is an affine function of its position (within Tolerance).
  bool Affine = true;
  /// The least-squares affine map position -> texture coordinate (column vectors):
  /// exact for an affine proxy, identity for an undeformed one. Where the stage
  /// knows a position but no triangle (the near plane of a camera inside, the
  /// opaque scene's depth) it takes the texture coordinate from this map.
  glm::dmat4 PositionToTexture{ 1.0 };
  /// The box of the positions (what the rays can cover on screen).
  glm::dvec3 PositionMin{ 0.0 };
  glm::dvec3 PositionMax{ 0.0 };

  std::size_t NumberOfTriangles() const { return this->Corners.size() / (3 * FloatsPerCorner); }
};

/// Texture-space distance under which a position counts as its texture coordinate.
constexpr double ProxyTolerance = 1e-5;

/**
 * The triangles of corners (positions, textureCoordinates: 3 doubles a corner,
 * three corners a triangle), all finite. Undeformed (every position within ProxyTolerance of its
 * texture coordinate): each position is stored as its texture coordinate, so
 * the box draws exactly as before positions were read. Turned outwards when the
 * triangles enclose a negative volume (reversed winding, or a mirroring move).
 */
ProxyTriangles MakeProxyTriangles(
  const std::vector<double>& positions, const std::vector<double>& textureCoordinates);

/**
 * The ray's segment through a proxy, as the rasterising stage finds it: the
 * line nearPoint + s (farPoint - nearPoint), s in [0, 1], in position space,
 * enters at its nearest triangle and leaves at its farthest, their texture
 * coordinates interpolated (barycentric in 3D: what perspective-correct
 * rasterisation interpolates). A nearest triangle facing away (the camera is
 * inside) starts the ray at nearPoint through PositionToTexture, if that lies
 * in the box [0,1]^3. False when the line meets no triangle.
 */
bool ProxyRaySegment(const ProxyTriangles& proxy, const glm::dvec3& nearPoint,
  const glm::dvec3& farPoint, glm::dvec3& entry, glm::dvec3& exit);
} // namespace raystage

#endif
