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
#include "RaystageTestUtilities.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkContourValues.h"
#include "vtkPiecewiseFunction.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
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

// Compares the GPU depth image with the reference's crossing, in sample steps.
int CompareDepth(const char* name, const std::vector<float>& depth, vtkImageData* image,
  vtkVolume* volume, vtkCamera* camera, double samplingRate)
{
  raystage::ReferenceTransferFunction tf;
  std::string error;
  if (!ref::MakeTransferFunction(volume->GetProperty(), tf, error))
  {
    std::printf("FAILED: reference transfer function: %s\n", error.c_str());
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  const raystage::ReferenceVolume values =
    ref::MakeVolume(dims, image->GetPointData()->GetScalars(), false, 0);
  vtkNew<vtkMatrix4x4> textureToWorld;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToWorld);
  const raystage::ReferenceCamera refCamera = ref::MakeCamera(camera, Size, Size, textureToWorld);
  const glm::dvec3 toIndex(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  const double stepVoxels = 1.0 / samplingRate;
  int both = 0, onlyGpu = 0, onlyReference = 0, beyondStep = 0, notFar = 0;
  double maxSteps = 0.0, sumSteps = 0.0, sumSigned = 0.0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const float d = depth[static_cast<size_t>(y) * Size + x];
      const bool gpu = d < 1.0f;
      glm::dvec3 expected;
      const bool cpu = raystage::ReferenceOpacityCrossing(
        values, tf, refCamera, x, y, Threshold, 16.0, expected);
      onlyGpu += gpu && !cpu ? 1 : 0;
      onlyReference += cpu && !gpu ? 1 : 0;
      notFar += !gpu && d != 1.0f ? 1 : 0;
      if (!(gpu && cpu))
      {
        continue;
      }
      const glm::dvec4 ndc((x + 0.5) / Size * 2.0 - 1.0, (y + 0.5) / Size * 2.0 - 1.0,
        2.0 * d - 1.0, 1.0);
      const glm::dvec4 h = refCamera.ClipToTexture * ndc;
      const glm::dvec3 t = glm::dvec3(h) / h.w;
      const double steps = glm::length((t - expected) * toIndex) / stepVoxels;
      glm::dvec3 entry, exit; // the ray's direction: the sign of the error (+: GPU farther)
      raystage::ReferenceRaySegment(refCamera, x, y, entry, exit);
      ++both;
      sumSteps += steps;
      sumSigned += glm::dot(t - expected, exit - entry) < 0.0 ? -steps : steps;
      maxSteps = std::max(maxSteps, steps);
      beyondStep += steps > 1.0 ? 1 : 0;
    }
  }
  std::printf("%s: depth vs reference crossing at opacity %.2f (GPU step %.3g voxels): %d "
              "pixels both cross, |error| mean %.4f max %.4f steps (signed mean %+.4f, + = GPU "
              "farther), %d beyond one step; %d only GPU, %d only reference; %d non-crossing "
              "pixels not at the far plane\n",
    name, Threshold, stepVoxels, both, both ? sumSteps / both : 0.0, maxSteps,
    both ? sumSigned / both : 0.0, beyondStep, onlyGpu, onlyReference, notFar);
  const int disagree = onlyGpu + onlyReference;
  const bool ok = both > 1000 && beyondStep == 0 && sumSteps < 0.1 * both && notFar == 0 &&
    disagree <= both / 100;
  std::printf("%s: depth image %s\n", name, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

// Texture position of window depth d at pixel (x, y).
glm::dvec3 DepthToTexture(const raystage::ReferenceCamera& camera, int x, int y, float d)
{
  const glm::dvec4 ndc(
    (x + 0.5) / Size * 2.0 - 1.0, (y + 0.5) / Size * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
  const glm::dvec4 h = camera.ClipToTexture * ndc;
  return glm::dvec3(h) / h.w;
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
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  vtkNew<vtkPiecewiseFunction> saveAll;
  saveAll->DeepCopy(opacity);
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.45, 0.0);
  opacity->AddPoint(0.4501, 0.8);
  opacity->AddPoint(1.0, 0.8);
  property->GetIsoSurfaceValues()->SetValue(0, 0.46);
  raystage::ReferenceTransferFunction tf;
  std::string error;
  if (!ref::MakeTransferFunction(property, tf, error))
  {
    std::printf("FAILED: reference transfer function: %s\n", error.c_str());
    return 1;
  }
  mapper->SetCompositingMode(vtkRaystageMapper::FIRST_HIT_POINT);
  window->Render();
  const std::vector<float> firstHit = ReadDepth(window);
  mapper->SetCompositingMode(vtkRaystageMapper::ISO);
  window->Render();
  const std::vector<float> iso = ReadDepth(window);
  mapper->SetCompositingMode(vtkRaystageMapper::DVR);
  opacity->DeepCopy(saveAll);
  const double stepVoxels = 1.0 / mapper->GetSamplingRate();

  int dims[3];
  image->GetDimensions(dims);
  const raystage::ReferenceVolume values =
    ref::MakeVolume(dims, image->GetPointData()->GetScalars(), false, 0);
  vtkNew<vtkMatrix4x4> textureToWorld;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToWorld);
  const raystage::ReferenceCamera refCamera = ref::MakeCamera(camera, Size, Size, textureToWorld);
  const glm::dvec3 toIndex(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  std::vector<glm::dvec4> isoTable(65536, glm::dvec4(1.0, 1.0, 1.0, 0.0));
  for (size_t i = 0; i < isoTable.size(); ++i)
  {
    isoTable[i].a = static_cast<double>(i) / (isoTable.size() - 1) >= 0.46 ? 0.8 : 0.0;
  }
  const raystage::ReferenceTransferFunction isoTf(0.0, 1.0, isoTable, 0.3);
  int hits = 0, hitBeyond = 0, hitNearer = 0, isoPixels = 0, isoBeyond = 0, nearer = 0;
  double hitMax = 0.0, isoMax = 0.0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const size_t p = static_cast<size_t>(y) * Size + x;
      glm::dvec3 onset;
      if (firstHit[p] < 1.0f &&
        raystage::ReferenceOpacityCrossing(values, tf, refCamera, x, y, 1e-9, 64.0, onset))
      {
        const double steps =
          glm::length((DepthToTexture(refCamera, x, y, firstHit[p]) - onset) * toIndex) / stepVoxels;
        glm::dvec3 entry, exit;
        raystage::ReferenceRaySegment(refCamera, x, y, entry, exit);
        hitNearer += steps > 1.0 &&
            glm::dot(DepthToTexture(refCamera, x, y, firstHit[p]) - onset, exit - entry) < 0.0
          ? 1
          : 0;
        ++hits;
        hitMax = std::max(hitMax, steps);
        hitBeyond += steps > 1.0 ? 1 : 0;
      }
      if (iso[p] < 1.0f &&
        raystage::ReferenceOpacityCrossing(values, isoTf, refCamera, x, y, 1e-9, 64.0, onset))
      {
        const double steps =
          glm::length((DepthToTexture(refCamera, x, y, iso[p]) - onset) * toIndex) / stepVoxels;
        glm::dvec3 entry, exit;
        raystage::ReferenceRaySegment(refCamera, x, y, entry, exit);
        nearer += steps > 1.0 &&
            glm::dot(DepthToTexture(refCamera, x, y, iso[p]) - onset, exit - entry) < 0.0
          ? 1
          : 0;
        ++isoPixels;
        isoMax = std::max(isoMax, steps);
        isoBeyond += steps > 1.0 ? 1 : 0;
      }
    }
  }
  std::printf("FirstHitPoint: %d pixels with a depth and a reference onset, %d (%.2f%%) beyond "
              "one step (%d of them nearer), max %.3f steps; ISO (0.46): %d pixels with a depth and a reference "
              "crossing, %d (%.2f%%) beyond one step (%d of them nearer), max %.3f steps\n",
    hits, hitBeyond, hits ? 100.0 * hitBeyond / hits : 0.0, hitNearer, hitMax, isoPixels, isoBeyond,
    isoPixels ? 100.0 * isoBeyond / isoPixels : 0.0, nearer, isoMax);
  // Not in front of the surface by more than a step (first hit: but for a few
  // grazing rays, where the mapper's transfer-function table is already above
  // 0 a little below 0.45); behind it only where the samples stepped over a
  // thin feature.
  const bool ok = hits > 1000 && hitNearer <= hits / 1000 && hitBeyond <= hits * 5 / 100 &&
    isoPixels > 1000 && nearer == 0 && isoBeyond <= isoPixels * 5 / 100;
  std::printf("hit modes %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

struct SphereFigures
{
  int Sphere = 0, Hidden = 0, HiddenOk = 0, Shown = 0, ShownOk = 0, OverWithoutDepth = 0;
  double HiddenAlpha = 0.0, ShownAlpha = 0.0;
};

// Classifies the sphere's pixels by whether the volume's depth lies in front.
SphereFigures CheckSphere(const std::vector<float>& volumeDepth,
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
} // namespace

int TestRaystageDepth(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.3);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  auto volume = raystage_test::MakeVolume(mapper, property);

  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(Size, Size, &ren);
  window->SetAlphaBitPlanes(1);
  ren->SetBackground(0, 0, 0);
  ren->SetBackgroundAlpha(0.0);
  ren->AddVolume(volume);
  raystage_test::FrameCamera(ren, 30, 20);
  vtkCamera* camera = ren->GetActiveCamera();

  // The sphere: behind the volume's centre along the view, shifted sideways so
  // that part of it is outside the volume's silhouette; it cuts into the volume.
  double fp[3], dop[3], up[3], right[3];
  camera->GetFocalPoint(fp);
  camera->GetDirectionOfProjection(dop);
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(fp[0] + 0.7 * dop[0] + 0.9 * right[0], fp[1] + 0.7 * dop[1] + 0.9 * right[1],
    fp[2] + 0.7 * dop[2] + 0.9 * right[2]);
  sphere->SetRadius(0.8);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(0.2, 0.9, 0.3);

  // Geometry after the volume: layer 1, keeping layer 0's depth, same camera.
  vtkNew<vtkRenderer> later;
  later->SetLayer(1);
  later->EraseOff(); // as ParaView's non-composited renderer (layer 2): depth kept
  later->InteractiveOff();
  later->SetActiveCamera(camera);
  later->AddActor(actor);
  window->SetNumberOfLayers(2);
  window->AddRenderer(later);
  const double bounds[6] = { -2.5, 2.5, -2.5, 2.5, -2.5, 2.5 }; // volume and sphere
  ren->ResetCameraClippingRange(const_cast<double*>(bounds));

  int failures = 0;
  actor->VisibilityOff();
  window->Render();
  const std::vector<float> depthOff = ReadDepth(window);
  const int written = static_cast<int>(
    std::count_if(depthOff.begin(), depthOff.end(), [](float d) { return d != 1.0f; }));
  std::printf("WriteDepth off (default %d): %d pixels of %d changed the depth buffer\n",
    vtkNew<vtkRaystageMapper>()->GetWriteDepth(), written, Size * Size);
  failures += written == 0 ? 0 : 1;

  mapper->WriteDepthOn();
  mapper->SetDepthThreshold(Threshold);
  window->Render();
  const std::vector<float> volumeDepth = ReadDepth(window);
  const std::vector<float> volumeColor = ReadColor(window);
  failures +=
    CompareDepth("TF1D", volumeDepth, image, volume, camera, mapper->GetSamplingRate());
  mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED);
  window->Render();
  failures += CompareDepth(
    "PreIntegrated", ReadDepth(window), image, volume, camera, mapper->GetSamplingRate());
  mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_1D);
  failures += CompareHits(window, mapper, image, volume, camera);

  actor->VisibilityOn();
  window->Render();
  const std::vector<float> withDepth = ReadColor(window);
  mapper->WriteDepthOff();
  window->Render();
  const std::vector<float> withoutDepth = ReadColor(window);
  volume->VisibilityOff();
  window->Render();
  const std::vector<float> sphereDepth = ReadDepth(window);

  const SphereFigures f =
    CheckSphere(volumeDepth, volumeColor, sphereDepth, withDepth, withoutDepth);
  std::printf("sphere: %d pixels; %d behind the volume's depth (mean volume alpha %.3f), %d of "
              "them show the volume alone; %d in front (mean volume alpha %.3f), %d of them "
              "show the sphere as without depth; without depth the sphere covers the volume "
              "at %d pixels\n",
    f.Sphere, f.Hidden, f.Hidden ? f.HiddenAlpha / f.Hidden : 0.0, f.HiddenOk, f.Shown,
    f.Shown ? f.ShownAlpha / f.Shown : 0.0, f.ShownOk, f.OverWithoutDepth);
  const bool sphereOk = f.Hidden > 500 && f.Shown > 500 && f.HiddenOk >= f.Hidden * 99 / 100 &&
    f.ShownOk >= f.Shown * 99 / 100 && f.OverWithoutDepth >= f.Sphere * 9 / 10;
  std::printf("sphere %s\n", sphereOk ? "ok" : "FAILED");
  failures += sphereOk ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
