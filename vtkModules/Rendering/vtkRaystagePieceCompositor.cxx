// VTK-HeaderTest-Exclude: vtkRaystagePieceCompositor.cxx
#include "vtkRaystagePieceCompositor.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <numeric>

namespace
{
// A rank's viewport and whether it has a partial, reduced with one maximum:
// {w, h, -w, -h, has} gives the largest and smallest size and whether any has.
constexpr int HeaderLength = 5;

// One float texel per pixel, read unfiltered by texelFetch.
bool UploadTexels(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, const int size[2],
  int components, const std::vector<float>& texels)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  // Create2DFromRaw only reads its data.
  return texture->Create2DFromRaw(
    size[0], size[1], components, VTK_FLOAT, const_cast<float*>(texels.data()));
}
}

vtkRaystagePieceCompositor::vtkRaystagePieceCompositor() = default;

vtkRaystagePieceCompositor::~vtkRaystagePieceCompositor() = default;

void vtkRaystagePieceCompositor::SetController(vtkMultiProcessController* controller)
{
  this->Controller = controller;
}

vtkMultiProcessController* vtkRaystagePieceCompositor::GetController() const
{
  return this->Controller;
}

bool vtkRaystagePieceCompositor::IsDistributed() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

float vtkRaystagePieceCompositor::Neutral(vtkRaystagePieceCombine rule)
{
  // Finite, so a float target holds it; far outside the normalised values [0, 1].
  switch (rule)
  {
    case vtkRaystagePieceCombine::MaximumValue:
      return -1e30f;
    case vtkRaystagePieceCombine::MinimumValue:
      return 1e30f;
    default:
      return 0.0f;
  }
}

int vtkRaystagePieceCompositor::Operation(vtkRaystagePieceCombine rule)
{
  switch (rule)
  {
    case vtkRaystagePieceCombine::MaximumValue:
      return vtkCommunicator::MAX_OP;
    case vtkRaystagePieceCombine::MinimumValue:
      return vtkCommunicator::MIN_OP;
    default:
      return vtkCommunicator::SUM_OP;
  }
}

void vtkRaystagePieceCompositor::ShareRanges(
  const double* local, int count, double* shared, bool* usable)
{
  // One maximum over {-lo, hi} of every range; a rank without scalars adds nothing.
  std::vector<double> mine(2 * count, -DBL_MAX);
  for (int i = 0; local && i < count; ++i)
  {
    if (std::isfinite(local[2 * i]) && std::isfinite(local[2 * i + 1]))
    {
      mine[2 * i] = -local[2 * i];
      mine[2 * i + 1] = local[2 * i + 1];
    }
  }
  std::vector<double> all(mine);
  if (this->IsDistributed())
  {
    this->Controller->AllReduce(mine.data(), all.data(), 2 * count, vtkCommunicator::MAX_OP);
  }
  for (int i = 0; i < count; ++i)
  {
    shared[2 * i] = -all[2 * i];
    shared[2 * i + 1] = all[2 * i + 1];
    usable[i] = all[2 * i] > -DBL_MAX && all[2 * i + 1] > -DBL_MAX;
  }
}

void vtkRaystagePieceCompositor::ShareBytes(vtkIdType local, vtkIdType& sum, vtkIdType& largest)
{
  sum = largest = local;
  if (!this->IsDistributed())
  {
    return;
  }
  // One collective: each rank's count in its own place, summed.
  const int ranks = this->Controller->GetNumberOfProcesses();
  std::vector<vtkIdType> mine(ranks, 0), all(ranks, 0);
  mine[this->Controller->GetLocalProcessId()] = local;
  this->Controller->AllReduce(mine.data(), all.data(), ranks, vtkCommunicator::SUM_OP);
  sum = std::accumulate(all.begin(), all.end(), vtkIdType(0));
  largest = *std::max_element(all.begin(), all.end());
}

void vtkRaystagePieceCompositor::DrawPartial(vtkOpenGLRenderWindow* window, const int size[2],
  vtkRaystagePieceCombine rule, const std::function<void()>& draw)
{
  this->Target.Draw(window, size, Neutral(rule), draw, this->Values);
  this->Size[0] = size[0];
  this->Size[1] = size[1];
}

bool vtkRaystagePieceCompositor::HasRay(vtkRaystagePieceCombine rule, const float* acc)
{
  switch (rule)
  {
    case vtkRaystagePieceCombine::MaximumValue:
      return acc[0] > -1e29f;
    case vtkRaystagePieceCombine::MinimumValue:
      return acc[0] < 1e29f;
    case vtkRaystagePieceCombine::ValueSum:
      return acc[1] > 0.0f;
    default:
      return acc[0] != 0.0f || acc[1] != 0.0f || acc[2] != 0.0f || acc[3] != 0.0f;
  }
}

bool vtkRaystagePieceCompositor::AgreeOnSize(bool hasPartial, int size[2], std::string& error)
{
  const int mine[HeaderLength] = { hasPartial ? this->Size[0] : 0, hasPartial ? this->Size[1] : 0,
    hasPartial ? -this->Size[0] : -INT_MAX, hasPartial ? -this->Size[1] : -INT_MAX,
    hasPartial ? 1 : 0 };
  int all[HeaderLength];
  this->Controller->AllReduce(mine, all, HeaderLength, vtkCommunicator::MAX_OP);
  if (all[4] == 0)
  {
    return false; // no rank has a ray to show
  }
  if (all[0] != -all[2] || all[1] != -all[3])
  {
    error = "Raystage: the ranks render viewports of different sizes (" + std::to_string(-all[2]) +
      " to " + std::to_string(all[0]) + " pixels wide); their pieces cannot be combined.";
    return false;
  }
  size[0] = all[0];
  size[1] = all[1];
  return true;
}

bool vtkRaystagePieceCompositor::Combine(vtkOpenGLRenderWindow* window,
  vtkRaystagePieceCombine rule, bool hasPartial, std::string& error)
{
  int size[2];
  if (!this->AgreeOnSize(hasPartial, size, error))
  {
    return false;
  }
  const size_t pixels = static_cast<size_t>(size[0]) * size[1];
  if (!hasPartial)
  {
    this->Values.assign(4 * pixels, Neutral(rule));
  }
  std::vector<char> hasRay(pixels);
  for (size_t p = 0; p < pixels; ++p)
  {
    hasRay[p] = HasRay(rule, &this->Values[4 * p]);
  }
  std::vector<float> combined(4 * pixels);
  this->Controller->AllReduce(
    this->Values.data(), combined.data(), static_cast<vtkIdType>(4 * pixels), Operation(rule));
  return this->KeepOwnedPixels(window, rule, size, hasRay, combined);
}

bool vtkRaystagePieceCompositor::KeepOwnedPixels(vtkOpenGLRenderWindow* window,
  vtkRaystagePieceCombine rule, const int size[2], const std::vector<char>& hasRay,
  std::vector<float>& combined)
{
  // Each pixel is drawn by one rank: the lowest that has a ray there. IceT
  // reads a rank's image only inside its piece's projected bounds, so the
  // rank that draws a pixel must be one whose piece covers it.
  const int rank = this->Controller->GetLocalProcessId();
  const size_t pixels = hasRay.size();
  std::vector<int> mine(pixels), owner(pixels);
  for (size_t p = 0; p < pixels; ++p)
  {
    mine[p] = hasRay[p] ? rank : INT_MAX;
  }
  this->Controller->AllReduce(
    mine.data(), owner.data(), static_cast<vtkIdType>(pixels), vtkCommunicator::MIN_OP);
  bool owns = false;
  for (size_t p = 0; p < pixels; ++p)
  {
    if (owner[p] != rank)
    {
      std::fill_n(&combined[4 * p], 4, Neutral(rule)); // drawn as nothing here
    }
    owns = owns || owner[p] == rank;
  }
  if (!owns || !window)
  {
    return false;
  }
  return UploadTexels(this->CombinedTexture, window, size, 4, combined);
}

std::vector<int> vtkRaystagePieceCompositor::RankPlaces(
  const std::vector<float>& gathered, size_t pixels) const
{
  // gathered: per rank, per pixel (first lattice step, maximum, has ray, 0).
  const int ranks = this->Controller->GetNumberOfProcesses();
  std::vector<int> places(static_cast<size_t>(ranks) * pixels, -1);
  for (size_t p = 0; p < pixels; ++p)
  {
    for (int r = 0; r < ranks; ++r)
    {
      const float* mine = &gathered[(r * pixels + p) * 4];
      if (mine[2] < 0.5f)
      {
        continue;
      }
      int place = 0; // pieces before this one along the ray (ties: the lower rank first)
      for (int q = 0; q < ranks; ++q)
      {
        const float* other = &gathered[(q * pixels + p) * 4];
        place += other[2] > 0.5f && (other[0] < mine[0] || (other[0] == mine[0] && q < r));
      }
      places[r * pixels + p] = place;
    }
  }
  return places;
}

void vtkRaystagePieceCompositor::UploadIncoming(vtkOpenGLRenderWindow* window, const int size[2],
  const std::vector<float>& accumulator, const std::vector<float>& maximum)
{
  UploadTexels(this->IncomingAccumulator, window, size, 4, accumulator);
  UploadTexels(this->IncomingMaximum, window, size, 1, maximum);
}

bool vtkRaystagePieceCompositor::CombineOrdered(vtkOpenGLRenderWindow* window, bool hasPartial,
  const std::function<void()>& drawRound, std::string& error)
{
  int size[2];
  if (!this->AgreeOnSize(hasPartial, size, error))
  {
    return false;
  }
  const size_t pixels = static_cast<size_t>(size[0]) * size[1];
  const int ranks = this->Controller->GetNumberOfProcesses();
  const int rank = this->Controller->GetLocalProcessId();
  if (!hasPartial)
  {
    this->Values.assign(4 * pixels, 0.0f);
  }
  std::vector<float> gathered(static_cast<size_t>(ranks) * 4 * pixels);
  this->Controller->AllGather(
    this->Values.data(), gathered.data(), static_cast<vtkIdType>(4 * pixels));
  const std::vector<int> places = this->RankPlaces(gathered, pixels);
  std::vector<float> state(4 * pixels, 0.0f), maximum(pixels, 0.0f);
  for (int round = 0; round < ranks; ++round)
  {
    // This rank continues the pixels where its piece is next along the ray.
    std::vector<float> incomingMaximum(pixels, -1.0f);
    for (size_t p = 0; p < pixels; ++p)
    {
      if (places[rank * pixels + p] == round)
      {
        incomingMaximum[p] = maximum[p];
      }
    }
    this->Values.assign(4 * pixels, 0.0f);
    if (hasPartial && drawRound && window)
    {
      this->UploadIncoming(window, size, state, incomingMaximum);
      this->DrawPartial(window, size, vtkRaystagePieceCombine::Ordered, drawRound);
    }
    std::vector<float> sum(4 * pixels);
    this->Controller->AllReduce(
      this->Values.data(), sum.data(), static_cast<vtkIdType>(4 * pixels), vtkCommunicator::SUM_OP);
    for (size_t p = 0; p < pixels; ++p)
    {
      for (int r = 0; r < ranks; ++r)
      {
        if (places[r * pixels + p] == round)
        {
          std::copy_n(&sum[4 * p], 4, &state[4 * p]);
          maximum[p] = std::max(maximum[p], gathered[(r * pixels + p) * 4 + 1]);
        }
      }
    }
  }
  std::vector<char> hasRay(pixels);
  for (size_t p = 0; p < pixels; ++p)
  {
    hasRay[p] = places[rank * pixels + p] >= 0;
  }
  return this->KeepOwnedPixels(window, vtkRaystagePieceCombine::Ordered, size, hasRay, state);
}

void vtkRaystagePieceCompositor::KeepEntries()
{
  this->Entries.swap(this->Values);
  this->Values.clear(); // no image unless one is drawn next: CombineOver adds nothing
}

bool vtkRaystagePieceCompositor::CombineOver(
  vtkOpenGLRenderWindow* window, bool hasPartial, std::string& error)
{
  int size[2];
  if (!this->AgreeOnSize(hasPartial, size, error))
  {
    return false;
  }
  const size_t pixels = static_cast<size_t>(size[0]) * size[1];
  const int ranks = this->Controller->GetNumberOfProcesses();
  if (!hasPartial || this->Entries.size() != 4 * pixels || this->Values.size() != 4 * pixels)
  {
    this->Entries.assign(4 * pixels, 0.0f);
    this->Values.assign(4 * pixels, 0.0f);
  }
  std::vector<float> entries(static_cast<size_t>(ranks) * 4 * pixels);
  std::vector<float> images(entries.size());
  const auto length = static_cast<vtkIdType>(4 * pixels);
  this->Controller->AllGather(this->Entries.data(), entries.data(), length);
  this->Controller->AllGather(this->Values.data(), images.data(), length);
  const std::vector<int> places = this->RankPlaces(entries, pixels);
  std::vector<float> combined(4 * pixels, 0.0f);
  std::vector<int> order(ranks);
  for (size_t p = 0; p < pixels; ++p)
  {
    std::fill(order.begin(), order.end(), -1);
    for (int r = 0; r < ranks; ++r)
    {
      const int place = places[r * pixels + p];
      if (place >= 0)
      {
        order[place] = r;
      }
    }
    float* acc = &combined[4 * p];
    for (int place = 0; place < ranks && order[place] >= 0; ++place)
    {
      const float* piece = &images[(order[place] * pixels + p) * 4];
      const float transmitted = 1.0f - acc[3];
      for (int c = 0; c < 4; ++c)
      {
        acc[c] += transmitted * piece[c];
      }
    }
  }
  const int rank = this->Controller->GetLocalProcessId();
  std::vector<char> hasRay(pixels);
  for (size_t p = 0; p < pixels; ++p)
  {
    hasRay[p] = places[rank * pixels + p] >= 0;
  }
  return this->KeepOwnedPixels(window, vtkRaystagePieceCombine::OrderedOver, size, hasRay, combined);
}

void vtkRaystagePieceCompositor::BindIncoming(vtkShaderProgram* program)
{
  this->IncomingAccumulator->Activate();
  this->IncomingMaximum->Activate();
  program->SetUniformi("in_incomingAccumulator", this->IncomingAccumulator->GetTextureUnit());
  program->SetUniformi("in_incomingMaximum", this->IncomingMaximum->GetTextureUnit());
}

void vtkRaystagePieceCompositor::UnbindIncoming()
{
  this->IncomingAccumulator->Deactivate();
  this->IncomingMaximum->Deactivate();
}

void vtkRaystagePieceCompositor::BindCombined(vtkShaderProgram* program)
{
  this->CombinedTexture->Activate();
  program->SetUniformi("in_combined", this->CombinedTexture->GetTextureUnit());
}

void vtkRaystagePieceCompositor::UnbindCombined()
{
  this->CombinedTexture->Deactivate();
}

void vtkRaystagePieceCompositor::Release(vtkWindow* window)
{
  this->Target.Release(window);
  this->CombinedTexture->ReleaseGraphicsResources(window);
  this->IncomingAccumulator->ReleaseGraphicsResources(window);
  this->IncomingMaximum->ReleaseGraphicsResources(window);
}
