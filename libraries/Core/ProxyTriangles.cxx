#include "ProxyTriangles.h"

#include <algorithm>
#include <cmath>

namespace raystage
{
namespace
{
// Six times the signed volume the triangles enclose (positive when they face outwards).
double SignedVolume(const std::vector<glm::dvec3>& p)
{
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3)
  {
    sum += glm::dot(p[i], glm::cross(p[i + 1], p[i + 2]));
  }
  return sum;
}

// The least-squares affine map q = (p, 1) -> t (normal equations in double);
// false when the positions span no volume.
bool FitAffine(const std::vector<glm::dvec3>& positions, const std::vector<glm::dvec3>& textures,
  glm::dmat4& fit)
{
  glm::dmat4 m(0.0), r(0.0);
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    const glm::dvec4 q(positions[i], 1.0);
    m += glm::outerProduct(q, q);
    r += glm::outerProduct(glm::dvec4(textures[i], 0.0), q);
  }
  const double det = glm::determinant(m);
  if (!(std::abs(det) > 1e-18) || !std::isfinite(det))
  {
    return false;
  }
  // t = r m^-1 q (r's rows: texture components; m symmetric).
  fit = r * glm::inverse(m);
  fit[0][3] = fit[1][3] = fit[2][3] = 0.0;
  fit[3][3] = 1.0;
  return true;
}

void AppendCorner(std::vector<float>& out, const glm::dvec3& position, const glm::dvec3& texture)
{
  for (int c = 0; c < 3; ++c)
  {
    out.push_back(static_cast<float>(position[c]));
  }
  for (int c = 0; c < 3; ++c)
  {
    out.push_back(static_cast<float>(texture[c]));
  }
}
} // namespace

ProxyTriangles MakeProxyTriangles(
  const std::vector<double>& positions, const std::vector<double>& textureCoordinates)
{
  ProxyTriangles result;
  const std::size_t n = std::min(positions.size(), textureCoordinates.size()) / 9 * 3;
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(positions[3 * i + c] - textureCoordinates[3 * i + c]));
    }
  }
  result.Deformed = worst > ProxyTolerance;
  // The box draws its clamped texture coordinates, as it always did.
  std::vector<glm::dvec3> drawn(n), carried(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* t = &textureCoordinates[3 * i];
    const double* p = &positions[3 * i];
    carried[i] = glm::clamp(glm::dvec3(t[0], t[1], t[2]), 0.0, 1.0);
    drawn[i] = result.Deformed ? glm::dvec3(p[0], p[1], p[2]) : carried[i];
  }
  const bool inwards = SignedVolume(drawn) < 0.0;
  result.Corners.reserve(n * ProxyTriangles::FloatsPerCorner);
  for (std::size_t i = 0; i < n; i += 3)
  {
    for (std::size_t k : { i, inwards ? i + 2 : i + 1, inwards ? i + 1 : i + 2 })
    {
      AppendCorner(result.Corners, drawn[k], carried[k]);
    }
  }
  if (n > 0)
  {
    result.PositionMin = result.PositionMax = drawn[0];
    for (const glm::dvec3& p : drawn)
    {
      result.PositionMin = glm::min(result.PositionMin, p);
      result.PositionMax = glm::max(result.PositionMax, p);
    }
  }
  if (result.Deformed && !FitAffine(drawn, carried, result.PositionToTexture))
  {
    result.PositionToTexture = glm::dmat4(1.0);
  }
  double residual = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const glm::dvec3 t(result.PositionToTexture * glm::dvec4(drawn[i], 1.0));
    residual = std::max(residual, glm::length(t - carried[i]));
  }
  result.Affine = residual <= 10.0 * ProxyTolerance;
  return result;
}

namespace
{
struct Hit
{
  double S;
  bool Front;
  glm::dvec3 Texture;
};

// The line origin + s d meeting triangle k (Moller-Trumbore), s in [0, 1].
bool IntersectTriangle(
  const ProxyTriangles& proxy, std::size_t k, const glm::dvec3& origin, const glm::dvec3& d, Hit& hit)
{
  const float* c = proxy.Corners.data() + k * 3 * ProxyTriangles::FloatsPerCorner;
  const int f = ProxyTriangles::FloatsPerCorner;
  const glm::dvec3 a(c[0], c[1], c[2]), b(c[f], c[f + 1], c[f + 2]),
    e(c[2 * f], c[2 * f + 1], c[2 * f + 2]);
  const glm::dvec3 ab = b - a, ae = e - a;
  const glm::dvec3 pv = glm::cross(d, ae);
  const double det = glm::dot(ab, pv);
  if (!(std::abs(det) > 1e-300))
  {
    return false;
  }
  const glm::dvec3 tv = origin - a;
  const double u = glm::dot(tv, pv) / det;
  const glm::dvec3 qv = glm::cross(tv, ab);
  const double v = glm::dot(d, qv) / det;
  const double s = glm::dot(ae, qv) / det;
  if (u < 0.0 || v < 0.0 || u + v > 1.0 || s < 0.0 || s > 1.0)
  {
    return false;
  }
  const glm::dvec3 ta(c[3], c[4], c[5]), tb(c[f + 3], c[f + 4], c[f + 5]),
    te(c[2 * f + 3], c[2 * f + 4], c[2 * f + 5]);
  hit = { s, glm::dot(glm::cross(ab, ae), d) < 0.0, (1.0 - u - v) * ta + u * tb + v * te };
  return true;
}
} // namespace

bool ProxyRaySegment(const ProxyTriangles& proxy, const glm::dvec3& nearPoint,
  const glm::dvec3& farPoint, glm::dvec3& entry, glm::dvec3& exit)
{
  const glm::dvec3 d = farPoint - nearPoint;
  Hit first{ 2.0, false, glm::dvec3(0.0) }, last{ -1.0, false, glm::dvec3(0.0) }, hit;
  for (std::size_t k = 0; k < proxy.NumberOfTriangles(); ++k)
  {
    if (IntersectTriangle(proxy, k, nearPoint, d, hit))
    {
      first = hit.S < first.S ? hit : first;
      last = hit.S > last.S ? hit : last;
    }
  }
  if (last.S < 0.0)
  {
    return false;
  }
  exit = last.Texture;
  if (first.Front)
  {
    entry = first.Texture;
    return true;
  }
  // The near-plane cap (parts of the entry pass, shaders/passes/entry_points.glsl).
  const glm::dvec3 t(proxy.PositionToTexture * glm::dvec4(nearPoint, 1.0));
  const double slack = 1e-4;
  if (glm::any(glm::lessThan(t, glm::dvec3(-slack))) ||
    glm::any(glm::greaterThan(t, glm::dvec3(1.0 + slack))))
  {
    return false;
  }
  entry = glm::clamp(t, 0.0, 1.0);
  return true;
}
} // namespace raystage
