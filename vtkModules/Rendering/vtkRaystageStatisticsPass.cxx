// VTK-HeaderTest-Exclude: vtkRaystageStatisticsPass.cxx
#include "vtkRaystageStatisticsPass.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <vector>

vtkRaystageStatisticsPass::vtkRaystageStatisticsPass() = default;

vtkRaystageStatisticsPass::~vtkRaystageStatisticsPass() = default;

void vtkRaystageStatisticsPass::AllocateTarget(vtkOpenGLRenderWindow* window, const int size[2])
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

void vtkRaystageStatisticsPass::Run(vtkOpenGLRenderWindow* window, const int size[2],
  const std::function<void()>& draw, vtkIdType& rays, vtkIdType& samples,
  vtkIdType& samplesInNonEmptyBlocks, vtkIdType& textureSamples)
{
  this->AllocateTarget(window, size);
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
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    draw();
  }
  std::vector<float> counts(4 * static_cast<size_t>(size[0]) * size[1]);
  glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_FLOAT, counts.data());
  state->PopFramebufferBindings();
  rays = samples = samplesInNonEmptyBlocks = textureSamples = 0;
  for (size_t i = 0; i < counts.size(); i += 4)
  {
    samples += static_cast<vtkIdType>(counts[i]);
    samplesInNonEmptyBlocks += static_cast<vtkIdType>(counts[i + 1]);
    textureSamples += static_cast<vtkIdType>(counts[i + 2]);
    rays += counts[i + 3] > 0.5f ? 1 : 0;
  }
}

void vtkRaystageStatisticsPass::Release(vtkWindow* window)
{
  this->Target->ReleaseGraphicsResources(window);
  this->Framebuffer->ReleaseGraphicsResources(window);
}
