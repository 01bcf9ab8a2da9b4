// Bricking (issue 11) through the mapper: forced bricks of 32 cells on a sparse 128^3
// volume against the one texture, every compositing mode, central and Sobel gradients and
// pre-integration, the 2D transfer function, empty-space skipping on (RMSE <= 0.5/255
// each, and equal sample counts from the statistics pass); residency (a
// transfer-function edit that makes more blocks visible uploads their bricks, and the image
// still matches the one texture); and an axis past GL_MAX_3D_TEXTURE_SIZE (2100 x 64 x 64)
// against the same function sampled at 1050 x 64 x 64, which fits one texture (within 1/255),
// and 1050 x 64 x 64 bricked against its one texture (exact); the blobs as unsigned char
// bricked (R8 atlas) against their one R8 texture. Prints the
// RMSE per mode, the resident texture bytes, and ms/frame bricked and not.
#include "AnalyticVolumes.h"
#include "RaystageTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using M = vtkRaystageMapper;

// The functions over [0, top]: top 1 for the float blobs, 255 for their uint8 copy.
void UseTransferFunction(vtkVolumeProperty* property, double opaqueFrom, double top = 1.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.5 * top, 0.3, 0.9, 0.4);
  color->AddRGBPoint(top, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(opaqueFrom * top, 0.0);
  opacity->AddPoint(std::min(opaqueFrom + 0.3, 0.95) * top, 0.3);
  opacity->AddPoint(top, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.05);
}

struct Mode
{
  const char* Name;
  int Classification;
  int Compositing;
  int Shading;
  int Gradient;
};

const Mode Modes[] = {
  { "DVR", M::TRANSFER_FUNCTION_1D, M::DVR, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "DVR Phong central", M::TRANSFER_FUNCTION_1D, M::DVR, M::PHONG, M::CENTRAL_DIFFERENCE },
  { "DVR Phong Sobel", M::TRANSFER_FUNCTION_1D, M::DVR, M::PHONG, M::SOBEL },
  { "DVR pre-integrated", M::PRE_INTEGRATED, M::DVR, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "MIP", M::TRANSFER_FUNCTION_1D, M::MIP, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "MinIP", M::TRANSFER_FUNCTION_1D, M::MINIP, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "Average", M::TRANSFER_FUNCTION_1D, M::AVERAGE, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "Additive", M::TRANSFER_FUNCTION_1D, M::ADDITIVE, M::SHADING_NONE, M::CENTRAL_DIFFERENCE },
  { "ISO", M::TRANSFER_FUNCTION_1D, M::ISO, M::PHONG, M::CENTRAL_DIFFERENCE },
  { "MIDA", M::TRANSFER_FUNCTION_1D, M::MIDA, M::PHONG, M::CENTRAL_DIFFERENCE },
  { "First-hit point", M::TRANSFER_FUNCTION_1D, M::FIRST_HIT_POINT, M::SHADING_NONE,
    M::CENTRAL_DIFFERENCE },
  { "First-hit normal", M::TRANSFER_FUNCTION_1D, M::FIRST_HIT_NORMAL, M::SHADING_NONE,
    M::SOBEL },
};

void SetMode(vtkRaystageMapper* mapper, const Mode& m)
{
  mapper->SetClassificationMode(m.Classification);
  mapper->SetCompositingMode(m.Compositing);
  mapper->SetShadingMode(m.Shading);
  mapper->SetGradientMode(m.Gradient);
}

// Every mode, one texture and then bricks of 32 cells.
int CompareModes(vtkRenderWindow* window, vtkRaystageMapper* mapper)
{
  double background[3];
  window->GetRenderers()->GetFirstRenderer()->GetBackground(background);
  std::vector<vtkSmartPointer<vtkImageData>> single;
  mapper->SetMaximumBrickSize(0);
  for (const Mode& m : Modes)
  {
    SetMode(mapper, m);
    single.push_back(raystage_test::Capture(window));
  }
  mapper->SetMaximumBrickSize(32);
  int failures = 0;
  std::printf("%-20s %8s %9s %8s %14s\n", "mode", "RMSE/255", "content", "bricks", "resident MiB");
  for (size_t i = 0; i < single.size(); ++i)
  {
    SetMode(mapper, Modes[i]);
    auto bricked = raystage_test::Capture(window);
    const vtkRaystageFrameStatistics& stats = mapper->GetLastFrameStatistics();
    const double rmse = raystage_test::RMSE255(bricked, single[i]);
    const double content = raystage_test::MeanDifferenceFrom(bricked, background);
    std::printf("%-20s %8.4f %9.2f %3d/%-4d %14.2f\n", Modes[i].Name, rmse, content,
      stats.ResidentBricks, stats.Bricks, stats.ResidentTextureBytes / (1024.0 * 1024.0));
    if (!(rmse <= 0.5) || content < 0.1 || stats.Bricks != 64)
    {
      std::printf("FAILED: %s\n", Modes[i].Name);
      ++failures;
    }
  }
  return failures;
}

// A 64 x 64 2D function (value x gradient magnitude, the mapper's default axes):
// colour by value, opaque above a value of 0.2 and below 80% of the gradient axis.
vtkSmartPointer<vtkImageData> MakeFunction2D()
{
  return raystage_test::MakeTransferFunction2D(64, 64, [](int i, int j, float rgba[4]) {
    const double value = i / 63.0;
    const double a = value > 0.2 && j < 51 ? 0.2 + 0.6 * value : 0.0;
    const double tuple[4] = { value, 1.0 - 0.5 * value, 0.3, a };
    std::copy(tuple, tuple + 4, rgba);
  });
}

// One frame with the one texture and one with bricks of 32 cells: RMSE, and the
// sample counts (the lattice and the skipped blocks are the bricks' too).
int CompareOneSetting(vtkRenderWindow* window, vtkRaystageMapper* mapper, const char* name)
{
  mapper->SetMaximumBrickSize(0);
  auto single = raystage_test::Capture(window);
  const vtkRaystageFrameStatistics one = mapper->GetLastFrameStatistics();
  mapper->SetMaximumBrickSize(32);
  auto bricked = raystage_test::Capture(window);
  const vtkRaystageFrameStatistics cut = mapper->GetLastFrameStatistics();
  const double rmse = raystage_test::RMSE255(bricked, single);
  double background[3];
  window->GetRenderers()->GetFirstRenderer()->GetBackground(background);
  const double content = raystage_test::MeanDifferenceFrom(bricked, background);
  std::printf("%-20s %8.4f/255, content %.2f, bricks %d/%d; samples %lld and %lld, in visible blocks %lld and "
              "%lld (one texture, bricked)\n",
    name, rmse, content, cut.ResidentBricks, cut.Bricks, static_cast<long long>(one.SamplesTaken),
    static_cast<long long>(cut.SamplesTaken), static_cast<long long>(one.SamplesInNonEmptyBlocks),
    static_cast<long long>(cut.SamplesInNonEmptyBlocks));
  if (!(rmse <= 0.5) || content < 0.1 || cut.Bricks != 64 || one.SamplesTaken == 0 ||
    one.SamplesTaken != cut.SamplesTaken ||
    one.SamplesInNonEmptyBlocks != cut.SamplesInNonEmptyBlocks)
  {
    std::printf("FAILED: %s bricked differs from the one texture\n", name);
    return 1;
  }
  return 0;
}

// The 2D transfer function (its gradient-magnitude block grid decides residency
// and skipping) and the statistics pass, across brick seams.
int Compare2DAndStatistics(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkVolume* volume)
{
  mapper->CollectStatisticsOn();
  SetMode(mapper, Modes[0]);
  int failures = CompareOneSetting(window, mapper, "DVR statistics");
  vtkVolumeProperty* property = volume->GetProperty();
  property->SetTransferFunction2D(MakeFunction2D());
  property->SetTransferFunctionModeTo2D();
  mapper->SetClassificationMode(M::TRANSFER_FUNCTION_2D);
  failures += CompareOneSetting(window, mapper, "DVR 2D TF");
  mapper->SetShadingMode(M::PHONG);
  failures += CompareOneSetting(window, mapper, "DVR 2D TF Phong");
  property->SetTransferFunctionModeTo1D();
  SetMode(mapper, Modes[0]);
  mapper->CollectStatisticsOff();
  return failures;
}

// Memory for what is visible under the texture budget: a 256^3 float volume (64 MiB,
// vtkRaystageVolumeTexture::SparseBrickingBytes) whose visible blocks fill at most half
// of its 64-cell bricks is cut into bricks and holds only those; skipping off (no
// culling) keeps one texture, and both draw the same picture.
int CheckSparseBricking()
{
  vtkNew<vtkRaystageMapper> mapper;
  mapper->EmptySpaceSkippingOff();
  auto image = raystage_test::MakeAnalyticVolume(256, raystage::ThreeBlobs);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 160, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  UseTransferFunction(volume->GetProperty(), 0.5);
  const auto frames = raystage_test::CaptureSkippingOffAndOn(window, mapper);
  const vtkRaystageFrameStatistics& one = frames.StatisticsOff;
  const vtkRaystageFrameStatistics& cut = frames.StatisticsOn;
  const double rmse = raystage_test::RMSE255(frames.On, frames.Off);
  std::printf("sparse 256^3 float: skipping off %d brick(s), %.2f MiB; on %d/%d bricks resident, "
              "%.2f MiB; RMSE %.4f/255\n",
    one.Bricks, one.ResidentTextureBytes / 1048576.0, cut.ResidentBricks, cut.Bricks,
    cut.ResidentTextureBytes / 1048576.0, rmse);
  if (one.Bricks != 1 || cut.Bricks != 64 || 2 * cut.ResidentBricks > cut.Bricks ||
    !(cut.ResidentTextureBytes < 0.6 * one.ResidentTextureBytes) || !(rmse <= 0.5))
  {
    std::printf("FAILED: a sparse volume over 64 MiB holds only its visible bricks\n");
    return 1;
  }
  return 0;
}

// A transfer function that shows only the blobs' cores, then one that shows more of them.
int CheckResidency(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkVolume* volume)
{
  SetMode(mapper, Modes[1]);
  UseTransferFunction(volume->GetProperty(), 0.75);
  mapper->SetMaximumBrickSize(32);
  window->Render();
  const vtkRaystageFrameStatistics cores = mapper->GetLastFrameStatistics();
  UseTransferFunction(volume->GetProperty(), 0.02);
  auto bricked = raystage_test::Capture(window);
  const vtkRaystageFrameStatistics wide = mapper->GetLastFrameStatistics();
  mapper->SetMaximumBrickSize(0);
  auto single = raystage_test::Capture(window);
  const double total = 64 * 33.0 * 33 * 33 * 4 + 64 * 16;
  const double rmse = raystage_test::RMSE255(bricked, single);
  std::printf("residency: cores %d/%d bricks, %.2f of %.2f MiB; after the edit %d/%d bricks, "
              "%.2f MiB; one texture %.2f MiB; RMSE after the edit %.4f/255\n",
    cores.ResidentBricks, cores.Bricks, cores.ResidentTextureBytes / 1048576.0, total / 1048576.0,
    wide.ResidentBricks, wide.Bricks, wide.ResidentTextureBytes / 1048576.0,
    mapper->GetLastFrameStatistics().ResidentTextureBytes / 1048576.0, rmse);
  const bool ok = cores.ResidentBricks < wide.ResidentBricks && cores.ResidentBricks > 0 &&
    cores.ResidentTextureBytes < 0.5 * total && rmse <= 0.5;
  std::printf("%s: residency follows the transfer function\n", ok ? "ok" : "FAILED");
  UseTransferFunction(volume->GetProperty(), 0.2);
  return ok ? 0 : 1;
}

int CompareSpeed(vtkRenderWindow* window, vtkRaystageMapper* mapper)
{
  SetMode(mapper, Modes[0]);
  mapper->SetMaximumBrickSize(0);
  const double single = raystage_test::MillisecondsPerFrame(window, 5);
  mapper->SetMaximumBrickSize(32);
  const double bricked = raystage_test::MillisecondsPerFrame(window, 5);
  std::printf("128^3 DVR: %.1f ms/frame one texture, %.1f ms/frame bricks of 32 (%.2fx)\n", single,
    bricked, bricked / single);
  return 0;
}

// f on [-1,1]^3 sampled at nx x 64 x 64 points.
vtkSmartPointer<vtkImageData> SampleLong(int nx)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, 64, 64);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(2.0 / (nx - 1), 2.0 / 63, 2.0 / 63);
  vtkNew<vtkFloatArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * 64 * 64);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    const int x = static_cast<int>(i % nx), y = static_cast<int>((i / nx) % 64),
              z = static_cast<int>(i / (static_cast<vtkIdType>(nx) * 64));
    const double p[3] = { -1 + 2.0 * x / (nx - 1), -1 + 2.0 * y / 63, -1 + 2.0 * z / 63 };
    values->SetValue(i, static_cast<float>(raystage::ThreeBlobs(p)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

int CheckOverLimit()
{
  vtkNew<vtkRaystageMapper> lengthy, halved;
  auto image = SampleLong(2100);
  auto window = raystage_test::RenderVolumeScene(lengthy, image, 160, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  UseTransferFunction(volume->GetProperty(), 0.2);
  const int limit = vtkTextureObject::GetMaximumTextureSize3D(
    vtkOpenGLRenderWindow::SafeDownCast(window));
  auto bricked = raystage_test::Capture(window);
  const vtkRaystageFrameStatistics stats = lengthy->GetLastFrameStatistics();
  halved->SetInputData(SampleLong(1050));
  volume->SetMapper(halved);
  auto reference = raystage_test::Capture(window);
  halved->SetMaximumBrickSize(64);
  auto halvedBricked = raystage_test::Capture(window);
  const double exact = raystage_test::RMSE255(halvedBricked, reference);
  std::printf("1050 x 64 x 64: bricks of 64 (17 of 65 x 64 x 64 texels) vs one texture RMSE "
              "%.4f/255 (allowed 0.5)\n",
    exact);
  double background[3];
  window->GetRenderers()->GetFirstRenderer()->GetBackground(background);
  const double rmse = raystage_test::RMSE255(bricked, reference);
  const double content = raystage_test::MeanDifferenceFrom(bricked, background);
  std::printf("over the limit: GL_MAX_3D_TEXTURE_SIZE %d; 2100 x 64 x 64 in %d bricks (%.2f MiB "
              "resident, the float volume %.2f MiB); vs 1050 x 64 x 64 in one texture: RMSE "
              "%.3f/255 (allowed 1: the same function at half the points along x), content %.2f\n",
    limit, stats.Bricks, stats.ResidentTextureBytes / 1048576.0, 2100.0 * 64 * 64 * 4 / 1048576.0,
    rmse, content);
  const bool ok = limit < 2100 ? stats.Bricks > 1 : true;
  return ok && exact <= 0.5 && rmse <= 1.0 && content > 0.5 ? 0 : 1;
}
} // namespace

// The blobs as unsigned char: bricks hold R8 texels as the one texture does.
int CompareNative(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkImageData* image,
  vtkVolume* volume)
{
  auto bytes = vtkSmartPointer<vtkImageData>::New();
  bytes->CopyStructure(image);
  bytes->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* from = image->GetPointData()->GetScalars();
  vtkDataArray* to = bytes->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    to->SetComponent(i, 0, std::round(255.0 * from->GetComponent(i, 0)));
  }
  mapper->SetInputData(bytes);
  UseTransferFunction(volume->GetProperty(), 0.2, 255.0);
  int failures = 0;
  for (const Mode& m : { Modes[1], Modes[4] })
  {
    SetMode(mapper, m);
    mapper->SetMaximumBrickSize(0);
    auto single = raystage_test::Capture(window);
    const vtkIdType singleBytes = mapper->GetLastFrameStatistics().ResidentTextureBytes;
    mapper->SetMaximumBrickSize(32);
    const double rmse = raystage_test::RMSE255(raystage_test::Capture(window), single);
    const vtkRaystageFrameStatistics& stats = mapper->GetLastFrameStatistics();
    std::printf("uint8 %-14s bricked vs one texture %.4f/255; one texture %lld bytes, bricks "
                "%d/%d resident %.2f MiB\n",
      m.Name, rmse, static_cast<long long>(singleBytes), stats.ResidentBricks, stats.Bricks,
      stats.ResidentTextureBytes / 1048576.0);
    if (!(rmse <= 0.5) || singleBytes != 128 * 128 * 128)
    {
      std::printf("FAILED: uint8 %s\n", m.Name);
      ++failures;
    }
  }
  mapper->SetMaximumBrickSize(0);
  mapper->SetInputData(image);
  UseTransferFunction(volume->GetProperty(), 0.2);
  return failures;
}

int TestRaystageBricking(int, char*[])
{
  vtkNew<vtkRaystageMapper> mapper;
  auto image = raystage_test::MakeAnalyticVolume(128, raystage::ThreeBlobs);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 160, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  UseTransferFunction(volume->GetProperty(), 0.2);
  volume->GetProperty()->SetAmbient(0.2);
  volume->GetProperty()->SetDiffuse(0.8);
  volume->GetProperty()->SetSpecular(0.3);
  volume->GetProperty()->GetIsoSurfaceValues()->SetValue(0, 0.5);
  int failures = CompareModes(window, mapper);
  failures += Compare2DAndStatistics(window, mapper, volume);
  failures += CompareNative(window, mapper, image, volume);
  failures += CheckResidency(window, mapper, volume);
  failures += CompareSpeed(window, mapper);
  failures += CheckOverLimit();
  failures += CheckSparseBricking();
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
