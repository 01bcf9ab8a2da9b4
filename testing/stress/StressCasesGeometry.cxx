// Hostile geometry: zero, negative, tiny, huge and non-finite spacing and
// origins; rotated, flipped, sheared and singular direction matrices; volume
// transforms; window sizes; overlapping volumes; empty, open and non-convex proxies.
#include "StressHarness.h"

#include "RaystageToolkit.h"

#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <cmath>
#include <limits>

using namespace stress;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Marschner-Lobb at spacing s and origin o on every axis, the unit distance scaled
// with s: the framed image must be the one at the default spacing.
Outcome Scaled(double s, double o, double tolerance = 2.0)
{
  Scene reference = MakeScene(MakeVolume());
  const Frame expected = Render(reference);
  auto image = MakeVolume();
  image->SetSpacing(s, s, s);
  image->SetOrigin(o, o, o);
  Scene scene = MakeScene(image);
  scene.Property->SetScalarOpacityUnitDistance(0.1 * s / 0.0625);
  Check check;
  check.Reference = &expected;
  check.ReferenceTolerance = tolerance;
  return Judge(scene, Expect::Image, check);
}

// Marschner-Lobb at spacing s and origin o, the camera framed on it: one clear error.
Outcome Unshowable(double s, double o, const char* words)
{
  auto image = MakeVolume();
  image->SetSpacing(s, s, s);
  image->SetOrigin(o, o, o);
  Scene scene = MakeScene(image);
  scene.Property->SetScalarOpacityUnitDistance(0.1 * s / 0.0625);
  Check check;
  check.MustSay = words;
  return Judge(scene, Expect::Error, check);
}

Outcome BadGeometry(const double spacing[3], const double origin[3])
{
  auto image = MakeVolume();
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetInputData(image); // framed on the good volume: the camera stays sane
  return Judge(scene, Expect::Error);
}

// A direction matrix (rows), against stock (or an error where it is singular).
Outcome Direction(const std::array<double, 9>& m, Expect expect = Expect::Image)
{
  auto image = MakeVolume();
  image->SetDirectionMatrix(m.data());
  Scene scene = MakeScene(image);
  return Judge(scene, expect, AgainstStock());
}

// A direction matrix that is not invertible: one clear error.
Outcome NotInvertible(const std::array<double, 9>& m)
{
  return Direction(m, Expect::Error);
}

// A direction matrix of axis flips must draw what the data reversed along those axes
// draws with the identity (the camera is framed, so where the box sits does not matter).
Outcome Flipped(bool fx, bool fy, bool fz)
{
  auto image = MakeVolume();
  const double m[9] = { fx ? -1.0 : 1.0, 0, 0, 0, fy ? -1.0 : 1.0, 0, 0, 0, fz ? -1.0 : 1.0 };
  image->SetDirectionMatrix(m);
  auto reversed = MakeVolume();
  vtkDataArray* from = image->GetPointData()->GetScalars();
  vtkDataArray* to = reversed->GetPointData()->GetScalars();
  const int n = image->GetDimensions()[0];
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const int a = fx ? n - 1 - i : i, b = fy ? n - 1 - j : j, c = fz ? n - 1 - k : k;
        to->SetTuple1(i + n * (j + n * k), from->GetTuple1(a + n * (b + n * c)));
      }
    }
  }
  Scene reference = MakeScene(reversed);
  const Frame expected = Render(reference);
  Scene scene = MakeScene(image);
  Check check;
  check.Reference = &expected;
  check.ReferenceTolerance = 1.0;
  check.CompareStock = true; // reported; stock's figure is not held against Raystage
  check.StockTolerance = 1e9;
  return Judge(scene, Expect::Image, check);
}

Outcome Window(int width, int height, double minCoverage, bool stock = false)
{
  Scene scene = MakeScene(MakeVolume(), 0, 1, width, height);
  Check check;
  check.MinCoverage = minCoverage;
  check.CompareStock = stock;
  return Judge(scene, Expect::Image, check);
}

// The proxy box of the default volume cropped to a texture-space box.
vtkSmartPointer<vtkPolyData> ProxyBox(vtkImageData* image, double x0, double x1, double y0,
  double y1, double z0, double z1)
{
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->SetCropBox(x0, x1, y0, y1, z0, z1);
  proxy->Update();
  vtkSmartPointer<vtkPolyData> out = proxy->GetOutput();
  return out;
}

// A connected proxy: the image or a clear message, never NaN.
Outcome WithProxy(const std::function<vtkSmartPointer<vtkPolyData>(vtkImageData*)>& make,
  Expect expect, double minCoverage = 0.01)
{
  auto image = MakeVolume();
  Scene scene = MakeScene(image);
  scene.Mapper->SetProxyGeometryData(make(image));
  Check check;
  check.MinCoverage = minCoverage;
  return Judge(scene, expect, check);
}

// The whole proxy box after `change`, as WithProxy.
Outcome WithChangedBox(const std::function<void(vtkPolyData*)>& change, Expect expect,
  double minCoverage = 0.01)
{
  return WithProxy(
    [&change](vtkImageData* image) {
      auto box = ProxyBox(image, 0, 1, 0, 1, 0, 1);
      change(box);
      return box;
    },
    expect, minCoverage);
}

// The proxy's texture coordinates point array.
vtkDataArray* TextureCoordinates(vtkPolyData* box)
{
  return box->GetPointData()->GetArray(vtkRaystageProxyGeometry::TextureCoordinatesName());
}

// The scene rendered with a second volume prop added, and with it hidden.
struct SecondVolumeFrames
{
  Frame Both;
  Frame One;
};
SecondVolumeFrames RenderWithAndWithout(Scene& scene, vtkVolume* second)
{
  scene.Renderer->AddVolume(second);
  scene.Renderer->ResetCamera();
  SecondVolumeFrames frames;
  frames.Both = Render(scene);
  second->VisibilityOff();
  frames.One = Render(scene);
  second->VisibilityOn();
  return frames;
}

// Two proxy boxes (texture-space bounds x0 x1 y0 y1 z0 z1) appended as one proxy.
Outcome WithTwoBoxes(std::array<double, 6> a, std::array<double, 6> b)
{
  return WithProxy(
    [a, b](vtkImageData* image) {
      vtkNew<vtkAppendPolyData> append;
      append->AddInputData(ProxyBox(image, a[0], a[1], a[2], a[3], a[4], a[5]));
      append->AddInputData(ProxyBox(image, b[0], b[1], b[2], b[3], b[4], b[5]));
      append->Update();
      vtkSmartPointer<vtkPolyData> out = append->GetOutput();
      return out;
    },
    Expect::ImageOrError);
}
} // namespace

// Spacing and origin.
STRESS_CASE(spacing, zero)
{
  const double s[3] = { 0, 0, 0 }, o[3] = { 0, 0, 0 };
  return BadGeometry(s, o);
}
STRESS_CASE(spacing, zero_on_one_axis)
{
  const double s[3] = { 0.0625, 0.0625, 0 }, o[3] = { 0, 0, 0 };
  return BadGeometry(s, o);
}
STRESS_CASE(spacing, nan)
{
  const double s[3] = { kNaN, 0.0625, 0.0625 }, o[3] = { 0, 0, 0 };
  return BadGeometry(s, o);
}
STRESS_CASE(spacing, inf)
{
  const double s[3] = { 0.0625, kInf, 0.0625 }, o[3] = { 0, 0, 0 };
  return BadGeometry(s, o);
}
STRESS_CASE(spacing, negative)
{
  auto image = MakeVolume();
  image->SetSpacing(-0.0625, -0.0625, -0.0625);
  image->SetOrigin(1, 1, 1);
  Scene scene = MakeScene(image);
  return Judge(scene, Expect::ImageOrError, AgainstStock());
}
STRESS_CASE(spacing, tiny_1em12) { return Scaled(1e-12, 0); }
STRESS_CASE(spacing, huge_1e12) { return Scaled(1e12, 0); }
STRESS_CASE(spacing, anisotropic_1_1_10)
{
  auto image = MakeVolume();
  image->SetSpacing(0.0625, 0.0625, 0.625);
  Scene scene = MakeScene(image);
  scene.Property->SetScalarOpacityUnitDistance(1.0);
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_CASE(origin, huge_1e12) { return Scaled(0.0625, 1e12, 2.0); }
STRESS_CASE(origin, negative_huge_minus_1e9) { return Scaled(0.0625, -1e9, 2.0); }
STRESS_CASE(origin, tiny_volume_far_away) { return Scaled(1e-6, 1e6, 2.0); }
STRESS_CASE(spacing, huge_1e30) { return Scaled(1e30, 0); }
STRESS_CASE(origin, huge_1e30_spacing_1e30) { return Scaled(1e30, 1e30, 2.0); }
// Boxes a VTK camera cannot show (its near plane stays 1e-20 or further away)
// or double cannot place: one clear message naming the spacing or origin.
STRESS_CASE(spacing, tiny_1em30) { return Unshowable(1e-30, 0, "spacing"); }
STRESS_CASE(origin, tiny_1em30_spacing_1em30) { return Unshowable(1e-30, 1e-30, "spacing"); }
STRESS_CASE(origin, huge_1e30_spacing_small) { return Unshowable(0.0625, 1e30, "origin"); }
STRESS_CASE(origin, nan)
{
  const double s[3] = { 0.0625, 0.0625, 0.0625 }, o[3] = { 0, kNaN, 0 };
  return BadGeometry(s, o);
}
STRESS_CASE(origin, inf)
{
  const double s[3] = { 0.0625, 0.0625, 0.0625 }, o[3] = { -kInf, 0, 0 };
  return BadGeometry(s, o);
}

// Direction matrices.
STRESS_CASE(direction, rotated_45_about_z)
{
  const double c = std::sqrt(0.5);
  const std::array<double, 9> m = { c, -c, 0, c, c, 0, 0, 0, 1 };
  return Direction(m);
}
STRESS_CASE(direction, rotated_oblique)
{
  // Rotation by 40 degrees about (1, 2, 3) / |(1, 2, 3)|.
  const double a = 40.0 * std::acos(-1.0) / 180.0, n = std::sqrt(14.0);
  const double x = 1 / n, y = 2 / n, z = 3 / n, c = std::cos(a), s = std::sin(a), t = 1 - c;
  const std::array<double, 9> m = { t * x * x + c, t * x * y - s * z, t * x * z + s * y,
    t * x * y + s * z, t * y * y + c, t * y * z - s * x, t * x * z - s * y, t * y * z + s * x,
    t * z * z + c };
  return Direction(m);
}
STRESS_CASE(direction, flipped_x) { return Flipped(true, false, false); }
STRESS_CASE(direction, flipped_y_z) { return Flipped(false, true, true); }
STRESS_CASE(direction, flipped_all) { return Flipped(true, true, true); }
STRESS_CASE(direction, axes_permuted) { return Direction({ 0, 0, 1, 1, 0, 0, 0, 1, 0 }); }
STRESS_CASE(direction, sheared)
{
  return Direction({ 1, 0.5, 0, 0, 1, 0, 0, 0, 1 }, Expect::ImageOrError);
}
STRESS_CASE(direction, singular_rank_2) { return NotInvertible({ 1, 0, 0, 0, 1, 0, 1, 1, 0 }); }
STRESS_CASE(direction, all_zero) { return NotInvertible({ 0, 0, 0, 0, 0, 0, 0, 0, 0 }); }
STRESS_CASE(direction, nan) { return NotInvertible({ kNaN, 0, 0, 0, 1, 0, 0, 0, 1 }); }
STRESS_CASE(transform, volume_scale_zero)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Volume->SetScale(0, 1, 1);
  return Judge(scene, Expect::Error);
}
STRESS_CASE(transform, volume_rotated_and_scaled)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Volume->SetScale(2, 0.5, 1);
  scene.Volume->RotateWXYZ(30, 1, 1, 0);
  scene.Renderer->ResetCamera();
  return Judge(scene, Expect::Image, AgainstStock());
}

// Window sizes.
STRESS_CASE(window, 1x1) { return Window(1, 1, 1.0); }
// One pixel across: the framed camera shows the stock mapper nothing either; finite, no message.
STRESS_CASE(window, 1x300) { return Window(1, 300, 0.0, true); }
STRESS_CASE(window, 300x1) { return Window(300, 1, 0.0, true); }
STRESS_CASE(window, 7x5) { return Window(7, 5, 0.1, true); }
STRESS_CASE(window, 1024x1024) { return Window(1024, 1024, 0.05, true); }
STRESS_SLOW_CASE(window, 2048x2048) { return Window(2048, 2048, 0.05); }
STRESS_SLOW_CASE(window, 4096x4096) { return Window(4096, 4096, 0.05); }
STRESS_CASE(window, grow_and_shrink)
{
  Scene scene = MakeScene(MakeVolume(), 0, 1, 64, 64);
  Render(scene);
  scene.Window->SetSize(200, 120);
  Render(scene);
  scene.Window->SetSize(90, 150);
  const Frame frame = Render(scene);
  Scene fresh = MakeScene(MakeVolume(), 0, 1, 90, 150);
  return JudgeAgainstFresh(scene, frame, fresh);
}

// Overlapping volumes in one renderer.
STRESS_CASE(overlap, two_raystage_volumes)
{
  Scene scene = MakeScene(MakeVolume());
  vtkNew<vtkRaystageMapper> second;
  second->SetInputData(MakeBlob(24, 24, 24));
  auto volume = raystage_toolkit::MakeVolume(second, scene.Property);
  volume->SetScale(2.0 / 23.0);
  volume->SetPosition(-0.5, -0.5, -0.5);
  const SecondVolumeFrames f = RenderWithAndWithout(scene, volume);
  if (!(f.Both.Coverage > f.One.Coverage) && Errors().empty())
  {
    return Fail("WRONG", Format("the second volume adds nothing (%.3f vs %.3f)", f.Both.Coverage,
                           f.One.Coverage));
  }
  return JudgeFrame(scene, f.Both, Expect::Image, Check());
}
STRESS_CASE(overlap, one_mapper_two_props)
{
  Scene scene = MakeScene(MakeVolume());
  auto copy = raystage_toolkit::MakeVolume(scene.Mapper, scene.Property);
  copy->SetPosition(1.0, 0.5, 0.0);
  const SecondVolumeFrames f = RenderWithAndWithout(scene, copy);
  if (!(f.Both.Coverage > f.One.Coverage * 1.1))
  {
    return Fail("WRONG", Format("the second prop adds nothing (%.3f vs %.3f)", f.Both.Coverage,
                           f.One.Coverage));
  }
  return JudgeFrame(scene, f.Both, Expect::Image, Check());
}
STRESS_CASE(overlap, raystage_inside_stock)
{
  Scene scene = MakeScene(MakeVolume());
  auto image = MakeBlob(20, 20, 20);
  auto stock = raystage_toolkit::MakeStockMapper(image, 0.5);
  auto volume = raystage_toolkit::MakeVolume(stock, raystage_toolkit::MakeProperty(0, 1, 1.0));
  volume->SetScale(0.1);
  volume->SetPosition(-1, -1, -1);
  scene.Renderer->AddVolume(volume);
  return Judge(scene, Expect::Image);
}

// Proxy geometries.
STRESS_CASE(proxy, empty_polydata)
{
  return WithProxy([](vtkImageData*) { return vtkSmartPointer<vtkPolyData>::New(); },
    Expect::ImageOrError);
}
STRESS_CASE(proxy, empty_with_texture_coordinates)
{
  return WithProxy(
    [](vtkImageData*) {
      auto proxy = vtkSmartPointer<vtkPolyData>::New();
      proxy->SetPoints(vtkSmartPointer<vtkPoints>::New());
      proxy->SetPolys(vtkSmartPointer<vtkCellArray>::New());
      vtkNew<vtkFloatArray> tcoords;
      tcoords->SetNumberOfComponents(3);
      tcoords->SetName(vtkRaystageProxyGeometry::TextureCoordinatesName());
      proxy->GetPointData()->AddArray(tcoords);
      return proxy;
    },
    Expect::Message);
}
STRESS_CASE(proxy, cropped_away)
{
  return WithProxy(
    [](vtkImageData* image) { return ProxyBox(image, 0.5, 0.5, 0, 1, 0, 1); }, Expect::Message);
}
STRESS_CASE(proxy, inverted_crop_box)
{
  return WithProxy([](vtkImageData* image) { return ProxyBox(image, 0.6, 0.4, 0, 1, 0, 1); },
    Expect::ImageOrError);
}
STRESS_CASE(proxy, open_box)
{
  return WithChangedBox(
    [](vtkPolyData* box) {
      vtkNew<vtkCellArray> polys;
      vtkIdType count;
      const vtkIdType* ids;
      int cell = 0;
      for (box->GetPolys()->InitTraversal(); box->GetPolys()->GetNextCell(count, ids); ++cell)
      {
        if (cell != 0)
        {
          polys->InsertNextCell(count, ids);
        }
      }
      box->SetPolys(polys);
    },
    Expect::ImageOrError);
}
STRESS_CASE(proxy, non_convex_l_shape)
{
  return WithTwoBoxes({ 0, 1, 0, 0.5, 0, 1 }, { 0, 0.5, 0.5, 1, 0, 1 });
}
STRESS_CASE(proxy, two_disjoint_boxes)
{
  return WithTwoBoxes({ 0, 0.3, 0, 1, 0, 1 }, { 0.7, 1, 0, 1, 0, 1 });
}
STRESS_CASE(proxy, no_texture_coordinates)
{
  return WithChangedBox(
    [](vtkPolyData* box) {
      box->GetPointData()->RemoveArray(vtkRaystageProxyGeometry::TextureCoordinatesName());
    },
    Expect::Message);
}
STRESS_CASE(proxy, nan_texture_coordinates)
{
  return WithChangedBox(
    [](vtkPolyData* box) { TextureCoordinates(box)->SetComponent(0, 0, kNaN); },
    Expect::ImageOrError);
}
STRESS_CASE(proxy, nan_point)
{
  return WithChangedBox(
    [](vtkPolyData* box) { box->GetPoints()->SetPoint(0, kNaN, 0.0, 0.0); }, Expect::Message);
}
STRESS_CASE(proxy, texture_coordinates_outside_box)
{
  return WithChangedBox(
    [](vtkPolyData* box) {
      vtkDataArray* t = TextureCoordinates(box);
      for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          t->SetComponent(i, c, 8.0 * t->GetComponent(i, c) - 4.0);
        }
      }
    },
    Expect::ImageOrError, 0.001);
}
STRESS_CASE(proxy, lines_only)
{
  return WithChangedBox(
    [](vtkPolyData* box) {
      vtkNew<vtkCellArray> lines;
      lines->InsertNextCell({ 0, 1 });
      box->SetLines(lines);
      box->SetPolys(vtkSmartPointer<vtkCellArray>::New());
    },
    Expect::Message);
}
STRESS_CASE(proxy, reversed_winding)
{
  return WithChangedBox(
    [](vtkPolyData* box) {
      for (vtkIdType cell = 0; cell < box->GetPolys()->GetNumberOfCells(); ++cell)
      {
        box->GetPolys()->ReverseCellAtId(cell);
      }
    },
    Expect::Image);
}
