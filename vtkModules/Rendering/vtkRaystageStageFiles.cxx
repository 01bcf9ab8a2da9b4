// VTK-HeaderTest-Exclude: vtkRaystageStageFiles.cxx
#include "vtkRaystageStageFiles.h"

#include "ExrImageIO.h" // RaystageCore
#include "vtkRaystageMapper.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace
{
// R of a scalar stage between lo and hi through dark blue, blue, cyan, yellow, white.
void Ramp(double x, unsigned char rgb[3])
{
  static const double stops[5][3] = { { 0.05, 0.03, 0.25 }, { 0.1, 0.3, 0.9 },
    { 0.1, 0.85, 0.9 }, { 0.95, 0.9, 0.15 }, { 1.0, 1.0, 1.0 } };
  const double s = std::min(std::max(x, 0.0), 1.0) * 4.0;
  const int i = std::min(static_cast<int>(s), 3);
  const double f = s - i;
  for (int c = 0; c < 3; ++c)
  {
    const double v = stops[i][c] + f * (stops[i + 1][c] - stops[i][c]);
    rgb[c] = static_cast<unsigned char>(std::lround(255.0 * v));
  }
}

unsigned char Byte(float v)
{
  const double clamped = std::isfinite(v) ? std::min(std::max(static_cast<double>(v), 0.0), 1.0) : 0.0;
  return static_cast<unsigned char>(std::lround(255.0 * clamped));
}

// The finite range of R over the pixels with A > 0; false when there are none.
bool WrittenRange(const float* rgba, vtkIdType pixels, double range[2])
{
  range[0] = std::numeric_limits<double>::max();
  range[1] = -range[0];
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const float r = rgba[4 * p];
    if (rgba[4 * p + 3] > 0.0f && std::isfinite(r))
    {
      range[0] = std::min(range[0], static_cast<double>(r));
      range[1] = std::max(range[1], static_cast<double>(r));
    }
  }
  return range[0] <= range[1];
}

raystage::FloatImage ToFloatImage(vtkImageData* stage)
{
  raystage::FloatImage image;
  vtkFloatArray* rgba = vtkFloatArray::SafeDownCast(stage->GetPointData()->GetArray("RGBA"));
  int dims[3];
  stage->GetDimensions(dims);
  if (rgba && rgba->GetNumberOfComponents() == 4 &&
    rgba->GetNumberOfTuples() == static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    image = raystage::FloatImage(dims[0], dims[1]);
    std::memcpy(image.Pixels.data(), rgba->GetPointer(0), sizeof(float) * image.Pixels.size());
  }
  return image;
}
} // namespace

namespace raystage_toolkit
{
bool IsColourStage(int stage)
{
  return stage == vtkRaystageMapper::STAGE_PROXY_GEOMETRY ||
    stage == vtkRaystageMapper::STAGE_ENTRY_POINTS ||
    stage == vtkRaystageMapper::STAGE_EXIT_POINTS || stage == vtkRaystageMapper::STAGE_FINAL_COLOUR;
}

vtkImageData* NewStagePicture(vtkImageData* stage, bool colour)
{
  vtkFloatArray* rgba =
    stage ? vtkFloatArray::SafeDownCast(stage->GetPointData()->GetArray("RGBA")) : nullptr;
  if (!rgba || rgba->GetNumberOfComponents() != 4)
  {
    return nullptr;
  }
  const vtkIdType pixels = rgba->GetNumberOfTuples();
  const float* in = rgba->GetPointer(0);
  double range[2] = { 0.0, 1.0 };
  const bool any = colour || WrittenRange(in, pixels, range);
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(pixels);
  unsigned char* out = rgb->GetPointer(0);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const float* texel = in + 4 * p;
    unsigned char* pixel = out + 3 * p;
    if (colour)
    {
      pixel[0] = Byte(texel[0]);
      pixel[1] = Byte(texel[1]);
      pixel[2] = Byte(texel[2]);
    }
    else if (any && texel[3] > 0.0f && std::isfinite(texel[0]))
    {
      Ramp(range[1] > range[0] ? (texel[0] - range[0]) / span : 1.0, pixel);
    }
    else
    {
      pixel[0] = pixel[1] = pixel[2] = 48; // not written
    }
  }
  vtkImageData* picture = vtkImageData::New();
  picture->SetDimensions(stage->GetDimensions());
  picture->GetPointData()->SetScalars(rgb);
  return picture;
}

bool WriteStages(vtkRaystageMapper* mapper, const std::string& folder, std::string& error)
{
  if (!mapper || !mapper->GetStageImage(0))
  {
    error = "no stages captured yet (vtkRaystageMapper::CaptureStages, then render)";
    return false;
  }
  if (folder.empty() || !vtksys::SystemTools::MakeDirectory(folder))
  {
    error = "cannot make the folder '" + folder + "'";
    return false;
  }
  for (int stage = 0; stage < vtkRaystageMapper::NUMBER_OF_STAGES; ++stage)
  {
    vtkImageData* image = mapper->GetStageImage(stage);
    const std::string base = folder + "/" + vtkRaystageMapper::GetStageName(stage);
    const raystage::FloatImage floats = ToFloatImage(image);
    if (floats.IsEmpty() || !raystage::WriteExr(base + ".exr", floats, &error))
    {
      error = base + ".exr: " + (error.empty() ? "no RGBA float array" : error);
      return false;
    }
    vtkImageData* picture = NewStagePicture(image, IsColourStage(stage));
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((base + ".png").c_str());
    writer->SetInputData(picture);
    writer->Write();
    picture->Delete();
    if (writer->GetErrorCode() != 0)
    {
      error = "cannot write " + base + ".png";
      return false;
    }
  }
  return true;
}
} // namespace raystage_toolkit
