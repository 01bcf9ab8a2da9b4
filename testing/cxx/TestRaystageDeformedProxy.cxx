// A proxy geometry whose points are moved draws the volume moved (the seed's
// design, Voreen section 3.1: "keeping the colours constant and changing the
// vertex positions can produce a rendering of a deformed volume").
//
// - Translated, scaled, rotated (vtkTransformFilter on the RaystageProxyGeometry
//   output): Raystage equals the stock mapper whose vtkVolume has the same
//   transform as user transform, in one view, within 1/255 (RMSE of the 8-bit
//   captures); the moved stock image is far from the unmoved one (the test
//   would see a proxy whose positions are ignored). With the camera inside the
//   moved volume (the near-plane cap through the proxy's affine fit): no
//   further from stock than the unmoved proxy inside (+0.1/255).
// - Bent (a sine warp of the positions of a subdivided proxy): Raystage equals
//   the CPU reference renderer given the same proxy (entry and exit where the
//   ray meets its triangles, their texture coordinates interpolated, a straight
//   march in texture space; early termination off, as the reference), float
//   RGBA, within 1/255 RMSE; from outside and
//   with the camera inside (the near-plane cap through the proxy's affine fit
//   in both).
// - WriteDepth with a translated proxy and camera: the depth buffer of the
//   unmoved scene (the depth is written where the volume is drawn).
// Prints every figure.
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct AffineScene
{
  vtkSmartPointer<vtkImageData> Image;
  raystage_toolkit::ComparedVolumes Volumes;
  vtkNew<vtkRaystageProxyGeometry> Proxy;
  vtkNew<vtkTransformFilter> Moved;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkRenderWindow> Window;
};

vtkSmartPointer<vtkImageData> CaptureOnly(AffineScene& scene, vtkVolume* volume)
{
  scene.Renderer->RemoveAllViewProps();
  scene.Renderer->AddVolume(volume);
  return raystage_test::Capture(scene.Window);
}

// The camera in front (or inside, moved with the volume: the near-plane cap).
void PlaceCamera(AffineScene& scene, vtkTransform* transform, bool inside)
{
  scene.Renderer->RemoveAllViewProps();
  scene.Renderer->AddVolume(scene.Volumes.StockVolume);
  raystage_test::FrameCameraFromFront(scene.Renderer, 30, 20);
  scene.Renderer->GetActiveCamera()->Zoom(0.8);
  if (inside)
  {
    raystage_test::PlaceCameraInside(scene.Renderer);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    double p[3], f[3];
    transform->TransformPoint(camera->GetPosition(), p);
    transform->TransformPoint(camera->GetFocalPoint(), f);
    camera->SetPosition(p);
    camera->SetFocalPoint(f);
  }
}

// Raystage with the moved proxy against stock with the same user transform:
// RMSE below bound, and (moves) the stock image changed by the move.
double CompareAffine(AffineScene& scene, const std::string& name, vtkTransform* transform,
  bool inside, bool moves, double bound, int& failures)
{
  scene.Moved->SetTransform(transform);
  scene.Volumes.StockVolume->SetUserTransform(transform);
  PlaceCamera(scene, transform, inside);
  auto stockMoved = CaptureOnly(scene, scene.Volumes.StockVolume);
  scene.Volumes.StockVolume->SetUserTransform(nullptr);
  auto stockUnmoved = CaptureOnly(scene, scene.Volumes.StockVolume);
  auto raystageMoved = CaptureOnly(scene, scene.Volumes.RaystageVolume);
  const double rmse = raystage_test::RMSE255(raystageMoved, stockMoved);
  const double moved = raystage_test::RMSE255(stockMoved, stockUnmoved);
  std::printf("%s: RMSE Raystage (moved proxy) vs stock (user transform) = %.3f/255 (bound "
              "%.3f); stock moved vs unmoved %.3f/255\n",
    name.c_str(), rmse, bound, moved);
  raystage_test::WritePNG(raystageMoved, "DeformedProxy-" + name + "-raystage.png");
  raystage_test::WritePNG(stockMoved, "DeformedProxy-" + name + "-stock.png");
  if (!(rmse < bound) || (moves && !(moved > 5.0)))
  {
    std::printf("FAILED: %s: the moved proxy does not draw the moved volume\n", name.c_str());
    ++failures;
  }
  return rmse;
}

// From outside within 1/255 of stock. With the camera inside, Raystage and
// stock differ by about 1/255 with the unmoved proxy already (the near plane):
// a moved proxy inside must add no more than 0.1/255 to that.
int TestAffine()
{
  AffineScene scene;
  scene.Image = raystage_test::MakeMarschnerLobb(48);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  scene.Volumes = raystage_test::MakeComparedVolumes(scene.Image, property, 4.0);
  scene.Volumes.Raystage->JitteringOff(); // the stock mapper is not jittered
  scene.Proxy->SetInputData(scene.Image);
  scene.Moved->SetInputConnection(scene.Proxy->GetOutputPort());
  scene.Volumes.Raystage->SetProxyGeometryConnection(scene.Moved->GetOutputPort());
  scene.Window = raystage_test::MakeWindow(300, 300, &scene.Renderer);

  int failures = 0;
  vtkNew<vtkTransform> identity, translated, scaled, rotated;
  translated->Translate(0.45, -0.3, 0.2);
  scaled->Scale(1.4, 0.7, 1.2);
  rotated->Translate(0.2, 0.1, 0.0);
  rotated->RotateZ(25.0);
  rotated->Scale(1.2, 1.2, 0.8);
  CompareAffine(scene, "identity", identity, false, false, 1.0, failures);
  const double inside =
    CompareAffine(scene, "identity-inside", identity, true, false, 1.5, failures) + 0.1;
  CompareAffine(scene, "translated", translated, false, true, 1.0, failures);
  CompareAffine(scene, "translated-inside", translated, true, true, inside, failures);
  CompareAffine(scene, "scaled", scaled, false, true, 1.0, failures);
  CompareAffine(scene, "scaled-inside", scaled, true, true, inside, failures);
  CompareAffine(scene, "rotated-scaled", rotated, false, true, 1.0, failures);
  return failures;
}

// The proxy of the image, its triangles subdivided (texture coordinates
// interpolated) and its points bent: x += a sin(pi y).
vtkSmartPointer<vtkPolyData> BentProxy(vtkImageData* image)
{
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(proxy->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(3);
  subdivide->Update();
  auto bent = vtkSmartPointer<vtkPolyData>::New();
  bent->DeepCopy(subdivide->GetOutput());
  vtkPoints* points = bent->GetPoints();
  const double pi = std::acos(-1.0);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    p[0] += 0.25 * std::sin(pi * p[1]);
    p[2] += 0.1 * std::cos(pi * p[0]);
    points->SetPoint(i, p);
  }
  return bent;
}

// The mapper's float image of the view against the reference with the bent
// proxy, and from outside without it (how far the bend moves the picture).
// inside: the camera inside the bent proxy, whose near-plane cap both take
// through the affine fit.
int CompareBent(const std::string& name, vtkRenderWindow* window, vtkRenderer* renderer,
  vtkRaystageReferenceRenderer* reference, vtkPolyData* bent, bool inside)
{
  namespace ref = vtkRaystageReferenceUtilities;
  window->Render();
  raystage::FloatImage framebuffer, expected, unbent;
  ref::ReadFramebuffer(window, framebuffer);
  reference->SetFromRenderer(renderer);
  if (!inside)
  {
    reference->SetProxyGeometry(nullptr);
    reference->Update();
    ref::ToFloatImage(reference->GetOutput(), unbent);
  }
  reference->SetProxyGeometry(bent);
  reference->Update();
  if (!ref::ToFloatImage(reference->GetOutput(), expected) || !reference->GetLastConverged())
  {
    std::printf("FAILED: %s: the reference did not render or converge\n", name.c_str());
    return 1;
  }
  const raystage::ImageComparison c = raystage::CompareImages(framebuffer, expected);
  const double bend = inside ? 0.0 : 255.0 * raystage::CompareImages(unbent, expected).RMSE;
  std::printf("%s: RMSE Raystage vs reference (same bent proxy) = %.3f/255, max abs %.3f/255; "
              "reference bent vs unbent %.3f/255 (%.2f s)\n",
    name.c_str(), 255.0 * c.RMSE, 255.0 * c.MaxAbsError, bend, reference->GetLastRenderSeconds());
  const int w = expected.Width, h = expected.Height;
  raystage_test::WritePNG(ref::ToImageDataRGB8(raystage::ToRGB8(framebuffer), w, h),
    "DeformedProxy-" + name + "-raystage.png");
  raystage_test::WritePNG(ref::ToImageDataRGB8(raystage::ToRGB8(expected), w, h),
    "DeformedProxy-" + name + "-reference.png");
  if (!c.Valid || !(c.RMSE < 1.0 / 255.0) || (!inside && !(bend > 5.0)))
  {
    std::printf("FAILED: %s: the bent proxy does not draw the reference's bent volume\n",
      name.c_str());
    return 1;
  }
  return 0;
}

int TestBent()
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto bent = BentProxy(image);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetProxyGeometryData(bent);
  mapper->SetEarlyRayTermination(1.0); // off: the reference's model
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(200, 200, &renderer);
  window->SetAlphaBitPlanes(1);
  renderer->SetBackground(0, 0, 0);
  renderer->SetBackgroundAlpha(0.0);
  renderer->AddVolume(volume);
  auto reference = vtkSmartPointer<vtkRaystageReferenceRenderer>::New();
  reference->SetInputData(image);
  reference->SetVolume(volume);
  reference->SetSamplesPerVoxel(4.0);
  reference->AutomaticConvergenceOn();
  raystage_test::FrameCamera(renderer, 30, 20);
  renderer->GetActiveCamera()->Zoom(0.85);
  int failures = CompareBent("bent", window, renderer, reference, bent, false);
  raystage_test::PlaceCameraInside(renderer);
  failures += CompareBent("bent-inside", window, renderer, reference, bent, true);
  return failures;
}

// The window depth the mapper writes (WriteDepth) for the proxy moved by
// `shift` and the camera moved alike: the view of the unmoved scene.
std::vector<float> DepthOfMovedScene(const double shift[3])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  vtkNew<vtkTransform> transform;
  transform->Translate(shift);
  vtkNew<vtkTransformFilter> moved;
  moved->SetInputConnection(proxy->GetOutputPort());
  moved->SetTransform(transform);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetProxyGeometryConnection(moved->GetOutputPort());
  mapper->WriteDepthOn();
  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(160, 160, &renderer);
  renderer->AddVolume(raystage_test::MakeVolume(mapper, raystage_test::MakeProperty(0.0, 1.0, 0.1)));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.5 + shift[0], 2.0 + shift[1], 4.5 + shift[2]);
  camera->SetFocalPoint(shift);
  camera->SetClippingRange(1.0, 10.0);
  window->Render();
  std::vector<float> depth(160 * 160);
  window->GetZbufferData(0, 0, 159, 159, depth.data());
  return depth;
}

// What a moved proxy writes as depth is where it draws the volume: the moved
// scene's depth buffer equals the unmoved one's.
int TestDepth()
{
  const double none[3] = { 0, 0, 0 }, shift[3] = { -0.45, -0.6, -1.35 }; // partly along the view
  const std::vector<float> unmoved = DepthOfMovedScene(none), moved = DepthOfMovedScene(shift);
  double worst = 0.0;
  int written = 0;
  for (std::size_t i = 0; i < unmoved.size(); ++i)
  {
    worst = std::max(worst, static_cast<double>(std::abs(unmoved[i] - moved[i])));
    written += unmoved[i] < 1.0f ? 1 : 0;
  }
  std::printf("depth: moved proxy and camera vs unmoved: max window-depth difference %.2e "
              "(%d pixels written)\n",
    worst, written);
  if (!(worst < 1e-3) || written < 2000)
  {
    std::printf("FAILED: the moved proxy writes the depth of the unmoved volume\n");
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageDeformedProxy(int, char*[])
{
  const int failures = TestAffine() + TestBent() + TestDepth();
  return failures == 0 ? 0 : 1;
}
