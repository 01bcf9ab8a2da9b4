#include "vtkRaystageMapperSettings.h"

#include "vtkRaystageFramePlanner.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageMapperInternals.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageModules.h"

#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlaneCollection.h"
#include "vtkPolyData.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
// Raystage's compositing mode of each VTK blend mode (-1: none).
struct BlendPair
{
  int Blend;
  int Compositing;
};
const BlendPair BlendPairs[] = {
  { vtkVolumeMapper::COMPOSITE_BLEND, vtkRaystageModes::DVR },
  { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkRaystageModes::MIP },
  { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkRaystageModes::MINIP },
  { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkRaystageModes::AVERAGE_STOCK },
  { vtkVolumeMapper::ADDITIVE_BLEND, vtkRaystageModes::ADDITIVE_STOCK },
  { vtkVolumeMapper::ISOSURFACE_BLEND, vtkRaystageModes::ISO },
};

// Raystage's sampling rate is clamped to this range (vtkRaystageMapper::SetSamplingRate).
constexpr double MinimumRate = 0.01;
constexpr double MaximumRate = 64.0;

using Slot = vtkRaystageSlot;

std::string TextOrEmpty(const char* text)
{
  return text ? text : "";
}

double SmallestSpacing(vtkImageData* image)
{
  const double* spacing = image->GetSpacing();
  return std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
}
} // namespace

std::unique_ptr<vtkRaystageSettingsTranslator> vtkRaystageSettingsTranslator::New(
  vtkRaystageMapper* mapper)
{
  return std::unique_ptr<vtkRaystageSettingsTranslator>(new vtkRaystageMapperSettings(mapper));
}

vtkRaystageMapperSettings::vtkRaystageMapperSettings(vtkRaystageMapper* mapper)
  : Mapper(mapper)
{
}

bool vtkRaystageMapperSettings::CompositingOfBlendMode(int blendMode, int& compositingMode)
{
  for (const BlendPair& pair : BlendPairs)
  {
    if (pair.Blend == blendMode)
    {
      compositingMode = pair.Compositing;
      return true;
    }
  }
  return false;
}

bool vtkRaystageMapperSettings::BlendModeOfCompositing(int compositingMode, int& blendMode)
{
  for (const BlendPair& pair : BlendPairs)
  {
    if (pair.Compositing == compositingMode)
    {
      blendMode = pair.Blend;
      return true;
    }
  }
  return false;
}

void vtkRaystageMapperSettings::BlendModeSet(int blendMode)
{
  int compositing = 0;
  if (CompositingOfBlendMode(blendMode, compositing) && compositing != this->Mapper->CompositingMode)
  {
    this->Mapper->CompositingMode = compositing;
    this->Mapper->Modified();
  }
}

void vtkRaystageMapperSettings::ModeSet(vtkRaystageSlot slot, int mode)
{
  int blend = 0;
  if (slot == vtkRaystageSlot::Compositing && BlendModeOfCompositing(mode, blend))
  {
    this->Mapper->BlendMode = blend;
  }
}

void vtkRaystageMapperSettings::SetSamplingFromSampleDistance(bool fromSampleDistance)
{
  if (fromSampleDistance != this->FromSampleDistance)
  {
    this->FromSampleDistance = fromSampleDistance;
    this->Mapper->Modified();
  }
}

void vtkRaystageMapperSettings::UseStockDefaults()
{
  // vtkGPUVolumeRayCastMapper's defaults, and its fixed ray termination (1 - 1/255).
  vtkRaystageMapper* m = this->Mapper;
  m->SetUseJittering(0);
  m->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  m->SetTransferFunction2DOpacity(vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE);
  this->SetSamplingFromSampleDistance(true);
}

//------------------------------------------------------------------------------
void vtkRaystageMapperSettings::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // As vtkGPUVolumeRayCastMapper::Render, with Raystage's own checks of the input.
  vtkRaystageMapper* m = this->Mapper;
  if (m->GeneratingCanonicalView)
  {
    m->GPURender(ren, vol);
    return;
  }
  m->InvokeEvent(vtkCommand::VolumeMapperRenderStartEvent, nullptr);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  m->GPURender(ren, vol);
  timer->StopTimer();
  m->TimeToDraw = timer->GetElapsedTime();
  double& time =
    vol && vol->GetAllocatedRenderTime() < 1.0 ? m->SmallTimeToDraw : m->BigTimeToDraw;
  time = m->TimeToDraw;
  m->InvokeEvent(vtkCommand::VolumeMapperRenderEndEvent, nullptr);
}

//------------------------------------------------------------------------------
void vtkRaystageMapperSettings::MakeModules(vtkVolume* vol, vtkRaystageFrameSettings& settings)
{
  vtkRaystageMapper* m = this->Mapper;
  vtkRaystageModuleSettings& modules = settings.Modules;
  modules.Modes[static_cast<int>(Slot::RayStart)] =
    m->UseJittering ? vtkRaystageModes::JITTERED : vtkRaystageModes::MIDPOINT;
  modules.Modes[static_cast<int>(Slot::Gradient)] = m->GradientMode;
  modules.Modes[static_cast<int>(Slot::Classification)] = m->ClassificationMode;
  modules.Modes[static_cast<int>(Slot::Shading)] = m->ShadingMode;
  modules.Modes[static_cast<int>(Slot::Compositing)] = m->CompositingMode;
  modules.Modes[static_cast<int>(Slot::Output)] = m->DebugOutput;
  modules.Overrides[static_cast<int>(Slot::Gradient)] = TextOrEmpty(m->GradientShader);
  modules.Overrides[static_cast<int>(Slot::Classification)] = TextOrEmpty(m->ClassificationShader);
  modules.Overrides[static_cast<int>(Slot::Shading)] = TextOrEmpty(m->ShadingShader);
  modules.Overrides[static_cast<int>(Slot::Compositing)] = TextOrEmpty(m->CompositingShader);
  modules.GradientArrayName = m->GradientArrayName;
  modules.Components = m->Internals->DrawnComponents;
  modules.IndependentComponents = vol->GetProperty()->GetIndependentComponents() != 0;
}

vtkRaystageFrameSettings vtkRaystageMapperSettings::Make(vtkVolume* vol, vtkImageData* image)
{
  vtkRaystageMapper* m = this->Mapper;
  vtkRaystageFrameSettings settings;
  this->MakeModules(vol, settings);
  settings.SamplingRate = m->SamplingRate;
  settings.InteractiveSamplingRate = m->InteractiveSamplingRate;
  settings.InteractiveUpdateRate = m->InteractiveUpdateRate;
  settings.EarlyRayTermination = m->EarlyRayTermination;
  settings.ErrorTarget = m->ErrorTarget;
  settings.DepthThreshold = m->DepthThreshold;
  settings.WriteDepth = m->WriteDepth;
  settings.EmptySpaceSkipping = m->EmptySpaceSkipping;
  settings.CollectStatistics = m->CollectStatistics;
  settings.VectorMode = m->VectorMode;
  settings.VectorComponent = m->VectorComponent;
  settings.MaximumTextureMemory = m->MaximumTextureMemory;
  settings.MaximumBrickSize = m->MaximumBrickSize;
  settings.Cropping = m->Cropping != 0;
  settings.CroppingRegionFlags = m->CroppingRegionFlags;
  settings.CroppingRegionPlanes = m->CroppingRegionPlanes;
  settings.WholeExtent = m->WholeExtent;
  settings.TransferFunction2DUnitDistance =
    m->TransferFunction2DOpacity == vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE
    ? m->GetTransferFunction2DUnitDistance(vol->GetProperty())
    : 0.0;
  settings.OwnedExtent = m->OwnedExtent;
  settings.ClippingPlanes = m->GetClippingPlanes();
  const int proxyPort = vtkRaystageMapper::PROXY_GEOMETRY_PORT;
  settings.ConnectedProxy = m->GetNumberOfInputConnections(proxyPort) > 0
    ? vtkPolyData::SafeDownCast(m->GetInputDataObject(proxyPort, 0))
    : nullptr;
  // Debug outputs show one stage's image per piece: "over" is what they mean.
  settings.CombinesPieces = m->DebugOutput == vtkRaystageModes::FINAL &&
    m->Internals->PiecePasses.CombinesPieces(
      vtkRaystageModules::Find(Slot::Compositing, m->CompositingMode));
  this->Apply(vol, image, settings, m->Internals->Messages);
  return settings;
}

double vtkRaystageMapperSettings::StillSampleDistance(
  vtkImageData* image, const int wholeExtent[6])
{
  // What vtkSmartVolumeMapper gives its GPU mapper at a still render
  // (LockSampleDistanceToInputSpacing, no auto adjustment): on several ranks
  // the whole extent, so that every piece reads the same opacities.
  int extent[6];
  const bool whole = wholeExtent[1] >= wholeExtent[0];
  std::copy_n(whole ? wholeExtent : image->GetExtent(), 6, extent);
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    spacing[axis] = std::abs(image->GetSpacing()[axis]);
  }
  const double distance = this->Mapper->SpacingAdjustedSampleDistance(spacing, extent);
  return distance > 0.0 && std::isfinite(distance) ? distance : 1.0;
}

//------------------------------------------------------------------------------
void vtkRaystageMapperSettings::UpdateReductionFactor(double allocatedTime)
{
  vtkRaystageMapper* m = this->Mapper;
  if (!m->AutoAdjustSampleDistances || m->TimeToDraw == 0.0)
  {
    this->ReductionFactor = 1.0;
    return;
  }
  double timeToDraw = allocatedTime < 1.0 ? m->SmallTimeToDraw : m->BigTimeToDraw;
  if (allocatedTime < 1.0 && timeToDraw == 0.0)
  {
    timeToDraw = m->BigTimeToDraw / 3.0;
  }
  timeToDraw = timeToDraw == 0.0 ? 10.0 : timeToDraw;
  const double fullTime = timeToDraw / this->ReductionFactor;
  double factor = std::min((allocatedTime / fullTime + this->ReductionFactor) / 2.0, 1.0);
  // Discrete steps, as the stock mapper takes them, so that the image does not flicker.
  factor = factor < 0.2 ? 0.1 : factor < 0.5 ? 0.2 : factor < 1.0 ? 0.5 : 1.0;
  factor = std::max(factor, 1.0 / m->MaximumImageSampleDistance);
  this->ReductionFactor = std::min(factor, 1.0 / m->MinimumImageSampleDistance);
}

double vtkRaystageMapperSettings::StockSampleDistance(vtkVolume* vol, vtkImageData* image)
{
  vtkRaystageMapper* m = this->Mapper;
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    spacing[axis] = std::abs(image->GetSpacing()[axis]);
  }
  if (!m->AutoAdjustSampleDistances)
  {
    if (!m->LockSampleDistanceToInputSpacing)
    {
      return m->SampleDistance;
    }
    // As the stock mapper: the SampleDistance where it is that distance already.
    int extent[6];
    image->GetExtent(extent);
    const double adjusted = m->SpacingAdjustedSampleDistance(spacing, extent);
    const double ratio = m->SampleDistance / adjusted;
    return ratio < 0.999 || ratio > 1.001 ? adjusted : m->SampleDistance;
  }
  // The smallest spacing in world units, over the reduction factor.
  vtkNew<vtkMatrix4x4> modelToWorld;
  vol->GetModelToWorldMatrix(modelToWorld);
  double smallest = std::numeric_limits<double>::max();
  for (int axis = 0; axis < 3; ++axis)
  {
    double length = 0.0;
    for (int row = 0; row < 3; ++row)
    {
      length += modelToWorld->GetElement(row, axis) * modelToWorld->GetElement(row, axis);
    }
    smallest = std::min(smallest, spacing[axis] * std::sqrt(length));
  }
  return smallest / std::min(this->ReductionFactor, 1.0);
}

double vtkRaystageMapperSettings::SamplingRateFromSampleDistance(
  vtkVolume* vol, vtkImageData* image, double fallback, vtkRaystageMessages& messages)
{
  this->UpdateReductionFactor(vol->GetAllocatedRenderTime());
  const double distance = this->StockSampleDistance(vol, image);
  const double rate = SmallestSpacing(image) / distance;
  const bool usable = distance > 0.0 && std::isfinite(rate);
  this->ReportOnce("SampleDistance", !usable,
    "Raystage: the sample distance " + std::to_string(distance) +
      " (SampleDistance, AutoAdjustSampleDistances, LockSampleDistanceToInputSpacing) gives no "
      "sampling rate; SamplingRate " + std::to_string(fallback) + " is used.",
    messages);
  if (!usable)
  {
    return fallback;
  }
  this->ReportOnce("SampleDistanceRange", rate < MinimumRate || rate > MaximumRate,
    "Raystage: the sample distance " + std::to_string(distance) + " asks for " +
      std::to_string(rate) + " samples per voxel; Raystage takes between 0.01 and 64.",
    messages);
  return std::min(std::max(rate, MinimumRate), MaximumRate);
}

//------------------------------------------------------------------------------
void vtkRaystageMapperSettings::Apply(vtkVolume* vol, vtkImageData* image,
  vtkRaystageFrameSettings& settings, vtkRaystageMessages& messages)
{
  if (this->FromSampleDistance && image)
  {
    const double rate =
      this->SamplingRateFromSampleDistance(vol, image, settings.SamplingRate, messages);
    // VTK's sampling has no interactive rate of its own: the reduction factor is its answer.
    settings.SamplingRate = rate;
    settings.InteractiveSamplingRate = rate;
    // The stock mapper takes a 2D function's alpha per its sample, whatever its distance.
    if (settings.TransferFunction2DUnitDistance > 0.0)
    {
      settings.TransferFunction2DUnitDistance = SmallestSpacing(image) / rate;
    }
  }
  this->LastSamplingRate = settings.SamplingRate;
  this->ReportUnsupported(vol, messages);
  this->ReportUnreadInputs(vol, messages);
}

void vtkRaystageMapperSettings::ReportUnreadInputs(vtkVolume* vol, vtkRaystageMessages& messages)
{
  vtkRaystageMapper* m = this->Mapper;
  // Raystage's own API always interpolates trilinearly; a mapper spoken to through
  // VTK's (the factory's, or one given a SampleDistance) is told what it drops.
  this->ReportOnce("InterpolationType",
    this->FromSampleDistance && vol->GetProperty()->GetInterpolationType() == VTK_NEAREST_INTERPOLATION,
    "Raystage: the volume property's InterpolationType Nearest is not honoured: the volume is "
    "interpolated trilinearly.",
    messages);
  bool extraVolumes = false;
  for (int port = 1; port < vtkRaystageMapper::PROXY_GEOMETRY_PORT && port < m->GetNumberOfInputPorts();
       ++port)
  {
    extraVolumes = extraVolumes || m->GetNumberOfInputConnections(port) > 0;
  }
  this->ReportOnce("MultiVolume", extraVolumes,
    "Raystage: vtkMultiVolume's further inputs (ports 1-9) are not drawn yet; only the volume "
    "on port 0 is.",
    messages);
}

void vtkRaystageMapperSettings::ReportUnsupported(vtkVolume* vol, vtkRaystageMessages& messages)
{
  vtkRaystageMapper* m = this->Mapper;
  int compositing = 0;
  this->ReportOnce("BlendMode", !CompositingOfBlendMode(m->BlendMode, compositing),
    "Raystage: BlendMode " + std::to_string(m->BlendMode) +
      " (SLICE_BLEND) has no compositing module; CompositingMode " +
      std::to_string(m->CompositingMode) + " is drawn.",
    messages);
  const double* range = m->AverageIPScalarRange;
  this->ReportOnce("AverageIPScalarRange",
    m->CompositingMode == vtkRaystageModes::AVERAGE_STOCK && (range[0] > -1e37 || range[1] < 1e37),
    "Raystage: AverageIPScalarRange is not honoured: every sample is averaged.", messages);
  this->ReportOnce("ImageSampleDistance", m->ImageSampleDistance != 1.0f,
    "Raystage: ImageSampleDistance is not honoured: one ray is cast per pixel.", messages);
  this->ReportOnce("GlobalIllumination",
    m->GlobalIlluminationReach != 0.0f || m->VolumetricScatteringBlending != 0.0f,
    "Raystage: GlobalIlluminationReach and VolumetricScatteringBlending (shadows) are not "
    "supported yet; the volume is drawn without shadows.",
    messages);
  this->ReportOnce("FinalColor", m->FinalColorWindow != 1.0f || m->FinalColorLevel != 0.5f,
    "Raystage: FinalColorWindow and FinalColorLevel are not honoured.", messages);
  this->ReportOnce("RenderToImage", m->RenderToImage != 0,
    "Raystage: RenderToImage is not supported yet; the volume is drawn into the window.",
    messages);
  this->ReportOnce("UseDepthPass", m->UseDepthPass != 0,
    "Raystage: UseDepthPass is not honoured (rays start at the volume's entry).", messages);
  this->ReportOnce("Transfer2DYAxisArray", m->Transfer2DYAxisArray && *m->Transfer2DYAxisArray,
    "Raystage: Transfer2DYAxisArray is not honoured: the 2D transfer function reads the "
    "gradient magnitude.",
    messages);
  this->ReportOnce("ComputeNormalFromOpacity",
    m->ComputeNormalFromOpacity && vol->GetProperty()->GetShade(),
    "Raystage: ComputeNormalFromOpacity is not honoured: normals are the scalars' gradient.",
    messages);
  // Masks are drawn (vtkRaystageMaskTextures); a label map's gradient opacities are not.
  this->ReportOnce("LabelGradientOpacity",
    m->MaskInput != nullptr && m->MaskType == vtkGPUVolumeRayCastMapper::LabelMapMaskType &&
      vol->GetProperty()->HasLabelGradientOpacity(),
    "Raystage: the label map's gradient opacities (vtkVolumeProperty::SetLabelGradientOpacity) "
    "are not read; masked labels are drawn without them.",
    messages);
}

void vtkRaystageMapperSettings::ReportOnce(const std::string& key, bool set,
  const std::string& message, vtkRaystageMessages& messages)
{
  if (!set)
  {
    this->Reported.erase(key);
  }
  else if (this->Reported.insert(key).second)
  {
    messages.Warning(message);
  }
}
