// Issue 12, the Raystage Inspector in client/server: vtkPVRaystageStageInformation,
// which carries a capture's nine stage images from the server to the client.
// - Before any capture (a mapper, a representation): 0 images, capture count 0, no error;
//   the stream round trip keeps 0 images.
// - Bad input: nullptr or another object, a stream of another stage count, a stage whose
//   float array is missing or of the wrong length: one clear error each, 0 images, no crash.
// - After a capture: 9 images equal to the mapper's (every float), the same after
//   CopyToStream / CopyFromStream (binary floats: stream bytes = 16 per pixel per stage
//   plus a small header, printed); an empty stage (no RGBA array) travels as empty.
// - AddInformation keeps the newer capture.
// - A capture past MaximumPixelBytes (a 1940 x 1940 view: 517 MiB of floats): one error
//   naming the limit and StageExportDirectory, 0 images, the capture still counted.
// - raystage_toolkit::WriteStageImages from the gathered images writes the same EXR as
//   WriteStages from the mapper; a list with a missing stage is an error.
// - Issue 24, the request: at 1292 x 577 (the view of the report) every stage as full
//   floats against what the inspector's Capture / Auto refresh now asks for (thumbnails
//   of at most 94 pixels, the enlarged stage 286): bytes and seconds of both (the
//   server's copy and the stream round trip) printed, the reduced stages the full
//   image's nearest pixels, every full size carried, a stage not asked for empty, and
//   the request carried by CopyParametersToStream / CopyParametersFromStream.
#include "RaystageChecks.h"
#include "RaystageTestUtilities.h"
#include "vtkPVRaystageStageInformation.h"
#include "vtkRaystageStageFiles.h"
#include "vtkRaystageVolumeRepresentation.h"

#include "ExrImageIO.h"
#include "vtkClientServerStream.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiProcessStream.h"
#include "vtkTimerLog.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using Info = vtkPVRaystageStageInformation;
constexpr int Width = 120;
constexpr int Height = 96;

using raystage_checks::Fail;

/// Whether two stage images hold the same dimensions and the same floats.
bool SameImage(vtkImageData* a, vtkImageData* b)
{
  if (!a || !b)
  {
    return a == b;
  }
  auto* fa = vtkFloatArray::SafeDownCast(a->GetPointData()->GetArray("RGBA"));
  auto* fb = vtkFloatArray::SafeDownCast(b->GetPointData()->GetArray("RGBA"));
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  return fa && fb && da[0] == db[0] && da[1] == db[1] &&
    fa->GetNumberOfValues() == fb->GetNumberOfValues() &&
    std::memcmp(fa->GetPointer(0), fb->GetPointer(0), sizeof(float) * fa->GetNumberOfValues()) ==
    0;
}

/// The stage information gathered from a mapper or representation.
vtkSmartPointer<Info> Gather(vtkObject* object)
{
  auto info = vtkSmartPointer<Info>::New();
  info->CopyFromObject(object);
  return info;
}

/// The information after a trip through a client/server stream.
vtkSmartPointer<Info> RoundTrip(Info* info)
{
  vtkClientServerStream stream;
  info->CopyToStream(&stream);
  auto copy = vtkSmartPointer<Info>::New();
  copy->CopyFromStream(&stream);
  return copy;
}

int CheckBeforeCapture(vtkRaystageMapper* mapper)
{
  raystage_test::ErrorWatcher errors;
  vtkNew<Info> info;
  errors.Watch(info);
  info->CopyFromObject(mapper);
  auto copy = RoundTrip(info);
  vtkNew<vtkRaystageVolumeRepresentation> representation;
  vtkNew<Info> fromRepresentation;
  errors.Watch(fromRepresentation);
  fromRepresentation->CopyFromObject(representation);
  std::printf("before a capture: %d images (count %d), after the stream %d (%llu bytes), "
              "from a representation %d; %d errors\n",
    info->GetNumberOfStageImages(), info->GetCaptureCount(), copy->GetNumberOfStageImages(),
    static_cast<unsigned long long>(copy->GetStreamBytes()),
    fromRepresentation->GetNumberOfStageImages(), errors.Count);
  return info->GetNumberOfStageImages() == 0 && copy->GetNumberOfStageImages() == 0 &&
      info->GetCaptureCount() == 0 && fromRepresentation->GetNumberOfStageImages() == 0 &&
      errors.Count == 0 && info->GetStageImage(0) == nullptr && info->GetStageImage(-1) == nullptr
    ? 0
    : Fail("no capture must give 0 images without an error");
}

int CheckBadInput()
{
  raystage_test::ErrorWatcher errors;
  vtkNew<Info> info;
  errors.Watch(info);
  int failures = 0;
  info->CopyFromObject(nullptr);
  vtkNew<vtkImageData> notARepresentation;
  info->CopyFromObject(notARepresentation);
  failures += errors.Count == 2 && info->GetNumberOfStageImages() == 0
    ? 0
    : Fail("nullptr or another object must be an error");
  vtkClientServerStream wrongCount;
  wrongCount << vtkClientServerStream::Reply << 1 << 5 << vtkClientServerStream::End;
  info->CopyFromStream(&wrongCount);
  vtkClientServerStream missingArray;
  missingArray << vtkClientServerStream::Reply << 1 << 9 << "proxy_geometry" << 4 << 4
               << vtkClientServerStream::End;
  info->CopyFromStream(&missingArray);
  const float few[3] = { 1, 2, 3 };
  vtkClientServerStream shortArray;
  shortArray << vtkClientServerStream::Reply << 1 << 9 << "proxy_geometry" << 4 << 4
             << vtkClientServerStream::InsertArray(few, 3) << vtkClientServerStream::End;
  info->CopyFromStream(&shortArray);
  info->CopyFromStream(nullptr);
  std::printf("bad input: %d errors (expected 6), %d images; last: %s\n", errors.Count,
    info->GetNumberOfStageImages(), errors.Last.c_str());
  failures += errors.Count == 6 && info->GetNumberOfStageImages() == 0 &&
      info->GetCaptureCount() == 0
    ? 0
    : Fail("a malformed stream must be an error and leave no images");
  return failures;
}

int CheckCapture(vtkRaystageMapper* mapper)
{
  auto info = Gather(mapper);
  auto copy = RoundTrip(info);
  int same = 0;
  for (int stage = 0; stage < Info::NumberOfStages; ++stage)
  {
    same += SameImage(mapper->GetStageImage(stage), info->GetStageImage(stage)) &&
        SameImage(mapper->GetStageImage(stage), copy->GetStageImage(stage)) &&
        std::string(copy->GetStageName(stage)) == vtkRaystageMapper::GetStageName(stage)
      ? 1
      : 0;
  }
  const unsigned long long pixels = info->GetPixelBytes(), bytes = copy->GetStreamBytes();
  std::printf("capture %d: %d images, %d equal to the mapper's after the stream; %llu bytes of "
              "float RGBA, stream %llu bytes (%llu of header)\n",
    copy->GetCaptureCount(), copy->GetNumberOfStageImages(), same, pixels, bytes, bytes - pixels);
  const bool sizes = pixels == 9ull * Width * Height * 16 && bytes >= pixels &&
    bytes < pixels + 1024;
  return same == 9 && copy->GetNumberOfStageImages() == 9 && copy->GetCaptureCount() == 1 &&
      sizes
    ? 0
    : Fail("the captured images must travel unchanged, as binary floats");
}

int CheckEmptyStageAndMerge(vtkRaystageMapper* mapper)
{
  // An empty stage: the depth image without its array travels as no image.
  vtkImageData* depth = mapper->GetStageImage(vtkRaystageMapper::STAGE_DEPTH);
  vtkSmartPointer<vtkDataArray> kept = depth->GetPointData()->GetArray("RGBA");
  depth->GetPointData()->RemoveArray("RGBA");
  vtkNew<Info> info;
  info->CopyFromObject(mapper);
  depth->GetPointData()->AddArray(kept);
  auto copy = RoundTrip(info);
  int failures = copy->GetNumberOfStageImages() == 8 &&
      copy->GetStageImage(vtkRaystageMapper::STAGE_DEPTH) == nullptr &&
      SameImage(copy->GetStageImage(8), mapper->GetStageImage(8))
    ? 0
    : Fail("an empty stage must travel as empty, the others unchanged");
  vtkNew<Info> merged; // capture 0: AddInformation takes the newer capture, and its empty stage stays empty
  merged->AddInformation(copy);
  merged->AddInformation(Gather(mapper)); // same capture: fills the missing stage
  std::printf("an empty stage: %d images after the stream, depth %s; merged %d images, count %d\n",
    copy->GetNumberOfStageImages(),
    copy->GetStageImage(vtkRaystageMapper::STAGE_DEPTH) ? "present" : "empty",
    merged->GetNumberOfStageImages(), merged->GetCaptureCount());
  failures += merged->GetNumberOfStageImages() == 9 && merged->GetCaptureCount() == 1
    ? 0
    : Fail("AddInformation must keep the newer capture and fill its missing stages");
  return failures;
}

int CheckWriteStageImages(vtkRaystageMapper* mapper)
{
  auto copy = RoundTrip(Gather(mapper));
  const std::string folder = vtksys::SystemTools::GetCurrentWorkingDirectory() +
    "/TestRaystageStageInformation";
  vtksys::SystemTools::RemoveADirectory(folder);
  std::vector<vtkImageData*> stages;
  for (int stage = 0; stage < Info::NumberOfStages; ++stage)
  {
    stages.push_back(copy->GetStageImage(stage));
  }
  std::string error;
  const bool fromList = raystage_toolkit::WriteStageImages(stages, folder + "/list", error);
  const bool fromMapper = raystage_toolkit::WriteStages(mapper, folder + "/mapper", error);
  raystage::FloatImage a, b;
  const bool same = raystage::ReadExr(folder + "/list/final_colour.exr", a) &&
    raystage::ReadExr(folder + "/mapper/final_colour.exr", b) && a.Pixels == b.Pixels &&
    a.Width == Width;
  stages[3] = nullptr;
  std::string missing;
  const bool refused = !raystage_toolkit::WriteStageImages(stages, folder + "/missing", missing);
  stages.pop_back();
  std::string count;
  const bool refusedCount = !raystage_toolkit::WriteStageImages(stages, folder + "/count", count);
  std::printf("WriteStageImages: %s, WriteStages: %s, final colour EXRs %s; a missing stage: %s; "
              "8 stages: %s\n",
    fromList ? "written" : "failed", fromMapper ? "written" : "failed", same ? "equal" : "DIFFER",
    missing.c_str(), count.c_str());
  return fromList && fromMapper && same && refused && refusedCount
    ? 0
    : Fail("WriteStageImages must write what WriteStages writes and refuse a bad list");
}
} // namespace

// The information as requested, after the stream; its seconds for the copy and the trip.
vtkSmartPointer<Info> Gather(vtkRaystageMapper* mapper, Info* request, double& seconds)
{
  vtkMultiProcessStream parameters; // the client's request, as the session carries it
  request->CopyParametersToStream(parameters);
  vtkNew<Info> server;
  server->CopyParametersFromStream(parameters);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  server->CopyFromObject(mapper);
  auto copy = RoundTrip(server);
  timer->StopTimer();
  seconds = timer->GetElapsedTime();
  return copy;
}

// Whether a reduced stage holds the full image's pixel under each of its pixel centres.
bool NearestPixels(vtkImageData* full, vtkImageData* reduced)
{
  int f[3], r[3];
  full->GetDimensions(f);
  reduced->GetDimensions(r);
  auto* a = vtkFloatArray::SafeDownCast(full->GetPointData()->GetArray("RGBA"));
  auto* b = vtkFloatArray::SafeDownCast(reduced->GetPointData()->GetArray("RGBA"));
  for (int j = 0; a && b && j < r[1]; ++j)
  {
    for (int i = 0; i < r[0]; ++i)
    {
      const int x = std::min(f[0] - 1, static_cast<int>((i + 0.5) * f[0] / r[0]));
      const int y = std::min(f[1] - 1, static_cast<int>((j + 0.5) * f[1] / r[1]));
      if (std::memcmp(a->GetPointer(4 * (static_cast<vtkIdType>(y) * f[0] + x)),
            b->GetPointer(4 * (static_cast<vtkIdType>(j) * r[0] + i)), 4 * sizeof(float)) != 0)
      {
        return false;
      }
    }
  }
  return a && b;
}

int CheckRequest(vtkRaystageMapper* mapper, vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  const int restore[2] = { size[0], size[1] };
  window->SetSize(1292, 577);
  mapper->CaptureStages();
  window->Render();
  window->SetSize(restore[0], restore[1]);
  vtkNew<Info> everything, display;
  display->SetAllStageRequests(94);
  display->SetStageRequest(vtkRaystageMapper::STAGE_FINAL_COLOUR, 286);
  display->SetStageRequest(vtkRaystageMapper::STAGE_PROXY_GEOMETRY, Info::NotSent);
  double fullSeconds = 0, displaySeconds = 0;
  auto full = Gather(mapper, everything, fullSeconds);
  auto reduced = Gather(mapper, display, displaySeconds);
  int nearest = 0, sizes = 0;
  for (int stage = 0; stage < Info::NumberOfStages; ++stage)
  {
    int fullSize[2], dims[3] = { 0, 0, 0 };
    reduced->GetStageFullSize(stage, fullSize);
    sizes += fullSize[0] == 1292 && fullSize[1] == 577 ? 1 : 0;
    vtkImageData* image = reduced->GetStageImage(stage);
    if (image)
    {
      image->GetDimensions(dims);
      nearest += NearestPixels(mapper->GetStageImage(stage), image) ? 1 : 0;
    }
  }
  int thumbnail[3], enlarged[3];
  reduced->GetStageImage(vtkRaystageMapper::STAGE_DEPTH)->GetDimensions(thumbnail);
  reduced->GetStageImage(vtkRaystageMapper::STAGE_FINAL_COLOUR)->GetDimensions(enlarged);
  std::printf("1292 x 577 capture: every stage as full floats %llu bytes in %.1f ms; the "
              "inspector's request %llu bytes in %.1f ms (%.0f x fewer): thumbnails %d x %d, "
              "enlarged %d x %d, %d of 8 sent stages the nearest pixels, %d of 9 full sizes\n",
    static_cast<unsigned long long>(full->GetStreamBytes()), 1000 * fullSeconds,
    static_cast<unsigned long long>(reduced->GetStreamBytes()), 1000 * displaySeconds,
    static_cast<double>(full->GetStreamBytes()) / reduced->GetStreamBytes(), thumbnail[0],
    thumbnail[1], enlarged[0], enlarged[1], nearest, sizes);
  return full->GetNumberOfStageImages() == 9 && reduced->GetNumberOfStageImages() == 8 &&
      nearest == 8 && sizes == 9 && thumbnail[0] == 94 && thumbnail[1] == 42 &&
      enlarged[0] == 286 && enlarged[1] == 128 &&
      reduced->GetStreamBytes() * 50 < full->GetStreamBytes()
    ? 0
    : Fail("the inspector's request must send the reduced stages it asks for, and little");
}

// A view whose nine float stages exceed what one gather carries.
int CheckTooLarge(vtkRaystageMapper* mapper, vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  const int restore[2] = { size[0], size[1] };
  window->SetSize(1940, 1940);
  mapper->CaptureStages();
  window->Render();
  raystage_test::ErrorWatcher errors;
  vtkNew<Info> info;
  errors.Watch(info);
  info->CopyFromObject(mapper);
  window->SetSize(restore[0], restore[1]);
  std::printf("1940 x 1940 capture: %d error(s), %d images, capture count %d; %s\n",
    errors.Count, info->GetNumberOfStageImages(), info->GetCaptureCount(), errors.Last.c_str());
  return errors.Count == 1 && info->GetNumberOfStageImages() == 0 &&
      info->GetCaptureCount() == mapper->GetStageCaptureCount() &&
      errors.Last.find("512 MiB") != std::string::npos &&
      errors.Last.find("StageExportDirectory") != std::string::npos
    ? 0
    : Fail("a capture past the gather limit must be one clear error and no images");
}

int TestRaystageStageInformation(int, char*[])
{
  const auto ml = raystage_test::MakeMarschnerLobbVolume(33, 0.1);
  vtkRaystageMapper* mapper = ml.Mapper;
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(Width, Height, &ren);
  ren->AddVolume(ml.Volume);
  raystage_test::FrameCamera(ren, 30, 20);
  int failures = CheckBeforeCapture(mapper);
  failures += CheckBadInput();
  mapper->CaptureStages();
  window->Render();
  failures += CheckCapture(mapper);
  failures += CheckEmptyStageAndMerge(mapper);
  failures += CheckWriteStageImages(mapper);
  failures += CheckRequest(mapper, window);
  failures += CheckTooLarge(mapper, window);
  std::printf("%s\n", failures ? "FAILED" : "all stage information checks passed");
  return failures ? 1 : 0;
}
