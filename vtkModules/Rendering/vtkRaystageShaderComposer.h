/**
 * @class   vtkRaystageShaderComposer
 * @brief   Assembles Raystage programs from the GLSL files of shaders/.
 *
 * The ray-traversal skeleton (shaders/raycast.glsl) has one slot per choice;
 * the composer puts the chosen file of each slot in place with
 * vtkShaderProgram::Substitute, then applies the fragment-shader replacements a
 * user added to the volume's vtkOpenGLShaderProperty. Only the chosen files end
 * up in the program text.
 */
#ifndef vtkRaystageShaderComposer_h
#define vtkRaystageShaderComposer_h

#include <string>

class vtkShaderProperty;

/// One choice per slot of the skeleton; each names shaders/<slot>/<choice>.glsl.
struct vtkRaystageShaderConfiguration
{
  std::string RayStart = "midpoint";
  std::string Gradient = "none";
  std::string Classification = "transfer_function_1d";
  std::string Shading = "none";
  std::string Compositing = "dvr";
  std::string Output = "final";

  /// One string naming the whole configuration.
  std::string Key() const
  {
    return RayStart + "|" + Gradient + "|" + Classification + "|" + Shading + "|" + Compositing +
      "|" + Output;
  }
};

class vtkRaystageShaderComposer
{
public:
  /**
   * The ray-traversal fragment shader for a configuration. On a missing file,
   * returns an empty string and says which in `error`.
   */
  static std::string ComposeRayTraversal(
    const vtkRaystageShaderConfiguration& config, std::string& error);

  /// A stand-alone shader file with its shared pieces (//RAYSTAGE::Unproject) in place.
  static std::string ComposeFile(const char* key);

  /**
   * Applies the user's fragment-shader replacements, or the whole fragment
   * code, of a vtkOpenGLShaderProperty (no-op for nullptr).
   */
  static void ApplyUserReplacements(std::string& fragmentSource, vtkShaderProperty* property);
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageShaderComposer.h
