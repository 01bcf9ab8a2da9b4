/**
 * @file    vtkRaystageStageFiles.h
 * @brief   The captured stages of a vtkRaystageMapper written as files (EXR and PNG).
 *
 * After a render that captured (vtkRaystageMapper::CaptureStages), WriteStages
 * writes every stage as <folder>/<name>.exr (32-bit float RGBA, lossless,
 * raystage::WriteExr) and <folder>/<name>.png (8 bits, to look at): the
 * Raystage Inspector's Auto view of the stage (raystage::StageToDisplay, Core's
 * StageView.h): the colour stages (proxy geometry, entry and exit points,
 * final colour) as their RGB clamped to [0, 1]; the scalar stages (ray length,
 * sample count, skipped fraction, accumulated opacity, depth) as R through the
 * pseudo-colour ramp from its finite minimum to its maximum over the pixels
 * with A > 0; pixels with A = 0 dark grey.
 * In the Rendering module (not the plain Toolkit library) so the ParaView
 * representation can call it.
 */
#ifndef vtkRaystageStageFiles_h
#define vtkRaystageStageFiles_h

#include "RaystageRenderingModule.h" // for export macro

#include <string>
#include <vector>

class vtkFloatArray;
class vtkImageData;
class vtkRaystageMapper;

namespace raystage_toolkit
{
/**
 * Writes every captured stage of `mapper` into `folder` (created if missing).
 * False, with `error` saying why, when the mapper has captured nothing yet,
 * the folder cannot be made or a file cannot be written.
 */
RAYSTAGERENDERING_EXPORT bool WriteStages(
  vtkRaystageMapper* mapper, const std::string& folder, std::string& error);

/**
 * Writes stage images as WriteStages does, from a list instead of a mapper:
 * `stages[s]` is stage s (vtkRaystageMapper::StageType, named by
 * vtkRaystageMapper::GetStageName; point array "RGBA", 4 floats per pixel),
 * NUMBER_OF_STAGES of them (the Raystage Inspector writes the images it
 * gathered from a server this way). False, with `error` saying why, for
 * another count, a missing or empty stage, a folder that cannot be made or a
 * file that cannot be written.
 */
RAYSTAGERENDERING_EXPORT bool WriteStageImages(
  const std::vector<vtkImageData*>& stages, const std::string& folder, std::string& error);

/**
 * The point array "RGBA" of a stage image, 4 floats per pixel of its 2D
 * extent, with the image's dimensions in `dims` (0 without an image); nullptr
 * when there is no such array or it does not fit the image.
 */
RAYSTAGERENDERING_EXPORT vtkFloatArray* GetStageRGBA(vtkImageData* stage, int dims[3]);

/// Whether a stage is shown as its RGB (colour) rather than R through the ramp (scalar).
RAYSTAGERENDERING_EXPORT bool IsColourStage(int stage);

/**
 * The 8-bit RGB picture of one stage image (point array "RGBA", 4 floats) as
 * WriteStages puts in its PNG; nullptr if the image has no such array.
 */
RAYSTAGERENDERING_EXPORT vtkImageData* NewStagePicture(vtkImageData* stage, bool colour);
} // namespace raystage_toolkit

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStageFiles.h
