#include "vtkRaystageEntryExitProvider.h"

#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModules.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

#include <algorithm>

vtkRaystageEntryExitProvider::vtkRaystageEntryExitProvider() = default;

vtkRaystageEntryExitProvider::~vtkRaystageEntryExitProvider() = default;

void vtkRaystageEntryExitProvider::SetProxyTriangles(const std::vector<float>&) {}

std::vector<double> vtkRaystageEntryExitProvider::MakeKey(vtkRenderer* ren, vtkVolume* vol,
  vtkMatrix4x4* textureToClip, const int origin[2], vtkMTimeType geometryTime) const
{
  // Everything the points depend on: the camera and volume (textureToClip),
  // the viewport, the geometry, and the opaque scene whose depth clips the rays
  // (the other visible props' redraw times).
  std::vector<double> key(textureToClip->GetData(), textureToClip->GetData() + 16);
  key.insert(key.end(), { static_cast<double>(this->Size[0]), static_cast<double>(this->Size[1]),
                          static_cast<double>(origin[0]), static_cast<double>(origin[1]),
                          static_cast<double>(geometryTime) });
  vtkMTimeType scene = 0;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop != vol && prop->GetVisibility())
    {
      scene = std::max(scene, prop->GetRedrawMTime());
    }
  }
  key.push_back(static_cast<double>(scene));
  key.push_back(static_cast<double>(props->GetNumberOfItems()));
  return key;
}

bool vtkRaystageEntryExitProvider::Update(vtkRenderer* ren, vtkVolume* vol,
  vtkMatrix4x4* textureToClip, bool mirrored, vtkMTimeType geometryTime)
{
  this->LastUpdateRedrew = false;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (!window || size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  if (size[0] != this->Size[0] || size[1] != this->Size[1] || !this->SceneDepth->GetHandle())
  {
    this->Size[0] = size[0];
    this->Size[1] = size[1];
    this->AllocateSceneDepth(window, this->SceneDepthFormat < -1 ? vtkTextureObject::Float32
                                                                   : this->SceneDepthFormat);
    this->Key.clear();
  }
  std::vector<double> key = this->MakeKey(ren, vol, textureToClip, origin, geometryTime);
  if (key == this->Key)
  {
    return true;
  }
  vtkNew<vtkMatrix4x4> clipToTexture;
  vtkMatrix4x4::Invert(textureToClip, clipToTexture);
  vtkRaystageMatrixUtilities::ToColumnMajor(clipToTexture, this->ClipToTexture);
  this->CaptureSceneDepth(window, origin);
  if (!this->Redraw(window, textureToClip, mirrored))
  {
    this->Key.clear();
    return false;
  }
  this->Key = std::move(key);
  this->LastUpdateRedrew = true;
  ++this->NumberOfRedraws;
  return true;
}

void vtkRaystageEntryExitProvider::AllocateSceneDepth(vtkOpenGLRenderWindow* window, int format)
{
  this->SceneDepth->ReleaseGraphicsResources(window);
  this->SceneDepth->SetContext(window);
  this->SceneDepth->SetMinificationFilter(vtkTextureObject::Nearest);
  this->SceneDepth->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (format < 0)
  {
    this->SceneDepth->AllocateDepthStencil(this->Size[0], this->Size[1]);
  }
  else
  {
    this->SceneDepth->AllocateDepth(this->Size[0], this->Size[1], format);
  }
  this->SceneDepthFormat = format;
}

bool vtkRaystageEntryExitProvider::BlitSceneDepth(
  vtkOpenGLRenderWindow* window, const int origin[2])
{
  GLint readFramebuffer = 0, depthBits = 0, stencilBits = 0, type = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  const GLenum depth = readFramebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  const GLenum stencil = readFramebuffer ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, stencil, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  int format = type == GL_FLOAT ? vtkTextureObject::Float32
    : depthBits == 16           ? vtkTextureObject::Fixed16
    : depthBits == 32           ? vtkTextureObject::Fixed32
                                : vtkTextureObject::Fixed24;
  format = stencilBits > 0 ? -1 : format;
  if (glGetError() != GL_NO_ERROR || depthBits <= 0 ||
    (stencilBits > 0 && (depthBits != 24 || type == GL_FLOAT)))
  {
    return false; // no depth, or a depth-stencil format SceneDepth cannot take
  }
  if (format != this->SceneDepthFormat)
  {
    this->AllocateSceneDepth(window, format);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushDrawFramebufferBinding();
  this->DepthClearFramebuffer->SetContext(window);
  this->DepthClearFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->DepthClearFramebuffer->AddDepthAttachment(this->SceneDepth);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(origin[0], origin[1], origin[0] + this->Size[0], origin[1] + this->Size[1], 0,
    0, this->Size[0], this->Size[1], GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const bool blitted = glGetError() == GL_NO_ERROR;
  state->PopDrawFramebufferBinding();
  return blitted;
}

bool vtkRaystageEntryExitProvider::CaptureSceneDepth(
  vtkOpenGLRenderWindow* window, const int origin[2])
{
  // A blit in the read framebuffer's own depth format: it resolves multisamples too
  // (vtkTextureObject::CopyFromFrameBuffer resolves into a 24-bit depth, which a
  // window of another format refuses, and its error is not seen here).
  while (glGetError() != GL_NO_ERROR)
  {
  }
  if (this->BlitSceneDepth(window, origin))
  {
    return true;
  }
  // Single-sampled: glCopyTexSubImage2D converts between depth formats.
  while (glGetError() != GL_NO_ERROR)
  {
  }
  if (window->GetMultiSamples() == 0)
  {
    this->SceneDepth->CopyFromFrameBuffer(origin[0], origin[1], 0, 0, this->Size[0], this->Size[1]);
    this->SceneDepth->Deactivate();
    if (glGetError() == GL_NO_ERROR)
    {
      return true;
    }
  }
  // No readable scene depth: treat the scene as empty (far plane everywhere).
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->DepthClearFramebuffer->SetContext(window);
  this->DepthClearFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->DepthClearFramebuffer->AddDepthAttachment(this->SceneDepth);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  state->PopFramebufferBindings();
  return false;
}

void vtkRaystageEntryExitProvider::ReleaseGraphicsResources(vtkWindow* window)
{
  this->SceneDepth->ReleaseGraphicsResources(window);
  this->DepthClearFramebuffer->ReleaseGraphicsResources(window);
  this->Key.clear();
  this->Size[0] = this->Size[1] = 0;
}

void vtkRaystageEntryExitProvider::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkRaystageModule* module = this->GetModule();
  os << indent << "Module: " << (module ? module->Name : std::string("(none)")) << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "NumberOfRedraws: " << this->NumberOfRedraws << "\n";
}
