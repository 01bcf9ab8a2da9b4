/**
 * @class   vtkRaystageShaderComposer
 * @brief   Assembles Raystage programs from the GLSL files of shaders/.
 *
 * The ray-traversal skeleton (shaders/raycast.glsl) has one slot per choice;
 * the composer puts the chosen file of each slot (or the user's override text
 * for it) in place, then applies the fragment-shader replacements a user added
 * to the volume's vtkOpenGLShaderProperty. Only the chosen files end up in the
 * program text. Each module is preceded by a `#line` directive that makes it
 * source string n with lines from n * 100000 + 1, so a compile error names the
 * module and the line within it even where the driver reports source 0 (Mesa
 * does for errors found after parsing); DescribeCompileLog turns the driver's
 * log into that message. Which file
 * fills a slot is the configuration's module record (vtkRaystageModules).
 */
#ifndef vtkRaystageShaderComposer_h
#define vtkRaystageShaderComposer_h

#include "vtkRaystageModules.h"

#include <array>
#include <string>
#include <vector>

class vtkShaderProperty;

/**
 * What the pixel writes (shaders/parts/peel/*): its ray's colour, or under VTK's
 * dual depth peeling (vtkDualDepthPeelingPass) the colours its volume pass asks
 * for at the stage it is in (vtkRaystagePeelPass).
 */
enum class vtkRaystagePeel
{
  None,      ///< parts/peel/none: the whole ray, one output
  Outside,   ///< parts/peel/outside: before the nearest / after the farthest layer, two outputs
  Between,   ///< parts/peel/between: between this peel's layers and the next's, two outputs
  Remaining, ///< parts/peel/remaining: the depths no peel reached, one output
  Unpeeled   ///< parts/peel/unpeeled: the whole ray as the back colour, two outputs
};

/// One module per slot of the skeleton, and the user's text for any slot.
struct vtkRaystageShaderConfiguration
{
  /// The module of each slot (index: vtkRaystageSlot); nullptr only for the skeleton's 0.
  std::array<const vtkRaystageModule*, vtkRaystageSlotCount> Modules{};
  /// The user's GLSL for a slot, in place of its module's file; empty: the file.
  std::array<std::string, vtkRaystageSlotCount> Overrides;
  /**
   * The volume is cut into bricks (an atlas and a page table): rs_sampleVolume
   * is shaders/volume/bricked.glsl instead of shaders/volume/single.glsl.
   */
  bool Bricked = false;
  /**
   * The ray trace variant: the same modules, plus shaders/output/trace.glsl and
   * the calls that record each sample of the ray into a shader storage buffer
   * (vtkRaystageRayTrace). Only the variant has them: the normal program pays
   * nothing for tracing.
   */
  bool Trace = false;

  /**
   * The program writes gl_FragDepth where the accumulated opacity reaches a
   * threshold (shaders/depth/write.glsl instead of shaders/depth/none.glsl).
   */
  bool WritesDepth = false;

  /// What the pixel writes (parts/peel/none unless the frame is drawn for depth peeling).
  vtkRaystagePeel Peel = vtkRaystagePeel::None;

  /**
   * The classifications' steps are scaled by the volume property's gradient
   * opacity (parts/gradient_opacity/table instead of parts/gradient_opacity/none,
   * and the vtkRaystageGradientOpacityTable resource).
   */
  bool GradientOpacity = false;

  /**
   * The mapper's mask (vtkRaystageMaskTextures::Kind): parts/mask/binary or
   * parts/mask/label_map in place of parts/mask/none, and the mask's resource.
   */
  int Mask = 0;

  /**
   * Error-targeted steps (vtkRaystageMapper::ErrorTarget): the samples each
   * block's step length allows (shaders/parts/step/adaptive.glsl instead of
   * shaders/parts/step/fixed.glsl).
   */
  bool AdaptiveSteps = false;

  const vtkRaystageModule* Get(vtkRaystageSlot slot) const
  {
    return this->Modules[static_cast<int>(slot)];
  }
  void Set(vtkRaystageSlot slot, const vtkRaystageModule* module)
  {
    this->Modules[static_cast<int>(slot)] = module;
  }
  const std::string& Override(vtkRaystageSlot slot) const
  {
    return this->Overrides[static_cast<int>(slot)];
  }
  /// The union of what the chosen modules need (vtkRaystageNeeds bits).
  unsigned Needs() const;
  /// The resources the chosen modules read, each kind once, in slot order.
  std::vector<vtkRaystageResourceFactory> Resources() const;
  /// One string naming the whole configuration, overrides and the volume sampler included.
  std::string Key() const;
};

/// A composed program and, per source-string number, what the lines belong to.
struct vtkRaystageComposedShader
{
  std::string Source;
  std::vector<std::string> SourceNames;
  std::string Error; // non-empty when a module is missing
  int Outputs = 1;   // fragOutput0 ... fragOutput<Outputs - 1>
};

class vtkRaystageShaderComposer
{
public:
  /// The ray-traversal fragment shader for a configuration.
  static vtkRaystageComposedShader ComposeRayTraversal(
    const vtkRaystageShaderConfiguration& config);

  /// A stand-alone shader file with its //RAYSTAGE::Include(...) parts in place.
  static std::string ComposeFile(const char* key);

  /// The vertex shader of the ray-traversal pass (a full-screen quad).
  static std::string ComposeQuadVertexShader();

  /**
   * Applies the user's fragment-shader replacements, or the whole fragment
   * code, of a vtkOpenGLShaderProperty (no-op for nullptr).
   */
  static void ApplyUserReplacements(std::string& fragmentSource, vtkShaderProperty* property);

  /**
   * A compile log rewritten for a reader: each "n:line(column): message" of the
   * driver becomes "<what source n is>, line <line>: message".
   */
  static std::string DescribeCompileLog(
    const std::string& log, const std::vector<std::string>& sourceNames);
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageShaderComposer.h
