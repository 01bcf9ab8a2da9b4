// VTK-HeaderTest-Exclude: vtkRaystageStageCapture.cxx
#include "vtkRaystageStageCapture.h"

#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageRasterState.h"
#include "vtkRaystageShaderComposer.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace
{
using M = vtkRaystageModes;
constexpr int ProxyStage = M::STAGE_PROXY_GEOMETRY;
constexpr int EntryStage = M::STAGE_ENTRY_POINTS;
constexpr int ExitStage = M::STAGE_EXIT_POINTS;
constexpr int RayLengthStage = M::STAGE_RAY_LENGTH;
constexpr int AccumulatedOpacityStage = M::STAGE_ACCUMULATED_OPACITY;
constexpr int FinalStage = M::STAGE_FINAL_COLOUR;

void AllocateTexture(vtkTextureObject* tex, vtkOpenGLRenderWindow* window, const int size[2],
  bool depth)
{
  tex->ReleaseGraphicsResources(window);
  tex->SetContext(window);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (depth)
  {
    tex->AllocateDepth(size[0], size[1], vtkTextureObject::Float32);
  }
  else
  {
    tex->Allocate2D(size[0], size[1], 4, VTK_FLOAT);
  }
}
} // namespace

vtkRaystageStageCapture::vtkRaystageStageCapture() = default;

vtkRaystageStageCapture::~vtkRaystageStageCapture() = default;

const char* vtkRaystageStageCapture::Name(int stage)
{
  static const char* const names[NumberOfStages] = { "proxy_geometry", "entry_points",
    "exit_points", "ray_length", "sample_count", "skipped_fraction", "accumulated_opacity",
    "depth", "final_colour" };
  return stage >= 0 && stage < NumberOfStages ? names[stage] : nullptr;
}

void vtkRaystageStageCapture::Begin(const int size[2])
{
  this->Size[0] = size[0];
  this->Size[1] = size[1];
  const size_t values = 4 * static_cast<size_t>(size[0]) * static_cast<size_t>(size[1]);
  for (std::vector<float>& texels : this->Texels)
  {
    texels.assign(values, 0.0f);
  }
}

void vtkRaystageStageCapture::DrawStage(
  vtkOpenGLRenderWindow* window, int stage, const std::function<void()>& draw)
{
  this->Target.Draw(window, this->Size, 0.0f, draw, this->Texels[stage]);
}

void vtkRaystageStageCapture::AllocateProxyTargets(vtkOpenGLRenderWindow* window)
{
  AllocateTexture(this->ProxyColour, window, this->Size, false);
  AllocateTexture(this->ProxyDepth, window, this->Size, true);
  this->ProxyTargetSize[0] = this->Size[0];
  this->ProxyTargetSize[1] = this->Size[1];
  this->ProxyFramebuffer->SetContext(window);
  this->ProxyFramebuffer->Bind();
  // New storage of another size: attach again (the framebuffer skips a held object).
  this->ProxyFramebuffer->RemoveColorAttachments(1);
  this->ProxyFramebuffer->RemoveDepthAttachment();
  this->ProxyFramebuffer->AddColorAttachment(0, this->ProxyColour);
  this->ProxyFramebuffer->AddDepthAttachment(this->ProxyDepth);
}

bool vtkRaystageStageCapture::DrawProxy(vtkOpenGLRenderWindow* window,
  const std::vector<float>& triangles, const float textureToClip[16], bool mirrored)
{
  static const std::string vs = vtkRaystageShaderComposer::ComposeFile("passes/proxy_vertex");
  static const std::string fs = vtkRaystageShaderComposer::ComposeFile("passes/proxy_front_faces");
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  const vtkRaystageSavedRasterState saved(state);
  state->PushFramebufferBindings();
  if (this->ProxyTargetSize[0] != this->Size[0] || this->ProxyTargetSize[1] != this->Size[1] ||
    !this->ProxyColour->GetHandle())
  {
    this->AllocateProxyTargets(window);
  }
  this->ProxyFramebuffer->Bind();
  this->ProxyFramebuffer->ActivateDrawBuffers(1);
  this->ProxyFramebuffer->ActivateReadBuffer(0);
  state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE); // the shader keeps front faces
  state->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  state->vtkglClearDepth(1.0);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_LESS);
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  this->ProxyVAO->Bind();
  this->ProxyTriangles->Upload(triangles, vtkOpenGLBufferObject::ArrayBuffer);
  vtkRaystageEntryExitPoints::AddCornerAttributes(this->ProxyVAO, program, this->ProxyTriangles);
  program->SetUniformMatrix4x4("in_textureToClip", const_cast<float*>(textureToClip));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size() / 6));
  this->ProxyVAO->Release();
  glFrontFace(GL_CCW);
  glReadPixels(0, 0, this->Size[0], this->Size[1], GL_RGBA, GL_FLOAT,
    this->Texels[ProxyStage].data());
  state->PopFramebufferBindings();
  return true;
}

void vtkRaystageStageCapture::FillEmpty(int stage, int alphaFrom)
{
  std::vector<float>& texels = this->Texels[stage];
  std::fill(texels.begin(), texels.end(), 0.0f);
  if (alphaFrom >= 0)
  {
    const std::vector<float>& from = this->Texels[alphaFrom];
    for (size_t i = 3; i < texels.size(); i += 4)
    {
      texels[i] = from[i];
    }
  }
}

void vtkRaystageStageCapture::DeriveRayLength()
{
  const std::vector<float>& entry = this->Texels[EntryStage];
  const std::vector<float>& exit = this->Texels[ExitStage];
  std::vector<float>& length = this->Texels[RayLengthStage];
  for (size_t i = 0; i < length.size(); i += 4)
  {
    const bool ray = entry[i + 3] > 0.5f;
    const float dx = exit[i] - entry[i], dy = exit[i + 1] - entry[i + 1],
                dz = exit[i + 2] - entry[i + 2];
    const float len = ray ? std::sqrt(dx * dx + dy * dy + dz * dz) : 0.0f;
    length[i] = length[i + 1] = length[i + 2] = len;
    length[i + 3] = ray ? 1.0f : 0.0f;
  }
}

void vtkRaystageStageCapture::DeriveAccumulatedOpacity()
{
  const std::vector<float>& final = this->Texels[FinalStage];
  std::vector<float>& opacity = this->Texels[AccumulatedOpacityStage];
  for (size_t i = 0; i < opacity.size(); i += 4)
  {
    std::fill(opacity.begin() + i, opacity.begin() + i + 4, final[i + 3]);
  }
}

void vtkRaystageStageCapture::Finish()
{
  this->DeriveRayLength();
  this->DeriveAccumulatedOpacity();
  const vtkIdType pixels = static_cast<vtkIdType>(this->Size[0]) * this->Size[1];
  for (int stage = 0; stage < NumberOfStages; ++stage)
  {
    if (!this->Images[stage])
    {
      this->Images[stage] = vtkSmartPointer<vtkImageData>::New();
    }
    vtkImageData* image = this->Images[stage];
    image->SetDimensions(this->Size[0], this->Size[1], 1);
    vtkNew<vtkFloatArray> rgba;
    rgba->SetName("RGBA");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(pixels);
    std::memcpy(rgba->GetPointer(0), this->Texels[stage].data(), sizeof(float) * 4 * pixels);
    image->GetPointData()->SetScalars(rgba);
    image->Modified();
    std::vector<float>().swap(this->Texels[stage]); // the image holds them now
  }
  ++this->Count;
}

vtkImageData* vtkRaystageStageCapture::Get(int stage) const
{
  return stage >= 0 && stage < NumberOfStages ? this->Images[stage].Get() : nullptr;
}

void vtkRaystageStageCapture::Release(vtkWindow* window)
{
  this->Target.Release(window);
  this->ProxyColour->ReleaseGraphicsResources(window);
  this->ProxyDepth->ReleaseGraphicsResources(window);
  this->ProxyFramebuffer->ReleaseGraphicsResources(window);
  this->ProxyTriangles->ReleaseGraphicsResources();
  this->ProxyVAO->ReleaseGraphicsResources();
  this->ProxyTargetSize[0] = this->ProxyTargetSize[1] = 0;
}
