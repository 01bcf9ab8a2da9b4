#include "RaystagePreset.h"

#include "RaystageProperties.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"
#include "vtk_jsoncpp.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace raystage_toolkit
{
namespace
{
// A JSON array of numbers whose length is a multiple of `stride` (> 0 entries); false otherwise.
bool ReadNumbers(const Json::Value& value, std::size_t stride, std::vector<double>& out)
{
  out.clear();
  if (!value.isArray() || value.empty() || value.size() % stride != 0)
  {
    return false;
  }
  for (const Json::Value& v : value)
  {
    if (!v.isNumeric() || !std::isfinite(v.asDouble()))
    {
      return false;
    }
    out.push_back(v.asDouble());
  }
  return true;
}

// True when the x of each point (every `stride`-th number) does not decrease.
bool Ascending(const std::vector<double>& points, std::size_t stride)
{
  for (std::size_t i = stride; i < points.size(); i += stride)
  {
    if (points[i] < points[i - stride])
    {
      return false;
    }
  }
  return true;
}

// The JSON document of a file, or false with `error`.
bool ParseFile(const std::string& path, Json::Value& root, std::string& error)
{
  std::ifstream file(path);
  if (!file)
  {
    error = "cannot open " + path;
    return false;
  }
  Json::CharReaderBuilder builder;
  std::string why;
  if (!Json::parseFromStream(builder, file, &root, &why))
  {
    error = path + " is not JSON: " + why;
    return false;
  }
  return true;
}

// Fills the preset from one preset object; false with `error` when unusable.
bool ReadPresetObject(const Json::Value& object, ParaViewPreset& preset, std::string& error)
{
  preset.Name = object.get("Name", "").asString();
  preset.ColorSpace = object.get("ColorSpace", "RGB").asString();
  if (!ReadNumbers(object["RGBPoints"], 4, preset.RGBPoints) || !Ascending(preset.RGBPoints, 4))
  {
    error = object.isMember("IndexedColors")
      ? "an indexed (categorical) colour map; Raystage needs \"RGBPoints\""
      : "\"RGBPoints\" must be a non-empty list of x, r, g, b numbers, x ascending";
    return false;
  }
  if (object.isMember("Points") &&
    (!ReadNumbers(object["Points"], 4, preset.OpacityPoints) ||
      !Ascending(preset.OpacityPoints, 4)))
  {
    error = "\"Points\" (opacity) must be a list of x, opacity, midpoint, sharpness numbers, "
            "x ascending";
    return false;
  }
  std::vector<double> nan;
  preset.HasNanColor = ReadNumbers(object["NanColor"], 3, nan) && nan.size() == 3;
  std::copy(nan.begin(), nan.begin() + (preset.HasNanColor ? 3 : 0), preset.NanColor);
  return true;
}

// The colour-space names ParaView writes, as vtkColorTransferFunction's constants.
int ColorSpaceOf(const std::string& name)
{
  static const std::map<std::string, int> spaces = { { "RGB", VTK_CTF_RGB },
    { "HSV", VTK_CTF_HSV }, { "Lab", VTK_CTF_LAB }, { "CIELAB", VTK_CTF_LAB },
    { "Diverging", VTK_CTF_DIVERGING }, { "Lab/CIEDE2000", VTK_CTF_LAB_CIEDE2000 },
    { "Step", VTK_CTF_STEP } };
  auto it = spaces.find(name);
  return it == spaces.end() ? -1 : it->second;
}

// The smallest and largest x of the preset's colour and opacity points.
void PresetRange(const ParaViewPreset& preset, double range[2])
{
  range[0] = range[1] = preset.RGBPoints[0];
  for (const std::vector<double>* points : { &preset.RGBPoints, &preset.OpacityPoints })
  {
    for (std::size_t i = 0; i < points->size(); i += 4)
    {
      range[0] = std::min(range[0], (*points)[i]);
      range[1] = std::max(range[1], (*points)[i]);
    }
  }
}

// Whether the preset's values are used as they are on data of range `data` (see the header).
bool FitsDataRange(const double preset[2], const double data[2])
{
  const double width = data[1] - data[0];
  const double slack = 0.01 * width;
  return preset[0] >= data[0] - slack && preset[1] <= data[1] + slack &&
    preset[1] - preset[0] >= 0.1 * width;
}
} // namespace

bool ReadParaViewPreset(const std::string& path, ParaViewPreset& preset, std::string& error)
{
  Json::Value root;
  if (!ParseFile(path, root, error))
  {
    return false;
  }
  const bool list = root.isArray();
  if ((list && (root.empty() || !root[0].isObject())) || (!list && !root.isObject()))
  {
    error = path + ": expected a list of preset objects (ParaView's preset JSON)";
    return false;
  }
  preset = ParaViewPreset();
  preset.Path = path;
  preset.PresetsInFile = list ? static_cast<int>(root.size()) : 1;
  if (!ReadPresetObject(list ? root[0] : root, preset, error))
  {
    error = path + ": " + error;
    return false;
  }
  if (ColorSpaceOf(preset.ColorSpace) < 0)
  {
    error = path + ": unknown \"ColorSpace\" " + preset.ColorSpace +
      " (RGB, HSV, Lab, Diverging, Lab/CIEDE2000, Step)";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkVolumeProperty> MakePresetProperty(const ParaViewPreset& preset,
  vtkImageData* image, double unitDistance, std::string* description)
{
  double data[2] = { 0.0, 1.0 };
  image->GetPointData()->GetScalars()->GetFiniteRange(data, 0);
  data[1] = data[1] > data[0] ? data[1] : data[0] + 1.0;
  double range[2];
  PresetRange(preset, range);
  const bool fits = FitsDataRange(range, data);
  const double scale =
    fits || range[1] == range[0] ? 1.0 : (data[1] - data[0]) / (range[1] - range[0]);
  const double shift = fits ? 0.0 : data[0] - range[0] * scale;
  auto at = [&](double x) { return x * scale + shift; };
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpace(ColorSpaceOf(preset.ColorSpace));
  const std::vector<double>& c = preset.RGBPoints;
  for (std::size_t i = 0; i < c.size(); i += 4)
  {
    color->AddRGBPoint(at(c[i]), c[i + 1], c[i + 2], c[i + 3]);
  }
  if (preset.HasNanColor)
  {
    color->SetNanColor(preset.NanColor[0], preset.NanColor[1], preset.NanColor[2]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  const std::vector<double>& o = preset.OpacityPoints;
  for (std::size_t i = 0; i < o.size(); i += 4)
  {
    opacity->AddPoint(at(o[i]), o[i + 1], o[i + 2], o[i + 3]);
  }
  if (o.empty())
  {
    opacity->AddPoint(at(range[0]), 0.0);
    opacity->AddPoint(at(range[1]), 1.0);
  }
  if (description)
  {
    std::ostringstream s;
    s << "ParaView preset \"" << preset.Name << "\" (" << preset.Path << ", " << preset.ColorSpace
      << ", " << c.size() / 4 << " colour and " << o.size() / 4 << " opacity points"
      << (o.empty() ? ": none saved, so ParaView's default ramp 0 to 1" : "") << ") ";
    if (fits)
    {
      s << "at its own data values [" << range[0] << ", " << range[1] << "]";
    }
    else
    {
      s << "rescaled from its range [" << range[0] << ", " << range[1] << "] to the data range ["
        << data[0] << ", " << data[1] << "] (the preset's range does not fit the data)";
    }
    s << ", unit distance " << unitDistance;
    *description = s.str();
  }
  return MakeProperty(color, opacity, unitDistance);
}
} // namespace raystage_toolkit
