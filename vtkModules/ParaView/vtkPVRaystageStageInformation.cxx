#include "vtkPVRaystageStageInformation.h"

#include "vtkRaystageMapper.h"
#include "vtkRaystageVolumeRepresentation.h"

#include "vtkClientServerStream.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiProcessStream.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <string>

static_assert(vtkPVRaystageStageInformation::NumberOfStages == vtkRaystageMapper::NUMBER_OF_STAGES,
  "the information carries every stage of the mapper");

vtkStandardNewMacro(vtkPVRaystageStageInformation);

namespace
{
/// The stage's float RGBA array when it has 4 components per pixel of its dimensions, else nullptr.
vtkFloatArray* StageRGBA(vtkImageData* image, int& width, int& height)
{
  width = height = 0;
  vtkFloatArray* rgba =
    image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA")) : nullptr;
  if (!rgba)
  {
    return nullptr;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return nullptr;
  }
  width = dims[0];
  height = dims[1];
  return rgba;
}

/// An empty stage image of width x height with its "RGBA" array allocated.
vtkSmartPointer<vtkImageData> NewStageImage(int width, int height)
{
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->GetPointData()->AddArray(rgba);
  return image;
}

/// The stage at sentWidth x sentHeight: each pixel the source pixel under its centre.
vtkSmartPointer<vtkImageData> ReducedStage(
  const float* source, int width, int height, int sentWidth, int sentHeight)
{
  vtkSmartPointer<vtkImageData> image = NewStageImage(sentWidth, sentHeight);
  float* target =
    vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA"))->GetPointer(0);
  for (int j = 0; j < sentHeight; ++j)
  {
    const int y = std::min(height - 1, static_cast<int>((j + 0.5) * height / sentHeight));
    for (int i = 0; i < sentWidth; ++i)
    {
      const int x = std::min(width - 1, static_cast<int>((i + 0.5) * width / sentWidth));
      std::copy_n(source + 4 * (static_cast<vtkIdType>(y) * width + x), 4,
        target + 4 * (static_cast<vtkIdType>(j) * sentWidth + i));
    }
  }
  return image;
}

/// Whether 4 floats per pixel of width x height fit the stream's int array length.
bool FitsStream(int width, int height)
{
  return static_cast<vtkTypeInt64>(width) * height * 4 <= std::numeric_limits<int>::max();
}
} // namespace

vtkPVRaystageStageInformation::vtkPVRaystageStageInformation()
{
  this->RootOnly = 1; // rank 0's images: those of the frame the client shows
  this->Clear();
}

vtkPVRaystageStageInformation::~vtkPVRaystageStageInformation() = default;

void vtkPVRaystageStageInformation::Clear()
{
  this->CaptureCount = 0;
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    this->Names[stage] = vtkRaystageMapper::GetStageName(stage);
    this->Images[stage] = nullptr;
    this->FullSizes[stage][0] = this->FullSizes[stage][1] = 0;
  }
}

void vtkPVRaystageStageInformation::SetStageRequest(int stage, int maximumSize)
{
  if (stage >= 0 && stage < NumberOfStages)
  {
    this->Requests[stage] = std::max(NotSent, maximumSize);
  }
}

int vtkPVRaystageStageInformation::GetStageRequest(int stage) const
{
  return stage >= 0 && stage < NumberOfStages ? this->Requests[stage] : NotSent;
}

void vtkPVRaystageStageInformation::SetAllStageRequests(int maximumSize)
{
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    this->SetStageRequest(stage, maximumSize);
  }
}

void vtkPVRaystageStageInformation::CopyParametersToStream(vtkMultiProcessStream& stream)
{
  stream << NumberOfStages;
  for (int request : this->Requests)
  {
    stream << request;
  }
}

void vtkPVRaystageStageInformation::CopyParametersFromStream(vtkMultiProcessStream& stream)
{
  int stages = 0;
  stream >> stages;
  for (int stage = 0; stage < stages; ++stage)
  {
    int request = FullFloats;
    stream >> request;
    this->SetStageRequest(stage, request);
  }
}

void vtkPVRaystageStageInformation::GetStageFullSize(int stage, int size[2]) const
{
  const bool valid = stage >= 0 && stage < NumberOfStages;
  size[0] = valid ? this->FullSizes[stage][0] : 0;
  size[1] = valid ? this->FullSizes[stage][1] : 0;
}

void vtkPVRaystageStageInformation::SentSize(
  int stage, int width, int height, int& sentWidth, int& sentHeight) const
{
  const int request = this->Requests[stage];
  sentWidth = request == NotSent ? 0 : width;
  sentHeight = request == NotSent ? 0 : height;
  const int longer = std::max(width, height);
  if (request > 0 && longer > request)
  {
    sentWidth = std::max(1, static_cast<int>(std::lround(static_cast<double>(width) * request / longer)));
    sentHeight =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(height) * request / longer)));
  }
}

void vtkPVRaystageStageInformation::CopyFromObject(vtkObject* object)
{
  this->Clear();
  vtkRaystageMapper* mapper = vtkRaystageMapper::SafeDownCast(object);
  if (auto* representation = vtkRaystageVolumeRepresentation::SafeDownCast(object))
  {
    mapper = representation->GetRaystageMapper();
  }
  if (!mapper)
  {
    vtkErrorMacro(<< "Raystage stage information: expected a vtkRaystageVolumeRepresentation or "
                     "a vtkRaystageMapper, got "
                  << (object ? object->GetClassName() : "nullptr"));
    return;
  }
  this->CopyFromMapper(mapper);
}

void vtkPVRaystageStageInformation::CopyFromMapper(vtkRaystageMapper* mapper)
{
  this->CaptureCount = mapper->GetStageCaptureCount();
  vtkTypeUInt64 bytes = 0;
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    int width = 0, height = 0, sentWidth = 0, sentHeight = 0;
    if (StageRGBA(mapper->GetStageImage(stage), width, height))
    {
      this->SentSize(stage, width, height, sentWidth, sentHeight);
      bytes += vtkTypeUInt64(16) * sentWidth * sentHeight;
    }
  }
  if (bytes > MaximumPixelBytes)
  {
    vtkErrorMacro(<< "Raystage stage information: the capture's " << (bytes >> 20)
                  << " MiB of float images exceed the " << (MaximumPixelBytes >> 20)
                  << " MiB one gather carries; use a smaller view, or StageExportDirectory to "
                     "write the stages on the server.");
    return;
  }
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    int width = 0, height = 0, sentWidth = 0, sentHeight = 0;
    vtkFloatArray* rgba = StageRGBA(mapper->GetStageImage(stage), width, height);
    if (!rgba)
    {
      continue; // no capture yet, or an empty stage
    }
    this->FullSizes[stage][0] = width;
    this->FullSizes[stage][1] = height;
    this->SentSize(stage, width, height, sentWidth, sentHeight);
    if (sentWidth > 0 && sentHeight > 0)
    {
      this->Images[stage] =
        ReducedStage(rgba->GetPointer(0), width, height, sentWidth, sentHeight);
    }
  }
}

void vtkPVRaystageStageInformation::AddInformation(vtkPVInformation* info)
{
  auto* other = vtkPVRaystageStageInformation::SafeDownCast(info);
  if (!other || other->CaptureCount < this->CaptureCount)
  {
    return;
  }
  const bool newer = other->CaptureCount > this->CaptureCount;
  this->CaptureCount = other->CaptureCount;
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    if (newer || !this->Images[stage])
    {
      this->Images[stage] = other->Images[stage];
      std::copy_n(other->FullSizes[stage], 2, this->FullSizes[stage]);
    }
  }
}

void vtkPVRaystageStageInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << this->CaptureCount << NumberOfStages;
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    int width = 0, height = 0;
    vtkFloatArray* rgba = StageRGBA(this->Images[stage], width, height);
    if (rgba && !FitsStream(width, height))
    {
      vtkErrorMacro(<< "Raystage stage information: " << this->Names[stage] << " (" << width
                    << " x " << height << ") is too large to send; sent as empty");
      rgba = nullptr;
    }
    if (!rgba)
    {
      width = height = 0;
    }
    *stream << this->Names[stage].c_str() << width << height << this->FullSizes[stage][0]
            << this->FullSizes[stage][1];
    if (rgba)
    {
      *stream << vtkClientServerStream::InsertArray(rgba->GetPointer(0), 4 * width * height);
    }
  }
  *stream << vtkClientServerStream::End;
  const unsigned char* data = nullptr;
  size_t length = 0;
  stream->GetData(&data, &length);
  this->StreamBytes = length;
}

void vtkPVRaystageStageInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  this->Clear();
  int count = 0, stages = 0;
  if (!stream || !stream->GetArgument(0, 0, &count) || !stream->GetArgument(0, 1, &stages) ||
    stages != NumberOfStages)
  {
    vtkErrorMacro(<< "Raystage stage information: not a stream of " << NumberOfStages
                  << " stages (got " << stages << ")");
    return;
  }
  int argument = 2;
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    if (!this->ReadStage(*stream, stage, argument))
    {
      vtkErrorMacro(<< "Raystage stage information: stage " << stage << " is malformed");
      this->Clear();
      return;
    }
  }
  this->CaptureCount = count;
  const unsigned char* data = nullptr;
  size_t length = 0;
  stream->GetData(&data, &length);
  this->StreamBytes = length;
}

bool vtkPVRaystageStageInformation::ReadStage(
  const vtkClientServerStream& stream, int stage, int& argument)
{
  const char* name = nullptr;
  int width = 0, height = 0;
  int* full = this->FullSizes[stage];
  if (!stream.GetArgument(0, argument, &name) || !stream.GetArgument(0, argument + 1, &width) ||
    !stream.GetArgument(0, argument + 2, &height) || width < 0 || height < 0 ||
    !FitsStream(width, height) || !stream.GetArgument(0, argument + 3, &full[0]) ||
    !stream.GetArgument(0, argument + 4, &full[1]) || full[0] < width || full[1] < height)
  {
    return false;
  }
  argument += 5;
  this->Names[stage] = name ? name : "";
  if (width == 0 || height == 0)
  {
    return true; // an empty stage
  }
  vtkTypeUInt32 length = 0;
  if (!stream.GetArgumentLength(0, argument, &length) ||
    length != static_cast<vtkTypeUInt32>(4) * width * height)
  {
    return false;
  }
  vtkSmartPointer<vtkImageData> image = NewStageImage(width, height);
  float* pixels =
    vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA"))->GetPointer(0);
  if (!stream.GetArgument(0, argument, pixels, length))
  {
    return false;
  }
  ++argument;
  this->Images[stage] = image;
  return true;
}

int vtkPVRaystageStageInformation::GetNumberOfStageImages() const
{
  return static_cast<int>(std::count_if(std::begin(this->Images), std::end(this->Images),
    [](const vtkSmartPointer<vtkImageData>& image) { return image != nullptr; }));
}

vtkImageData* vtkPVRaystageStageInformation::GetStageImage(int stage) const
{
  return stage >= 0 && stage < NumberOfStages ? this->Images[stage].GetPointer() : nullptr;
}

const char* vtkPVRaystageStageInformation::GetStageName(int stage) const
{
  return stage >= 0 && stage < NumberOfStages ? this->Names[stage].c_str() : "";
}

vtkTypeUInt64 vtkPVRaystageStageInformation::GetPixelBytes() const
{
  vtkTypeUInt64 bytes = 0;
  for (const auto& image : this->Images)
  {
    int width = 0, height = 0;
    if (StageRGBA(image, width, height))
    {
      bytes += static_cast<vtkTypeUInt64>(width) * height * 4 * sizeof(float);
    }
  }
  return bytes;
}

void vtkPVRaystageStageInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CaptureCount: " << this->CaptureCount << "\n";
  os << indent << "StageImages: " << this->GetNumberOfStageImages() << " of " << NumberOfStages
     << "\n";
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    int width = 0, height = 0;
    StageRGBA(this->Images[stage], width, height);
    os << indent.GetNextIndent() << this->Names[stage] << ": "
       << (this->Images[stage] ? std::to_string(width) + " x " + std::to_string(height)
                               : std::string("(empty)"))
       << "\n";
  }
  os << indent << "PixelBytes: " << this->GetPixelBytes() << "\n";
  os << indent << "StreamBytes: " << this->StreamBytes << "\n";
}
