/**
 * @file RaystageTestUtilities.h
 * @brief Test-only helpers of the C++ tests (error watching, baselines, test
 * shaders, the shared real volumes), over RaystageToolkit.
 *
 * Namespace raystage_test also makes the toolkit's names (raystage_toolkit:
 * volumes, properties, scenes, captures, float framebuffer, timing) available
 * as raystage_test::..., so the tests use one prefix.
 */
#ifndef RaystageTestUtilities_h
#define RaystageTestUtilities_h

#include "RaystageToolkit.h"

#include "vtkNew.h"
#include "vtkRaystageMapper.h" // InputScene::Mapper
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkFloatArray;
class vtkImageData;
class vtkObject;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace raystage_test
{
using namespace raystage_toolkit;

/**
 * Counts the ErrorEvents of the objects it watches and keeps their text (the
 * last one and all of them), so tests can check what was reported.
 */
class ErrorWatcher
{
public:
  ErrorWatcher();
  /// Watches `object` from the start.
  explicit ErrorWatcher(vtkObject* object);
  ~ErrorWatcher();
  ErrorWatcher(const ErrorWatcher&) = delete;
  void operator=(const ErrorWatcher&) = delete;

  void Watch(vtkObject* object);
  /// Counts the object's WarningEvents instead.
  void WatchWarnings(vtkObject* object);
  void Reset();

  int Count = 0;
  std::string Last;
  std::string All;

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData);
  vtkNew<vtkCallbackCommand> Callback;
};

/**
 * A Raystage mapper over Marschner-Lobb n^3 in RenderVolumeScene (size x size,
 * orbited 30 and 20 degrees), its errors watched: the scene of the tests that
 * give the mapper shaders of their own, broken ones too.
 */
struct WatchedScene
{
  vtkNew<vtkRaystageMapper> Mapper;
  ErrorWatcher Errors;
  vtkSmartPointer<vtkRenderWindow> Window;

  WatchedScene(int n, int size);
};

/**
 * The renderer showing only the volume, the camera in front of it
 * (FrameCameraFromFront, orbited 30 and 20 degrees): the window's capture.
 */
vtkSmartPointer<vtkImageData> CaptureAlone(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume);

/// Captures of one view with empty-space skipping off and on, and each frame's statistics.
struct SkippingOffAndOn
{
  vtkSmartPointer<vtkImageData> Off;
  vtkSmartPointer<vtkImageData> On;
  vtkRaystageFrameStatistics StatisticsOff;
  vtkRaystageFrameStatistics StatisticsOn;
};

/// Captures the window with the mapper's empty-space skipping off, then on (left on).
SkippingOffAndOn CaptureSkippingOffAndOn(vtkRenderWindow* window, vtkRaystageMapper* mapper);

/// The volume a scene of RenderVolumeScene (or any one-volume window) shows.
vtkVolume* SceneVolume(vtkRenderWindow* window);

/// The camera inside the [-1,1]^3 test volumes, looking across it (60 degree view).
void PlaceCameraInside(vtkRenderer* renderer);

/**
 * Renders a volume mapper over Marschner-Lobb data in a square window, the
 * camera orbited by (azimuth, elevation); what the regression tests share.
 */
vtkSmartPointer<vtkRenderWindow> RenderVolumeScene(
  vtkVolumeMapper* mapper, vtkImageData* image, int size, double azimuth, double elevation);

/// Raystage drawing an image with a property, as a volume prop.
struct RaystageVolume
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkRaystageMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
};

/// Marschner-Lobb n^3 (float, MakeMarschnerLobb) with MakeProperty(0, 1, unitDistance).
RaystageVolume MakeMarschnerLobbVolume(int n, double unitDistance);

/**
 * A width x height window (MakeWindow) reading a float framebuffer
 * (UseFloatFramebuffer) that shows the volume, the camera framed and orbited
 * by (azimuth, elevation); its renderer in `renderer`.
 */
vtkSmartPointer<vtkRenderWindow> MakeFloatScene(vtkVolume* volume, int width, int height,
  double azimuth, double elevation, vtkRenderer** renderer);

/**
 * Compares a capture with testing/baselines/<name>.png: returns the RMSE in
 * units of 1/255, or -1 when the baseline is missing or of another size. The
 * capture is always written to <name>.png in the working directory, so a new
 * or changed baseline can be looked at and copied in.
 */
double CompareWithBaseline(vtkImageData* capture, const std::string& name);

/// One of the real volumes of ../shared/data, with a transfer function over its range.
struct SharedVolume
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
};

/**
 * The shared real volumes that are present and readable (a line is printed for
 * each one skipped), each with MakeProperty over its scalar range and a unit
 * distance of two of its smallest spacings.
 */
std::vector<SharedVolume> LoadSharedVolumes(const std::string& directory);

/**
 * One Raystage mapper in a 200 x 200 window (MakeWindow's background) that
 * renders each input it is given alone, with MakeProperty(lo, hi, 0.1), from
 * one camera (+z at 5, orbited 25 and 15 degrees): the input-type tests' scene.
 */
struct InputScene
{
  vtkNew<vtkRaystageMapper> Mapper;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkVolume> Volume;

  InputScene();
  /// Renders image with the transfer function over [lo, hi]; the capture.
  vtkSmartPointer<vtkImageData> Render(vtkImageData* image, double lo, double hi);
};

/// A float array (name may be null) of tuples x components values, all `value`.
vtkSmartPointer<vtkFloatArray> MakeConstantArray(
  const char* name, int components, vtkIdType tuples, float value);

/// An opaque sphere (vtkSphereSource, resolution in theta and phi) as an actor.
vtkSmartPointer<vtkActor> MakeSphereActor(
  double x, double y, double z, double radius, int resolution);

/// The text of testing/glsl/<name> (GLSL the tests feed to overrides), or "".
std::string ReadTestShader(const std::string& name);
} // namespace raystage_test

#endif
