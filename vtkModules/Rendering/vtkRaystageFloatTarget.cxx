// VTK-HeaderTest-Exclude: vtkRaystageFloatTarget.cxx
#include "vtkRaystageFloatTarget.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkRaystageFloatTarget::vtkRaystageFloatTarget() = default;

vtkRaystageFloatTarget::~vtkRaystageFloatTarget() = default;

void vtkRaystageFloatTarget::Allocate(vtkOpenGLRenderWindow* window, const int size[2])
{
  if (this->Target->GetHandle() && static_cast<int>(this->Target->GetWidth()) == size[0] &&
    static_cast<int>(this->Target->GetHeight()) == size[1])
  {
    return;
  }
  this->Target->ReleaseGraphicsResources(window);
  this->Target->SetContext(window);
  this->Target->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Target->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Target->Allocate2D(size[0], size[1], 4, VTK_FLOAT);
}

void vtkRaystageFloatTarget::Draw(vtkOpenGLRenderWindow* window, const int size[2], float clear,
  const std::function<void()>& draw, std::vector<float>& texels)
{
  this->Allocate(window, size);
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->SetContext(window);
  this->Framebuffer->Bind();
  // Re-attach: the target may have new storage of another size.
  this->Framebuffer->RemoveColorAttachments(1);
  this->Framebuffer->AddColorAttachment(0, this->Target);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->ActivateReadBuffer(0);
  {
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    vtkOpenGLState::ScopedglClearColor savedClear(state);
    state->vtkglViewport(0, 0, size[0], size[1]);
    state->vtkglDisable(GL_BLEND);
    state->vtkglClearColor(clear, clear, clear, clear);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    draw();
  }
  texels.resize(4 * static_cast<size_t>(size[0]) * size[1]);
  glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_FLOAT, texels.data());
  state->PopFramebufferBindings();
}

void vtkRaystageFloatTarget::Release(vtkWindow* window)
{
  this->Target->ReleaseGraphicsResources(window);
  this->Framebuffer->ReleaseGraphicsResources(window);
}
