/**
 * @class   vtkRaystageBoxEntryExit
 * @brief   Entry/exit provider for the plain box of the volume: computed in the ray traversal.
 *
 * No render passes: the EntryExit module "Box" (shaders/entryexit/box.glsl)
 * cuts each pixel's line of sight with the box [0,1]^3 of texture space, starts
 * the ray on the near plane when the camera is inside, and shortens it at the
 * opaque scene's depth, which Update captures (only when the camera, viewport
 * or scene changed). vtkRaystageMapper uses it when no proxy geometry is
 * connected and no tight hull applies.
 */
#ifndef vtkRaystageBoxEntryExit_h
#define vtkRaystageBoxEntryExit_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkRaystageEntryExitProvider.h"

class RAYSTAGERENDERING_EXPORT vtkRaystageBoxEntryExit : public vtkRaystageEntryExitProvider
{
public:
  static vtkRaystageBoxEntryExit* New();
  vtkTypeMacro(vtkRaystageBoxEntryExit, vtkRaystageEntryExitProvider);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetModuleName() override { return "Box"; }
  bool UsesProxyGeometry() override { return false; }

  /// in_clipToTexture, in_sceneDepth.
  void Bind(vtkShaderProgram* program) override;
  void Unbind() override;

protected:
  vtkRaystageBoxEntryExit();
  ~vtkRaystageBoxEntryExit() override;

  /// Nothing to draw beyond the scene depth the base class captured.
  bool Redraw(vtkOpenGLRenderWindow* window, vtkMatrix4x4* textureToClip, bool mirrored) override;

private:
  vtkRaystageBoxEntryExit(const vtkRaystageBoxEntryExit&) = delete;
  void operator=(const vtkRaystageBoxEntryExit&) = delete;
};

#endif
