#include "RaystageFloatFramebuffer.h"

#include "vtkFramebufferPass.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>

namespace raystage_toolkit
{
vtkFramebufferPass* UseFloatFramebuffer(vtkRenderer* renderer)
{
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> pass;
  pass->SetDelegatePass(steps);
  pass->SetColorFormat(vtkTextureObject::Float32);
  // Fixed32: the depth format vtkOpenGLGPUVolumeRayCastMapper allocates for its
  // copy of the scene depth (AllocateDepth(..., 4) in VTK 9.2) and blits into; a
  // blit between different depth formats fails with GL_INVALID_OPERATION and the
  // stock mapper then draws nothing.
  pass->SetDepthFormat(vtkTextureObject::Fixed32);
  renderer->SetPass(pass);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetBackgroundAlpha(0.0);
  renderer->GradientBackgroundOff();
  renderer->TexturedBackgroundOff();
  return pass;
}

bool ReadFloatFramebuffer(vtkRenderer* renderer, raystage::FloatImage& out)
{
  out = raystage::FloatImage();
  auto* pass = renderer ? vtkFramebufferPass::SafeDownCast(renderer->GetPass()) : nullptr;
  auto* window =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  vtkTextureObject* texture = pass ? pass->GetColorTexture() : nullptr;
  if (!window || !texture || !texture->GetHandle())
  {
    return false;
  }
  const int width = static_cast<int>(texture->GetWidth());
  const int height = static_cast<int>(texture->GetHeight());
  if (width <= 0 || height <= 0)
  {
    return false;
  }
  window->MakeCurrent();
  raystage::FloatImage image(width, height);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  texture->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, image.Pixels.data());
  texture->Deactivate();
  if (glGetError() != GL_NO_ERROR)
  {
    return false;
  }
  out = std::move(image);
  return true;
}

bool RenderFloat(vtkRenderer* renderer, raystage::FloatImage& out)
{
  if (!renderer || !renderer->GetRenderWindow())
  {
    out = raystage::FloatImage();
    return false;
  }
  renderer->GetRenderWindow()->Render();
  return ReadFloatFramebuffer(renderer, out);
}

long long CountNonFinite(const raystage::FloatImage& image)
{
  long long count = 0;
  for (float v : image.Pixels)
  {
    count += std::isfinite(v) ? 0 : 1;
  }
  return count;
}
} // namespace raystage_toolkit
