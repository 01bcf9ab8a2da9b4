/**
 * @file RaystageFloatFramebuffer.h
 * @brief Unquantised renderings: a renderer drawn into a 32-bit float RGBA
 * texture and read back as raystage::FloatImage.
 *
 * The 8-bit window framebuffer rounds every channel to 1/255, which floors the
 * RMSE against the reference at about 0.3/255 and hides convergence. Here the
 * renderer's scene goes through a vtkFramebufferPass (colour format Float32,
 * delegate vtkRenderStepsPass: the usual opaque, translucent, volumetric and
 * overlay steps) and its colour texture is read with glGetTexImage. The pass
 * still blits into the window, so on-screen captures keep working.
 *
 * With a transparent black background (UseFloatFramebuffer sets it) the texture
 * holds premultiplied linear RGBA in [0,1] as vtkRaystageMapper and
 * vtkOpenGLGPUVolumeRayCastMapper composite it (both blend with GL_ONE,
 * GL_ONE_MINUS_SRC_ALPHA), which is what the reference renderer returns.
 *
 * The pass's depth target is Fixed32 because the stock mapper blits the scene
 * depth into a Fixed32 texture of its own and a blit between depth formats
 * fails (it then draws nothing); windows must not be stencil-capable (the
 * default), or the stock mapper's copy becomes depth-stencil and fails the same way.
 */
#ifndef RaystageFloatFramebuffer_h
#define RaystageFloatFramebuffer_h

#include "FloatImage.h" // RaystageCore

class vtkFramebufferPass;
class vtkRenderer;

namespace raystage_toolkit
{
/**
 * Installs a Float32 vtkFramebufferPass (over vtkRenderStepsPass) as the
 * renderer's pass and sets a transparent black background (the window does not
 * need alpha bit planes: the float texture always has alpha). Returns the pass,
 * owned by the renderer; the renderer releases it with its graphics resources.
 */
vtkFramebufferPass* UseFloatFramebuffer(vtkRenderer* renderer);

/**
 * The colour texture of the renderer's float pass (installed with
 * UseFloatFramebuffer) as float RGBA, row 0 at the bottom, as of the last
 * render. False (and `out` empty) when there is no such pass or nothing has
 * been rendered yet.
 */
bool ReadFloatFramebuffer(vtkRenderer* renderer, raystage::FloatImage& out);

/// Renders the renderer's window, then ReadFloatFramebuffer.
bool RenderFloat(vtkRenderer* renderer, raystage::FloatImage& out);

/// Counts the non-finite (NaN or Inf) channel values of an image.
long long CountNonFinite(const raystage::FloatImage& image);
} // namespace raystage_toolkit

#endif
