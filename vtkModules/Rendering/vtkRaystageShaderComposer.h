/**
 * @class   vtkRaystageShaderComposer
 * @brief   Assembles Raystage programs from the GLSL files of shaders/.
 *
 * The ray-traversal skeleton (shaders/raycast.glsl) has one slot per choice;
 * the composer puts the chosen file of each slot (or the user's override text
 * for it) in place, then applies the fragment-shader replacements a user added
 * to the volume's vtkOpenGLShaderProperty. Only the chosen files end up in the
 * program text. Each module is preceded by a `#line 1 <n>` directive, so a
 * compile error names the module (source-string number n) and the line within
 * it; DescribeCompileLog turns the driver's log into that message.
 */
#ifndef vtkRaystageShaderComposer_h
#define vtkRaystageShaderComposer_h

#include <array>
#include <string>
#include <vector>

class vtkShaderProperty;

/// The skeleton's slots, numbered as the source strings of their #line directives.
enum class vtkRaystageSlot
{
  RayStart = 1,
  Gradient,
  Classification,
  Shading,
  Compositing,
  Output,
  Skipping
};

/// One choice per slot of the skeleton; each names shaders/<slot>/<choice>.glsl.
struct vtkRaystageShaderConfiguration
{
  std::string RayStart = "midpoint";
  std::string Gradient = "none";
  std::string Classification = "transfer_function_1d";
  std::string Shading = "none";
  std::string Compositing = "dvr";
  std::string Output = "final";
  std::string Skipping = "none";
  /// The user's GLSL for a slot, in place of the chosen file; empty: the file.
  std::array<std::string, 8> Overrides;

  const std::string& Choice(vtkRaystageSlot slot) const;
  /// One string naming the whole configuration, overrides included.
  std::string Key() const;
};

/// A composed program and, per source-string number, what the lines belong to.
struct vtkRaystageComposedShader
{
  std::string Source;
  std::vector<std::string> SourceNames;
  std::string Error; // non-empty when a module is missing
};

class vtkRaystageShaderComposer
{
public:
  /// The slot's name as used in messages and property names ("Compositing").
  static const char* SlotName(vtkRaystageSlot slot);

  /// The folder of shaders/ that holds a slot's choices ("compositing").
  static const char* SlotFolder(vtkRaystageSlot slot);

  /// The ray-traversal fragment shader for a configuration.
  static vtkRaystageComposedShader ComposeRayTraversal(
    const vtkRaystageShaderConfiguration& config);

  /// A stand-alone shader file with its shared pieces (//RAYSTAGE::Unproject) in place.
  static std::string ComposeFile(const char* key);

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
