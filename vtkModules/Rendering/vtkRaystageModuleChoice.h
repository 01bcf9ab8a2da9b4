/**
 * @file    vtkRaystageModuleChoice.h
 * @brief   Which module fills each slot of a frame, from the mapper's settings and the records.
 *
 * The modes the user chose, checked against what the scene has (a 2D
 * transfer function, a gradient array) and against what the records say the
 * modules need (a gradient only where one is read, shading only where the
 * compositing shades, counting only for the statistics outputs). Fallbacks are
 * described in `note`.
 */
#ifndef vtkRaystageModuleChoice_h
#define vtkRaystageModuleChoice_h

#include "vtkRaystageShaderComposer.h"

#include <array>
#include <string>

class vtkImageData;
class vtkVolumeProperty;

/// What the mapper's properties say about the modules (indices: vtkRaystageSlot).
struct vtkRaystageModuleSettings
{
  std::array<int, vtkRaystageSlotCount> Modes{};
  std::array<std::string, vtkRaystageSlotCount> Overrides;
  const char* GradientArrayName = nullptr;
};

namespace vtkRaystageModuleChoice
{
/// The configuration for the settings (Skipping "None", EntryExit left to the plan).
vtkRaystageShaderConfiguration Choose(const vtkRaystageModuleSettings& settings,
  vtkImageData* image, vtkVolumeProperty* property, std::string& note);

/**
 * Whether leaving out blocks that are invisible under the transfer function
 * changes nothing: the compositing's record says invisible samples add
 * nothing, the classification has a block rule (2D only with a gradient the
 * block grid bounds), and no user text replaces either.
 */
bool IsExactWithoutInvisibleBlocks(const vtkRaystageShaderConfiguration& config);
} // namespace vtkRaystageModuleChoice

#endif
// VTK-HeaderTest-Exclude: vtkRaystageModuleChoice.h
