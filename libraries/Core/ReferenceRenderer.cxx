#include "ReferenceRenderer.h"

#include "ImageMetrics.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace raystage
{
// ---------------------------------------------------------------- volume
ReferenceVolume::ReferenceVolume(const glm::ivec3& dimensions, std::vector<double> values)
  : Dimensions(dimensions)
  , Values(std::move(values))
{
  double lowest = std::numeric_limits<double>::infinity();
  for (double v : this->Values)
  {
    if (std::isfinite(v))
    {
      lowest = std::min(lowest, v);
    }
  }
  if (!std::isfinite(lowest))
  {
    lowest = 0.0; // nothing finite at all
  }
  for (double& v : this->Values)
  {
    if (!std::isfinite(v))
    {
      v = lowest;
    }
  }
}

bool ReferenceVolume::IsValid() const
{
  const glm::ivec3& d = this->Dimensions;
  return d.x >= 1 && d.y >= 1 && d.z >= 1 &&
    this->Values.size() == static_cast<std::size_t>(d.x) * d.y * d.z;
}

double ReferenceVolume::SampleIndex(const glm::dvec3& index) const
{
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const int last = this->Dimensions[a] - 1;
    const double p = std::min(static_cast<double>(last), std::max(0.0, index[a]));
    // The cell's lower corner; the last point belongs to the last cell.
    i0[a] = std::max(0, std::min(last - 1, static_cast<int>(p)));
    f[a] = last > 0 ? p - i0[a] : 0.0;
  }
  const int sx = this->Dimensions.x > 1 ? 1 : 0;
  const std::size_t sy = this->Dimensions.y > 1 ? this->Dimensions.x : 0;
  const std::size_t sz =
    this->Dimensions.z > 1 ? static_cast<std::size_t>(this->Dimensions.x) * this->Dimensions.y : 0;
  const double* v = this->Values.data() +
    (static_cast<std::size_t>(i0[2]) * this->Dimensions.y + i0[1]) * this->Dimensions.x + i0[0];
  const double x00 = v[0] + f[0] * (v[sx] - v[0]);
  const double x10 = v[sy] + f[0] * (v[sy + sx] - v[sy]);
  const double x01 = v[sz] + f[0] * (v[sz + sx] - v[sz]);
  const double x11 = v[sz + sy] + f[0] * (v[sz + sy + sx] - v[sz + sy]);
  const double y0 = x00 + f[1] * (x10 - x00);
  const double y1 = x01 + f[1] * (x11 - x01);
  return y0 + f[2] * (y1 - y0);
}

double ReferenceVolume::SampleTexture(const glm::dvec3& t) const
{
  return this->SampleIndex(t * glm::dvec3(this->Dimensions - 1));
}

// ---------------------------------------------------------------- transfer function
ReferenceTransferFunction::ReferenceTransferFunction(
  double lo, double hi, const std::vector<glm::dvec4>& rgba, double unitDistance)
  : Lo(lo)
{
  if (rgba.empty())
  {
    return;
  }
  if (!(hi > lo))
  {
    hi = lo + 1.0;
  }
  this->Scale = static_cast<double>(rgba.size() - 1) / (hi - lo);
  this->Table.reserve(rgba.size());
  for (const glm::dvec4& e : rgba)
  {
    this->Table.emplace_back(glm::dvec3(e), Extinction(e.a, unitDistance));
  }
}

ReferenceTransferFunction ReferenceTransferFunction::Constant(
  const glm::dvec3& color, double opacity, double unitDistance)
{
  const glm::dvec4 entry(color, opacity);
  return ReferenceTransferFunction(0.0, 1.0, { entry, entry }, unitDistance);
}

double ReferenceTransferFunction::Extinction(double opacity, double unitDistance)
{
  // a = 1 would be an infinite extinction; 1 - 1e-12 per unit distance is opaque
  // for any practical purpose and keeps the arithmetic finite.
  const double a = std::isfinite(opacity) ? std::min(1.0 - 1e-12, std::max(0.0, opacity)) : 0.0;
  const double u = unitDistance > 0.0 ? unitDistance : 1.0;
  return -std::log1p(-a) / u;
}

glm::dvec4 ReferenceTransferFunction::ColorAndExtinction(double value) const
{
  const int last = static_cast<int>(this->Table.size()) - 1;
  if (last == 0)
  {
    return this->Table[0];
  }
  const double u = std::min(static_cast<double>(last), std::max(0.0, (value - this->Lo) * this->Scale));
  const int i = std::min(last - 1, static_cast<int>(u));
  const double w = u - i;
  return this->Table[i] + w * (this->Table[i + 1] - this->Table[i]);
}

// ---------------------------------------------------------------- camera and rays
ReferenceCamera ReferenceCamera::FromWorldToClip(
  int width, int height, const glm::dmat4& worldToClip, const glm::dmat4& textureToWorld)
{
  ReferenceCamera camera;
  camera.Width = width;
  camera.Height = height;
  camera.TextureToWorld = textureToWorld;
  camera.ClipToTexture = glm::inverse(worldToClip * textureToWorld);
  return camera;
}

namespace
{
bool Unproject(const glm::dmat4& clipToTexture, double x, double y, double z, glm::dvec3& t)
{
  const glm::dvec4 h = clipToTexture * glm::dvec4(x, y, z, 1.0);
  if (!(std::abs(h.w) > 0.0) || !std::isfinite(h.w))
  {
    return false;
  }
  t = glm::dvec3(h) / h.w;
  return std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z);
}
} // namespace

bool ReferenceRaySegment(
  const ReferenceCamera& camera, int px, int py, glm::dvec3& entry, glm::dvec3& exit)
{
  const double x = (px + 0.5) / camera.Width * 2.0 - 1.0;
  const double y = (py + 0.5) / camera.Height * 2.0 - 1.0;
  glm::dvec3 nearPoint, farPoint;
  if (!Unproject(camera.ClipToTexture, x, y, -1.0, nearPoint) ||
    !Unproject(camera.ClipToTexture, x, y, 1.0, farPoint))
  {
    return false;
  }
  if (camera.Proxy)
  {
    return ProxyRaySegment(*camera.Proxy, nearPoint, farPoint, entry, exit);
  }
  // Slab clipping of nearPoint + s (farPoint - nearPoint), s in [0,1], to [0,1]^3.
  const glm::dvec3 d = farPoint - nearPoint;
  double s0 = 0.0, s1 = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (nearPoint[a] < 0.0 || nearPoint[a] > 1.0)
      {
        return false;
      }
      continue;
    }
    double lo = (0.0 - nearPoint[a]) / d[a];
    double hi = (1.0 - nearPoint[a]) / d[a];
    if (lo > hi)
    {
      std::swap(lo, hi);
    }
    s0 = std::max(s0, lo);
    s1 = std::min(s1, hi);
  }
  if (!(s1 > s0))
  {
    return false;
  }
  entry = glm::clamp(nearPoint + s0 * d, 0.0, 1.0);
  exit = glm::clamp(nearPoint + s1 * d, 0.0, 1.0);
  return true;
}

// ---------------------------------------------------------------- integration
namespace
{
// Front-to-back accumulation of segments with a known optical depth.
struct RayAccumulator
{
  glm::dvec3 Color{ 0.0 };
  double Transmittance = 1.0;

  void AddSegment(double opticalDepth, const glm::dvec3& color)
  {
    const double alpha = -std::expm1(-opticalDepth);
    this->Color += this->Transmittance * alpha * color;
    this->Transmittance *= 1.0 - alpha;
  }
};

// One step between samples a and b (rgb colour, a extinction) of world length h:
// trapezoid optical depth, emission colour weighted by extinction.
void AddStep(RayAccumulator& ray, const glm::dvec4& a, const glm::dvec4& b, double h)
{
  const double sum = a.a + b.a;
  if (sum <= 0.0)
  {
    return;
  }
  const glm::dvec3 color = (a.a * glm::dvec3(a) + b.a * glm::dvec3(b)) / sum;
  ray.AddSegment(0.5 * h * sum, color);
}

void StorePixel(FloatImage& image, int x, int y, const RayAccumulator& ray)
{
  float* p = image.At(x, y);
  for (int c = 0; c < 3; ++c)
  {
    p[c] = static_cast<float>(ray.Color[c]);
  }
  p[3] = static_cast<float>(1.0 - ray.Transmittance);
}

// A volume's values through a transfer function.
class VolumeClassifier : public ReferenceClassifier
{
public:
  VolumeClassifier(const ReferenceVolume& volume, const ReferenceTransferFunction& function)
    : Volume(volume)
    , TransferFunction(function)
  {
  }
  glm::ivec3 GetDimensions() const override { return this->Volume.GetDimensions(); }
  std::string Check() const override
  {
    if (!this->Volume.IsValid())
    {
      return "the volume is empty or its values do not match its dimensions";
    }
    return this->TransferFunction.IsValid() ? "" : "the transfer function is empty";
  }
  glm::dvec4 Classify(const glm::dvec3& index) const override
  {
    return this->TransferFunction.ColorAndExtinction(this->Volume.SampleIndex(index));
  }

private:
  const ReferenceVolume& Volume;
  const ReferenceTransferFunction& TransferFunction;
};

struct RenderPass
{
  const ReferenceClassifier& Classifier;
  const ReferenceCamera& Camera;
  double SamplesPerVoxel;
  double Cutoff;
  FloatImage Fine;   // at SamplesPerVoxel
  FloatImage Coarse; // every second sample of the same rays

  // Integrates pixel (x, y) at both step sizes.
  void TracePixel(int x, int y)
  {
    RayAccumulator fine, coarse;
    glm::dvec3 entry, exit;
    if (ReferenceRaySegment(this->Camera, x, y, entry, exit))
    {
      this->Integrate(entry, exit, fine, coarse);
    }
    StorePixel(this->Fine, x, y, fine);
    StorePixel(this->Coarse, x, y, coarse);
  }

  void Integrate(const glm::dvec3& entry, const glm::dvec3& exit, RayAccumulator& fine,
    RayAccumulator& coarse) const
  {
    const glm::dvec3 toIndex(this->Classifier.GetDimensions() - 1);
    const glm::dvec3 spanIndex = (exit - entry) * toIndex;
    const double worldLength =
      glm::length(glm::dvec3(this->Camera.TextureToWorld * glm::dvec4(exit - entry, 0.0)));
    const double voxels = glm::length(spanIndex);
    if (!(worldLength > 0.0))
    {
      return;
    }
    const long long coarseSteps =
      std::max(1LL, static_cast<long long>(std::ceil(0.5 * voxels * this->SamplesPerVoxel)));
    const long long steps = 2 * coarseSteps;
    const double h = worldLength / static_cast<double>(steps);
    const glm::dvec3 start = entry * toIndex;
    const glm::dvec3 step = spanIndex / static_cast<double>(steps);
    glm::dvec4 previous = this->Classify(start);
    glm::dvec4 previousCoarse = previous;
    for (long long i = 1; i <= steps; ++i)
    {
      const glm::dvec4 sample = this->Classify(start + static_cast<double>(i) * step);
      AddStep(fine, previous, sample, h);
      previous = sample;
      if (i % 2 == 0)
      {
        AddStep(coarse, previousCoarse, sample, 2.0 * h);
        previousCoarse = sample;
        if (fine.Transmittance < this->Cutoff && coarse.Transmittance < this->Cutoff)
        {
          break;
        }
      }
    }
  }

  glm::dvec4 Classify(const glm::dvec3& index) const
  {
    return this->Classifier.Classify(index);
  }

  void Run(int threads)
  {
    std::atomic<int> nextRow(0);
    auto work = [&]() {
      for (int y = nextRow++; y < this->Camera.Height; y = nextRow++)
      {
        for (int x = 0; x < this->Camera.Width; ++x)
        {
          this->TracePixel(x, y);
        }
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i)
    {
      pool.emplace_back(work);
    }
    work();
    for (std::thread& t : pool)
    {
      t.join();
    }
  }
};

std::string CheckInputs(const ReferenceClassifier& classifier, const ReferenceCamera& camera,
  const ReferenceSettings& settings)
{
  const std::string error = classifier.Check();
  if (!error.empty())
  {
    return error;
  }
  if (camera.Width <= 0 || camera.Height <= 0)
  {
    return "the image size must be positive";
  }
  if (!(settings.SamplesPerVoxel > 0.0) || !std::isfinite(settings.SamplesPerVoxel))
  {
    return "the samples per voxel must be positive";
  }
  return std::string();
}
} // namespace

ReferenceResult RenderReference(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const ReferenceCamera& camera,
  const ReferenceSettings& settings)
{
  return RenderReference(VolumeClassifier(volume, transferFunction), camera, settings);
}

ReferenceResult RenderReference(const ReferenceClassifier& classifier,
  const ReferenceCamera& camera, const ReferenceSettings& settings)
{
  ReferenceResult result;
  result.Error = CheckInputs(classifier, camera, settings);
  if (!result.Error.empty())
  {
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const int threads = settings.Threads > 0
    ? settings.Threads
    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  double samplesPerVoxel = settings.SamplesPerVoxel;
  for (;;)
  {
    RenderPass pass{ classifier, camera, samplesPerVoxel,
      settings.TransmittanceCutoff, FloatImage(camera.Width, camera.Height),
      FloatImage(camera.Width, camera.Height) };
    pass.Run(threads);
    ++result.Passes;
    result.SamplesPerVoxel = samplesPerVoxel;
    result.ConvergenceRMSE = ImageRMSE(pass.Fine, pass.Coarse);
    result.Converged = result.ConvergenceRMSE < settings.Tolerance;
    result.Image = std::move(pass.Fine);
    if (!settings.Automatic || result.Converged ||
      2.0 * samplesPerVoxel > settings.MaximumSamplesPerVoxel)
    {
      break;
    }
    samplesPerVoxel *= 2.0;
  }
  result.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

bool ReferenceOpacityCrossing(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const ReferenceCamera& camera, int px,
  int py, double threshold, double samplesPerVoxel, glm::dvec3& position)
{
  glm::dvec3 entry, exit;
  if (!(threshold > 0.0 && threshold < 1.0) || !(samplesPerVoxel > 0.0) ||
    !std::isfinite(samplesPerVoxel) || !volume.IsValid() || !transferFunction.IsValid() ||
    !ReferenceRaySegment(camera, px, py, entry, exit))
  {
    return false;
  }
  const glm::dvec3 toIndex(volume.GetDimensions() - 1);
  const double worldLength =
    glm::length(glm::dvec3(camera.TextureToWorld * glm::dvec4(exit - entry, 0.0)));
  if (!(worldLength > 0.0))
  {
    return false;
  }
  const double voxels = glm::length((exit - entry) * toIndex);
  const long long steps =
    std::max(1LL, static_cast<long long>(std::ceil(voxels * samplesPerVoxel)));
  const double h = worldLength / static_cast<double>(steps);
  const double target = -std::log1p(-threshold); // the optical depth of that opacity
  double depth = 0.0;
  double previous = transferFunction.ColorAndExtinction(volume.SampleTexture(entry)).a;
  for (long long i = 1; i <= steps; ++i)
  {
    const double s = static_cast<double>(i) / static_cast<double>(steps);
    const double sample =
      transferFunction.ColorAndExtinction(volume.SampleTexture(entry + s * (exit - entry))).a;
    const double step = 0.5 * h * (previous + sample);
    if (step > 0.0 && depth + step >= target)
    {
      const double f = (target - depth) / step;
      position = entry + ((static_cast<double>(i - 1) + f) / static_cast<double>(steps)) * (exit - entry);
      return true;
    }
    depth += step;
    previous = sample;
  }
  return false;
}

double ReferenceWindowDepth(const ReferenceCamera& camera, const glm::dvec3& t)
{
  const glm::dvec4 clip = glm::inverse(camera.ClipToTexture) * glm::dvec4(t, 1.0);
  return 0.5 * clip.z / clip.w + 0.5;
}
} // namespace raystage
