#include "vtkRaystageEmptySpace.h"

#include "BlockClassification.h"
#include "BlockMinMaxGrid.h"
#include "TightProxy.h"

#include "vtkShaderProgram.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkWindow.h"

#include <algorithm>

namespace
{
// Intensity classification (opacity = value): a block can be seen unless all its values are 0.
raystage::BlockOccupancy ClassifyByValue(const raystage::BlockMinMaxGrid& grid)
{
  raystage::BlockOccupancy occupancy;
  occupancy.Layout = grid.GetLayout();
  for (const raystage::ValueRange& range : grid.GetValueRanges())
  {
    occupancy.Occupied.push_back(range.Max > 0.0f ? 1 : 0);
    occupancy.OccupiedBlocks += occupancy.Occupied.back();
  }
  occupancy.EmptyBlocks = occupancy.Occupied.size() - occupancy.OccupiedBlocks;
  return occupancy;
}

// Every block visible: for classifications the grid does not model (2D).
void MarkAllVisible(raystage::BlockOccupancy& occupancy)
{
  std::fill(occupancy.Occupied.begin(), occupancy.Occupied.end(), 1);
  occupancy.OccupiedBlocks = occupancy.Occupied.size();
  occupancy.EmptyBlocks = 0;
}
} // namespace

vtkRaystageEmptySpace::vtkRaystageEmptySpace() = default;
vtkRaystageEmptySpace::~vtkRaystageEmptySpace() = default;

void vtkRaystageEmptySpace::SetVolume(std::vector<float> values, const int dimensions[3])
{
  raystage::BlockGridOptions options;
  options.BlockSize = BlockSize;
  this->Values = std::move(values);
  std::copy(dimensions, dimensions + 3, this->Dimensions);
  this->Grid.reset(new raystage::BlockMinMaxGrid(raystage::BlockMinMaxGrid::Build(
    this->Values.data(), glm::ivec3(dimensions[0], dimensions[1], dimensions[2]), options)));
  this->GradientGrid.reset();
  this->Key.clear();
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

raystage::BlockOccupancy vtkRaystageEmptySpace::ClassifyBy2D()
{
  if (!this->GradientGrid || this->GradientGridTransform != this->DifferenceToGradient)
  {
    // Gradient-magnitude ranges in the shader's units, once per volume and transform.
    raystage::BlockGridOptions options;
    options.BlockSize = BlockSize;
    options.GradientMagnitude = true;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        options.GradientTransform[c][r] = static_cast<float>(this->DifferenceToGradient[3 * r + c]);
      }
    }
    this->GradientGrid.reset(new raystage::BlockMinMaxGrid(raystage::BlockMinMaxGrid::Build(
      this->Values.data(), glm::ivec3(this->Dimensions[0], this->Dimensions[1], this->Dimensions[2]),
      options)));
    this->GradientGridTransform = this->DifferenceToGradient;
  }
  const raystage::OpacityTable2D table(this->Opacity2D, this->Size2D[0], this->Size2D[1],
    raystage::TableMapping{ this->ValueTo2D[0], this->ValueTo2D[1] },
    raystage::TableMapping{ this->GradientTo2D[0], this->GradientTo2D[1] },
    raystage::TableSampling::TexelCentres);
  return raystage::ClassifyBlocks(*this->GradientGrid, table);
}

raystage::BlockOccupancy vtkRaystageEmptySpace::ClassifyByTable(bool preIntegrated,
  const std::vector<float>& table, const double valueToTable[2], int preIntegrationSize) const
{
  std::vector<float> opacities(table.size() / 4);
  for (size_t i = 0; i < opacities.size(); ++i)
  {
    opacities[i] = table[4 * i + 3];
  }
  const raystage::OpacityTable1D opacity(
    std::move(opacities), raystage::TableMapping{ valueToTable[0], valueToTable[1] });
  return preIntegrated
    ? raystage::ClassifyBlocksPreIntegrated(*this->Grid, opacity, preIntegrationSize)
    : raystage::ClassifyBlocks(*this->Grid, opacity);
}

bool vtkRaystageEmptySpace::Classify(vtkOpenGLRenderWindow* window, vtkRaystageBlockRule rule,
  const std::vector<float>& table, unsigned long tableTime, const double valueToTable[2],
  int preIntegrationSize)
{
  if (!this->Grid || table.empty())
  {
    return false;
  }
  const bool twoD = rule == vtkRaystageBlockRule::Table2D;
  const std::string key = std::to_string(static_cast<int>(rule)) + "|" +
    std::to_string(tableTime) + "|" +
    std::to_string(valueToTable[0]) + "|" + std::to_string(valueToTable[1]) +
    (twoD ? "|" + std::to_string(this->Time2D) : std::string());
  if (key == this->Key && this->DistanceTexture->GetHandle())
  {
    return true;
  }
  const bool have2D = !this->Opacity2D.empty() && this->DifferenceToGradient.size() == 9;
  raystage::BlockOccupancy occupancy = rule == vtkRaystageBlockRule::Intensity
    ? ClassifyByValue(*this->Grid)
    : (twoD && have2D ? this->ClassifyBy2D()
                      : this->ClassifyByTable(rule == vtkRaystageBlockRule::PreIntegrated, table,
                          valueToTable, preIntegrationSize));
  if ((twoD && !have2D) || rule == vtkRaystageBlockRule::NotSkippable)
  {
    MarkAllVisible(occupancy); // no rule, or no 2D function known: nothing is skipped
  }
  if (!this->UploadDistances(window, occupancy))
  {
    return false;
  }
  this->KeepTightPlanes(occupancy);
  this->EmptyFraction = occupancy.GetEmptyFraction();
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

void vtkRaystageEmptySpace::KeepTightPlanes(const raystage::BlockOccupancy& occupancy)
{
  this->TightPlanes.clear();
  if (occupancy.OccupiedBlocks == 0)
  {
    // Nothing visible: a proxy of nothing (one plane cutting all of the box away).
    this->TightPlanes = { -1.0, 0.0, 0.0, -2.0 };
    return;
  }
  for (const raystage::Plane& plane : raystage::ComputeTightProxyPlanes(occupancy))
  {
    this->TightPlanes.insert(
      this->TightPlanes.end(), { plane.Normal.x, plane.Normal.y, plane.Normal.z, plane.Offset });
  }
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
