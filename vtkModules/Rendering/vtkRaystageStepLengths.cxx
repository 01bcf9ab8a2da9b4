// VTK-HeaderTest-Exclude: vtkRaystageStepLengths.cxx
#include "vtkRaystageStepLengths.h"

#include "vtkRaystageVisibleBlocks.h"

#include "BlockMinMaxGrid.h"
#include "ErrorTargetSteps.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkWindow.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

bool vtkRaystageStepLengths::Update(
  vtkOpenGLRenderWindow* window, vtkRaystageVisibleBlocks& blocks, const Inputs& inputs)
{
  const raystage::BlockMinMaxGrid* grid = blocks.GetGrid();
  if (!grid || !inputs.Table || inputs.Table->size() < 8 || !(inputs.Target > 0.0))
  {
    return false;
  }
  std::ostringstream key;
  key.precision(17);
  key << inputs.PreIntegrated << '|' << inputs.Target << '|' << inputs.VoxelOverUnit << '|' << inputs.TableTime << '|'
      << inputs.ValueToTable[0] << '|' << inputs.ValueToTable[1] << '|' << inputs.VolumeVersion;
  if (key.str() == this->Key && this->Texture->GetHandle())
  {
    return true;
  }
  const std::vector<float>& differences = blocks.GetDifferenceBounds();
  if (differences.size() != grid->GetValueRanges().size())
  {
    return false;
  }
  raystage::StepLengthOptions options;
  options.Target = raystage::ErrorBudget::QuadratureShare * inputs.Target / 255.0;
  options.VoxelOverUnit = inputs.VoxelOverUnit;
  options.Mapping = { inputs.ValueToTable[0], inputs.ValueToTable[1] };
  options.MaximumLength = grid->GetLayout().BlockSize;
  options.Calibration = inputs.PreIntegrated ? raystage::StepLengthOptions::PreIntegratedCalibration
                                             : raystage::StepLengthOptions::DefaultCalibration;
  try
  {
    this->Lengths = raystage::ChooseStepLengths(
      *grid, differences, raystage::IntegrandBound(*inputs.Table), options);
  }
  catch (const std::exception&)
  {
    return false;
  }
  const glm::ivec3 dims = grid->GetLayout().BlockDims;
  const int blockDims[3] = { dims.x, dims.y, dims.z };
  if (!this->Upload(window, blockDims))
  {
    return false;
  }
  this->Key = key.str();
  ++this->Updates;
  return true;
}

bool vtkRaystageStepLengths::Upload(vtkOpenGLRenderWindow* window, const int blocks[3])
{
  vtkTextureObject* texture = this->Texture;
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  return texture->Create3DFromRaw(
           blocks[0], blocks[1], blocks[2], 1, VTK_FLOAT, this->Lengths.data()) != 0;
}

void vtkRaystageStepLengths::Bind(vtkShaderProgram* program)
{
  if (!this->Texture->GetHandle())
  {
    return;
  }
  this->Texture->Activate();
  program->SetUniformi("in_stepLength", this->Texture->GetTextureUnit());
}

void vtkRaystageStepLengths::Unbind()
{
  if (this->Texture->GetHandle())
  {
    this->Texture->Deactivate();
  }
}

double vtkRaystageStepLengths::VoxelOverUnit(
  vtkMatrix4x4* textureToWorld, const int dimensions[3], double unitDistance)
{
  double longest = 0.0;
  for (int corner = 0; corner < 4; ++corner)
  {
    // The four diagonals of the unit box: (1, +-1, +-1) through the linear part.
    const double d[3] = { 1.0, (corner & 1) ? -1.0 : 1.0, (corner & 2) ? -1.0 : 1.0 };
    double w[3];
    for (int r = 0; r < 3; ++r)
    {
      w[r] = textureToWorld->GetElement(r, 0) * d[0] + textureToWorld->GetElement(r, 1) * d[1] +
        textureToWorld->GetElement(r, 2) * d[2];
    }
    longest = std::max(longest, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  }
  double voxels = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double cells = std::max(dimensions[axis] - 1, 1);
    voxels += cells * cells;
  }
  const double ratio = longest / std::sqrt(voxels) / unitDistance;
  return unitDistance > 0.0 && std::isfinite(ratio) && ratio > 0.0 ? ratio : 1.0;
}

void vtkRaystageStepLengths::Release(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
  this->Key.clear();
}
