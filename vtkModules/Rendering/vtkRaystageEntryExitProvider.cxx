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

void vtkRaystageEntryExitProvider::SetProxyTriangles(const std::vector<float>&, vtkMatrix4x4*) {}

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
    this->SceneDepth->ReleaseGraphicsResources(window);
    this->SceneDepth->SetContext(window);
    this->SceneDepth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->SceneDepth->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->SceneDepth->AllocateDepth(size[0], size[1], vtkTextureObject::Float32);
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

bool vtkRaystageEntryExitProvider::CaptureSceneDepth(
  vtkOpenGLRenderWindow* window, const int origin[2])
{
  // glCopyTexSubImage2D converts between depth formats (a blit would need the
  // render window's exact depth format).
  while (glGetError() != GL_NO_ERROR)
  {
  }
  this->SceneDepth->CopyFromFrameBuffer(origin[0], origin[1], 0, 0, this->Size[0], this->Size[1]);
  this->SceneDepth->Deactivate();
  if (glGetError() == GL_NO_ERROR)
  {
    return true;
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
