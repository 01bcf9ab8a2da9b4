// The reference volume renderer without VTK or GL: the analytic answer for a
// homogeneous box, and the convergence self-check on Marschner-Lobb.
#include "AnalyticVolumes.h"
#include "ImageMetrics.h"
#include "ReferenceRenderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
// A camera given by its own frame, so the test can build each pixel's ray from
// it without the inverse matrices the renderer uses.
struct TestCamera
{
  glm::dvec3 Eye, Forward, Right, Up;
  bool Parallel = false;
  double HalfHeight = 1.0; // of the view at distance 1 (perspective) or of the view (parallel)
  double Near = 0.1, Far = 100.0;
  int Width = 0, Height = 0;

  static TestCamera LookAt(const glm::dvec3& eye, const glm::dvec3& focus, const glm::dvec3& up)
  {
    TestCamera c;
    c.Eye = eye;
    c.Forward = glm::normalize(focus - eye);
    c.Right = glm::normalize(glm::cross(c.Forward, up));
    c.Up = glm::cross(c.Right, c.Forward);
    return c;
  }

  double Aspect() const { return static_cast<double>(this->Width) / this->Height; }

  glm::dmat4 WorldToClip() const
  {
    const glm::dmat4 view = glm::lookAt(this->Eye, this->Eye + this->Forward, this->Up);
    const double h = this->HalfHeight, w = h * this->Aspect();
    const glm::dmat4 projection = this->Parallel
      ? glm::ortho(-w, w, -h, h, this->Near, this->Far)
      : glm::perspective(2.0 * std::atan(h), this->Aspect(), this->Near, this->Far);
    return projection * view;
  }

  // The ray of a pixel centre from the near plane to the far plane.
  void Ray(int px, int py, glm::dvec3& from, glm::dvec3& to) const
  {
    const double x = (px + 0.5) / this->Width * 2.0 - 1.0;
    const double y = (py + 0.5) / this->Height * 2.0 - 1.0;
    const double ox = x * this->HalfHeight * this->Aspect(), oy = y * this->HalfHeight;
    if (this->Parallel)
    {
      const glm::dvec3 o = this->Eye + ox * this->Right + oy * this->Up;
      from = o + this->Near * this->Forward;
      to = o + this->Far * this->Forward;
    }
    else
    {
      const glm::dvec3 d = this->Forward + ox * this->Right + oy * this->Up; // forward component 1
      from = this->Eye + this->Near * d;
      to = this->Eye + this->Far * d;
    }
  }
};

// An oriented box: origin + rotation * (diag(size) * t), t in [0,1]^3.
struct TestBox
{
  glm::dvec3 Origin, Size;
  glm::dmat3 Rotation;

  glm::dmat4 TextureToWorld() const
  {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c)
    {
      m[c] = glm::dvec4(this->Rotation[c] * this->Size[c], 0.0);
    }
    m[3] = glm::dvec4(this->Origin, 1.0);
    return m;
  }

  // World length of the part of segment [from, to] inside the box.
  double ChordLength(const glm::dvec3& from, const glm::dvec3& to) const
  {
    double s0, s1;
    return this->Clip(from, to, s0, s1) ? (s1 - s0) * glm::length(to - from) : 0.0;
  }

  // The parameters in [0,1] of segment [from, to] where it enters and leaves the box.
  bool Clip(const glm::dvec3& from, const glm::dvec3& to, double& s0, double& s1) const
  {
    const glm::dmat3 toLocal = glm::transpose(this->Rotation);
    const glm::dvec3 a = toLocal * (from - this->Origin), d = toLocal * (to - from);
    s0 = 0.0;
    s1 = 1.0;
    for (int i = 0; i < 3; ++i)
    {
      double lo = -a[i] / d[i], hi = (this->Size[i] - a[i]) / d[i];
      if (lo > hi)
      {
        std::swap(lo, hi);
      }
      s0 = std::max(s0, lo);
      s1 = std::min(s1, hi);
    }
    return s1 > s0;
  }
};

int CheckHomogeneousBox(const char* name, const TestCamera& camera, const TestBox& box)
{
  const glm::dvec3 color(0.2, 0.5, 0.9);
  const double opacity = 0.3, unitDistance = 0.7;
  const glm::ivec3 dims(5, 4, 3);
  const raystage::ReferenceVolume volume(dims, std::vector<double>(5 * 4 * 3, 0.5));
  const auto tf = raystage::ReferenceTransferFunction::Constant(color, opacity, unitDistance);
  const auto refCamera = raystage::ReferenceCamera::FromWorldToClip(
    camera.Width, camera.Height, camera.WorldToClip(), box.TextureToWorld());
  raystage::ReferenceSettings settings;
  settings.SamplesPerVoxel = 1.0; // constant fields integrate exactly at any step
  const raystage::ReferenceResult result = raystage::RenderReference(volume, tf, refCamera, settings);
  if (!result.Error.empty())
  {
    std::printf("%s: FAILED: %s\n", name, result.Error.c_str());
    return 1;
  }
  double maxError = 0.0, maxAlpha = 0.0;
  int hit = 0;
  for (int y = 0; y < camera.Height; ++y)
  {
    for (int x = 0; x < camera.Width; ++x)
    {
      glm::dvec3 from, to;
      camera.Ray(x, y, from, to);
      const double length = box.ChordLength(from, to);
      const double alpha = 1.0 - std::pow(1.0 - opacity, length / unitDistance);
      const float* p = result.Image.At(x, y);
      const double expected[4] = { color.r * alpha, color.g * alpha, color.b * alpha, alpha };
      for (int c = 0; c < 4; ++c)
      {
        maxError = std::max(maxError, std::abs(p[c] - expected[c]));
      }
      hit += length > 0.0 ? 1 : 0;
      maxAlpha = std::max(maxAlpha, alpha);
    }
  }
  // The box must cover part of the image and leave part of it empty, or the
  // check would not test the ray set-up.
  const int pixels = camera.Width * camera.Height;
  const bool ok = maxError < 1e-6 && hit > pixels / 20 && (hit < pixels || std::string(name) == "inside") &&
    maxAlpha > 0.2;
  std::printf("%s: %d of %d pixels hit, max alpha %.4f, max |error| %.3g (bound 1e-6) %s\n", name,
    hit, pixels, maxAlpha, maxError, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

TestBox RotatedBox()
{
  TestBox box;
  box.Size = glm::dvec3(1.6, 1.0, 0.6);
  box.Rotation = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 2, 0.5))));
  box.Origin = -(box.Rotation * (0.5 * box.Size)); // centred on the world origin
  return box;
}

// A piecewise-linear function through (x, y) nodes, clamped at the ends.
double PiecewiseLinear(const std::vector<glm::dvec2>& nodes, double x)
{
  if (x <= nodes.front().x)
  {
    return nodes.front().y;
  }
  for (std::size_t i = 1; i < nodes.size(); ++i)
  {
    if (x <= nodes[i].x)
    {
      const double w = (x - nodes[i - 1].x) / (nodes[i].x - nodes[i - 1].x);
      return nodes[i - 1].y + w * (nodes[i].y - nodes[i - 1].y);
    }
  }
  return nodes.back().y;
}

// The colours and opacities of raystage_test::MakeProperty(0, 1, ...) as a table.
raystage::ReferenceTransferFunction MarschnerLobbTransferFunction(double unitDistance)
{
  const std::vector<glm::dvec2> opacity = { { 0, 0 }, { 0.3, 0 }, { 0.5, 0.3 }, { 0.75, 0.6 },
    { 1, 0.9 } };
  const double at[4] = { 0, 0.45, 0.7, 1 };
  const glm::dvec3 colors[4] = { { 0.1, 0.2, 0.8 }, { 0.2, 0.8, 0.3 }, { 0.9, 0.8, 0.2 },
    { 0.9, 0.1, 0.1 } };
  std::vector<glm::dvec4> table(65536);
  for (std::size_t i = 0; i < table.size(); ++i)
  {
    const double v = static_cast<double>(i) / (table.size() - 1);
    glm::dvec3 c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = PiecewiseLinear({ { at[0], colors[0][k] }, { at[1], colors[1][k] },
                               { at[2], colors[2][k] }, { at[3], colors[3][k] } },
        v);
    }
    table[i] = glm::dvec4(c, PiecewiseLinear(opacity, v));
  }
  return raystage::ReferenceTransferFunction(0.0, 1.0, table, unitDistance);
}

raystage::ReferenceVolume MarschnerLobbVolume(int n)
{
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(n) * n * n);
  const double spacing = 2.0 / (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        values.push_back(raystage::MarschnerLobb(-1 + i * spacing, -1 + j * spacing, -1 + k * spacing));
      }
    }
  }
  return raystage::ReferenceVolume(glm::ivec3(n), std::move(values));
}

/// A 64 x 48 perspective view (30 degrees) of the rotated box from (1.5, 1.2, 3).
TestCamera PerspectiveCamera()
{
  TestCamera camera = TestCamera::LookAt({ 1.5, 1.2, 3.0 }, { 0, 0, 0 }, { 0, 1, 0 });
  camera.Width = 64;
  camera.Height = 48;
  camera.HalfHeight = std::tan(glm::radians(15.0));
  camera.Near = 0.5;
  camera.Far = 8.0;
  return camera;
}
} // namespace

int TestReferenceAnalytic(int, char*[])
{
  int failures = 0;
  const TestBox box = RotatedBox();

  const TestCamera perspective = PerspectiveCamera();
  failures += CheckHomogeneousBox("perspective", perspective, box);

  TestCamera parallel = perspective;
  parallel.Parallel = true;
  parallel.HalfHeight = 0.9;
  parallel.Width = 40;
  parallel.Height = 60;
  failures += CheckHomogeneousBox("parallel", parallel, box);

  // Inside the box: rays start on the near plane.
  TestCamera inside = TestCamera::LookAt({ 0.0, 0.05, 0.0 }, { 0.3, -0.2, -1.0 }, { 0, 1, 0 });
  inside.Width = inside.Height = 48;
  inside.HalfHeight = std::tan(glm::radians(30.0));
  inside.Near = 0.05;
  inside.Far = 10.0;
  failures += CheckHomogeneousBox("inside", inside, box);
  return failures == 0 ? 0 : 1;
}

// The opacity crossing in a homogeneous box: the opacity 1 - exp(-sigma d) reaches
// the threshold at d = -ln(1 - threshold) / sigma from where the ray enters.
int TestReferenceOpacityCrossing(int, char*[])
{
  const TestBox box = RotatedBox();
  const TestCamera camera = PerspectiveCamera();
  const double opacity = 0.6, unitDistance = 0.5, threshold = 0.7;
  const raystage::ReferenceVolume volume(glm::ivec3(5, 4, 3), std::vector<double>(60, 0.5));
  const auto tf = raystage::ReferenceTransferFunction::Constant({ 1, 1, 1 }, opacity, unitDistance);
  const auto refCamera = raystage::ReferenceCamera::FromWorldToClip(
    camera.Width, camera.Height, camera.WorldToClip(), box.TextureToWorld());
  const double expected = std::log1p(-threshold) / std::log1p(-opacity) * unitDistance;
  double maxError = 0.0, maxDepthError = 0.0;
  int crossing = 0, through = 0, wrong = 0;
  for (int y = 0; y < camera.Height; ++y)
  {
    for (int x = 0; x < camera.Width; ++x)
    {
      glm::dvec3 from, to, t;
      camera.Ray(x, y, from, to);
      double s0 = 0.0, s1 = 0.0;
      const bool hits = box.Clip(from, to, s0, s1);
      const double chord = hits ? (s1 - s0) * glm::length(to - from) : 0.0;
      const bool found = raystage::ReferenceOpacityCrossing(volume, tf, refCamera, x, y,
        threshold, 4.0, t);
      if (std::abs(chord - expected) < 1e-6)
      {
        continue; // grazing the threshold: either answer is right
      }
      wrong += found != (chord > expected) ? 1 : 0;
      through += hits && !found ? 1 : 0;
      if (found)
      {
        ++crossing;
        const glm::dvec3 world(box.TextureToWorld() * glm::dvec4(t, 1.0));
        const glm::dvec3 entry = from + s0 * (to - from);
        maxError = std::max(maxError, std::abs(glm::length(world - entry) - expected));
        const glm::dvec4 clip = camera.WorldToClip() * glm::dvec4(world, 1.0);
        maxDepthError = std::max(maxDepthError,
          std::abs(raystage::ReferenceWindowDepth(refCamera, t) - (0.5 * clip.z / clip.w + 0.5)));
      }
    }
  }
  const bool ok = wrong == 0 && crossing > 100 && through > 10 && maxError < 1e-9 &&
    maxDepthError < 1e-12;
  std::printf("homogeneous box, threshold %.2f at %.4f world units in: %d pixels cross, %d go "
              "through, %d wrong; max distance error %.3g (bound 1e-9), window depth error "
              "%.3g %s\n",
    threshold, expected, crossing, through, wrong, maxError, maxDepthError, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

int TestReferenceConvergence(int, char*[])
{
  const raystage::ReferenceVolume volume = MarschnerLobbVolume(41);
  const raystage::ReferenceTransferFunction tf = MarschnerLobbTransferFunction(0.1);
  TestCamera camera = TestCamera::LookAt({ 2.6, 2.0, 4.2 }, { 0, 0, 0 }, { 0, 1, 0 });
  camera.Width = camera.Height = 96;
  camera.HalfHeight = std::tan(glm::radians(15.0));
  camera.Near = 2.0;
  camera.Far = 8.0;
  glm::dmat4 textureToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(-1.0));
  textureToWorld = glm::scale(textureToWorld, glm::dvec3(2.0));
  const auto refCamera = raystage::ReferenceCamera::FromWorldToClip(
    camera.Width, camera.Height, camera.WorldToClip(), textureToWorld);

  raystage::ReferenceSettings settings;
  settings.SamplesPerVoxel = 2.0;
  settings.Automatic = true;
  settings.MaximumSamplesPerVoxel = 128.0;
  const raystage::ReferenceResult result = raystage::RenderReference(volume, tf, refCamera, settings);
  if (!result.Error.empty())
  {
    std::printf("FAILED: %s\n", result.Error.c_str());
    return 1;
  }
  double meanAlpha = 0.0;
  for (int y = 0; y < camera.Height; ++y)
  {
    for (int x = 0; x < camera.Width; ++x)
    {
      meanAlpha += result.Image.At(x, y)[3];
    }
  }
  meanAlpha /= camera.Width * camera.Height;
  std::printf("Marschner-Lobb 41^3 at %dx%d: halving the step changes the image by RMSE %.3g "
              "(bound 1e-4) at %g samples per voxel, %d passes, %.2f s; mean alpha %.3f\n",
    camera.Width, camera.Height, result.ConvergenceRMSE, result.SamplesPerVoxel, result.Passes,
    result.Seconds, meanAlpha);

  // The order of the quadrature: the change should shrink about 4x per halving.
  settings.Automatic = false;
  settings.SamplesPerVoxel = result.SamplesPerVoxel * 2.0;
  const raystage::ReferenceResult finer = raystage::RenderReference(volume, tf, refCamera, settings);
  std::printf("at %g samples per voxel: change %.3g (ratio %.2f), distance to the previous "
              "result %.3g\n",
    finer.SamplesPerVoxel, finer.ConvergenceRMSE, result.ConvergenceRMSE / finer.ConvergenceRMSE,
    raystage::ImageRMSE(result.Image, finer.Image));
  const bool ok = result.Converged && result.ConvergenceRMSE < 1e-4 && meanAlpha > 0.05 &&
    finer.ConvergenceRMSE < result.ConvergenceRMSE;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
