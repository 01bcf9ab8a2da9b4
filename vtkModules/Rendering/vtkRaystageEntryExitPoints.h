/**
 * @class   vtkRaystageEntryExitPoints
 * @brief   Entry/exit provider that rasterises a proxy geometry into ray entry and exit points.
 *
 * Draws the proxy (triangles whose corners are drawn at their positions and
 * carry their texture coordinates: a proxy whose points were moved draws the
 * volume moved) into two float RGBA textures the size of the viewport: the entry texture holds the
 * texture coordinate where each pixel's ray enters the proxy, the exit texture
 * where it leaves (alpha 1 where there is a ray). The nearest fragment is the
 * entry; if it is a back face the camera is inside and the ray starts on the near
 * plane (near-plane cap). The depth of the opaque geometry already in the
 * framebuffer shortens the exit, and hides entries behind it.
 *
 * The vtkRaystageEntryExitProvider of vtkRaystageMapper for a connected,
 * clipped or tight proxy (EntryExit module "Textures"); callable on its own
 * for debugging a proxy.
 */
#ifndef vtkRaystageEntryExitPoints_h
#define vtkRaystageEntryExitPoints_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkNew.h"                  // for vtkNew
#include "vtkRaystageEntryExitProvider.h"

#include <vector> // for std::vector

class vtkMatrix4x4;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class RAYSTAGERENDERING_EXPORT vtkRaystageEntryExitPoints : public vtkRaystageEntryExitProvider
{
public:
  static vtkRaystageEntryExitPoints* New();
  vtkTypeMacro(vtkRaystageEntryExitPoints, vtkRaystageEntryExitProvider);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const vtkRaystageModule* GetModule() override;
  bool UsesProxyGeometry() override { return true; }

  void SetProxyTriangles(const std::vector<float>& corners, vtkMatrix4x4* positionToTexture) override;

  /// in_entryPoints, in_exitPoints.
  void Bind(vtkShaderProgram* program) override;
  void Unbind() override;

  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// Binds a buffer of SetProxyTriangles' corners to positionIn and textureCoordIn of
  /// shaders/passes/proxy_vertex.glsl (also for the stage capture's proxy view).
  static void AddCornerAttributes(
    vtkOpenGLVertexArrayObject* vao, vtkShaderProgram* program, vtkOpenGLBufferObject* corners);

protected:
  vtkRaystageEntryExitPoints();
  ~vtkRaystageEntryExitPoints() override;

  /// Draws the exit pass, then the entry pass, into the textures.
  bool Redraw(vtkOpenGLRenderWindow* window, vtkMatrix4x4* textureToClip, bool mirrored) override;
  void AllocateTargets(vtkOpenGLRenderWindow* window);
  /// nearest: the entry pass (depth LESS); otherwise the exit pass (depth GREATER).
  bool DrawPass(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    vtkTextureObject* target, bool nearest, float* textureToClip);

  int TargetSize[2] = { 0, 0 };
  std::vector<float> Triangles; // 6 floats a corner: position, texture coordinate
  bool TrianglesUploaded = false;
  float PositionToTexture[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }; // column-major

  vtkNew<vtkTextureObject> EntryTexture;
  vtkNew<vtkTextureObject> ExitTexture;
  vtkNew<vtkTextureObject> PointsDepth;
  vtkNew<vtkOpenGLFramebufferObject> PointsFramebuffer;
  vtkNew<vtkOpenGLBufferObject> TriangleBuffer;
  vtkNew<vtkOpenGLVertexArrayObject> EntryVAO;
  vtkNew<vtkOpenGLVertexArrayObject> ExitVAO;

private:
  vtkRaystageEntryExitPoints(const vtkRaystageEntryExitPoints&) = delete;
  void operator=(const vtkRaystageEntryExitPoints&) = delete;
};

#endif
