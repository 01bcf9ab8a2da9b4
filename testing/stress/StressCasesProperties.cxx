// Hostile settings: empty and degenerate transfer functions, absurd property
// values (sampling rates, unit distances, thresholds, modes), isosurface value
// lists, every mode on non-finite data, and shader overrides that never end.
#include "StressHarness.h"

#include "RaystageToolkit.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkContourValues.h"

#include <cmath>
#include <limits>

using namespace stress;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

vtkPiecewiseFunction* Opacity(Scene& scene)
{
  return scene.Property->GetScalarOpacity();
}

// Opacity points (x, y) replacing the scene's function.
void SetOpacity(Scene& scene, std::initializer_list<std::pair<double, double>> points)
{
  Opacity(scene)->RemoveAllPoints();
  for (const auto& p : points)
  {
    Opacity(scene)->AddPoint(p.first, p.second);
  }
}

Outcome Rate(double rate, Expect expect)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetSamplingRate(rate);
  return Judge(scene, expect);
}

Outcome UnitDistance(double distance, Expect expect)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Property->SetScalarOpacityUnitDistance(distance);
  Check check;
  check.MustSay = "unit distance";
  return Judge(scene, expect, check);
}

Outcome Termination(double threshold, Expect expect, double minCoverage = 0.01)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetEarlyRayTermination(threshold);
  Check check;
  check.MinCoverage = minCoverage;
  return Judge(scene, expect, check);
}

Outcome Iso(const std::vector<double>& values, Expect expect)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetCompositingMode(vtkRaystageMapper::ISO);
  scene.Property->GetIsoSurfaceValues()->SetNumberOfContours(static_cast<int>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    scene.Property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), values[i]);
  }
  return Judge(scene, expect);
}

// The compositing slot replaced by `glsl`, in a small window: must end (image or error).
Outcome Override(const char* slot, const std::string& glsl, Expect expect)
{
  Scene scene = MakeScene(MakeVolume(17), 0, 1, 32, 32);
  const std::string s = slot;
  if (s == "compositing")
  {
    scene.Mapper->SetCompositingShader(glsl.c_str());
  }
  else if (s == "classification")
  {
    scene.Mapper->SetClassificationShader(glsl.c_str());
  }
  else if (s == "shading")
  {
    scene.Mapper->SetShadingMode(vtkRaystageMapper::PHONG);
    scene.Mapper->SetShadingShader(glsl.c_str());
  }
  else
  {
    scene.Mapper->SetGradientShader(glsl.c_str());
    scene.Mapper->SetShadingMode(vtkRaystageMapper::LAMBERT);
  }
  return Judge(scene, expect);
}

const char* const compositingTail = R"(
void rs_compositeBegin(inout vec4 acc) { acc = vec4(0.0); }
vec4 rs_compositeEnd(vec4 acc, rs_Ray ray) { return vec4(fract(acc.rgb) * 0.5, 0.5); }
)";
// Waves of 7, 8 and 9 voxels (33^3): their gradients reach about 1.5 times the
// top of a 2D function's gradient axis (VTK's normalised gradient magnitude),
// with opacities per sample (the unit distance is the sample distance: stock
// does not correct a 2D function's opacities for the step) low enough that
// sample positions hardly matter, at 8 samples per voxel.
Scene MakeTf2dScene()
{
  const double pi2 = 2.0 * std::acos(-1.0);
  auto waves = raystage_toolkit::MakeGrid(33, 2.0 / 32, -1.0, "waves", [=](int i, int j, int k) {
    return 0.5 + 0.5 * std::sin(pi2 * i / 7.0) * std::sin(pi2 * j / 8.0) * std::sin(pi2 * k / 9.0);
  });
  Scene scene = MakeScene(waves);
  scene.Mapper->SetSamplingRate(8.0);
  scene.Property->SetScalarOpacityUnitDistance(2.0 / 32 / 8.0);
  SetOpacity(scene, { { 0, 0 }, { 0.3, 0 }, { 0.5, 0.03 }, { 0.75, 0.06 }, { 1, 0.09 } });
  return scene;
}

// A 256 x 256 RGBA 2D function, fill(value, gradient, rgba) at each pixel
// ([0,1] over each axis), made for a gradient range of 0.1 (origin and spacing,
// which no ray caster reads); the scene switched to it (Raystage and stock).
void SetTransferFunction2D(
  Scene& scene, const std::function<void(double, double, double[4])>& fill)
{
  raystage_toolkit::SetUnitTransferFunction2D(scene.Property, fill);
  scene.Mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
}
} // namespace

// Transfer functions.
STRESS_CASE(tf, no_points)
{
  Scene scene = MakeScene(MakeVolume());
  Opacity(scene)->RemoveAllPoints();
  scene.Property->GetRGBTransferFunction()->RemoveAllPoints();
  return Judge(scene, Expect::Blank);
}
STRESS_CASE(tf, one_opacity_point)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 0.5, 0.3 } });
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_CASE(tf, one_colour_point)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Property->GetRGBTransferFunction()->RemoveAllPoints();
  scene.Property->GetRGBTransferFunction()->AddRGBPoint(0.5, 1, 0.5, 0);
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_CASE(tf, all_zero_opacity)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 0, 0 }, { 1, 0 } });
  const Outcome outcome = Judge(scene, Expect::Blank);
  for (const std::string& w : Warnings())
  {
    if (w.find("crop box") != std::string::npos)
    {
      return Fail("WRONG", "spurious warning: " + w);
    }
  }
  return outcome;
}
STRESS_CASE(tf, all_one_opacity)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 0, 1 }, { 1, 1 } });
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_CASE(tf, empty_colour_function)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Property->GetRGBTransferFunction()->RemoveAllPoints();
  return Judge(scene, Expect::Image); // black, with the opacity (stock differs: no reference)
}
STRESS_CASE(tf, outside_data_range)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 10, 0 }, { 20, 1 } });
  return Judge(scene, Expect::Blank);
}
STRESS_CASE(tf, huge_range)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { -1e300, 0 }, { 1e300, 1 } });
  // Over [0, 1] that is opacity 0.5: what a constant 0.5 draws (stock reads the range in
  // float). One colour: the table spans the function's range, so [0, 1] is one entry.
  Scene constant = MakeScene(MakeVolume());
  SetOpacity(constant, { { 0, 0.5 }, { 1, 0.5 } });
  for (Scene* s : { &scene, &constant })
  {
    s->Property->GetRGBTransferFunction()->RemoveAllPoints();
    s->Property->GetRGBTransferFunction()->AddRGBPoint(0, 1, 0.8, 0.3);
  }
  const Frame expected = Render(constant);
  return Judge(scene, Expect::ImageOrError, AgainstReference(expected));
}
STRESS_CASE(tf, nan_point)
{
  Scene scene = MakeScene(MakeVolume());
  Opacity(scene)->AddPoint(kNaN, 0.5);
  return Judge(scene, Expect::ImageOrError);
}
STRESS_CASE(tf, opacity_above_one_and_negative)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 0, -3 }, { 0.4, -1 }, { 0.6, 5 }, { 1, 9 } });
  // Clamped to [0, 1]: 0 up to 0.4 + 0.2 / 6, 1 from 0.4 + 0.4 / 6.
  Scene clamped = MakeScene(MakeVolume());
  SetOpacity(clamped, { { 0, 0 }, { 0.4 + 0.2 / 6, 0 }, { 0.4 + 0.4 / 6, 1 }, { 1, 1 } });
  const Frame expected = Render(clamped);
  return Judge(scene, Expect::Image, AgainstReference(expected));
}
STRESS_CASE(tf, step_function)
{
  Scene scene = MakeScene(MakeVolume());
  SetOpacity(scene, { { 0, 0 }, { 0.5, 0 }, { 0.5000001, 1 }, { 1, 1 } });
  Check check;
  check.CompareStock = true;
  check.StockTolerance = 12.0; // a discontinuity: sampling positions decide, not the mapper
  return Judge(scene, Expect::Image, check);
}
STRESS_CASE(tf, tf2d_mode_without_function)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  return Judge(scene, Expect::Error);
}
STRESS_CASE(tf, tf2d_empty_image)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  vtkNew<vtkImageData> empty;
  scene.Property->SetTransferFunction2D(empty);
  return Judge(scene, Expect::Error);
}
STRESS_CASE(tf, tf2d_wrong_type)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  vtkNew<vtkImageData> bytes;
  bytes->SetDimensions(16, 16, 1);
  bytes->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  bytes->GetPointData()->GetScalars()->Fill(255);
  scene.Property->SetTransferFunction2D(bytes);
  return Judge(scene, Expect::ImageOrError);
}
STRESS_CASE(tf, tf2d_whole_image_past_its_range)
{
  // One box over the whole 2D function, every row the 1D function, while the
  // data's gradients reach past the image (ParaView's editor range not
  // rescaled to the data): stock reads those at the image's edge, so Raystage
  // must draw the 1D function's image, with skipping as without.
  Scene oneD = MakeTf2dScene();
  const Frame expected = Render(oneD);
  Scene scene = MakeTf2dScene();
  SetTransferFunction2D(scene, [&](double value, double, double c[4]) {
    scene.Property->GetRGBTransferFunction()->GetColor(value, c);
    c[3] = Opacity(scene)->GetValue(value);
  });
  scene.Mapper->SetEmptySpaceSkipping(false);
  const Frame unskipped = Render(scene);
  scene.Mapper->SetEmptySpaceSkipping(true);
  const Frame frame = Render(scene);
  if (!(RMSE255(frame, unskipped) < 0.5))
  {
    return Fail("WRONG", Format("skipping changes the image by %.2f/255", RMSE255(frame, unskipped)));
  }
  Check check;
  check.Reference = &expected;
  check.ReferenceTolerance = 4.0;
  check.CompareStock = true;
  check.StockTolerance = 2.0;
  return JudgeFrame(scene, frame, Expect::Image, check);
}
STRESS_CASE(tf, tf2d_top_rows_only)
{
  // Only the 2D function's top rows are opaque: only samples with gradients at
  // or past its top edge show, with skipping as without.
  Scene scene = MakeTf2dScene();
  SetTransferFunction2D(scene, [](double, double gradient, double c[4]) {
    c[0] = 1.0, c[1] = 0.6, c[2] = 0.2, c[3] = gradient > 0.99 ? 0.06 : 0.0;
  });
  scene.Mapper->SetEmptySpaceSkipping(false);
  const Frame unskipped = Render(scene);
  scene.Mapper->SetEmptySpaceSkipping(true);
  Check check;
  check.Reference = &unskipped;
  check.ReferenceTolerance = 0.5;
  check.CompareStock = true; // reported: a hard edge on the gradient axis
  check.StockTolerance = 1e9;
  return Judge(scene, Expect::Image, check);
}
STRESS_CASE(tf, preintegrated_all_zero)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED);
  SetOpacity(scene, { { 0, 0 }, { 1, 0 } });
  return Judge(scene, Expect::Blank);
}

// Absurd property values.
STRESS_CASE(prop, sampling_rate_0) { return Rate(0.0, Expect::Image); }
STRESS_CASE(prop, sampling_rate_minus_1) { return Rate(-1.0, Expect::Image); }
STRESS_CASE(prop, sampling_rate_nan) { return Rate(kNaN, Expect::Error); }
STRESS_CASE(prop, sampling_rate_inf) { return Rate(kInf, Expect::Image); }
STRESS_CASE(prop, sampling_rate_1e9) { return Rate(1e9, Expect::Image); }
STRESS_CASE(prop, interactive_rate_0_while_interacting)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetInteractiveSamplingRate(0.0);
  scene.Mapper->SetInteractiveUpdateRate(kNaN);
  scene.Window->SetDesiredUpdateRate(1e9);
  return Judge(scene, Expect::ImageOrError);
}
STRESS_CASE(prop, unit_distance_0) { return UnitDistance(0.0, Expect::Message); }
STRESS_CASE(prop, unit_distance_minus_1) { return UnitDistance(-1.0, Expect::Message); }
STRESS_CASE(prop, unit_distance_nan) { return UnitDistance(kNaN, Expect::Message); }
STRESS_CASE(prop, unit_distance_inf) { return UnitDistance(kInf, Expect::Message); }
STRESS_CASE(prop, unit_distance_1em12) { return UnitDistance(1e-12, Expect::Image); }
STRESS_CASE(prop, unit_distance_1e12) { return UnitDistance(1e12, Expect::Blank); }
STRESS_CASE(prop, early_termination_0) { return Termination(0.0, Expect::ImageOrError, 0.0); }
STRESS_CASE(prop, early_termination_minus_1) { return Termination(-1.0, Expect::ImageOrError, 0.0); }
STRESS_CASE(prop, early_termination_2) { return Termination(2.0, Expect::Image); }
STRESS_CASE(prop, early_termination_nan) { return Termination(kNaN, Expect::Error); }
STRESS_CASE(prop, unknown_compositing_mode)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetCompositingMode(99);
  Check check;
  check.MustSay = "no module";
  return Judge(scene, Expect::Error, check);
}
STRESS_CASE(prop, debug_output_past_end)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetDebugOutput(42);
  return Judge(scene, Expect::Image);
}
STRESS_CASE(prop, program_cache_capacity_0)
{
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetProgramCacheCapacity(0);
  scene.Mapper->SetProgramCacheCapacity(-5);
  return Judge(scene, Expect::Image);
}
STRESS_CASE(prop, every_mode_on_nan_inf_data)
{
  auto image = MakeVolume(25);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); i += 5)
  {
    scalars->SetTuple1(i, i % 2 ? kNaN : (i % 3 ? kInf : -kInf));
  }
  Scene scene = MakeScene(image, 0, 1, 48, 48);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  scene.Mapper->SetShadingMode(vtkRaystageMapper::PHONG);
  std::string shown;
  for (int mode = vtkRaystageMapper::DVR; mode <= vtkRaystageMapper::MIDA; ++mode)
  {
    scene.Mapper->SetCompositingMode(mode);
    const Frame frame = Render(scene);
    if (frame.NonFinite > 0 || !Errors().empty())
    {
      return JudgeFrame(scene, frame, Expect::Image, Check());
    }
    shown += Format(" %d:%.0f%%", mode, 100 * frame.Coverage);
  }
  return Ok("every compositing mode finite; covers" + shown);
}
STRESS_CASE(prop, shading_on_constant_volume)
{
  // A zero gradient everywhere: normalising it must not make NaN.
  auto image = MakeBlob(17, 17, 17);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    scalars->SetTuple1(i, 0.8);
  }
  Scene scene = MakeScene(image);
  std::string shown;
  for (int shading : { vtkRaystageMapper::LAMBERT, vtkRaystageMapper::PHONG,
         vtkRaystageMapper::BLINN_PHONG })
  {
    scene.Mapper->SetShadingMode(shading);
    const Frame frame = Render(scene);
    const Outcome outcome = JudgeFrame(scene, frame, Expect::Image, Check());
    if (outcome.Kind != "OK")
    {
      return outcome;
    }
    shown += Format(" %.0f%%", 100 * frame.Coverage);
  }
  return Ok("Lambert, Phong, Blinn-Phong finite; covers" + shown);
}

// Isosurface values.
STRESS_CASE(iso, no_values) { return Iso({}, Expect::Error); }
STRESS_CASE(iso, one_value) { return Iso({ 0.5 }, Expect::Image); }
STRESS_CASE(iso, nan_value) { return Iso({ kNaN, 0.5 }, Expect::ImageOrError); }
STRESS_CASE(iso, outside_range) { return Iso({ 5.0, -3.0 }, Expect::Blank); }
STRESS_CASE(iso, 5000_values)
{
  std::vector<double> values;
  for (int i = 0; i < 5000; ++i)
  {
    values.push_back(0.3 + 0.5 * i / 5000.0);
  }
  Scene scene = MakeScene(MakeVolume());
  scene.Mapper->SetCompositingMode(vtkRaystageMapper::ISO);
  scene.Property->GetIsoSurfaceValues()->SetNumberOfContours(5000);
  for (int i = 0; i < 5000; ++i)
  {
    scene.Property->GetIsoSurfaceValues()->SetValue(i, values[i]);
  }
  Check check;
  check.MustSay = "isosurface values";
  return Judge(scene, Expect::Message, check);
}

// Shader overrides.
STRESS_CASE(override, compositing_while_forever)
{
  const std::string glsl = std::string(R"(
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  while (value >= 0.0) { acc.r += 1e-7; }
  return true;
}
)") + compositingTail;
  return Override("compositing", glsl, Expect::ImageOrError);
}
STRESS_CASE(override, compositing_for_forever)
{
  const std::string glsl = std::string(R"(
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  for (int i = 0; i >= 0 || value >= 0.0; i += 0) { acc.g += value; }
  return true;
}
)") + compositingTail;
  return Override("compositing", glsl, Expect::ImageOrError);
}
STRESS_CASE(override, classification_do_while_forever)
{
  const char* glsl = R"(
vec4 rs_classify(float value, vec3 t)
{
  vec4 c = vec4(value);
  do { c.r = c.r * 0.5 + 0.25; c.a += 1e-7; } while (c.a >= 0.0);
  return c;
}
vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return vec4(c.rgb, rs_stepOpacity(c.a, ray));
}
vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray) { return vec4(0.0); }
)";
  return Override("classification", glsl, Expect::ImageOrError);
}
STRESS_CASE(override, compositing_never_ends_the_ray)
{
  // Returns true forever and lengthens nothing: the skeleton's step bound ends the ray.
  const std::string glsl = std::string(R"(
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray) { return true; }
)") + compositingTail;
  return Override("compositing", glsl, Expect::Image);
}
STRESS_CASE(override, syntax_error)
{
  return Override("compositing", "this is not GLSL {", Expect::Error);
}
STRESS_CASE(override, missing_function)
{
  return Override("compositing", "void rs_compositeBegin(inout vec4 acc) { acc = vec4(0.0); }",
    Expect::Error);
}
STRESS_CASE(override, empty_string_is_built_in)
{
  return Override("compositing", "", Expect::Image);
}
STRESS_CASE(override, nan_colour)
{
  const std::string glsl = std::string(R"(
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  acc += vec4(0.0 / (value - value));
  return true;
}
)") + compositingTail;
  return Override("compositing", glsl, Expect::ImageOrError);
}
STRESS_CASE(override, huge_comment)
{
  const std::string glsl = "// " + std::string(1 << 20, 'x') + "\n";
  Scene scene = MakeScene(MakeVolume(17), 0, 1, 32, 32);
  scene.Mapper->SetCompositingShader((glsl + "\n").c_str());
  return Judge(scene, Expect::ImageOrError);
}
STRESS_CASE(override, shader_replacement_garbage)
{
  Scene scene = MakeScene(MakeVolume(17), 0, 1, 32, 32);
  auto* property = vtkOpenGLShaderProperty::SafeDownCast(scene.Volume->GetShaderProperty());
  property->AddFragmentShaderReplacement(
    "fragOutput0 = rs_output(ray);", true, "fragOutput0 = %%% garbage;", false);
  return Judge(scene, Expect::Error);
}
