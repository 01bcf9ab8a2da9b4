// Adding a module means its GLSL file and its record, nothing else: a test-only
// classification (the value as grey, testing/glsl/classification_grey_value.glsl)
// is registered at run time, chosen by its mode and rendered. The program holds
// it (and none of the built-in classifications); the image is grey, not blank,
// and unlike the 1D transfer function's. A second module with the same mode or
// name is refused with the reason; a mode no module has is refused by the mapper.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageModules.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
constexpr int GreyValueMode = 100;

// The largest difference between the colour channels of any pixel.
double LargestChannelSpread(vtkImageData* capture)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(capture->GetPointData()->GetScalars());
  double spread = 0.0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    const double r = rgb->GetComponent(i, 0), g = rgb->GetComponent(i, 1), b = rgb->GetComponent(i, 2);
    spread = std::max(spread, std::max(std::abs(r - g), std::abs(g - b)));
  }
  return spread;
}

bool RegisterGreyValue(std::string& why)
{
  vtkRaystageModule module;
  module.Slot = vtkRaystageSlot::Classification;
  module.Mode = GreyValueMode;
  module.Name = "GreyValue";
  module.File = "classification/grey_value";
  module.BlockRule = vtkRaystageBlockRule::Table1D; // opacity is the 1D table's
  return vtkRaystageModules::Register(
    module, raystage_test::ReadTestShader("classification_grey_value.glsl"), &why);
}
} // namespace

int TestRaystageRegisteredModule(int, char*[])
{
  int failures = 0;
  std::string why;
  if (!RegisterGreyValue(why))
  {
    std::printf("FAILED: could not register the module: %s\n", why.c_str());
    return 1;
  }
  const bool again = RegisterGreyValue(why);
  std::printf("registering it twice: %s (%s)\n", again ? "accepted" : "refused", why.c_str());
  failures += again ? 1 : 0;

  auto image = raystage_test::MakeMarschnerLobb(48);
  vtkNew<vtkRaystageMapper> mapper;
  auto window = raystage_test::RenderVolumeScene(mapper, image, 128, 30, 20);
  auto tf1d = raystage_test::Capture(window);
  mapper->SetClassificationMode(GreyValueMode);
  auto grey = raystage_test::Capture(window);
  const std::string& source = mapper->GetFragmentShaderSource();
  const bool holdsModule =
    source.find("//RAYSTAGE::Classification: shaders/classification/grey_value.glsl") !=
    std::string::npos;
  const bool holdsBuiltIn = source.find("shaders/classification/transfer_function_1d") !=
    std::string::npos;
  const double background[3] = { 0.1, 0.1, 0.15 };
  const double content = raystage_test::MeanDifferenceFrom(grey, background);
  const double spread = LargestChannelSpread(grey);
  const double fromTF1D = raystage_test::RMSE255(grey, tf1d);
  raystage_test::WritePNG(grey, "RegisteredModule-grey.png");
  std::printf("grey module: in the program %d, a built-in classification in it %d, content "
              "%.1f/255, largest channel spread %.0f/255 (background 13), RMSE to TF1D %.2f/255\n",
    holdsModule, holdsBuiltIn, content, spread, fromTF1D);
  if (!holdsModule || holdsBuiltIn || content < 2.0 || spread > 14.0 || fromTF1D < 2.0)
  {
    std::printf("FAILED: the registered module is not what was rendered\n");
    ++failures;
  }

  raystage_test::ErrorWatcher errors(mapper);
  mapper->SetClassificationMode(12345);
  std::printf("unknown mode: %d error(s), mode stays %d: %s\n", errors.Count,
    mapper->GetClassificationMode(), errors.Last.c_str());
  if (errors.Count != 1 || mapper->GetClassificationMode() != GreyValueMode)
  {
    std::printf("FAILED: an unknown mode must be refused with one error\n");
    ++failures;
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
