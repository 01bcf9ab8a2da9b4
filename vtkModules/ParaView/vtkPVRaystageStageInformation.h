/**
 * @class   vtkPVRaystageStageInformation
 * @brief   The stage images of a Raystage display's last capture, gathered from
 *          the server to the client (the Raystage Inspector in client/server).
 *
 * CopyFromObject takes a vtkRaystageVolumeRepresentation (the VTK object of
 * the display's Raystage sub-proxy) or a vtkRaystageMapper and copies the
 * mapper's capture count (vtkRaystageMapper::GetStageCaptureCount) and its
 * nine stage images (vtkRaystageMapper::GetStageImage: name, width, height,
 * float RGBA, row 0 at the bottom). Before any capture there are no images
 * (GetNumberOfStageImages() == 0); a stage without a valid "RGBA" array of
 * 4 floats per pixel is carried as empty (no image).
 *
 * Gathered from rank 0 only (RootOnly): on several ranks each rank captures
 * its own piece, and rank 0's are the images of the composited frame that the
 * client shows (as the rank 0 files of StageExportDirectory). CopyToStream
 * writes the floats as binary arrays (vtkClientServerStream::InsertArray), not
 * as text, so a 400 x 400 capture carries 9 x 400 x 400 x 16 bytes plus a few
 * hundred bytes of header. AddInformation keeps the newest capture: the one
 * with the larger capture count, and for equal counts fills the stages this
 * one lacks from the other.
 *
 * What is sent is a request of the client (carried to the server by
 * CopyParametersToStream): per stage, not at all, as full floats (the default
 * for every stage), or reduced to at most N pixels along its longer side
 * (nearest pixels, floats: what a thumbnail shows). The full size of every
 * captured stage travels either way (GetStageFullSize). The inspector's
 * Capture and Auto refresh ask for thumbnail-sized stages and the enlarged one
 * at its shown size (1292 x 577 view: about 1 MB instead of 107 MB), and for
 * one stage's full floats only when it is enlarged, read out or traced, and
 * for all of them on Export (issue 24).
 *
 * Used by pqRaystageInspector through vtkSMProxy::GatherInformation on the
 * Raystage sub-proxy (location vtkPVSession::RENDER_SERVER), only when the user
 * captures: a normal render never gathers.
 *
 * @sa vtkRaystageVolumeRepresentation, vtkRaystageMapper::CaptureStages
 */
#ifndef vtkPVRaystageStageInformation_h
#define vtkPVRaystageStageInformation_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkPVInformation.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkImageData;
class vtkRaystageMapper;

class RAYSTAGEPARAVIEW_EXPORT vtkPVRaystageStageInformation : public vtkPVInformation
{
public:
  static vtkPVRaystageStageInformation* New();
  vtkTypeMacro(vtkPVRaystageStageInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The number of stages carried (vtkRaystageMapper::NUMBER_OF_STAGES).
  static constexpr int NumberOfStages = 9;

  /**
   * The most float bytes one gather carries (512 MiB, a 1920 x 1920 view's
   * nine stages): past it the capture is refused with an error naming the
   * limit and StageExportDirectory (the files written on the server).
   */
  static constexpr vtkTypeUInt64 MaximumPixelBytes = vtkTypeUInt64(512) << 20;

  /**
   * Copies the capture count and stage images of a vtkRaystageVolumeRepresentation's
   * mapper or of a vtkRaystageMapper; anything else (or nullptr) is an error and
   * leaves no images.
   */
  void CopyFromObject(vtkObject* object) override;

  /// Keeps the newer capture (see the class comment).
  void AddInformation(vtkPVInformation* other) override;

  ///@{
  /**
   * The request (see the class comment): for a stage, NotSent, FullFloats
   * (0, the default) or a positive maximum size in pixels of its longer side
   * (smaller images are sent whole). Carried to the server with the gather.
   */
  static constexpr int NotSent = -1;
  static constexpr int FullFloats = 0;
  void SetStageRequest(int stage, int maximumSize);
  int GetStageRequest(int stage) const;
  /// The same request for every stage.
  void SetAllStageRequests(int maximumSize);
  void CopyParametersToStream(vtkMultiProcessStream& stream) override;
  void CopyParametersFromStream(vtkMultiProcessStream& stream) override;
  ///@}

  /// The captured size of a stage (before any reduction); 0 x 0 when none was captured.
  void GetStageFullSize(int stage, int size[2]) const;

  ///@{
  /// The capture count and the stages with their float RGBA as binary arrays.
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;
  ///@}

  /// Forgets the images (capture count 0).
  void Clear();

  /// The mapper's completed captures when the information was taken (0: none yet).
  int GetCaptureCount() const { return this->CaptureCount; }

  /// Stages that carry an image (0 before any capture, 9 after a full one).
  int GetNumberOfStageImages() const;

  /**
   * The image of a stage: point array "RGBA" (float, 4 components, row 0 at the
   * bottom), as vtkRaystageMapper::GetStageImage; nullptr for an empty stage
   * or a stage out of range.
   */
  vtkImageData* GetStageImage(int stage) const;

  /// The stage's name as the mapper gives it ("final_colour", ...); "" out of range.
  const char* GetStageName(int stage) const;

  /// The bytes of float RGBA carried (16 per pixel of each stage image).
  vtkTypeUInt64 GetPixelBytes() const;

  /// The size of the last stream CopyToStream wrote or CopyFromStream read (0: none).
  vtkTypeUInt64 GetStreamBytes() const { return this->StreamBytes; }

protected:
  vtkPVRaystageStageInformation();
  ~vtkPVRaystageStageInformation() override;

  /// Copies the mapper's stages as requested (deep copies or reduced copies of its images).
  void CopyFromMapper(vtkRaystageMapper* mapper);
  /// The pixels a stage of width x height is sent with (0 x 0: not sent).
  void SentSize(int stage, int width, int height, int& sentWidth, int& sentHeight) const;
  /// One stage's image from the stream's message 0 from `argument` on; false if malformed.
  bool ReadStage(const vtkClientServerStream& stream, int stage, int& argument);

  int CaptureCount = 0;
  std::string Names[NumberOfStages];
  vtkSmartPointer<vtkImageData> Images[NumberOfStages];
  int FullSizes[NumberOfStages][2] = {};
  int Requests[NumberOfStages] = {};
  vtkTypeUInt64 StreamBytes = 0;

private:
  vtkPVRaystageStageInformation(const vtkPVRaystageStageInformation&) = delete;
  void operator=(const vtkPVRaystageStageInformation&) = delete;
};

#endif
