#include "vtkRaystageVisibleBlocks.h"

#include "BlockMinMaxGrid.h"
#include "ErrorTargetSteps.h"
#include "TightProxy.h"
#include "vtkDataArray.h"
#include "vtkRaystageScalars.h"

#include <algorithm>
#include <exception>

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

glm::ivec3 ToGlm(const int dimensions[3])
{
  return glm::ivec3(dimensions[0], dimensions[1], dimensions[2]);
}
} // namespace

vtkRaystageVisibleBlocks::vtkRaystageVisibleBlocks() = default;
vtkRaystageVisibleBlocks::~vtkRaystageVisibleBlocks() = default;

bool vtkRaystageVisibleBlocks::SetVolume(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, const double range[2], const int dimensions[3])
{
  this->Grid.reset();
  this->GradientGrid.reset();
  this->DifferenceBounds.clear();
  this->Scalars = nullptr;
  std::fill(this->Dimensions, this->Dimensions + 3, 0);
  if (!scalars || dimensions[0] < 1 || dimensions[1] < 1 || dimensions[2] < 1 ||
    scalars->GetNumberOfTuples() !=
      static_cast<vtkIdType>(dimensions[0]) * static_cast<vtkIdType>(dimensions[1]) * dimensions[2])
  {
    return false;
  }
  this->Scalars = scalars;
  this->VectorMode = vectorMode;
  this->VectorComponent = vectorComponent;
  this->Normalisation =
    vtkRaystageScalars::FindNormalisation(scalars, vectorMode, vectorComponent, range);
  std::copy(dimensions, dimensions + 3, this->Dimensions);
  raystage::BlockGridOptions options;
  options.BlockSize = BlockSize;
  this->Grid = this->BuildGrid(options);
  if (!this->Grid)
  {
    this->Scalars = nullptr;
    std::fill(this->Dimensions, this->Dimensions + 3, 0);
    return false;
  }
  return true;
}

std::unique_ptr<raystage::BlockMinMaxGrid> vtkRaystageVisibleBlocks::BuildGrid(
  const raystage::BlockGridOptions& options) const
{
  vtkDataArray* scalars = this->Scalars;
  const vtkIdType slice = static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1];
  if (!scalars || scalars->GetNumberOfTuples() != slice * this->Dimensions[2])
  {
    return nullptr;
  }
  // Called from the core's worker threads, a slab each: the read only reads the array.
  const raystage::BlockMinMaxGrid::SlabSource source = [&](int zFirst, int zCount, float* out) {
    vtkRaystageScalars::ReadNormalisedTuples(scalars, this->VectorMode, this->VectorComponent,
      this->Normalisation, zFirst * slice, zCount * slice, out);
  };
  try
  {
    return std::unique_ptr<raystage::BlockMinMaxGrid>(new raystage::BlockMinMaxGrid(
      raystage::BlockMinMaxGrid::Build(source, ToGlm(this->Dimensions), options)));
  }
  catch (const std::exception&) // out of memory for a slab
  {
    return nullptr;
  }
}

raystage::BlockOccupancy vtkRaystageVisibleBlocks::AllVisible() const
{
  raystage::BlockOccupancy occupancy;
  if (this->Grid)
  {
    occupancy.Layout = this->Grid->GetLayout();
  }
  occupancy.Occupied.assign(occupancy.Layout.GetNumberOfBlocks(), 1);
  occupancy.OccupiedBlocks = occupancy.Occupied.size();
  return occupancy;
}

raystage::BlockOccupancy vtkRaystageVisibleBlocks::Classify(vtkRaystageBlockRule rule,
  const std::vector<float>& opacities, const double valueToTable[2], int preIntegrationSize) const
{
  using Rule = vtkRaystageBlockRule;
  const bool byTable = rule == Rule::Table1D || rule == Rule::PreIntegrated;
  if (!this->Grid || (rule != Rule::Intensity && (!byTable || opacities.empty())))
  {
    return this->AllVisible();
  }
  if (rule == Rule::Intensity)
  {
    return ClassifyByValue(*this->Grid);
  }
  const raystage::OpacityTable1D table(
    opacities, raystage::TableMapping{ valueToTable[0], valueToTable[1] });
  return rule == Rule::PreIntegrated
    ? raystage::ClassifyBlocksPreIntegrated(*this->Grid, table, preIntegrationSize)
    : raystage::ClassifyBlocks(*this->Grid, table);
}

raystage::BlockOccupancy vtkRaystageVisibleBlocks::ClassifyBy2D(const std::vector<float>& opacity,
  int width, int height, const double valueTo2D[2], const double gradientTo2D[2],
  const double differenceToGradient[9])
{
  if (!this->Grid || width < 1 || height < 1 ||
    opacity.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
  {
    return this->AllVisible();
  }
  const std::vector<double> transform(differenceToGradient, differenceToGradient + 9);
  if (!this->GradientGridIsCurrent(transform))
  {
    // Gradient-magnitude ranges in the shader's units, once per volume and transform.
    raystage::BlockGridOptions options;
    options.BlockSize = BlockSize;
    options.GradientMagnitude = true;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        options.GradientTransform[c][r] = static_cast<float>(transform[3 * r + c]);
      }
    }
    this->GradientGrid = this->BuildGrid(options);
    this->GradientGridTransform = transform;
    this->GradientGridTime = this->Scalars ? this->Scalars->GetMTime() : 0;
  }
  if (!this->GradientGrid)
  {
    return this->AllVisible(); // the array no longer matches the volume
  }
  const raystage::OpacityTable2D table(opacity, width, height,
    raystage::TableMapping{ valueTo2D[0], valueTo2D[1] },
    raystage::TableMapping{ gradientTo2D[0], gradientTo2D[1] },
    raystage::TableSampling::TexelCentres);
  return raystage::ClassifyBlocks(*this->GradientGrid, table);
}

bool vtkRaystageVisibleBlocks::GradientGridIsCurrent(const std::vector<double>& transform) const
{
  return this->GradientGrid && this->GradientGridTransform == transform && this->Scalars &&
    this->Scalars->GetMTime() == this->GradientGridTime;
}

std::vector<double> vtkRaystageVisibleBlocks::ComputeTightPlanes(
  const raystage::BlockOccupancy& occupancy)
{
  if (occupancy.OccupiedBlocks == 0)
  {
    // Nothing visible: a proxy of nothing (one plane cutting all of the box away).
    return { -1.0, 0.0, 0.0, -2.0 };
  }
  std::vector<double> planes;
  for (const raystage::Plane& plane : raystage::ComputeTightProxyPlanes(occupancy))
  {
    planes.insert(planes.end(), { plane.Normal.x, plane.Normal.y, plane.Normal.z, plane.Offset });
  }
  return planes;
}

std::vector<double> vtkRaystageVisibleBlocks::ComputeTightPlanes(vtkDataArray* scalars,
  int vectorMode, int vectorComponent, const double range[2], const int dimensions[3],
  vtkRaystageBlockRule rule, const std::vector<float>& opacities, const double valueToTable[2],
  int preIntegrationSize)
{
  vtkRaystageVisibleBlocks blocks;
  if (!blocks.SetVolume(scalars, vectorMode, vectorComponent, range, dimensions))
  {
    return {};
  }
  return ComputeTightPlanes(blocks.Classify(rule, opacities, valueToTable, preIntegrationSize));
}

const std::vector<float>& vtkRaystageVisibleBlocks::GetDifferenceBounds()
{
  if (!this->Grid || !this->Scalars)
  {
    this->DifferenceBounds.clear();
    return this->DifferenceBounds;
  }
  if (!this->DifferenceBounds.empty() && this->DifferenceBoundsTime == this->Scalars->GetMTime())
  {
    return this->DifferenceBounds;
  }
  vtkDataArray* scalars = this->Scalars;
  const vtkIdType slice = static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1];
  const raystage::BlockMinMaxGrid::SlabSource source = [&](int zFirst, int zCount, float* out) {
    vtkRaystageScalars::ReadNormalisedTuples(scalars, this->VectorMode, this->VectorComponent,
      this->Normalisation, zFirst * slice, zCount * slice, out);
  };
  try
  {
    this->DifferenceBounds = raystage::BuildBlockDifferenceBounds(source, this->Grid->GetLayout());
  }
  catch (const std::exception&) // out of memory for a slab
  {
    this->DifferenceBounds.clear();
  }
  this->DifferenceBoundsTime = scalars->GetMTime();
  return this->DifferenceBounds;
}
