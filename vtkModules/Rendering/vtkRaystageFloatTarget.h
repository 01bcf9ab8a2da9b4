/**
 * @class   vtkRaystageFloatTarget
 * @brief   An off-screen RGBA float target: draw into it, read it back.
 *
 * The statistics pass and the pieces' partial accumulators
 * (vtkRaystagePieceCompositor) both draw one ray-traversal pass into 32-bit
 * float texels and read them back unquantised.
 */
#ifndef vtkRaystageFloatTarget_h
#define vtkRaystageFloatTarget_h

#include "vtkNew.h"

#include <functional>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkRaystageFloatTarget
{
public:
  vtkRaystageFloatTarget();
  ~vtkRaystageFloatTarget();
  vtkRaystageFloatTarget(const vtkRaystageFloatTarget&) = delete;
  void operator=(const vtkRaystageFloatTarget&) = delete;

  /**
   * Clears a size[0] x size[1] target to `clear` in every channel, runs `draw`
   * into it (no blending) and reads it back into `texels` (RGBA, row by row).
   */
  void Draw(vtkOpenGLRenderWindow* window, const int size[2], float clear,
    const std::function<void()>& draw, std::vector<float>& texels);

  void Release(vtkWindow* window);

private:
  void Allocate(vtkOpenGLRenderWindow* window, const int size[2]);

  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkTextureObject> Target;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageFloatTarget.h
