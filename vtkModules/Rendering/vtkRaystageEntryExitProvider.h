/**
 * @class   vtkRaystageEntryExitProvider
 * @brief   Stage 2, the seam: where each pixel's ray enters and leaves the volume.
 *
 * vtkRaystageMapper asks a provider for every frame's entry and exit points.
 * A provider names the EntryExit module (shaders/entryexit/*.glsl) whose
 * rs_entryExit the ray traversal compiles in, prepares what that module reads
 * (Update, lazily: only when the camera, the viewport, the geometry or the
 * opaque scene changed) and binds it (Bind/Unbind). Providers:
 * vtkRaystageEntryExitPoints rasterises a proxy geometry into textures;
 * vtkRaystageBoxEntryExit intersects the plain box in the shader (no passes).
 * Both shorten rays at the opaque scene's depth, captured before the volume.
 */
#ifndef vtkRaystageEntryExitProvider_h
#define vtkRaystageEntryExitProvider_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkNew.h"                  // for vtkNew
#include "vtkObject.h"

#include <vector> // for std::vector

class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;
struct vtkRaystageModule;

class RAYSTAGERENDERING_EXPORT vtkRaystageEntryExitProvider : public vtkObject
{
public:
  vtkTypeMacro(vtkRaystageEntryExitProvider, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The EntryExit module the ray traversal reads this provider with (a vtkRaystageModules record).
  virtual const vtkRaystageModule* GetModule() = 0;

  /// Whether the provider draws a proxy geometry (then it needs SetProxyTriangles).
  virtual bool UsesProxyGeometry() = 0;

  /**
   * The proxy as a triangle soup: 9 floats (three texture coordinates) per
   * triangle, counter-clockwise seen from outside in texture space. Equal
   * triangles change nothing. Ignored by providers that use no proxy.
   */
  virtual void SetProxyTriangles(const std::vector<float>& triangles);

  /**
   * Prepares the entry and exit points of the renderer's current viewport for
   * `vol`, whose texture space textureToClip takes to clip space (VTK's
   * row-major matrices; mirrored: it flips handedness). Does nothing when
   * neither that, the viewport, geometryTime (when the proxy or box changed)
   * nor the opaque scene changed since the last call. False when there is
   * nothing to draw. Call inside a render with the renderer's framebuffer bound.
   */
  bool Update(vtkRenderer* ren, vtkVolume* vol, vtkMatrix4x4* textureToClip, bool mirrored,
    vtkMTimeType geometryTime);

  /// Whether the last Update redrew (false: the earlier points were still valid).
  bool GetLastUpdateRedrew() const { return this->LastUpdateRedrew; }
  /// Updates that redrew, since construction.
  vtkGetMacro(NumberOfRedraws, int);

  ///@{
  /// Activates what the module reads and sets its uniforms; Unbind after drawing.
  virtual void Bind(vtkShaderProgram* program) = 0;
  virtual void Unbind() = 0;
  ///@}

  /// The viewport's depth before the volume, as captured by the last redraw (window depth).
  vtkTextureObject* GetSceneDepth() { return this->SceneDepth; }

  virtual void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkRaystageEntryExitProvider();
  ~vtkRaystageEntryExitProvider() override;

  /// The work of an Update that found the points stale; the scene depth is captured.
  virtual bool Redraw(vtkOpenGLRenderWindow* window, vtkMatrix4x4* textureToClip, bool mirrored) = 0;

  /// The viewport's depth before the volume, copied into SceneDepth (far plane if unreadable).
  bool CaptureSceneDepth(vtkOpenGLRenderWindow* window, const int origin[2]);

  int Size[2] = { 0, 0 };
  vtkNew<vtkTextureObject> SceneDepth;
  float ClipToTexture[16] = { 0 }; // of the last redraw, column-major

private:
  std::vector<double> MakeKey(vtkRenderer* ren, vtkVolume* vol, vtkMatrix4x4* textureToClip,
    const int origin[2], vtkMTimeType geometryTime) const;

  /**
   * Blits the read framebuffer's depth (resolving multisamples) into SceneDepth,
   * reallocated in the read framebuffer's depth format, which a blit needs;
   * false where that format is not one SceneDepth can take or the blit failed.
   */
  bool BlitSceneDepth(vtkOpenGLRenderWindow* window, const int origin[2]);
  /// SceneDepth allocated as `format` (0: 32-bit float, else a vtkTextureObject depth format; -1: depth-stencil).
  void AllocateSceneDepth(vtkOpenGLRenderWindow* window, int format);

  std::vector<double> Key;
  int SceneDepthFormat = -2; // as AllocateSceneDepth's format; -2: none yet
  bool LastUpdateRedrew = false;
  int NumberOfRedraws = 0;
  vtkNew<vtkOpenGLFramebufferObject> DepthClearFramebuffer; // fallback without scene depth

  vtkRaystageEntryExitProvider(const vtkRaystageEntryExitProvider&) = delete;
  void operator=(const vtkRaystageEntryExitProvider&) = delete;
};

#endif
