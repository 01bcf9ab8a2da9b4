// The volume property's Shade on Raystage (issue 21): with ShadingMode None,
// Raystage lights the volume with VTK's stock model (the Stock shading module)
// and must match VTK's stock vtkOpenGLGPUVolumeRayCastMapper in one window,
// same camera, transfer function and lights: (a) the renderer's headlight (the
// stock mapper's "default lighting"), (b) a vtkLightKit (ParaView's view), (c)
// a positional spot light and a positional point light with attenuation, on a
// blob field of isotropic spacing and one of anisotropic spacing and
// dimensions, with Specular > 0 in (a) and (c); and (b) once more with the
// renderer's two-sided lighting off. RMSE <= 2/255 each; prints the figures.
#include "RaystageTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
// Three Gaussian blobs over a box of about [-1,1]^3 (physical coordinates / half
// the box's largest extent), on dims with spacing: smooth, so both mappers'
// samples agree, with surfaces facing every way.
vtkSmartPointer<vtkImageData> MakeBlobs(const int dims[3], const double spacing[3])
{
  double half[3];
  for (int a = 0; a < 3; ++a)
  {
    half[a] = 0.5 * (dims[a] - 1) * spacing[a];
  }
  const double scale = std::max(half[0], std::max(half[1], half[2]));
  auto f = [=](int i, int j, int k)
  {
    const double p[3] = { (i * spacing[0] - half[0]) / scale, (j * spacing[1] - half[1]) / scale,
      (k * spacing[2] - half[2]) / scale };
    const double centres[4][4] = { { -0.3, -0.1, 0.0, 0.35 }, { 0.4, 0.3, 0.15, 0.12 },
      { 0.1, -0.5, -0.25, 0.08 }, { -0.25, 0.5, -0.2, 0.05 } };
    double value = 0.0;
    for (const auto& c : centres)
    {
      const double d2 =
        (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]);
      value += std::exp(-d2 / c[3]);
    }
    return value;
  };
  auto image = raystage_test::MakeGrid(dims, 1.0, 0.0, "blobs", f);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(-half[0], -half[1], -half[2]);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> MakeShadedProperty(double unitDistance)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.2, 0.9, 0.55, 0.3);
  color->AddRGBPoint(0.6, 0.85, 0.85, 0.8);
  color->AddRGBPoint(1.0, 0.3, 0.6, 0.95);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(0.45, 0.7);
  opacity->AddPoint(1.2, 0.9);
  auto property = raystage_test::MakeProperty(color, opacity, unitDistance);
  property->ShadeOn();
  return property;
}

// The light sets, for a volume of about [-size, size]^3.
void Headlight(vtkRenderer* ren, double)
{
  vtkNew<vtkLight> light; // what vtkRenderer::CreateLight makes: the stock "default lighting"
  light->SetLightTypeToHeadlight();
  ren->AddLight(light);
}

void LightKit(vtkRenderer* ren, double)
{
  vtkNew<vtkLightKit> kit; // ParaView's view: key, fill, head and two back lights
  kit->AddLightsToRenderer(ren);
}

void SpotAndPointLights(vtkRenderer* ren, double size)
{
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(2.0 * size, 1.5 * size, 3.0 * size);
  spot->SetFocalPoint(0.0, -0.1 * size, 0.0);
  spot->SetConeAngle(22.0);
  spot->SetExponent(3.0);
  spot->SetAttenuationValues(0.6, 0.1 / size, 0.02 / (size * size));
  spot->SetColor(1.0, 0.95, 0.85);
  ren->AddLight(spot);
  vtkNew<vtkLight> point; // cone angle over 90: a positional light shining every way
  point->SetLightTypeToSceneLight();
  point->SetPositional(true);
  point->SetPosition(-3.0 * size, -1.0 * size, 2.0 * size);
  point->SetConeAngle(180.0);
  point->SetAttenuationValues(1.0, 0.0, 0.05 / (size * size));
  point->SetIntensity(0.8);
  point->SetAmbientColor(0.25, 0.2, 0.2);
  ren->AddLight(point);
}

struct LightCase
{
  const char* Name;
  void (*AddLights)(vtkRenderer*, double size);
  double Ambient, Diffuse, Specular, SpecularPower;
  bool TwoSided; ///< the renderer's two-sided lighting
};

struct BlobVolume
{
  const char* Name;
  int Dims[3];
  double Spacing[3];
};

// One volume under one light set: Raystage then the stock mapper in the same window.
bool Compare(const BlobVolume& blob, const LightCase& lights)
{
  auto image = MakeBlobs(blob.Dims, blob.Spacing);
  auto property = MakeShadedProperty(raystage_test::MinimumSpacing(image));
  property->SetAmbient(lights.Ambient);
  property->SetDiffuse(lights.Diffuse);
  property->SetSpecular(lights.Specular);
  property->SetSpecularPower(lights.SpecularPower);
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, 4.0);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(400, 400, &ren);
  ren->AddVolume(volumes.RaystageVolume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  ren->RemoveAllLights();
  ren->SetTwoSidedLighting(lights.TwoSided);
  double bounds[6];
  image->GetBounds(bounds);
  lights.AddLights(ren, 0.5 * (bounds[1] - bounds[0]));
  auto raystageImage = raystage_test::Capture(window);
  ren->RemoveAllViewProps();
  ren->AddVolume(volumes.StockVolume);
  auto stockImage = raystage_test::Capture(window);
  const double rmse = raystage_test::RMSE255(raystageImage, stockImage);
  const double background[3] = { 0.1, 0.1, 0.15 };
  const double content = raystage_test::MeanDifferenceFrom(stockImage, background);
  const std::string name = std::string(blob.Name) + "-" + lights.Name;
  std::printf("%s: RMSE Raystage vs stock = %.3f/255 (stock image %.1f/255 from background)\n",
    name.c_str(), rmse, content);
  raystage_test::WritePNG(raystageImage, "StockShading-raystage-" + name + ".png");
  raystage_test::WritePNG(stockImage, "StockShading-stock-" + name + ".png");
  const bool passed = rmse <= 2.0 && content > 3.0;
  if (!passed)
  {
    std::printf("FAILED: %s differs from the stock mapper's lit image (or is empty)\n", name.c_str());
  }
  return passed;
}
} // namespace

int TestRaystageStockShading(int, char*[])
{
  const BlobVolume blobs[] = {
    { "isotropic", { 64, 64, 64 }, { 1.0, 1.0, 1.0 } },
    // Box sides 48 x 64 x 80: the stock normal (texture -> eye applied to the
    // gradient) leans away from the true one by these ratios.
    { "anisotropic", { 81, 57, 41 }, { 0.6, 8.0 / 7.0, 2.0 } },
  };
  const LightCase cases[] = {
    { "headlight", Headlight, 0.1, 0.7, 0.2, 10.0, true },       // VTK's default material
    { "lightkit", LightKit, 0.0, 1.0, 0.0, 100.0, true },        // ParaView's default material
    { "spot", SpotAndPointLights, 0.2, 0.9, 0.5, 30.0, true },   // positional lights, highlights
    { "lightkit-one-sided", LightKit, 0.1, 0.8, 0.3, 20.0, false }, // n.l < 0 unlit
  };
  int failures = 0;
  for (const BlobVolume& blob : blobs)
  {
    for (const LightCase& lights : cases)
    {
      failures += Compare(blob, lights) ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
