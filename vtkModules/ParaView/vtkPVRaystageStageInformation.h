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

  /// Copies the mapper's stages (deep copies of its images).
  void CopyFromMapper(vtkRaystageMapper* mapper);
  /// One stage's image from the stream's message 0 from `argument` on; false if malformed.
  bool ReadStage(const vtkClientServerStream& stream, int stage, int& argument);

  int CaptureCount = 0;
  std::string Names[NumberOfStages];
  vtkSmartPointer<vtkImageData> Images[NumberOfStages];
  vtkTypeUInt64 StreamBytes = 0;

private:
  vtkPVRaystageStageInformation(const vtkPVRaystageStageInformation&) = delete;
  void operator=(const vtkPVRaystageStageInformation&) = delete;
};

#endif
