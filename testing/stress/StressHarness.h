/**
 * @file StressHarness.h
 * @brief The hostile-input suite's harness: the case registry, a message
 * recorder on VTK's output window, a small Raystage scene with a float
 * framebuffer, and the judge that turns a rendering into an outcome.
 *
 * A case builds its input in code, renders it with vtkRaystageMapper and
 * returns an Outcome. Kinds: OK (a correct image), ERROR (one clear message,
 * nothing wrong drawn), BLACK (nothing drawn where the volume is visible, and
 * no message), NAN (non-finite pixels), WRONG (an image that differs from the
 * expectation, or a message where none is due). CRASH and HANG are decided by
 * the driver (run_stress.py), which runs every case in its own process.
 */
#ifndef StressHarness_h
#define StressHarness_h

#include "FloatImage.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkImageData;
class vtkRaystageMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace stress
{
/// What a case returns.
struct Outcome
{
  std::string Kind; ///< OK, ERROR, BLACK, NAN or WRONG
  std::string Message;
};

/// One case of the suite.
struct Case
{
  std::string Name;
  std::string Group;
  bool Slow = false; ///< left out of the ctest subset (--quick)
  std::function<Outcome()> Run;
};

/// All registered cases, in registration order.
std::vector<Case>& Registry();

/// Registers a case at static-initialisation time.
struct Register
{
  Register(const char* group, const char* name, std::function<Outcome()> run, bool slow = false);
};

/// Starts recording VTK's error and warning output (also echoed to stderr).
void InstallMessageRecorder();
/// Errors (vtkErrorMacro text, the "ERROR: In file, line" prefix removed) since the start.
const std::vector<std::string>& Errors();
const std::vector<std::string>& Warnings();
/// Forget what was recorded (e.g. after a set-up render whose messages do not count).
void ClearMessages();

/// A Raystage scene: one renderer with a float framebuffer (transparent black background).
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkRaystageMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkVolumeProperty> Property;
};

/// The scene of an image, framed from (30, 20) degrees; property over [lo, hi].
Scene MakeScene(vtkImageData* image, double lo = 0.0, double hi = 1.0, int width = 96,
  int height = 96);

/// The rendered frame, read unquantised.
struct Frame
{
  raystage::FloatImage Image;
  double Coverage = 0.0;    ///< fraction of pixels with alpha above 0.02
  long long NonFinite = 0;  ///< NaN or Inf channel values
};

/// Renders the scene's window and reads the float framebuffer.
Frame Render(Scene& scene);

/// RMSE of two frames in units of 1/255 (1e9 when they do not match in size).
double RMSE255(const Frame& a, const Frame& b);

/**
 * The same scene rendered by VTK's stock GPU ray caster (same property, sample
 * distance of the smallest spacing / 2); the Raystage mapper is put back after.
 * Returns false (stock not comparable) when the stock mapper reports an error or
 * draws nothing. Its messages are not kept.
 */
bool RenderStock(Scene& scene, Frame& out);

/// What the input deserves.
enum class Expect
{
  Image,        ///< a visible image and no error (warnings allowed)
  Error,        ///< one clear error or warning; nothing NaN
  Blank,        ///< nothing drawn is the right image (a message is allowed too)
  ImageOrError, ///< either a visible image or a clear message
  Message       ///< a clear message must come; any finite image
};

/// Options of the judge.
struct Check
{
  double MinCoverage = 0.01;       ///< Image: the fraction of pixels the volume must cover
  bool CompareStock = false;       ///< Image: RMSE against stock must be below StockTolerance
  double StockTolerance = 8.0;     ///< in 1/255
  const Frame* Reference = nullptr; ///< Image: RMSE against this must be below ReferenceTolerance
  double ReferenceTolerance = 2.0;
  std::string MustSay;             ///< Error/Message: words the message must hold
};

/// A check that also holds the image against the stock GPU ray caster's.
Check AgainstStock();

/// A check that holds the image against `reference` (which must outlive the check).
Check AgainstReference(
  const Frame& reference, double tolerance = Check().ReferenceTolerance);

/// Renders and judges the scene as the expectation says.
Outcome Judge(Scene& scene, Expect expect, const Check& check = Check());

/// Judges a frame already rendered (messages as recorded so far).
Outcome JudgeFrame(Scene& scene, const Frame& frame, Expect expect, const Check& check);

/**
 * Judges a frame of the scene (after changes) against a fresh scene of what it
 * now shows, rendered from the same camera: an Image within 0.5/255 of it.
 */
Outcome JudgeAgainstFresh(Scene& scene, const Frame& frame, Scene& fresh);

/// The first error, else the first warning, else "".
std::string FirstMessage();

/// Marschner-Lobb n^3 on [-1,1]^3 (float, values in [0,1]) as the scenes' default input.
vtkSmartPointer<vtkImageData> MakeVolume(int n = 33, int scalarType = 10 /* VTK_FLOAT */);

/// An image of the given dimensions: a smooth blob plus a ramp along x (float "values" in [0,1]), spacing 1.
vtkSmartPointer<vtkImageData> MakeBlob(int nx, int ny, int nz, int scalarType = 10);

/// Outcome helpers.
Outcome Ok(const std::string& message);
Outcome Fail(const std::string& kind, const std::string& message);
std::string Format(const char* format, ...);
} // namespace stress

/// Registers the function `Stress_<group>_<name>` as case "<group>.<name>".
#define STRESS_CASE(group, name)                                                                   \
  static stress::Outcome Stress_##group##_##name();                                               \
  static stress::Register StressRegister_##group##_##name(#group, #name, Stress_##group##_##name); \
  static stress::Outcome Stress_##group##_##name()

/// As STRESS_CASE, left out of the quick (ctest) subset.
#define STRESS_SLOW_CASE(group, name)                                                              \
  static stress::Outcome Stress_##group##_##name();                                               \
  static stress::Register StressRegister_##group##_##name(                                        \
    #group, #name, Stress_##group##_##name, true);                                                 \
  static stress::Outcome Stress_##group##_##name()

#endif
