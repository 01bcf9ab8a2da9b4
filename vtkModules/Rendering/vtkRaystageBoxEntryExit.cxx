#include "vtkRaystageBoxEntryExit.h"

#include "vtkRaystageModules.h"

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

bool vtkRaystageBoxEntryExit::SetCut(const double box[6], const std::vector<double>& planes)
{
  if (planes.size() > 4 * static_cast<size_t>(MaximumCutPlanes) || planes.size() % 4)
  {
    return false;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    this->BoxMin[axis] = static_cast<float>(box[2 * axis]);
    this->BoxMax[axis] = static_cast<float>(box[2 * axis + 1]);
  }
  this->CutPlanes.assign(planes.begin(), planes.end());
  return true;
}

void vtkRaystageBoxEntryExit::Bind(vtkShaderProgram* program)
{
  this->SceneDepth->Activate();
  program->SetUniformi("in_sceneDepth", this->SceneDepth->GetTextureUnit());
  program->SetUniformMatrix4x4("in_clipToTexture", this->ClipToTexture);
  program->SetUniform3f("in_boxMin", this->BoxMin);
  program->SetUniform3f("in_boxMax", this->BoxMax);
  const int count = static_cast<int>(this->CutPlanes.size() / 4);
  program->SetUniformi("in_cutPlaneCount", count);
  if (count > 0)
  {
    program->SetUniform4fv("in_cutPlanes", count, this->CutPlanes.data());
  }
}

void vtkRaystageBoxEntryExit::Unbind()
{
  this->SceneDepth->Deactivate();
}

void vtkRaystageBoxEntryExit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Box: " << this->BoxMin[0] << " " << this->BoxMax[0] << " " << this->BoxMin[1]
     << " " << this->BoxMax[1] << " " << this->BoxMin[2] << " " << this->BoxMax[2] << "\n";
  os << indent << "CutPlanes: " << this->CutPlanes.size() / 4 << "\n";
}

const vtkRaystageModule* vtkRaystageBoxEntryExit::GetModule()
{
  return vtkRaystageModules::Get(vtkRaystageModuleRole::BoxEntryExit);
}
