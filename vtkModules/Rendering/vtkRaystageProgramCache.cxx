// VTK-HeaderTest-Exclude: vtkRaystageProgramCache.cxx
#include "vtkRaystageProgramCache.h"

#include "vtkRaystageModules.h"

#include "vtkRaystageShaderComposer.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"

#include <cstdint>
#include "vtk_glew.h"

namespace
{
/**
 * A shader program that compiles each of its shaders once and keeps the
 * fragment shader's log instead of printing the whole text (what
 * vtkShaderProgram::CompileShader does); the cache reports it by slot and line.
 */
class vtkRaystageQuadProgram : public vtkShaderProgram
{
public:
  static vtkRaystageQuadProgram* New();
  vtkTypeMacro(vtkRaystageQuadProgram, vtkShaderProgram);

  std::string CompileLog;

protected:
  vtkRaystageQuadProgram() = default;
  ~vtkRaystageQuadProgram() override = default;

  int CompileShader() override
  {
    if (!this->GetVertexShader()->Compile())
    {
      this->CompileLog = "quad vertex shader: " + this->GetVertexShader()->GetError();
      return 0;
    }
    if (!this->GetFragmentShader()->Compile())
    {
      this->CompileLog = this->GetFragmentShader()->GetError();
      return 0;
    }
    if (!this->AttachShader(this->GetVertexShader()) ||
      !this->AttachShader(this->GetFragmentShader()) || !this->Link())
    {
      this->CompileLog = "link: " + this->GetError();
      return 0;
    }
    this->Compiled = true;
    return 1;
  }

private:
  vtkRaystageQuadProgram(const vtkRaystageQuadProgram&) = delete;
  void operator=(const vtkRaystageQuadProgram&) = delete;
};
vtkStandardNewMacro(vtkRaystageQuadProgram);
} // namespace

vtkRaystageProgramCache::vtkRaystageProgramCache(size_t capacity)
  : Capacity(capacity > 1 ? capacity : 2)
{
}

vtkRaystageProgramCache::~vtkRaystageProgramCache() = default;

vtkShaderProgram* vtkRaystageProgramCache::Get(vtkOpenGLRenderWindow* window,
  const vtkRaystageShaderConfiguration& config, vtkShaderProperty* shaderProperty, bool fallBack,
  std::string& error, bool* built)
{
  // Compose only for a configuration (or user replacement) not seen before.
  const std::string key = config.Key() + "#" +
    std::to_string(reinterpret_cast<uintptr_t>(shaderProperty)) + "#" +
    std::to_string(shaderProperty ? shaderProperty->GetMTime() : 0) + "#" +
    std::to_string(vtkRaystageModules::GetShaderDirectoryVersion()); // live module files
  const Entry* entry = this->FindByKey(key);
  const int builds = this->Builds;
  if (!entry)
  {
    vtkRaystageComposedShader composed = vtkRaystageShaderComposer::ComposeRayTraversal(config);
    if (!composed.Error.empty())
    {
      error = composed.Error;
      if (built)
      {
        *built = false;
      }
      return nullptr;
    }
    vtkRaystageShaderComposer::ApplyUserReplacements(composed.Source, shaderProperty);
    entry = this->Build(window, key, composed);
  }
  this->ReportFailure(*entry, fallBack, this->Builds != builds, error);
  if (built)
  {
    *built = entry->Program != nullptr;
  }
  if (entry->Program && fallBack)
  {
    this->LastGoodKey = key;
    this->LastGoodSource = entry->Source;
  }
  if (entry->Program || !fallBack)
  {
    return entry->Program;
  }
  const Entry* lastGood = this->LastGoodKey.empty() ? nullptr : this->FindByKey(this->LastGoodKey);
  return lastGood ? lastGood->Program.Get() : nullptr;
}

void vtkRaystageProgramCache::ReportFailure(
  const Entry& entry, bool fallBack, bool compiledNow, std::string& error)
{
  // Said when it is compiled, or when the frame's program (fallBack) is it again after another.
  const bool news = compiledNow || (fallBack && entry.Source != this->LastFailedSource);
  if (fallBack)
  {
    this->LastFailedSource = entry.Program ? std::string() : entry.Source;
  }
  if (!entry.Program && news)
  {
    error = "the ray-traversal program does not compile; keeping the last program that did.\n" +
      entry.Error;
  }
}

const vtkRaystageProgramCache::Entry* vtkRaystageProgramCache::FindByKey(const std::string& key)
{
  auto source = this->SourceByKey.find(key);
  if (source == this->SourceByKey.end())
  {
    return nullptr;
  }
  auto entry = this->BySource.find(source->second);
  if (entry == this->BySource.end())
  {
    this->SourceByKey.erase(source); // its program was evicted
    return nullptr;
  }
  this->Entries.splice(this->Entries.begin(), this->Entries, entry->second);
  return &*entry->second;
}

const vtkRaystageProgramCache::Entry* vtkRaystageProgramCache::Build(
  vtkOpenGLRenderWindow* window, const std::string& key, const vtkRaystageComposedShader& composed)
{
  if (this->SourceByKey.size() > 8 * this->Capacity)
  {
    this->SourceByKey.clear(); // keys of evicted programs; sources are composed again
  }
  this->SourceByKey[key] = composed.Source;
  auto known = this->BySource.find(composed.Source);
  if (known != this->BySource.end())
  {
    this->Entries.splice(this->Entries.begin(), this->Entries, known->second);
    return &*known->second;
  }
  this->Entries.push_front(this->Compile(window, composed));
  this->BySource[composed.Source] = this->Entries.begin();
  this->EvictBeyondCapacity(window);
  return &this->Entries.front();
}

bool vtkRaystageProgramCache::Use(vtkOpenGLRenderWindow* window, vtkShaderProgram* program)
{
  window->GetShaderCache()->ClearLastShaderBound();
  return window->GetShaderCache()->ReadyShaderProgram(program) != nullptr;
}

vtkRaystageProgramCache::Entry vtkRaystageProgramCache::Compile(
  vtkOpenGLRenderWindow* window, const vtkRaystageComposedShader& composed)
{
  ++this->Builds;
  static const std::string vertex = vtkRaystageShaderComposer::ComposeQuadVertexShader();
  vtkNew<vtkRaystageQuadProgram> program;
  program->GetVertexShader()->SetSource(vertex);
  program->GetFragmentShader()->SetSource(composed.Source);
  program->SetNumberOfOutputs(composed.Outputs); // fragOutput0 ...
  Entry entry;
  entry.Source = composed.Source;
  if (window->GetShaderCache()->ReadyShaderProgram(program))
  {
    entry.Program = program;
    return entry;
  }
  entry.Error =
    vtkRaystageShaderComposer::DescribeCompileLog(program->CompileLog, composed.SourceNames);
  program->ReleaseGraphicsResources(window);
  return entry;
}

void vtkRaystageProgramCache::EvictBeyondCapacity(vtkWindow* window)
{
  while (this->Entries.size() > this->Capacity)
  {
    Entry& oldest = this->Entries.back();
    if (oldest.Program)
    {
      this->ReleaseQuadVAO(oldest.Program);
      oldest.Program->ReleaseGraphicsResources(window);
    }
    this->BySource.erase(oldest.Source);
    this->Entries.pop_back();
  }
}

void vtkRaystageProgramCache::DrawQuad(vtkShaderProgram* program)
{
  if (!this->QuadBuffer->GetHandle())
  {
    const std::vector<float> corners = { -1.f, -1.f, 1.f, -1.f, -1.f, 1.f, 1.f, 1.f };
    this->QuadBuffer->Upload(corners, vtkOpenGLBufferObject::ArrayBuffer);
  }
  // One vertex array per program, set up once (the statistics pass alternates with the frame's).
  vtkSmartPointer<vtkOpenGLVertexArrayObject>& vao = this->QuadVAOs[program];
  const bool created = !vao;
  if (created)
  {
    vao = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  vao->Bind();
  if (created)
  {
    vao->AddAttributeArray(
      program, this->QuadBuffer, "vertexNDC", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
  }
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  vao->Release();
}

void vtkRaystageProgramCache::ReleaseQuadVAO(vtkShaderProgram* program)
{
  auto found = this->QuadVAOs.find(program);
  if (found != this->QuadVAOs.end())
  {
    found->second->ReleaseGraphicsResources();
    this->QuadVAOs.erase(found);
  }
}

void vtkRaystageProgramCache::Release(vtkWindow* window)
{
  for (Entry& entry : this->Entries)
  {
    if (entry.Program)
    {
      entry.Program->ReleaseGraphicsResources(window);
    }
  }
  this->Entries.clear();
  this->BySource.clear();
  this->SourceByKey.clear();
  this->LastGoodKey.clear();
  this->LastFailedSource.clear();
  for (auto& vao : this->QuadVAOs)
  {
    vao.second->ReleaseGraphicsResources();
  }
  this->QuadVAOs.clear();
  this->QuadBuffer->ReleaseGraphicsResources();
}
