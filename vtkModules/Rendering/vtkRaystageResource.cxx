// VTK-HeaderTest-Exclude: vtkRaystageResource.cxx
#include "vtkRaystageResource.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>

//------------------------------------------------------------------------------
bool vtkRaystageResource::Prepare(const vtkRaystageResourceContext&)
{
  return this->IsReady();
}

void vtkRaystageResource::Bind(vtkShaderProgram*, const vtkRaystageResourceContext&) {}

void vtkRaystageResource::BindTexture(vtkShaderProgram* program, const char* name)
{
  this->Texture->Activate();
  program->SetUniformi(name, this->Texture->GetTextureUnit());
}

void vtkRaystageResource::Release(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
}

void vtkRaystageResource::ResetTexture(vtkOpenGLRenderWindow* window)
{
  vtkTextureObject* texture = this->Texture;
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
}

//------------------------------------------------------------------------------
vtkRaystageResourceSet::vtkRaystageResourceSet() = default;
vtkRaystageResourceSet::~vtkRaystageResourceSet() = default;

vtkRaystageResource* vtkRaystageResourceSet::Find(vtkRaystageResourceFactory kind) const
{
  for (const auto& made : this->Made)
  {
    if (made.first == kind)
    {
      return made.second.get();
    }
  }
  return nullptr;
}

vtkRaystageResource* vtkRaystageResourceSet::Get(vtkRaystageResourceFactory kind)
{
  vtkRaystageResource* found = this->Find(kind);
  if (!found)
  {
    this->Made.emplace_back(kind, kind());
    found = this->Made.back().second.get();
  }
  return found;
}

bool vtkRaystageResourceSet::Prepare(const std::vector<vtkRaystageResourceFactory>& kinds,
  const vtkRaystageResourceContext& context)
{
  bool ready = true;
  for (vtkRaystageResourceFactory kind : kinds)
  {
    ready = ready && this->Get(kind)->Prepare(context);
  }
  return ready;
}

void vtkRaystageResourceSet::Bind(const std::vector<vtkRaystageResourceFactory>& kinds,
  vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  for (vtkRaystageResourceFactory kind : kinds)
  {
    this->Get(kind)->Bind(program, context);
  }
}

void vtkRaystageResourceSet::Unbind(const std::vector<vtkRaystageResourceFactory>& kinds)
{
  for (vtkRaystageResourceFactory kind : kinds)
  {
    this->Get(kind)->Unbind();
  }
}

void vtkRaystageResourceSet::Release(vtkWindow* window)
{
  for (auto& made : this->Made)
  {
    made.second->Release(window);
  }
}
