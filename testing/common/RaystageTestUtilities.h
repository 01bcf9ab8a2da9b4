/**
 * @file RaystageTestUtilities.h
 * @brief Scenes, volumes and image comparison shared by the C++ tests and the demo.
 */
#ifndef RaystageTestUtilities_h
#define RaystageTestUtilities_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkImageData;
class vtkObject;
class vtkRaystageMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace raystage_test
{
/// Marschner-Lobb sampled at n^3 points on [-1,1]^3 (float, values in [0,1]).
vtkSmartPointer<vtkImageData> MakeMarschnerLobb(int n, int scalarType = 10 /* VTK_FLOAT */,
  double valueScale = 1.0, double valueShift = 0.0);

/// f sampled at n^3 points on [-1,1]^3 (float scalars).
vtkSmartPointer<vtkImageData> MakeAnalyticVolume(int n, const std::function<double(const double x[3])>& f);

/// A colour/opacity transfer function over [lo, hi] with a few features.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(double lo, double hi, double unitDistance);

/// An off-screen-capable window of the given size with one renderer.
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height, vtkRenderer** renderer);

/// A volume prop using mapper and property.
vtkSmartPointer<vtkVolume> MakeVolume(vtkVolumeMapper* mapper, vtkVolumeProperty* property);

/**
 * Counts the ErrorEvents of the objects it watches and keeps their text (the
 * last one and all of them), so tests can check what was reported.
 */
class ErrorWatcher
{
public:
  ErrorWatcher();
  ~ErrorWatcher();
  ErrorWatcher(const ErrorWatcher&) = delete;
  void operator=(const ErrorWatcher&) = delete;

  void Watch(vtkObject* object);
  void Reset();

  int Count = 0;
  std::string Last;
  std::string All;

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData);
  vtkNew<vtkCallbackCommand> Callback;
};

/// The volume a scene of RenderVolumeScene (or any one-volume window) shows.
vtkVolume* SceneVolume(vtkRenderWindow* window);

/// Resets the camera on the visible props, then orbits it (degrees).
void FrameCamera(vtkRenderer* renderer, double azimuth, double elevation);

/// The camera inside the [-1,1]^3 test volumes, looking across it (60 degree view).
void PlaceCameraInside(vtkRenderer* renderer);

/// VTK's stock GPU ray caster at a fixed sample distance (no auto adjustment).
vtkSmartPointer<vtkVolumeMapper> MakeStockMapper(vtkImageData* image, double sampleDistance);

/// Raystage and the stock GPU ray caster on one image and property, at the same
/// sampling (samplesPerVoxel along a ray = spacing / samplesPerVoxel for the stock).
struct ComparedVolumes
{
  vtkSmartPointer<vtkRaystageMapper> Raystage;
  vtkSmartPointer<vtkVolume> RaystageVolume;
  vtkSmartPointer<vtkVolume> StockVolume;
};
ComparedVolumes MakeComparedVolumes(
  vtkImageData* image, vtkVolumeProperty* property, double samplesPerVoxel);

/**
 * Renders a volume mapper over Marschner-Lobb data in a square window, the
 * camera orbited by (azimuth, elevation); what the regression tests share.
 */
vtkSmartPointer<vtkRenderWindow> RenderVolumeScene(
  vtkVolumeMapper* mapper, vtkImageData* image, int size, double azimuth, double elevation);

/// Renders and reads the window back as RGB.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);

/// Root-mean-square difference of two RGB captures, in units of 1/255.
double RMSE255(vtkImageData* a, vtkImageData* b);

/// The RGB of the centre pixel of a capture (0-255).
void CenterPixel(vtkImageData* image, double rgb[3]);

/// Mean of all channels (to tell an image from a blank one), in units of 1/255.
double MeanDifferenceFrom(vtkImageData* image, const double rgb[3]);

/// Median milliseconds per frame over `frames` renders (glFinish'd), after one warm-up render.
double MillisecondsPerFrame(vtkRenderWindow* window, int frames, bool warmUp = true);

/// Writes a capture as PNG.
void WritePNG(vtkImageData* image, const std::string& path);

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
 * The shared real volumes that are present (a line is printed for each one
 * absent), each with MakeProperty over its scalar range and a unit distance of
 * two of its smallest spacings.
 */
std::vector<SharedVolume> LoadSharedVolumes(const std::string& directory);

/// A volume from a .vti, .mhd or legacy .vtk file (empty image if unreadable).
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path);

/// The text of testing/glsl/<name> (GLSL the tests feed to overrides), or "".
std::string ReadTestShader(const std::string& name);

/// The shared real data folder (../shared/data next to the checkout), or "" if absent.
std::string SharedDataDirectory();
} // namespace raystage_test

#endif
