// Every choice of every ray-traversal slot, rendered on Marschner-Lobb and
// compared with its baseline (testing/baselines/TestRaystageModules_<case>.png);
// each program must hold the chosen modules and none of their siblings, and no
// gradient code unless a module needs it.
#include "RaystageTestUtilities.h"

#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaystageGradient.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct ModuleCase
{
  const char* Name;
  int Gradient;
  int Classification;
  int Shading;
  int Compositing;
  // The files the program must hold, one per slot (gradient, classification, shading, compositing).
  const char* Files[4];
  // Volume and transfer function: the ball with two shells, or (for the
  // projections of low and mean values) the whole Marschner-Lobb box with a ramp.
  bool BoxWithRamp = false;
};

using M = vtkRaystageMapper;
const ModuleCase Cases[] = {
  { "gradient_none", M::GRADIENT_NONE, M::TRANSFER_FUNCTION_1D, M::SHADING_NONE, M::DVR,
    { "none", "transfer_function_1d", "none", "dvr" } },
  { "gradient_forward", M::FORWARD_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::DVR,
    { "forward_difference", "transfer_function_1d", "phong", "dvr" } },
  { "gradient_backward", M::BACKWARD_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::DVR,
    { "backward_difference", "transfer_function_1d", "phong", "dvr" } },
  { "gradient_central", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::DVR,
    { "central_difference", "transfer_function_1d", "phong", "dvr" } },
  { "gradient_sobel", M::SOBEL, M::TRANSFER_FUNCTION_1D, M::PHONG, M::DVR,
    { "sobel", "transfer_function_1d", "phong", "dvr" } },
  { "gradient_precomputed", M::PRECOMPUTED, M::TRANSFER_FUNCTION_1D, M::PHONG, M::DVR,
    { "precomputed", "transfer_function_1d", "phong", "dvr" } },
  { "classification_intensity", M::CENTRAL_DIFFERENCE, M::INTENSITY, M::SHADING_NONE, M::DVR,
    { "none", "intensity", "none", "dvr" } },
  { "classification_tf2d", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_2D, M::SHADING_NONE, M::DVR,
    { "central_difference", "transfer_function_2d", "none", "dvr" } },
  { "classification_preintegrated", M::CENTRAL_DIFFERENCE, M::PRE_INTEGRATED, M::SHADING_NONE,
    M::DVR, { "none", "pre_integrated", "none", "dvr" } },
  { "shading_lambert", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::LAMBERT, M::DVR,
    { "central_difference", "transfer_function_1d", "lambert", "dvr" } },
  { "shading_blinn_phong", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::BLINN_PHONG, M::DVR,
    { "central_difference", "transfer_function_1d", "blinn_phong", "dvr" } },
  // Compositing modes that do not shade compile neither shading nor gradient,
  // whatever ShadingMode says.
  { "compositing_mip", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::MIP,
    { "none", "transfer_function_1d", "none", "mip" } },
  { "compositing_minip", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::MINIP,
    { "none", "transfer_function_1d", "none", "minip" }, true },
  { "compositing_average", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::AVERAGE,
    { "none", "transfer_function_1d", "none", "average" }, true },
  { "compositing_additive", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::ADDITIVE,
    { "none", "transfer_function_1d", "none", "additive" } },
  { "compositing_iso", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG, M::ISO,
    { "central_difference", "transfer_function_1d", "phong", "iso" } },
  { "compositing_first_hit_point", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::PHONG,
    M::FIRST_HIT_POINT, { "none", "transfer_function_1d", "none", "first_hit_point" } },
  { "compositing_first_hit_normal", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::SHADING_NONE,
    M::FIRST_HIT_NORMAL, { "central_difference", "transfer_function_1d", "none", "first_hit_normal" } },
  { "compositing_mida", M::CENTRAL_DIFFERENCE, M::TRANSFER_FUNCTION_1D, M::SHADING_NONE, M::MIDA,
    { "none", "transfer_function_1d", "none", "mida" } },
};

const char* const Folders[4] = { "gradient", "classification", "shading", "compositing" };
const char* const Slots[4] = { "Gradient", "Classification", "Shading", "Compositing" };
const std::vector<std::vector<std::string>> Choices = {
  { "none", "forward_difference", "backward_difference", "central_difference", "sobel",
    "precomputed" },
  { "intensity", "transfer_function_1d", "transfer_function_2d", "pre_integrated" },
  { "none", "lambert", "phong", "blinn_phong" },
  { "dvr", "mip", "minip", "average", "additive", "iso", "first_hit_point", "first_hit_normal",
    "mida" },
};

// A ParaView-style 2D transfer function over value [0,1] x normalised gradient
// magnitude [0,1]: smooth regions of high value red, steep ones of middle value yellow.
vtkSmartPointer<vtkImageData> MakeTransferFunction2D()
{
  const int n = 64;
  auto image = raystage_test::MakeTransferFunction2D(n, n, [n](int i, int j, float c[4]) {
    const double v = (i + 0.5) / n, g = (j + 0.5) / n;
    if (v > 0.6 && g < 0.3)
    {
      c[0] = 0.9f, c[1] = 0.15f, c[2] = 0.1f, c[3] = 0.5f;
    }
    else if (v > 0.35 && g >= 0.3)
    {
      c[0] = 0.95f, c[1] = 0.85f, c[2] = 0.2f, c[3] = 0.15f;
    }
  });
  image->SetSpacing(1.0 / n, 1.0 / n, 1.0);
  return image;
}

// Marschner-Lobb 64^3 faded out towards a ball of radius 0.9: round silhouettes
// that show the lighting, with the ripples inside.
vtkSmartPointer<vtkImageData> MakeBallOfMarschnerLobb()
{
  auto image = raystage_test::MakeMarschnerLobb(64);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double fade = std::min(std::max((0.9 - r) / 0.15, 0.0), 1.0);
    values->SetComponent(i, 0, values->GetComponent(i, 0) * fade);
  }
  return image;
}

// Two shells of Marschner-Lobb (around 0.5 and above 0.8): surfaces for the
// shading and gradient modules to show, with empty space between them.
void UseShellTransferFunction(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.5, 0.3, 0.85, 0.35);
  color->AddRGBPoint(0.8, 0.95, 0.75, 0.2);
  color->AddRGBPoint(1.0, 0.9, 0.15, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.44, 0.0);
  opacity->AddPoint(0.5, 0.35);
  opacity->AddPoint(0.56, 0.0);
  opacity->AddPoint(0.78, 0.0);
  opacity->AddPoint(0.85, 0.8);
  opacity->AddPoint(1.0, 0.9);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.05);
}

// Opacity rising over the low half of the values, for MinIP and average.
void UseRampTransferFunction(vtkVolumeProperty* property)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.15, 0.0);
  opacity->AddPoint(0.5, 1.0);
  property->SetScalarOpacity(opacity);
}

// The chosen module of each slot is in the program, its siblings are not, and
// without a gradient module nothing defines or calls a gradient.
int CheckSource(const std::string& source, const ModuleCase& c)
{
  int failures = 0;
  for (int slot = 0; slot < 4; ++slot)
  {
    for (const std::string& choice : Choices[slot])
    {
      const std::string tag =
        std::string("//RAYSTAGE::") + Slots[slot] + ": shaders/" + Folders[slot] + "/" + choice + ".glsl";
      const bool present = source.find(tag) != std::string::npos;
      if (present != (choice == c.Files[slot]))
      {
        std::printf("FAILED %s: %s is %s\n", c.Name, tag.c_str(), present ? "present" : "missing");
        ++failures;
      }
    }
  }
  const bool gradientCode = source.find("vec3 rs_gradient(vec3 t)\n{") != std::string::npos;
  if (gradientCode != (std::string(c.Files[0]) != "none"))
  {
    std::printf("FAILED %s: gradient code %s\n", c.Name, gradientCode ? "compiled in" : "missing");
    ++failures;
  }
  return failures;
}
} // namespace

int TestRaystageModules(int, char*[])
{
  auto image = MakeBallOfMarschnerLobb();
  vtkNew<vtkRaystageGradient> gradient;
  gradient->SetInputData(image);
  gradient->Update();
  auto box = raystage_test::MakeMarschnerLobb(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetJittering(false); // the baselines are of the midpoint lattice (the default before issue 24)
  auto window = raystage_test::RenderVolumeScene(mapper, gradient->GetOutput(), 160, 30, 20);
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  vtkVolume* volume = raystage_test::SceneVolume(window);
  vtkVolumeProperty* property = volume->GetProperty();
  UseShellTransferFunction(property);
  property->SetAmbient(0.15);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.5);
  property->SetSpecularPower(24.0);
  property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  property->GetIsoSurfaceValues()->SetValue(1, 0.85);
  property->SetTransferFunction2D(MakeTransferFunction2D());

  int failures = 0;
  double background[3];
  ren->GetBackground(background);
  for (const ModuleCase& c : Cases)
  {
    mapper->SetInputData(c.BoxWithRamp ? box.Get() : gradient->GetOutput());
    if (c.BoxWithRamp)
    {
      UseRampTransferFunction(property);
    }
    else
    {
      UseShellTransferFunction(property);
    }
    mapper->SetGradientMode(c.Gradient);
    mapper->SetClassificationMode(c.Classification);
    mapper->SetShadingMode(c.Shading);
    mapper->SetCompositingMode(c.Compositing);
    auto capture = raystage_test::Capture(window);
    failures += CheckSource(mapper->GetFragmentShaderSource(), c);
    const double rmse =
      raystage_test::CompareWithBaseline(capture, std::string("TestRaystageModules_") + c.Name);
    const double mean = raystage_test::MeanDifferenceFrom(capture, background);
    std::printf("%-30s RMSE to baseline %7.3f/255, mean %6.2f/255\n", c.Name, rmse, mean);
    if (rmse < 0.0 || rmse > 2.0 || mean < 1.0)
    {
      std::printf("FAILED %s: %s\n", c.Name,
        rmse < 0.0 ? "no baseline (capture written to the working directory)"
                   : (mean < 1.0 ? "blank image" : "differs from the baseline"));
      ++failures;
    }
  }
  std::printf("%s: %d failure(s)\n", failures ? "FAILED" : "PASSED", failures);
  return failures ? 1 : 0;
}
