// The GPU ray trace (vtkRaystageMapper::TracePixel, issue 12) on Marschner-Lobb
// 41^3, DVR with the 1D transfer function, early termination at 1 - 1/255 as in
// the bench, 128x128 float framebuffer, the central pixel: (1) the trace's
// accumulated RGBA at its last sample and its final record equal the pixel's
// float value within 1e-5; (2) it matches the reference trace of the same
// lattice (vtkRaystageReferenceUtilities::CompareRayTrace) within 2/255 per
// channel, the bench's and TestRaystageMatchesReference's RMSE bound; (3) a
// classification override that makes values above 0.6 opaque red is flagged at
// the first sample whose value passes 0.6 (by lattice index: the override
// keeps the proxy from being cut to the visible blocks). Also: the normal program has no trace
// code, and a trace request builds one more program, once; with Phong shading
// the gradient columns are filled and the trace still ends at the pixel; on the
// sparse volume with empty-space skipping steps are skipped and it still matches.
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "vtkRaystageMapper.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
namespace ref = vtkRaystageReferenceUtilities;
const double Tolerance = 2.0 / 255.0;
const int Size = 128;

double Column(vtkTable* table, const char* name, vtkIdType row)
{
  vtkDataArray* column = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  return column && row >= 0 && row < column->GetNumberOfTuples() ? column->GetTuple1(row) : NAN;
}

double Field(vtkTable* table, const char* name, int component = 0)
{
  vtkDataArray* array = table->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, component) : NAN;
}

std::string EndReason(vtkTable* table)
{
  auto* reason = vtkStringArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("EndReason"));
  return reason ? reason->GetValue(0) : "?";
}

// Renders with a trace of the central pixel; the pixel's float value into `pixel`.
vtkTable* TraceCentre(vtkRenderer* renderer, vtkRaystageMapper* mapper, double pixel[4])
{
  mapper->TracePixel(Size / 2, Size / 2);
  raystage::FloatImage image;
  if (!raystage_test::RenderFloat(renderer, image))
  {
    return nullptr;
  }
  for (int c = 0; c < 4; ++c)
  {
    pixel[c] = image.At(Size / 2, Size / 2)[c];
  }
  return mapper->GetLastRayTrace();
}

// (1): the last sample and the final record against the pixel.
int CheckAgainstPixel(vtkTable* trace, const double pixel[4])
{
  const vtkIdType last = trace->GetNumberOfRows() - 1;
  const char* names[4] = { "AccumulatedR", "AccumulatedG", "AccumulatedB", "AccumulatedA" };
  double lastError = 0.0, finalError = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    lastError = std::max(lastError, std::abs(Column(trace, names[c], last) - pixel[c]));
    finalError = std::max(finalError, std::abs(Field(trace, "FinalRGBA", c) - pixel[c]));
  }
  std::printf("trace: %lld samples (lattice %g..%g of %g), %g steps skipped, ended: %s\n",
    static_cast<long long>(trace->GetNumberOfRows()), Field(trace, "FirstStep"),
    Field(trace, "LastStep"), Field(trace, "LatticeSteps"), Field(trace, "StepsSkipped"),
    EndReason(trace).c_str());
  std::printf("pixel (%.6f %.6f %.6f %.6f); last sample's accumulated RGBA differs by %.3g, "
              "the final record by %.3g\n",
    pixel[0], pixel[1], pixel[2], pixel[3], lastError, finalError);
  if (!(trace->GetNumberOfRows() > 10) || !(lastError <= 1e-5) || !(finalError <= 1e-5))
  {
    std::printf("FAILED: the trace must end at the pixel's value within 1e-5\n");
    return 1;
  }
  return 0;
}

int CompareWithReference(vtkTable* trace, vtkImageData* image, vtkVolumeProperty* property,
  double earlyTermination, int expectedFirst, const char* what)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  const raystage::ReferenceVolume volume =
    ref::MakeVolume(image->GetDimensions(), image->GetPointData()->GetScalars(), false, 0);
  std::string error;
  const int first =
    ref::CompareRayTrace(trace, volume, property, range, earlyTermination, Tolerance, error);
  std::printf("%s: first sample beyond %.4f of the reference: %d (expected %d), largest "
              "difference %.3g (%.3f/255)%s%s\n",
    what, Tolerance, first, expectedFirst, Field(trace, "LargestDifference"),
    255.0 * Field(trace, "LargestDifference"), error.empty() ? "" : ", ", error.c_str());
  if (first != expectedFirst)
  {
    std::printf("FAILED: %s\n", what);
    return 1;
  }
  return 0;
}

// A 1D transfer function that is opaque red above 0.6: the module's text with one line added.
std::string BrokenClassification()
{
  std::string text = vtkRaystageModules::GetSource("classification/transfer_function_1d");
  vtkShaderProgram::Substitute(text, "  float u = clamp(",
    "  if (value > 0.6) return vec4(1.0, 0.0, 0.0, 1.0);\n  float u = clamp(", false);
  return text;
}

// The first row whose value passes 0.6, and the accumulated opacity before it.
int FirstAbove(vtkTable* trace, double threshold, double& opacityBefore)
{
  opacityBefore = 0.0;
  for (vtkIdType row = 0; row < trace->GetNumberOfRows(); ++row)
  {
    if (Column(trace, "Scalar", row) > threshold)
    {
      return static_cast<int>(row);
    }
    opacityBefore = Column(trace, "AccumulatedA", row);
  }
  return -1;
}
// Phong shading compiles a gradient in: the trace's gradient columns are filled
// and the trace still ends at the pixel. Also prints the steps skipped along a row.
int CheckShadedTrace(vtkRenderer* renderer, vtkRaystageMapper* mapper)
{
  mapper->SetShadingMode(vtkRaystageMapper::PHONG);
  double pixel[4];
  vtkTable* trace = TraceCentre(renderer, mapper, pixel);
  if (!trace)
  {
    std::printf("FAILED: no shaded trace\n");
    return 1;
  }
  double largestGradient = 0.0;
  for (vtkIdType row = 0; row < trace->GetNumberOfRows(); ++row)
  {
    const double g[3] = { Column(trace, "GradientX", row), Column(trace, "GradientY", row),
      Column(trace, "GradientZ", row) };
    largestGradient = std::max(largestGradient, std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
  }
  std::printf("Phong: gradient compiled %g, largest traced gradient %.4g\n",
    Field(trace, "GradientCompiled"), largestGradient);
  int failures = CheckAgainstPixel(trace, pixel);
  if (Field(trace, "GradientCompiled") != 1.0 || !(largestGradient > 0.0))
  {
    std::printf("FAILED: the shaded trace has no gradients\n");
    ++failures;
  }
  mapper->SetShadingMode(vtkRaystageMapper::SHADING_NONE);
  for (int x = 8; x < Size; x += 24)
  {
    mapper->TracePixel(x, Size / 2);
    renderer->GetRenderWindow()->Render();
    vtkTable* t = mapper->GetLastRayTrace();
    std::printf("pixel (%d, %d): %lld samples, %g steps skipped, %s\n", x, Size / 2,
      static_cast<long long>(t ? t->GetNumberOfRows() : -1), t ? Field(t, "StepsSkipped") : -1.0,
      t ? EndReason(t).c_str() : "no trace");
  }
  return failures;
}
// The sparse volume (blobs and a shell, most 8^3 blocks empty) with empty-space
// skipping: the trace counts skipped steps and still matches the pixel and the
// reference (which takes every lattice sample; the skipped ones add nothing).
int CheckSkippingTrace(double earlyTermination)
{
  auto image = raystage_test::MakeSparseVolume(64);
  auto property = raystage_test::MakeSparseProperty(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetEarlyRayTermination(earlyTermination);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(volume, Size, Size, 30, 20, &renderer);
  double pixel[4];
  vtkTable* trace = TraceCentre(renderer, mapper, pixel);
  if (!trace)
  {
    std::printf("FAILED: no sparse trace\n");
    return 1;
  }
  int failures = CheckAgainstPixel(trace, pixel);
  failures += CompareWithReference(trace, image, property, earlyTermination, -1, "sparse, skipping");
  if (!(Field(trace, "StepsSkipped") > 0.0))
  {
    std::printf("FAILED: the sparse trace skipped nothing\n");
    ++failures;
  }
  return failures;
}
// The row of a trace whose lattice index is `index`, or -1.
int RowOfLatticeIndex(vtkTable* trace, double index)
{
  int row = -1;
  for (vtkIdType r = 0; row < 0 && r < trace->GetNumberOfRows(); ++r)
  {
    row = Column(trace, "Index", r) == index ? static_cast<int>(r) : -1;
  }
  return row;
}

// A classification override that is opaque red above 0.6: its trace matches its pixel, and
// the reference finds the first differing sample where the ray first passes 0.6. Failures,
// or -1 when there is no broken trace or the plain ray never passes 0.6 while visible.
int CheckBrokenTrace(vtkRenderer* renderer, vtkRaystageMapper* mapper, vtkTable* trace,
  vtkImageData* image, vtkVolumeProperty* property, double earlyTermination)
{
  double opacityBefore;
  const int changed = FirstAbove(trace, 0.6, opacityBefore);
  std::printf("first sample above 0.6: %d (accumulated opacity before it %.4f)\n", changed,
    opacityBefore);
  const std::string broken = BrokenClassification();
  mapper->SetClassificationShader(broken.c_str());
  double pixel[4];
  vtkTable* brokenTrace = TraceCentre(renderer, mapper, pixel);
  if (!brokenTrace || changed < 0 || opacityBefore > 0.9)
  {
    std::printf("FAILED: no broken trace, or the ray never passes 0.6 while visible\n");
    return -1;
  }
  int failures = CheckAgainstPixel(brokenTrace, pixel);
  // The override keeps the proxy from being cut to the visible blocks: the ray
  // may start earlier on the lattice, so the sample is found by its lattice index.
  const double latticeIndex = Column(trace, "Index", changed);
  const int expected = RowOfLatticeIndex(brokenTrace, latticeIndex);
  std::printf("the first changed sample is lattice index %g: row %d of the broken trace\n",
    latticeIndex, expected);
  failures += CompareWithReference(brokenTrace, image, property, earlyTermination, expected,
    "broken classification");
  return failures;
}
} // namespace

int TestRaystageRayTrace(int, char*[])
{
  const auto ml = raystage_test::MakeMarschnerLobbVolume(41, 0.1);
  vtkRaystageMapper* mapper = ml.Mapper;
  const double earlyTermination = 1.0 - 1.0 / 255.0;
  mapper->SetEarlyRayTermination(earlyTermination);
  raystage_test::ErrorWatcher errors(mapper);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(ml.Volume, Size, Size, 30, 20, &renderer);
  raystage::FloatImage plain;
  raystage_test::RenderFloat(renderer, plain);
  const int builds = mapper->GetNumberOfProgramBuilds();
  const bool clean = mapper->GetFragmentShaderSource().find("rs_trace") == std::string::npos;

  double pixel[4];
  vtkSmartPointer<vtkTable> trace = TraceCentre(renderer, mapper, pixel); // kept past the next trace
  const int traceBuilds = mapper->GetNumberOfProgramBuilds() - builds;
  std::printf("normal program free of trace code: %d; programs built for the trace: %d; "
              "errors: %s\n", clean, traceBuilds, errors.All.c_str());
  if (!trace || !clean || traceBuilds != 1 || errors.Count)
  {
    std::printf("FAILED: no trace, or trace code in the normal program\n");
    return 1;
  }
  int failures = CheckAgainstPixel(trace, pixel);
  failures += CompareWithReference(
    trace, ml.Image, ml.Property, earlyTermination, -1, "reference");
  failures += CheckShadedTrace(renderer, mapper);
  failures += CheckSkippingTrace(earlyTermination);

  const int broken = CheckBrokenTrace(
    renderer, mapper, trace, ml.Image, ml.Property, earlyTermination);
  if (broken < 0)
  {
    return 1;
  }
  failures += broken;
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
