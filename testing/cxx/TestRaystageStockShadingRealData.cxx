// The volume property's Shade on a real volume (issue 21): neghip.vti of
// ../shared/data (skipped where absent) with ParaView's default transfer
// function, Shade on, drawn by Raystage (ShadingMode None: the Stock module)
// and by VTK's stock GPU ray caster, under the renderer's headlight and under
// a vtkLightKit (ParaView's view). RMSE <= 2/255 each; prints the figures.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>

namespace
{
// Raystage then the stock mapper under the renderer's current lights: the RMSE.
double CompareLit(const raystage_test::ComparedVolumes& volumes, vtkRenderer* ren,
  vtkRenderWindow* window, const std::string& name)
{
  ren->RemoveAllViewProps();
  ren->AddVolume(volumes.RaystageVolume);
  auto raystageImage = raystage_test::Capture(window);
  ren->RemoveAllViewProps();
  ren->AddVolume(volumes.StockVolume);
  auto stockImage = raystage_test::Capture(window);
  raystage_test::WritePNG(raystageImage, "StockShadingRealData-raystage-" + name + ".png");
  raystage_test::WritePNG(stockImage, "StockShadingRealData-stock-" + name + ".png");
  return raystage_test::RMSE255(raystageImage, stockImage);
}
} // namespace

int TestRaystageStockShadingRealData(int, char*[])
{
  const std::string dir = raystage_test::SharedDataDirectory();
  auto image = dir.empty() ? nullptr : raystage_test::ReadVolume(dir + "/neghip.vti");
  if (!image)
  {
    std::printf("SKIP: ../shared/data/neghip.vti is absent\n");
    return 125;
  }
  auto property = raystage_test::MakeParaViewLikeProperty(image);
  property->ShadeOn();
  property->SetAmbient(0.0); // ParaView's default material
  property->SetDiffuse(1.0);
  property->SetSpecular(0.0);
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(400, 400, &ren);
  ren->AddVolume(volumes.RaystageVolume);
  raystage_test::FrameCamera(ren, 40, 25);
  int failures = 0;
  for (const char* lights : { "headlight", "lightkit" })
  {
    ren->RemoveAllLights();
    if (std::string(lights) == "headlight")
    {
      vtkNew<vtkLight> headlight;
      headlight->SetLightTypeToHeadlight();
      ren->AddLight(headlight);
    }
    else
    {
      vtkNew<vtkLightKit> kit;
      kit->AddLightsToRenderer(ren);
    }
    const double rmse = CompareLit(volumes, ren, window, lights);
    std::printf("neghip.vti, %s: RMSE Raystage vs stock = %.3f/255\n", lights, rmse);
    failures += rmse <= 2.0 ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
