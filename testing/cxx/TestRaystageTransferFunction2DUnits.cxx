// The units of the 2D transfer function's axes, as the stock GPU ray caster
// (ParaView's "Volume") reads the image: the whole image spans [0, 1] on both
// axes, the value normalised over the data range and VTK's normalised gradient
// magnitude, |grad f| * mean voxel size / (0.25 * data range), whatever the
// image's origin and spacing (ParaView's editor puts its axis ranges, the
// gradient in data units, there; vtkOpenGLGPUVolumeRayCastMapper does not read
// them). On a ramp f = 10 x (spacing 1 over [-20,20]^3, range 400) every sample
// has |grad f| = 10, i.e. 0.1 of the image height, so a function whose rows
// below a split are red and above it green shows green for a split at 0.08 and
// red for one at 0.12, for ParaView's geometry (origin, spacing in data units)
// and for a plain image (origin 0, spacing 1) alike; Raystage and stock both.
// (The former version of this test read the origin and spacing as axes in
// normalised units, a model the stock mapper does not have.)
#include "RaystageTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>

namespace
{
vtkSmartPointer<vtkImageData> MakeRamp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(41, 41, 41);
  image->SetOrigin(-20, -20, -20);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(41 * 41 * 41);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    values->SetValue(i, static_cast<float>(10.0 * x[0]));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// n x n rows red below `split` (row j at fraction j / (n - 1) of the height), green above.
vtkSmartPointer<vtkImageData> MakeSplitFunction(double split, bool paraviewGeometry)
{
  const int n = 100;
  const auto fill = [n, split](int, int j, float rgba[4]) {
    const float red[4] = { 1, 0, 0, 0.5f }, green[4] = { 0, 1, 0, 0.5f };
    const float* c = j / (n - 1.0) < split ? red : green;
    std::copy(c, c + 4, rgba);
  };
  auto function = raystage_test::MakeTransferFunction2D(n, n, fill);
  if (paraviewGeometry)
  {
    // ParaView's editor: Range [-200, 200, 0, 10] (value, gradient in data units).
    function->SetOrigin(-200, 0, 0);
    function->SetSpacing(400.0 / n, 10.0 / n, 1);
  }
  return function;
}

int CheckMapper(const char* name, vtkVolumeMapper* mapper, vtkImageData* ramp)
{
  auto window = raystage_test::RenderVolumeScene(mapper, ramp, 96, 0, 0);
  vtkVolumeProperty* property = raystage_test::SceneVolume(window)->GetProperty();
  property->SetTransferFunctionModeTo2D();
  int failures = 0;
  for (bool paraviewGeometry : { true, false })
  {
    for (double split : { 0.08, 0.12 })
    {
      property->SetTransferFunction2D(MakeSplitFunction(split, paraviewGeometry));
      auto capture = raystage_test::Capture(window);
      double rgb[3];
      raystage_test::CenterPixel(capture, rgb);
      const bool greenExpected = split < 0.1;
      const bool pass = (rgb[1] > rgb[0]) == greenExpected;
      std::printf("%s, %s geometry, split at %.2f: centre (%g, %g, %g), expected %s %s\n", name,
        paraviewGeometry ? "ParaView" : "plain", split, rgb[0], rgb[1], rgb[2],
        greenExpected ? "green" : "red", pass ? "ok" : "FAILED");
      failures += pass ? 0 : 1;
    }
  }
  return failures;
}
} // namespace

int TestRaystageTransferFunction2DUnits(int, char*[])
{
  auto ramp = MakeRamp();
  vtkNew<vtkRaystageMapper> raystage;
  raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  auto stock = raystage_test::MakeStockMapper(ramp, 0.5);
  int failures = CheckMapper("Raystage", raystage, ramp);
  failures += CheckMapper("stock", stock, ramp);
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
