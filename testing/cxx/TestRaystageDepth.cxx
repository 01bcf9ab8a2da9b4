// Issue 12, depth: with WriteDepth the mapper writes the window depth where the
// accumulated opacity first reaches DepthThreshold. Geometry drawn after the
// volume is then hidden where the volume is opaque enough. In VTK a renderer's
// opaque and translucent actors are drawn before its volumes (vtkRenderer:
// opaque, translucent, volumetric, overlay), so "later geometry" is a second
// renderer on a higher layer that does not erase (EraseOff keeps colour and
// depth): the arrangement of ParaView's non-composited renderer (vtkPVRenderView:
// layer 2, EraseOff, the same camera) for labels, widgets and annotations.
//
// Checks, on Marschner-Lobb 41^3 with an opaque sphere behind and partly inside
// the volume:
// - without WriteDepth the depth buffer stays cleared (1) everywhere: today's behaviour;
// - with it the depth image matches the reference's threshold crossing
//   (raystage::ReferenceOpacityCrossing) within one sample step where both cross,
//   and is 1 where the GPU ray never crosses;
// - the sphere is hidden exactly where the volume's depth is in front of it and
//   drawn unchanged elsewhere; without depth it is drawn over the volume everywhere.
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkContourValues.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
namespace ref = vtkRaystageReferenceUtilities;

constexpr int Size = 200;
constexpr double Threshold = 0.5;

std::vector<float> ReadDepth(vtkRenderWindow* window)
{
  std::vector<float> depth(static_cast<size_t>(Size) * Size, -1.0f);
  window->GetZbufferData(0, 0, Size - 1, Size - 1, depth.data());
  return depth;
}

std::vector<float> ReadColor(vtkRenderWindow* window)
{
  vtkNew<vtkFloatArray> data;
  window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 0, data);
  const float* p = data->GetPointer(0);
  return std::vector<float>(p, p + static_cast<size_t>(Size) * Size * 4);
}

double MaxColorDifference(const std::vector<float>& a, const std::vector<float>& b, size_t pixel)
{
  double d = 0.0;
  for (size_t c = 0; c < 3; ++c)
  {
    d = std::max(d, static_cast<double>(std::abs(a[4 * pixel + c] - b[4 * pixel + c])));
  }
  return d;
}

// The reference transfer function of the property; false (and a message) if it cannot be made.
bool MakeReferenceFunction(vtkVolumeProperty* property, raystage::ReferenceTransferFunction& tf)
{
  std::string error;
  if (!ref::MakeTransferFunction(property, tf, error))
  {
    std::printf("FAILED: reference transfer function: %s\n", error.c_str());
    return false;
  }
  return true;
}

// The pixels where the GPU depth and the reference crossing agree, in sample steps.
struct DepthFigures
{
  int Both = 0, OnlyGpu = 0, OnlyReference = 0, BeyondStep = 0, NotFar = 0;
  double MaxSteps = 0.0, SumSteps = 0.0, SumSigned = 0.0;
};

// Adds pixel (x, y) of the GPU depth image to the figures.
void AddDepthPixel(const raystage_test::ReferenceView& view,
  const raystage::ReferenceTransferFunction& tf, int x, int y, float d, double stepVoxels,
  DepthFigures& f)
{
  const bool gpu = d < 1.0f;
  glm::dvec3 expected;
  const bool cpu = raystage::ReferenceOpacityCrossing(
    view.Values, tf, view.Camera, x, y, Threshold, 16.0, expected);
  f.OnlyGpu += gpu && !cpu ? 1 : 0;
  f.OnlyReference += cpu && !gpu ? 1 : 0;
  f.NotFar += !gpu && d != 1.0f ? 1 : 0;
  if (!(gpu && cpu))
  {
    return;
  }
  const glm::dvec3 t = view.DepthToTexture(x, y, d);
  const double steps = view.Steps(t, expected, stepVoxels);
  glm::dvec3 entry, exit; // the ray's direction: the sign of the error (+: GPU farther)
  raystage::ReferenceRaySegment(view.Camera, x, y, entry, exit);
  ++f.Both;
  f.SumSteps += steps;
  f.SumSigned += glm::dot(t - expected, exit - entry) < 0.0 ? -steps : steps;
  f.MaxSteps = std::max(f.MaxSteps, steps);
  f.BeyondStep += steps > 1.0 ? 1 : 0;
}

// Compares the GPU depth image with the reference's crossing, in sample steps.
int CompareDepth(const char* name, const std::vector<float>& depth, vtkImageData* image,
  vtkVolume* volume, vtkCamera* camera, double samplingRate)
{
  raystage::ReferenceTransferFunction tf;
  if (!MakeReferenceFunction(volume->GetProperty(), tf))
  {
    return 1;
  }
  const raystage_test::ReferenceView view =
    raystage_test::MakeReferenceView(image, camera, Size, Size);
  const double stepVoxels = 1.0 / samplingRate;
  DepthFigures f;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      AddDepthPixel(view, tf, x, y, depth[static_cast<size_t>(y) * Size + x], stepVoxels, f);
    }
  }
  std::printf("%s: depth vs reference crossing at opacity %.2f (GPU step %.3g voxels): %d "
              "pixels both cross, |error| mean %.4f max %.4f steps (signed mean %+.4f, + = GPU "
              "farther), %d beyond one step; %d only GPU, %d only reference; %d non-crossing "
              "pixels not at the far plane\n",
    name, Threshold, stepVoxels, f.Both, f.Both ? f.SumSteps / f.Both : 0.0, f.MaxSteps,
    f.Both ? f.SumSigned / f.Both : 0.0, f.BeyondStep, f.OnlyGpu, f.OnlyReference, f.NotFar);
  const int disagree = f.OnlyGpu + f.OnlyReference;
  const bool ok = f.Both > 1000 && f.BeyondStep == 0 && f.SumSteps < 0.1 * f.Both &&
    f.NotFar == 0 && disagree <= f.Both / 100;
  std::printf("%s: depth image %s\n", name, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

// The depth of a hit mode against the reference's onset, in sample steps.
struct HitFigures
{
  int Pixels = 0, Beyond = 0, Nearer = 0;
  double Max = 0.0;
};

// Adds pixel (x, y) of a hit mode's depth image where the reference finds an onset too.
void AddHitPixel(const raystage_test::ReferenceView& view,
  const raystage::ReferenceTransferFunction& tf, int x, int y, float depth, double stepVoxels,
  HitFigures& f)
{
  glm::dvec3 onset;
  if (!(depth < 1.0f) ||
    !raystage::ReferenceOpacityCrossing(view.Values, tf, view.Camera, x, y, 1e-9, 64.0, onset))
  {
    return;
  }
  const glm::dvec3 t = view.DepthToTexture(x, y, depth);
  const double steps = view.Steps(t, onset, stepVoxels);
  glm::dvec3 entry, exit;
  raystage::ReferenceRaySegment(view.Camera, x, y, entry, exit);
  f.Nearer += steps > 1.0 && glm::dot(t - onset, exit - entry) < 0.0 ? 1 : 0;
  ++f.Pixels;
  f.Max = std::max(f.Max, steps);
  f.Beyond += steps > 1.0 ? 1 : 0;
}

// Opacity 0 below 0.45 and 0.8 above, and the isovalue 0.46.
void UseHitFunction(vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.45, 0.0);
  opacity->AddPoint(0.4501, 0.8);
  opacity->AddPoint(1.0, 0.8);
  property->GetIsoSurfaceValues()->SetValue(0, 0.46);
}

// The reference function of ISO at 0.46: alpha 0.8 from 0.46, 0 below.
raystage::ReferenceTransferFunction IsoReferenceFunction()
{
  std::vector<glm::dvec4> isoTable(65536, glm::dvec4(1.0, 1.0, 1.0, 0.0));
  for (size_t i = 0; i < isoTable.size(); ++i)
  {
    isoTable[i].a = static_cast<double>(i) / (isoTable.size() - 1) >= 0.46 ? 0.8 : 0.0;
  }
  return raystage::ReferenceTransferFunction(0.0, 1.0, isoTable, 0.3);
}

// The depth image of a compositing mode.
std::vector<float> RenderDepth(vtkRenderWindow* window, vtkRaystageMapper* mapper, int mode)
{
  mapper->SetCompositingMode(mode);
  window->Render();
  return ReadDepth(window);
}

// The hit modes: with opacity 0 below 0.45 and 0.8 above, FirstHitPoint's depth
// is the first sample past the value 0.45 (within a step after the reference's
// first non-zero opacity), and ISO's at 0.46 (alpha 0.8, past the threshold)
// its bisection-refined crossing of 0.46 (the reference's onset of a function
// that is 0 below 0.46). Thin features that the GPU's samples step over (and
// the reference's 64 per voxel do not) lie farther: the checks are that no
// pixel is in front by more than a step and at most 5% are behind by more.
int CompareHits(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkImageData* image,
  vtkVolume* volume, vtkCamera* camera)
{
  vtkVolumeProperty* property = volume->GetProperty();
  vtkNew<vtkPiecewiseFunction> saveAll;
  saveAll->DeepCopy(property->GetScalarOpacity());
  UseHitFunction(property);
  raystage::ReferenceTransferFunction tf;
  if (!MakeReferenceFunction(property, tf))
  {
    return 1;
  }
  const std::vector<float> firstHit =
    RenderDepth(window, mapper, vtkRaystageMapper::FIRST_HIT_POINT);
  const std::vector<float> iso = RenderDepth(window, mapper, vtkRaystageMapper::ISO);
  mapper->SetCompositingMode(vtkRaystageMapper::DVR);
  property->GetScalarOpacity()->DeepCopy(saveAll);
  const double stepVoxels = 1.0 / mapper->GetSamplingRate();

  const raystage_test::ReferenceView view =
    raystage_test::MakeReferenceView(image, camera, Size, Size);
  const raystage::ReferenceTransferFunction isoTf = IsoReferenceFunction();
  HitFigures hit, isoHit;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const size_t p = static_cast<size_t>(y) * Size + x;
      AddHitPixel(view, tf, x, y, firstHit[p], stepVoxels, hit);
      AddHitPixel(view, isoTf, x, y, iso[p], stepVoxels, isoHit);
    }
  }
  std::printf("FirstHitPoint: %d pixels with a depth and a reference onset, %d (%.2f%%) beyond "
              "one step (%d of them nearer), max %.3f steps; ISO (0.46): %d pixels with a depth and a reference "
              "crossing, %d (%.2f%%) beyond one step (%d of them nearer), max %.3f steps\n",
    hit.Pixels, hit.Beyond, hit.Pixels ? 100.0 * hit.Beyond / hit.Pixels : 0.0, hit.Nearer,
    hit.Max, isoHit.Pixels, isoHit.Beyond,
    isoHit.Pixels ? 100.0 * isoHit.Beyond / isoHit.Pixels : 0.0, isoHit.Nearer, isoHit.Max);
  // Not in front of the surface by more than a step (first hit: but for a few
  // grazing rays, where the mapper's transfer-function table is already above
  // 0 a little below 0.45); behind it only where the samples stepped over a
  // thin feature.
  const bool ok = hit.Pixels > 1000 && hit.Nearer <= hit.Pixels / 1000 &&
    hit.Beyond <= hit.Pixels * 5 / 100 && isoHit.Pixels > 1000 && isoHit.Nearer == 0 &&
    isoHit.Beyond <= isoHit.Pixels * 5 / 100;
  std::printf("hit modes %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

struct SphereFigures
{
  int Sphere = 0, Hidden = 0, HiddenOk = 0, Shown = 0, ShownOk = 0, OverWithoutDepth = 0;
  double HiddenAlpha = 0.0, ShownAlpha = 0.0;
};

// Classifies the sphere's pixels by whether the volume's depth lies in front.
SphereFigures ClassifySpherePixels(const std::vector<float>& volumeDepth,
  const std::vector<float>& volumeColor, const std::vector<float>& sphereDepth,
  const std::vector<float>& withDepth, const std::vector<float>& withoutDepth)
{
  SphereFigures f;
  const double tolerance = 1.5 / 255.0;
  for (size_t p = 0; p < volumeDepth.size(); ++p)
  {
    if (!(sphereDepth[p] < 1.0f))
    {
      continue;
    }
    ++f.Sphere;
    f.OverWithoutDepth += MaxColorDifference(withoutDepth, volumeColor, p) > 4.0 / 255.0 ? 1 : 0;
    if (volumeDepth[p] < sphereDepth[p])
    {
      ++f.Hidden;
      f.HiddenAlpha += volumeColor[4 * p + 3];
      f.HiddenOk += MaxColorDifference(withDepth, volumeColor, p) < tolerance ? 1 : 0;
    }
    else
    {
      ++f.Shown;
      f.ShownAlpha += volumeColor[4 * p + 3];
      f.ShownOk += MaxColorDifference(withDepth, withoutDepth, p) < tolerance ? 1 : 0;
    }
  }
  return f;
}

// The sphere: behind the volume's centre along the view, shifted sideways so
// that part of it is outside the volume's silhouette; it cuts into the volume.
vtkSmartPointer<vtkActor> MakeSphereBehind(vtkCamera* camera)
{
  double fp[3], dop[3], up[3], right[3];
  camera->GetFocalPoint(fp);
  camera->GetDirectionOfProjection(dop);
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  auto actor = raystage_test::MakeSphereActor(fp[0] + 0.7 * dop[0] + 0.9 * right[0],
    fp[1] + 0.7 * dop[1] + 0.9 * right[1], fp[2] + 0.7 * dop[2] + 0.9 * right[2], 0.8, 64);
  actor->GetProperty()->SetColor(0.2, 0.9, 0.3);
  return actor;
}

// Geometry after the volume: layer 1, keeping layer 0's depth, same camera.
void AddLaterRenderer(vtkRenderWindow* window, vtkRenderer* ren, vtkActor* actor)
{
  vtkNew<vtkRenderer> later;
  later->SetLayer(1);
  later->EraseOff(); // as ParaView's non-composited renderer (layer 2): depth kept
  later->InteractiveOff();
  later->SetActiveCamera(ren->GetActiveCamera());
  later->AddActor(actor);
  window->SetNumberOfLayers(2);
  window->AddRenderer(later);
  const double bounds[6] = { -2.5, 2.5, -2.5, 2.5, -2.5, 2.5 }; // volume and sphere
  ren->ResetCameraClippingRange(const_cast<double*>(bounds));
}

// Without WriteDepth the depth buffer stays cleared (1) everywhere.
int CheckDepthOff(vtkRenderWindow* window)
{
  window->Render();
  const std::vector<float> depthOff = ReadDepth(window);
  const int written = static_cast<int>(
    std::count_if(depthOff.begin(), depthOff.end(), [](float d) { return d != 1.0f; }));
  std::printf("WriteDepth off (default %d): %d pixels of %d changed the depth buffer\n",
    vtkNew<vtkRaystageMapper>()->GetWriteDepth(), written, Size * Size);
  return written == 0 ? 0 : 1;
}

// The sphere is hidden exactly where the volume's depth is in front of it and
// drawn unchanged elsewhere; without depth it is drawn over the volume everywhere.
int CheckSphereFigures(const SphereFigures& f)
{
  std::printf("sphere: %d pixels; %d behind the volume's depth (mean volume alpha %.3f), %d of "
              "them show the volume alone; %d in front (mean volume alpha %.3f), %d of them "
              "show the sphere as without depth; without depth the sphere covers the volume "
              "at %d pixels\n",
    f.Sphere, f.Hidden, f.Hidden ? f.HiddenAlpha / f.Hidden : 0.0, f.HiddenOk, f.Shown,
    f.Shown ? f.ShownAlpha / f.Shown : 0.0, f.ShownOk, f.OverWithoutDepth);
  const bool sphereOk = f.Hidden > 500 && f.Shown > 500 && f.HiddenOk >= f.Hidden * 99 / 100 &&
    f.ShownOk >= f.Shown * 99 / 100 && f.OverWithoutDepth >= f.Sphere * 9 / 10;
  std::printf("sphere %s\n", sphereOk ? "ok" : "FAILED");
  return sphereOk ? 0 : 1;
}

// The sphere drawn with and without the volume's depth, and alone.
int CheckSphere(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkVolume* volume,
  vtkActor* actor, const std::vector<float>& volumeDepth, const std::vector<float>& volumeColor)
{
  actor->VisibilityOn();
  window->Render();
  const std::vector<float> withDepth = ReadColor(window);
  mapper->WriteDepthOff();
  window->Render();
  const std::vector<float> withoutDepth = ReadColor(window);
  volume->VisibilityOff();
  window->Render();
  const std::vector<float> sphereDepth = ReadDepth(window);
  return CheckSphereFigures(
    ClassifySpherePixels(volumeDepth, volumeColor, sphereDepth, withDepth, withoutDepth));
}
} // namespace

int TestRaystageDepth(int, char*[])
{
  const auto ml = raystage_test::MakeMarschnerLobbVolume(41, 0.3);
  vtkRaystageMapper* mapper = ml.Mapper;
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(Size, Size, &ren);
  window->SetAlphaBitPlanes(1);
  ren->SetBackground(0, 0, 0);
  ren->SetBackgroundAlpha(0.0);
  ren->AddVolume(ml.Volume);
  raystage_test::FrameCamera(ren, 30, 20);
  vtkCamera* camera = ren->GetActiveCamera();
  auto actor = MakeSphereBehind(camera);
  AddLaterRenderer(window, ren, actor);

  actor->VisibilityOff();
  int failures = CheckDepthOff(window);

  mapper->WriteDepthOn();
  mapper->SetDepthThreshold(Threshold);
  window->Render();
  const std::vector<float> volumeDepth = ReadDepth(window);
  const std::vector<float> volumeColor = ReadColor(window);
  failures +=
    CompareDepth("TF1D", volumeDepth, ml.Image, ml.Volume, camera, mapper->GetSamplingRate());
  mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED);
  window->Render();
  failures += CompareDepth(
    "PreIntegrated", ReadDepth(window), ml.Image, ml.Volume, camera, mapper->GetSamplingRate());
  mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_1D);
  failures += CompareHits(window, mapper, ml.Image, ml.Volume, camera);
  failures += CheckSphere(window, mapper, ml.Volume, actor, volumeDepth, volumeColor);
  return failures == 0 ? 0 : 1;
}
