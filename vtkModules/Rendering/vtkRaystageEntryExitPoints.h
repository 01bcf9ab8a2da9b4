/**
 * @class   vtkRaystageEntryExitPoints
 * @brief   Entry/exit stage: rasterises a proxy geometry into ray entry and exit points.
 *
 * Draws the proxy (triangles whose vertices are volume texture coordinates) into
 * two float RGBA textures the size of the viewport: the entry texture holds the
 * texture coordinate where each pixel's ray enters the proxy, the exit texture
 * where it leaves (alpha 1 where there is a ray). The nearest fragment is the
 * entry; if it is a back face the camera is inside and the ray starts on the near
 * plane (near-plane cap). The depth of the opaque geometry already in the
 * framebuffer shortens the exit, and hides entries behind it.
 *
 * Used by vtkRaystageMapper; callable on its own for debugging a proxy.
 */
#ifndef vtkRaystageEntryExitPoints_h
#define vtkRaystageEntryExitPoints_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkNew.h"                  // for vtkNew
#include "vtkObject.h"

#include <vector> // for std::vector

class vtkMatrix4x4;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class RAYSTAGERENDERING_EXPORT vtkRaystageEntryExitPoints : public vtkObject
{
public:
  static vtkRaystageEntryExitPoints* New();
  vtkTypeMacro(vtkRaystageEntryExitPoints, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The proxy as a triangle soup: 9 floats (three texture coordinates) per
   * triangle, counter-clockwise seen from outside in texture space.
   */
  void SetProxyTriangles(const std::vector<float>& triangles);

  /**
   * Draws entry and exit points for the renderer's current viewport.
   * textureToClip maps texture space to clip space (VTK row-major convention);
   * mirrored says whether it flips handedness (then front faces are clockwise).
   * Must be called inside a render, with the renderer's framebuffer bound.
   */
  bool Render(vtkRenderer* ren, vtkMatrix4x4* textureToClip, bool mirrored);

  ///@{
  /// The last entry and exit textures (RGBA32F, viewport size).
  vtkTextureObject* GetEntryTexture() { return this->EntryTexture; }
  vtkTextureObject* GetExitTexture() { return this->ExitTexture; }
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkRaystageEntryExitPoints();
  ~vtkRaystageEntryExitPoints() override;

  bool CaptureSceneDepth(vtkOpenGLRenderWindow* window, const int origin[2]);
  void AllocateTargets(vtkOpenGLRenderWindow* window);
  /// nearest: the entry pass (depth LESS); otherwise the exit pass (depth GREATER).
  bool DrawPass(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    vtkTextureObject* target, bool nearest, float* textureToClip, float* clipToTexture);

  int Size[2] = { 0, 0 };
  std::vector<float> Triangles;
  bool TrianglesUploaded = false;

  vtkNew<vtkTextureObject> EntryTexture;
  vtkNew<vtkTextureObject> ExitTexture;
  vtkNew<vtkTextureObject> SceneDepth;
  vtkNew<vtkTextureObject> PointsDepth;
  vtkNew<vtkOpenGLFramebufferObject> DepthClearFramebuffer; // fallback without scene depth
  vtkNew<vtkOpenGLFramebufferObject> PointsFramebuffer;
  vtkNew<vtkOpenGLBufferObject> TriangleBuffer;
  vtkNew<vtkOpenGLVertexArrayObject> EntryVAO;
  vtkNew<vtkOpenGLVertexArrayObject> ExitVAO;

private:
  vtkRaystageEntryExitPoints(const vtkRaystageEntryExitPoints&) = delete;
  void operator=(const vtkRaystageEntryExitPoints&) = delete;
};

#endif
