#include "vtkRaystageBoxEntryExit.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

vtkStandardNewMacro(vtkRaystageBoxEntryExit);

vtkRaystageBoxEntryExit::vtkRaystageBoxEntryExit() = default;

vtkRaystageBoxEntryExit::~vtkRaystageBoxEntryExit() = default;

bool vtkRaystageBoxEntryExit::Redraw(vtkOpenGLRenderWindow*, vtkMatrix4x4*, bool)
{
  return true;
}

void vtkRaystageBoxEntryExit::Bind(vtkShaderProgram* program)
{
  this->SceneDepth->Activate();
  program->SetUniformi("in_sceneDepth", this->SceneDepth->GetTextureUnit());
  program->SetUniformMatrix4x4("in_clipToTexture", this->ClipToTexture);
}

void vtkRaystageBoxEntryExit::Unbind()
{
  this->SceneDepth->Deactivate();
}

void vtkRaystageBoxEntryExit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
