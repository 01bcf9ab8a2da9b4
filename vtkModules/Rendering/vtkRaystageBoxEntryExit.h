/**
 * @class   vtkRaystageBoxEntryExit
 * @brief   Entry/exit provider for a convex cut of the volume's box: computed in the ray traversal.
 *
 * No render passes: the EntryExit module "Box" (shaders/entryexit/box.glsl)
 * cuts each pixel's line of sight with a box of texture space ([0,1]^3, or
 * the cropping sub-volume) and up to MaximumCutPlanes half-spaces (the tight
 * hull of the visible blocks), starts the ray on the near plane when the
 * camera is inside, and shortens it at the opaque scene's depth, which Update
 * captures (only when the camera, viewport or scene changed). A new cut only
 * changes uniforms. vtkRaystageMapper uses it when no proxy geometry is
 * connected: entry and exit are exact and need no float targets (which cost
 * 2 x 16 bytes per pixel plus a depth buffer in the rasterising provider).
 */
#ifndef vtkRaystageBoxEntryExit_h
#define vtkRaystageBoxEntryExit_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkRaystageEntryExitProvider.h"

#include <vector> // for std::vector

class RAYSTAGERENDERING_EXPORT vtkRaystageBoxEntryExit : public vtkRaystageEntryExitProvider
{
public:
  static vtkRaystageBoxEntryExit* New();
  vtkTypeMacro(vtkRaystageBoxEntryExit, vtkRaystageEntryExitProvider);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const vtkRaystageModule* GetModule() override;
  bool UsesProxyGeometry() override { return false; }

  /// Half-spaces SetCut takes at most (the tight hull has 26).
  static constexpr int MaximumCutPlanes = 32;

  /**
   * Cuts the ray to the texture-space box `box` (x min, x max, y min, ...) and
   * the half-spaces `planes`, 4 numbers each (normal, offset: inside where
   * n.x + d >= 0); false, with the cut unchanged, beyond MaximumCutPlanes.
   */
  bool SetCut(const double box[6], const std::vector<double>& planes);

  /// in_clipToTexture, in_sceneDepth, the cut.
  void Bind(vtkShaderProgram* program) override;
  void Unbind() override;

protected:
  vtkRaystageBoxEntryExit();
  ~vtkRaystageBoxEntryExit() override;

  /// Nothing to draw beyond the scene depth the base class captured.
  bool Redraw(vtkOpenGLRenderWindow* window, vtkMatrix4x4* textureToClip, bool mirrored) override;

private:
  float BoxMin[3] = { 0.f, 0.f, 0.f };
  float BoxMax[3] = { 1.f, 1.f, 1.f };
  std::vector<float> CutPlanes; // 4 floats per plane

  vtkRaystageBoxEntryExit(const vtkRaystageBoxEntryExit&) = delete;
  void operator=(const vtkRaystageBoxEntryExit&) = delete;
};

#endif
