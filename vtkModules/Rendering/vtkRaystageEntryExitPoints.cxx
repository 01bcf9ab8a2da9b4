#include "vtkRaystageEntryExitPoints.h"

#include "vtkRaystageMatrixUtilities.h"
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

void vtkRaystageEntryExitPoints::SetProxyTriangles(const std::vector<float>& triangles)
{
  if (triangles != this->Triangles)
  {
    this->Triangles = triangles;
    this->TrianglesUploaded = false;
    this->Modified();
  }
}

void vtkRaystageEntryExitPoints::AllocateTargets(vtkOpenGLRenderWindow* window)
{
  AllocateColorTarget(this->EntryTexture, window, this->Size);
  AllocateColorTarget(this->ExitTexture, window, this->Size);
  AllocateDepthTarget(this->SceneDepth, window, this->Size);
  AllocateDepthTarget(this->PointsDepth, window, this->Size);

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->DepthClearFramebuffer->SetContext(window);
  this->DepthClearFramebuffer->Bind();
  this->DepthClearFramebuffer->AddDepthAttachment(this->SceneDepth);
  this->PointsFramebuffer->SetContext(window);
  this->PointsFramebuffer->Bind();
  this->PointsFramebuffer->AddColorAttachment(0, this->EntryTexture);
  this->PointsFramebuffer->AddDepthAttachment(this->PointsDepth);
  state->PopFramebufferBindings();
}

bool vtkRaystageEntryExitPoints::CaptureSceneDepth(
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
  state->PushDrawFramebufferBinding();
  this->DepthClearFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  state->PopDrawFramebufferBinding();
  return false;
}

bool vtkRaystageEntryExitPoints::DrawPass(vtkOpenGLRenderWindow* window,
  vtkOpenGLVertexArrayObject* vao, vtkTextureObject* target, bool nearest, float* textureToClip,
  float* clipToTexture)
{
  // The pass programs never change: compose their text once.
  static const std::string vs = vtkRaystageShaderComposer::ComposeFile("proxy_vertex");
  static const std::string entryFS = vtkRaystageShaderComposer::ComposeFile("entry_points");
  static const std::string exitFS = vtkRaystageShaderComposer::ComposeFile("exit_points");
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
  vao->AddAttributeArray(program, this->TriangleBuffer, "textureCoordIn", 0,
    3 * sizeof(float), VTK_FLOAT, 3, false);

  this->SceneDepth->Activate();
  program->SetUniformi("in_sceneDepth", this->SceneDepth->GetTextureUnit());
  program->SetUniformMatrix4x4("in_textureToClip", textureToClip);
  program->SetUniformMatrix4x4("in_clipToTexture", clipToTexture);
  const float size[2] = { static_cast<float>(this->Size[0]), static_cast<float>(this->Size[1]) };
  program->SetUniform2f("in_viewportSize", size);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(this->Triangles.size() / 3));
  this->SceneDepth->Deactivate();
  vao->Release();
  return true;
}

bool vtkRaystageEntryExitPoints::Render(
  vtkRenderer* ren, vtkMatrix4x4* textureToClip, bool mirrored)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window || this->Triangles.empty())
  {
    return false;
  }
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  if (size[0] != this->Size[0] || size[1] != this->Size[1] || !this->EntryTexture->GetHandle())
  {
    this->Size[0] = size[0];
    this->Size[1] = size[1];
    this->AllocateTargets(window);
  }
  this->CaptureSceneDepth(window, origin);

  vtkNew<vtkMatrix4x4> clipToTextureMatrix;
  vtkMatrix4x4::Invert(textureToClip, clipToTextureMatrix);
  float toClip[16], toTexture[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(textureToClip, toClip);
  vtkRaystageMatrixUtilities::ToColumnMajor(clipToTextureMatrix, toTexture);

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglClearColor savedClearColor(state);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable savedScissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  state->PushFramebufferBindings();
  this->PointsFramebuffer->Bind();
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  const bool ok = this->DrawPass(window, this->ExitVAO, this->ExitTexture, false,
                    toClip, toTexture) &&
    this->DrawPass(window, this->EntryVAO, this->EntryTexture, true, toClip,
      toTexture);
  glFrontFace(GL_CCW);
  state->vtkglClearDepth(1.0);
  state->PopFramebufferBindings();
  return ok;
}

void vtkRaystageEntryExitPoints::ReleaseGraphicsResources(vtkWindow* window)
{
  this->EntryTexture->ReleaseGraphicsResources(window);
  this->ExitTexture->ReleaseGraphicsResources(window);
  this->SceneDepth->ReleaseGraphicsResources(window);
  this->PointsDepth->ReleaseGraphicsResources(window);
  this->DepthClearFramebuffer->ReleaseGraphicsResources(window);
  this->PointsFramebuffer->ReleaseGraphicsResources(window);
  this->TriangleBuffer->ReleaseGraphicsResources();
  this->EntryVAO->ReleaseGraphicsResources();
  this->ExitVAO->ReleaseGraphicsResources();
  this->TrianglesUploaded = false;
  this->Size[0] = this->Size[1] = 0;
}

void vtkRaystageEntryExitPoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Triangles: " << this->Triangles.size() / 9 << "\n";
}
