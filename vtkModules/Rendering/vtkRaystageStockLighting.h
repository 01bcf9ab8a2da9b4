/**
 * @file    vtkRaystageStockLighting.h
 * @brief   The uniforms of shading/stock.glsl: VTK's stock lighting as
 *          vtkOpenGLGPUVolumeRayCastMapper sets it (SetLightingShaderParameters).
 *
 * The C++ twin of VTK 9.2's vtkOpenGLGPUVolumeRayCastMapper: which lights are
 * switched on, whether they are its "default lighting" (one headlight of
 * intensity 1), their colours times intensity and their view-space directions
 * and positions (positional lights first), the renderer's two-sided lighting,
 * the material, and the matrices and steps its gradient and positions are read
 * with, expressed in Raystage's texture coordinates t (0 and 1 at the first
 * and last point centres).
 */
#ifndef vtkRaystageStockLighting_h
#define vtkRaystageStockLighting_h

class vtkRenderer;
class vtkShaderProgram;
struct vtkRaystageUniformContext;

namespace vtkRaystageStockLighting
{
/// The lights shading/stock.glsl takes (its uniform arrays' size).
constexpr int MaxLights = 16;

/// The lights the stock mapper would use: switched on, at most MaxLights of them.
struct Lights
{
  int Count = 0;      ///< switched on (all of them, even past MaxLights)
  int Positional = 0; ///< of which positional
  /// The stock mapper's "default lighting": one light on, a headlight of intensity 1.
  bool DefaultLighting = false;
};

/// Counts the renderer's lights as vtkOpenGLGPUVolumeRayCastMapper::ReplaceShaderValues does.
Lights CountLights(vtkRenderer* renderer);

/// Every uniform of shading/stock.glsl (the material included).
void SetUniforms(vtkShaderProgram* program, const vtkRaystageUniformContext& context);
} // namespace vtkRaystageStockLighting

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStockLighting.h
