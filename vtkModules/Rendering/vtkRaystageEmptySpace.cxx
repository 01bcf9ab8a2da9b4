#include "vtkRaystageEmptySpace.h"

#include "vtkShaderProgram.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkWindow.h"

#include <algorithm>

vtkRaystageEmptySpace::vtkRaystageEmptySpace() = default;
vtkRaystageEmptySpace::~vtkRaystageEmptySpace() = default;

void vtkRaystageEmptySpace::SetVolume(vtkDataArray* scalars, int vectorMode, int vectorComponent,
  const double range[2], const int dimensions[3])
{
  this->Blocks.SetVolume(scalars, vectorMode, vectorComponent, range, dimensions);
  this->Key.clear();
  ++this->VolumeVersion;
}

void vtkRaystageEmptySpace::SetDifferenceToGradient(const double matrix[9])
{
  const std::vector<double> m(matrix, matrix + 9);
  if (m != this->DifferenceToGradient)
  {
    this->DifferenceToGradient = m;
    this->Key.clear(); // 2D classifications depend on it
  }
}

void vtkRaystageEmptySpace::SetTransferFunction2D(const std::vector<float>& opacity, int width,
  int height, const double valueTo2D[2], const double gradientTo2D[2], unsigned long time)
{
  if (time == this->Time2D && !this->Opacity2D.empty())
  {
    return; // the same function
  }
  this->Opacity2D = opacity;
  this->Size2D[0] = width;
  this->Size2D[1] = height;
  std::copy(valueTo2D, valueTo2D + 2, this->ValueTo2D);
  std::copy(gradientTo2D, gradientTo2D + 2, this->GradientTo2D);
  this->Time2D = time;
}

raystage::BlockOccupancy vtkRaystageEmptySpace::ClassifyBlocks(vtkRaystageBlockRule rule,
  const std::vector<float>& table, const double valueToTable[2], int preIntegrationSize)
{
  using Rule = vtkRaystageBlockRule;
  if (rule == Rule::NotSkippable)
  {
    return this->Blocks.AllVisible();
  }
  if (rule == Rule::Table2D)
  {
    // Without a 2D function nothing is skipped.
    const bool have2D = !this->Opacity2D.empty() && this->DifferenceToGradient.size() == 9;
    return have2D ? this->Blocks.ClassifyBy2D(this->Opacity2D, this->Size2D[0], this->Size2D[1],
                      this->ValueTo2D, this->GradientTo2D, this->DifferenceToGradient.data())
                  : this->Blocks.AllVisible();
  }
  std::vector<float> opacities(table.size() / 4);
  for (size_t i = 0; i < opacities.size(); ++i)
  {
    opacities[i] = table[4 * i + 3];
  }
  return this->Blocks.Classify(rule, opacities, valueToTable, preIntegrationSize);
}

bool vtkRaystageEmptySpace::Classify(vtkOpenGLRenderWindow* window, vtkRaystageBlockRule rule,
  const std::vector<float>& table, unsigned long tableTime, const double valueToTable[2],
  int preIntegrationSize)
{
  if (!this->Blocks.HasVolume() || table.empty())
  {
    return false;
  }
  const bool twoD = rule == vtkRaystageBlockRule::Table2D;
  const std::string key = std::to_string(static_cast<int>(rule)) + "|" +
    std::to_string(tableTime) + "|" + std::to_string(valueToTable[0]) + "|" +
    std::to_string(valueToTable[1]) + (twoD ? "|" + std::to_string(this->Time2D) : std::string());
  if (key == this->Key && this->DistanceTexture->GetHandle())
  {
    return true;
  }
  this->Occupancy = this->ClassifyBlocks(rule, table, valueToTable, preIntegrationSize);
  if (!this->UploadDistances(window, this->Occupancy))
  {
    return false;
  }
  this->TightPlanes = vtkRaystageVisibleBlocks::ComputeTightPlanes(this->Occupancy);
  this->EmptyFraction = this->Occupancy.GetEmptyFraction();
  ++this->Classifications;
  this->Key = key;
  return true;
}

bool vtkRaystageEmptySpace::UploadDistances(
  vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy)
{
  std::vector<uint8_t> distance = raystage::ComputeEmptyBlockDistance(occupancy);
  const glm::ivec3 blocks = occupancy.Layout.BlockDims;
  vtkTextureObject* texture = this->DistanceTexture;
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  if (!texture->Create3DFromRaw(blocks.x, blocks.y, blocks.z, 1, VTK_UNSIGNED_CHAR, distance.data()))
  {
    return false;
  }
  this->GridDimensions[0] = blocks.x;
  this->GridDimensions[1] = blocks.y;
  this->GridDimensions[2] = blocks.z;
  return true;
}

void vtkRaystageEmptySpace::SetUniforms(vtkShaderProgram* program)
{
  if (!this->DistanceTexture->GetHandle())
  {
    return;
  }
  program->SetUniformi("in_blockDistance", this->DistanceTexture->GetTextureUnit());
  const float blocks[3] = { static_cast<float>(this->GridDimensions[0]),
    static_cast<float>(this->GridDimensions[1]), static_cast<float>(this->GridDimensions[2]) };
  program->SetUniform3f("in_blockGridDimensions", blocks);
  program->SetUniformf("in_blockSize", static_cast<float>(BlockSize));
}

void vtkRaystageEmptySpace::ReleaseGraphicsResources(vtkWindow* window)
{
  this->DistanceTexture->ReleaseGraphicsResources(window);
  this->Key.clear();
}
