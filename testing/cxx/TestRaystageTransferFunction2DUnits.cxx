// The 2D transfer function's second axis is VTK's and ParaView's normalised
// gradient magnitude, |grad f| * mean voxel size / (0.25 * data range): on a
// ramp f = 10 x (spacing 1 over [-20,20]^3, range 400) every sample has
// |grad f| = 10, i.e. 0.1 on that axis, so a 2D function whose rows below a
// split are red and above it green shows green for a split at 0.08 and red for
// one at 0.12 (ParaView's image geometry: origin and spacing give the axes).
#include "RaystageTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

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

// Value [-200, 200] x normalised gradient magnitude [0, 0.2]; red below `split`, green above.
vtkSmartPointer<vtkImageData> MakeSplitFunction(double split)
{
  const int n = 40;
  auto function = vtkSmartPointer<vtkImageData>::New();
  function->SetDimensions(n, n, 1);
  function->SetOrigin(-200, 0, 0);
  function->SetSpacing(400.0 / n, 0.2 / n, 1);
  function->AllocateScalars(VTK_FLOAT, 4);
  auto* rgba = vtkFloatArray::SafeDownCast(function->GetPointData()->GetScalars());
  for (int j = 0; j < n; ++j)
  {
    const double g = (j + 0.5) * 0.2 / n;
    for (int i = 0; i < n; ++i)
    {
      const float red[4] = { 1, 0, 0, 0.5f }, green[4] = { 0, 1, 0, 0.5f };
      rgba->SetTypedTuple(j * n + i, g < split ? red : green);
    }
  }
  return function;
}
} // namespace

int TestRaystageTransferFunction2DUnits(int, char*[])
{
  auto ramp = MakeRamp();
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  auto window = raystage_test::RenderVolumeScene(mapper, ramp, 96, 0, 0);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  int failures = 0;
  for (double split : { 0.08, 0.12 })
  {
    volume->GetProperty()->SetTransferFunction2D(MakeSplitFunction(split));
    auto capture = raystage_test::Capture(window);
    double rgb[3];
    raystage_test::CenterPixel(capture, rgb);
    const bool greenExpected = split < 0.1;
    std::printf("split at %.2f: centre (%g, %g, %g), expected %s\n", split, rgb[0], rgb[1], rgb[2],
      greenExpected ? "green" : "red");
    if ((rgb[1] > rgb[0]) != greenExpected)
    {
      std::printf("FAILED: the normalised gradient magnitude is not 0.1\n");
      ++failures;
    }
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
