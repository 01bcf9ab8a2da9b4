// VTK-HeaderTest-Exclude: vtkRaystageStageFiles.cxx
#include "vtkRaystageStageFiles.h"

#include "ExrImageIO.h" // RaystageCore
#include "StageView.h"  // RaystageCore: the inspector's view of a stage
#include "vtkRaystageMapper.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace
{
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
  const char* name = vtkRaystageMapper::GetStageName(stage);
  return name && raystage::IsColourStage(name); // the inspector's rule (StageView.h)
}

vtkFloatArray* GetStageRGBA(vtkImageData* stage, int dims[3])
{
  vtkFloatArray* rgba =
    stage ? vtkFloatArray::SafeDownCast(stage->GetPointData()->GetArray("RGBA")) : nullptr;
  dims[0] = dims[1] = dims[2] = 0;
  if (stage)
  {
    stage->GetDimensions(dims);
  }
  const bool fits = rgba && rgba->GetNumberOfComponents() == 4 &&
    rgba->GetNumberOfTuples() == static_cast<vtkIdType>(dims[0]) * dims[1];
  return fits ? rgba : nullptr;
}

vtkImageData* NewStagePicture(vtkImageData* stage, bool colour)
{
  int dims[3];
  vtkFloatArray* rgba = GetStageRGBA(stage, dims);
  if (!rgba)
  {
    return nullptr;
  }
  // The inspector's Auto view (raystage::StageToDisplay: row 0 at the top).
  const raystage::StageChannel channel =
    colour ? raystage::StageChannel::RGB : raystage::StageChannel::R;
  const std::size_t pixels = static_cast<std::size_t>(dims[0]) * dims[1];
  const raystage::ChannelRange range =
    raystage::DisplayRange(rgba->GetPointer(0), pixels, channel);
  std::vector<unsigned char> display(4 * pixels);
  raystage::StageToDisplay(rgba->GetPointer(0), dims[0], dims[1], channel, range, display.data());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(pixels));
  for (int y = 0; y < dims[1]; ++y)
  {
    const unsigned char* row =
      display.data() + 4 * static_cast<std::size_t>(dims[1] - 1 - y) * dims[0];
    unsigned char* out = rgb->GetPointer(3 * static_cast<vtkIdType>(y) * dims[0]);
    for (int x = 0; x < dims[0]; ++x)
    {
      std::copy(row + 4 * x, row + 4 * x + 3, out + 3 * x);
    }
  }
  vtkImageData* picture = vtkImageData::New();
  picture->SetDimensions(dims[0], dims[1], 1);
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
  std::vector<vtkImageData*> stages;
  for (int stage = 0; stage < vtkRaystageMapper::NUMBER_OF_STAGES; ++stage)
  {
    stages.push_back(mapper->GetStageImage(stage));
  }
  return WriteStageImages(stages, folder, error);
}

bool WriteStageImages(
  const std::vector<vtkImageData*>& stages, const std::string& folder, std::string& error)
{
  if (stages.size() != static_cast<std::size_t>(vtkRaystageMapper::NUMBER_OF_STAGES))
  {
    error = "expected " + std::to_string(vtkRaystageMapper::NUMBER_OF_STAGES) +
      " stage images, got " + std::to_string(stages.size());
    return false;
  }
  if (folder.empty() || !vtksys::SystemTools::MakeDirectory(folder))
  {
    error = "cannot make the folder '" + folder + "'";
    return false;
  }
  for (int stage = 0; stage < vtkRaystageMapper::NUMBER_OF_STAGES; ++stage)
  {
    vtkImageData* image = stages[stage];
    const std::string base = folder + "/" + vtkRaystageMapper::GetStageName(stage);
    const raystage::FloatImage floats =
      image ? ToFloatImage(image) : raystage::FloatImage();
    if (floats.IsEmpty() || !raystage::WriteExr(base + ".exr", floats, &error))
    {
      error = base + ".exr: " + (error.empty() ? "no RGBA float array" : error);
      return false;
    }
    vtkSmartPointer<vtkImageData> picture =
      vtkSmartPointer<vtkImageData>::Take(NewStagePicture(image, IsColourStage(stage)));
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((base + ".png").c_str());
    writer->SetInputData(picture);
    if (picture)
    {
      writer->Write();
    }
    if (!picture || writer->GetErrorCode() != 0)
    {
      error = "cannot write " + base + ".png";
      return false;
    }
  }
  return true;
}
} // namespace raystage_toolkit
