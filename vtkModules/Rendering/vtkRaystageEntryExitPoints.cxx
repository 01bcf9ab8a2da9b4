#include "vtkRaystageEntryExitPoints.h"

#include "vtkRaystageModules.h"

#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageRasterState.h"
#include "vtkRaystageShaderComposer.h"

#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkRaystageEntryExitPoints);

namespace
{
void AllocateColorTarget(vtkTextureObject* tex, vtkOpenGLRenderWindow* window, const int size[2])
{
  tex->ReleaseGraphicsResources(window);
  tex->SetContext(window);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->Allocate2D(size[0], size[1], 4, VTK_FLOAT);
}

void AllocateDepthTarget(vtkTextureObject* tex, vtkOpenGLRenderWindow* window, const int size[2])
{
  tex->ReleaseGraphicsResources(window);
  tex->SetContext(window);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  tex->AllocateDepth(size[0], size[1], vtkTextureObject::Float32);
}
} // namespace

vtkRaystageEntryExitPoints::vtkRaystageEntryExitPoints() = default;

vtkRaystageEntryExitPoints::~vtkRaystageEntryExitPoints() = default;

void vtkRaystageEntryExitPoints::SetProxyTriangles(
  const std::vector<float>& corners, vtkMatrix4x4* positionToTexture)
{
  float toTexture[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  if (positionToTexture)
  {
    vtkRaystageMatrixUtilities::ToColumnMajor(positionToTexture, toTexture);
  }
  if (corners != this->Triangles || !std::equal(toTexture, toTexture + 16, this->PositionToTexture))
  {
    this->Triangles = corners;
    std::copy(toTexture, toTexture + 16, this->PositionToTexture);
    this->TrianglesUploaded = false;
    this->Modified();
  }
}

void vtkRaystageEntryExitPoints::AllocateTargets(vtkOpenGLRenderWindow* window)
{
  AllocateColorTarget(this->EntryTexture, window, this->Size);
  AllocateColorTarget(this->ExitTexture, window, this->Size);
  AllocateDepthTarget(this->PointsDepth, window, this->Size);
  this->TargetSize[0] = this->Size[0];
  this->TargetSize[1] = this->Size[1];

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->PointsFramebuffer->SetContext(window);
  this->PointsFramebuffer->Bind();
  // The framebuffer skips re-attaching a texture object it holds already, but
  // the object now has new, larger storage: without removing the old
  // attachments a grown view would still draw into the old size.
  this->PointsFramebuffer->RemoveColorAttachments(1);
  this->PointsFramebuffer->RemoveDepthAttachment();
  this->PointsFramebuffer->AddColorAttachment(0, this->EntryTexture);
  this->PointsFramebuffer->AddDepthAttachment(this->PointsDepth);
  state->PopFramebufferBindings();
}

bool vtkRaystageEntryExitPoints::DrawPass(vtkOpenGLRenderWindow* window,
  vtkOpenGLVertexArrayObject* vao, vtkTextureObject* target, bool nearest, float* textureToClip)
{
  // The pass programs never change: compose their text once.
  static const std::string vs = vtkRaystageShaderComposer::ComposeFile("passes/proxy_vertex");
  static const std::string entryFS = vtkRaystageShaderComposer::ComposeFile("passes/entry_points");
  static const std::string exitFS = vtkRaystageShaderComposer::ComposeFile("passes/exit_points");
  const std::string& fs = nearest ? entryFS : exitFS;
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (!program)
  {
    vtkErrorMacro("The " << (nearest ? "entry" : "exit") << "-point program did not compile.");
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  this->PointsFramebuffer->AddColorAttachment(0, target);
  this->PointsFramebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  state->vtkglClearDepth(nearest ? 1.0 : 0.0);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(nearest ? GL_LESS : GL_GREATER);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);

  vao->Bind();
  if (!this->TrianglesUploaded)
  {
    this->TriangleBuffer->Upload(this->Triangles, vtkOpenGLBufferObject::ArrayBuffer);
    this->TrianglesUploaded = true;
  }
  // The attribute binding depends on the program, which the cache may replace.
  vtkRaystageEntryExitPoints::AddCornerAttributes(vao, program, this->TriangleBuffer);

  this->SceneDepth->Activate();
  program->SetUniformi("in_sceneDepth", this->SceneDepth->GetTextureUnit());
  program->SetUniformMatrix4x4("in_textureToClip", textureToClip);
  program->SetUniformMatrix4x4("in_clipToTexture", this->ClipToTexture);
  program->SetUniformMatrix4x4("in_positionToTexture", this->PositionToTexture);
  const float size[2] = { static_cast<float>(this->Size[0]), static_cast<float>(this->Size[1]) };
  program->SetUniform2f("in_viewportSize", size);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(this->Triangles.size() / 6));
  this->SceneDepth->Deactivate();
  vao->Release();
  return true;
}

bool vtkRaystageEntryExitPoints::Redraw(
  vtkOpenGLRenderWindow* window, vtkMatrix4x4* textureToClip, bool mirrored)
{
  if (this->Triangles.empty())
  {
    return false;
  }
  if (this->Size[0] != this->TargetSize[0] || this->Size[1] != this->TargetSize[1] ||
    !this->EntryTexture->GetHandle())
  {
    this->AllocateTargets(window);
  }
  float toClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(textureToClip, toClip);
  vtkOpenGLState* state = window->GetState();
  const vtkRaystageSavedRasterState saved(state);
  state->PushFramebufferBindings();
  this->PointsFramebuffer->Bind();
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  const bool ok = this->DrawPass(window, this->ExitVAO, this->ExitTexture, false, toClip) &&
    this->DrawPass(window, this->EntryVAO, this->EntryTexture, true, toClip);
  glFrontFace(GL_CCW);
  state->vtkglClearDepth(1.0);
  state->PopFramebufferBindings();
  return ok;
}

void vtkRaystageEntryExitPoints::Bind(vtkShaderProgram* program)
{
  this->EntryTexture->Activate();
  this->ExitTexture->Activate();
  program->SetUniformi("in_entryPoints", this->EntryTexture->GetTextureUnit());
  program->SetUniformi("in_exitPoints", this->ExitTexture->GetTextureUnit());
}

void vtkRaystageEntryExitPoints::Unbind()
{
  this->EntryTexture->Deactivate();
  this->ExitTexture->Deactivate();
}

void vtkRaystageEntryExitPoints::ReleaseGraphicsResources(vtkWindow* window)
{
  this->EntryTexture->ReleaseGraphicsResources(window);
  this->ExitTexture->ReleaseGraphicsResources(window);
  this->PointsDepth->ReleaseGraphicsResources(window);
  this->PointsFramebuffer->ReleaseGraphicsResources(window);
  this->TriangleBuffer->ReleaseGraphicsResources();
  this->EntryVAO->ReleaseGraphicsResources();
  this->ExitVAO->ReleaseGraphicsResources();
  this->TrianglesUploaded = false;
  this->TargetSize[0] = this->TargetSize[1] = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkRaystageEntryExitPoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Triangles: " << this->Triangles.size() / 18 << "\n";
}

void vtkRaystageEntryExitPoints::AddCornerAttributes(
  vtkOpenGLVertexArrayObject* vao, vtkShaderProgram* program, vtkOpenGLBufferObject* corners)
{
  // 6 floats a corner: the position, then the texture coordinate.
  const int stride = 6 * sizeof(float);
  vao->AddAttributeArray(program, corners, "positionIn", 0, stride, VTK_FLOAT, 3, false);
  vao->AddAttributeArray(
    program, corners, "textureCoordIn", 3 * sizeof(float), stride, VTK_FLOAT, 3, false);
}

const vtkRaystageModule* vtkRaystageEntryExitPoints::GetModule()
{
  return vtkRaystageModules::Get(vtkRaystageModuleRole::TexturesEntryExit);
}
