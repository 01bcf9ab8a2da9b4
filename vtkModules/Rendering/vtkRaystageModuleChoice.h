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
  /// Components of the scalars drawn together (ReadsAllComponents), else 1.
  int Components = 1;
  /// The property's IndependentComponents (with Components > 1).
  bool IndependentComponents = true;
};

namespace vtkRaystageModuleChoice
{
/**
 * Whether the mapper draws every component of scalars with `components`
 * components together, as VTK's stock GPU ray caster does: 2 or 4 dependent
 * components (the property's IndependentComponents off; any vector mode,
 * as ParaView's MapScalars off forces component mode), or 2 to 4
 * independent components when no vector mode picks one value.
 */
bool ReadsAllComponents(int components, vtkVolumeProperty* property, int vectorMode);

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
