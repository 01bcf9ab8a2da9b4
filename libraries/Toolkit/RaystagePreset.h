/**
 * @file RaystagePreset.h
 * @brief Colour maps and opacity functions saved by ParaView as preset JSON
 * (the colour map editor's "Save to preset" / "Export"), as a volume property.
 *
 * A preset file is a JSON list of objects (a single object is taken too), each
 * with "Name", "ColorSpace" ("RGB", "HSV", "Lab", "Diverging",
 * "Lab/CIEDE2000", "Step"), "RGBPoints" [x, r, g, b, ...] and, when the
 * opacity was saved with it, "Points" [x, opacity, midpoint, sharpness, ...];
 * optionally "NanColor" [r, g, b]. The points are data values.
 */
#ifndef RaystagePreset_h
#define RaystagePreset_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkVolumeProperty;

namespace raystage_toolkit
{
/// One preset of a ParaView preset file.
struct ParaViewPreset
{
  std::string Path; // the file it came from
  std::string Name;
  std::string ColorSpace = "RGB";
  std::vector<double> RGBPoints;     // x, r, g, b per point, x ascending
  std::vector<double> OpacityPoints; // x, opacity, midpoint, sharpness per point; may be empty
  bool HasNanColor = false;
  double NanColor[3] = { 0.0, 0.0, 0.0 };
  int PresetsInFile = 0; // the first is used
};

/**
 * Reads the first preset of a ParaView preset JSON file. False with `error`
 * set when the file is missing, not JSON, or its first preset has no usable
 * "RGBPoints" (an indexed/categorical preset), malformed "Points", or an
 * unknown colour space.
 */
bool ReadParaViewPreset(const std::string& path, ParaViewPreset& preset, std::string& error);

/**
 * The preset as a volume property for `image` (linear interpolation, no
 * shading, the given opacity unit distance). The points are used as the data
 * values they are when the preset's range (of its colour and opacity points)
 * lies within the image's scalar range (1% slack each side) and spans at least
 * a tenth of it; otherwise both functions are rescaled linearly from the
 * preset's range to the data range. Without "Points" the opacity is ParaView's
 * default ramp, 0 to 1 over the range. `description` (if given) says which.
 */
vtkSmartPointer<vtkVolumeProperty> MakePresetProperty(const ParaViewPreset& preset,
  vtkImageData* image, double unitDistance, std::string* description = nullptr);
} // namespace raystage_toolkit

#endif
