#include "vtkRaystageMapper.h"

#include "vtkRaystageMapperInternals.h"
#include "vtkRaystageModuleChoice.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageScalars.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkRaystageMapper);

namespace
{
using Slot = vtkRaystageSlot;

std::string TextOrEmpty(const char* text)
{
  return text ? text : "";
}
} // namespace

vtkRaystageMapper::vtkRaystageMapper()
  : Internals(new vtkRaystageMapperInternals(this))
{
  this->SetNumberOfInputPorts(2);
  this->SetGradientArrayName("Gradient");
}

vtkRaystageMapper::~vtkRaystageMapper()
{
  this->SetGradientArrayName(nullptr);
  this->SetGradientShader(nullptr);
  this->SetClassificationShader(nullptr);
  this->SetShadingShader(nullptr);
  this->SetCompositingShader(nullptr);
}

int vtkRaystageMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkRaystageMapper::SetProxyGeometryConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRaystageMapper::SetProxyGeometryData(vtkPolyData* proxy)
{
  this->SetInputDataObject(1, proxy);
}

//------------------------------------------------------------------------------
// Properties.

bool vtkRaystageMapper::HasModule(int slot, int mode)
{
  const auto s = static_cast<Slot>(slot);
  if (vtkRaystageModules::Find(s, mode))
  {
    return true;
  }
  vtkErrorMacro(<< "Raystage: the " << vtkRaystageModules::SlotName(s) << " slot has no module "
                << "of mode " << mode << "; the setting stays.");
  return false;
}

#define RAYSTAGE_MODE_SETTER(Name, SlotValue)                                                      \
  void vtkRaystageMapper::Set##Name(int mode)                                                      \
  {                                                                                                \
    if (mode != this->Name && this->HasModule(static_cast<int>(SlotValue), mode))                  \
    {                                                                                              \
      this->Name = mode;                                                                           \
      this->Modified();                                                                            \
    }                                                                                              \
  }
RAYSTAGE_MODE_SETTER(GradientMode, Slot::Gradient)
RAYSTAGE_MODE_SETTER(ClassificationMode, Slot::Classification)
RAYSTAGE_MODE_SETTER(ShadingMode, Slot::Shading)
RAYSTAGE_MODE_SETTER(CompositingMode, Slot::Compositing)
#undef RAYSTAGE_MODE_SETTER

void vtkRaystageMapper::SetFiniteClamped(
  const char* name, double value, double lo, double hi, double& member)
{
  if (std::isnan(value))
  {
    vtkErrorMacro(<< "Raystage: " << name << " NaN refused; it stays " << member << ".");
    return;
  }
  const double clamped = std::min(std::max(value, lo), hi);
  if (clamped != member)
  {
    member = clamped;
    this->Modified();
  }
}

void vtkRaystageMapper::SetSamplingRate(double rate)
{
  this->SetFiniteClamped("SamplingRate", rate, 0.01, 64.0, this->SamplingRate);
}

void vtkRaystageMapper::SetEarlyRayTermination(double threshold)
{
  this->SetFiniteClamped("EarlyRayTermination", threshold, 0.0, 1.0, this->EarlyRayTermination);
}

void vtkRaystageMapper::SetDepthThreshold(double threshold)
{
  this->SetFiniteClamped("DepthThreshold", threshold, 0.0, 1.0, this->DepthThreshold);
}

void vtkRaystageMapper::SetInteractiveSamplingRate(double rate)
{
  this->SetFiniteClamped(
    "InteractiveSamplingRate", rate, 0.01, 64.0, this->InteractiveSamplingRate);
}

void vtkRaystageMapper::SetInteractiveUpdateRate(double rate)
{
  this->SetFiniteClamped("InteractiveUpdateRate", rate, 0.0, 1000.0, this->InteractiveUpdateRate);
}

const vtkRaystageFrameStatistics& vtkRaystageMapper::GetLastFrameStatistics() const
{
  return this->Internals->Statistics;
}

void vtkRaystageMapper::SetController(vtkMultiProcessController* controller)
{
  if (controller != this->Internals->PiecePasses.GetController())
  {
    this->Internals->PiecePasses.SetController(controller);
    this->Modified();
  }
}

vtkMultiProcessController* vtkRaystageMapper::GetController()
{
  return this->Internals->PiecePasses.GetController();
}

void vtkRaystageMapper::SetEntryExitProvider(vtkRaystageEntryExitProvider* provider)
{
  if (provider != this->Internals->UserProvider)
  {
    this->Internals->UserProvider = provider;
    this->Modified();
  }
}

vtkRaystageEntryExitProvider* vtkRaystageMapper::GetEntryExitProvider()
{
  return this->Internals->UserProvider;
}

vtkRaystageEntryExitProvider* vtkRaystageMapper::GetLastEntryExitProvider()
{
  return this->Internals->LastEntryExitProvider;
}

//------------------------------------------------------------------------------
// Programs.

const std::string& vtkRaystageMapper::GetFragmentShaderSource() const
{
  return this->Internals->RayCaster.GetPrograms().GetLastGoodSource();
}

int vtkRaystageMapper::GetNumberOfProgramBuilds() const
{
  return this->Internals->RayCaster.GetPrograms().GetNumberOfBuilds();
}

int vtkRaystageMapper::GetNumberOfCachedPrograms() const
{
  return this->Internals->RayCaster.GetPrograms().GetNumberOfPrograms();
}

void vtkRaystageMapper::SetProgramCacheCapacity(int capacity)
{
  if (capacity < 2 || static_cast<size_t>(capacity) == this->GetProgramCacheCapacity())
  {
    return;
  }
  this->Internals->RayCaster.ResetPrograms(static_cast<size_t>(capacity));
  this->Modified();
}

int vtkRaystageMapper::GetProgramCacheCapacity() const
{
  return static_cast<int>(this->Internals->RayCaster.GetPrograms().GetCapacity());
}

//------------------------------------------------------------------------------
// The ray trace and the stage capture.

void vtkRaystageMapper::TracePixel(int x, int y)
{
  this->Internals->TracePass.Request(x, y);
  this->Modified();
}

vtkTable* vtkRaystageMapper::GetLastRayTrace()
{
  return this->Internals->TracePass.GetLastTrace();
}

void vtkRaystageMapper::CaptureStages()
{
  this->Internals->StageCapturePass.Request();
  this->Modified();
}

bool vtkRaystageMapper::IsStageCapturePending() const
{
  return this->Internals->StageCapturePass.IsPending();
}

vtkImageData* vtkRaystageMapper::GetStageImage(int stage)
{
  return this->Internals->StageCapturePass.GetCapture().Get(stage);
}

const char* vtkRaystageMapper::GetStageName(int stage)
{
  return vtkRaystageStageCapture::Name(stage);
}

int vtkRaystageMapper::GetStageCaptureCount() const
{
  return this->Internals->StageCapturePass.GetCapture().GetCount();
}

//------------------------------------------------------------------------------
// Input.

double* vtkRaystageMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  if (!std::all_of(bounds, bounds + 6, [](double b) { return std::isfinite(b); }))
  {
    vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
    const double* o = image ? image->GetOrigin() : bounds;
    const double* s = image ? image->GetSpacing() : bounds;
    this->Internals->Messages.Error("Raystage: the image's bounds are not finite (origin " +
      std::to_string(o[0]) + ", " + std::to_string(o[1]) + ", " + std::to_string(o[2]) +
      "; spacing " + std::to_string(s[0]) + ", " + std::to_string(s[1]) + ", " +
      std::to_string(s[2]) + "); nothing is drawn.");
  }
  // A box the camera culls before Render (smaller than its near plane allows) says why here.
  auto* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  const std::string geometry = input ? vtkRaystageScalars::CheckGeometry(input) : std::string();
  if (!geometry.empty())
  {
    this->Internals->Messages.Error(geometry);
  }
  return bounds;
}

vtkImageData* vtkRaystageMapper::GetInputImage()
{
  for (int port = 0; port < 2; ++port)
  {
    if (this->GetNumberOfInputConnections(port) > 0 && this->GetInputAlgorithm(port, 0))
    {
      this->GetInputAlgorithm(port, 0)->Update();
    }
  }
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (!image)
  {
    this->Internals->Messages.Error("Raystage renders vtkImageData; the input is " +
      std::string(input ? input->GetClassName() : "missing") + ".");
  }
  return image;
}

vtkDataArray* vtkRaystageMapper::SelectScalars(vtkImageData* image, vtkVolumeProperty* property)
{
  std::string error;
  // Components drawn together (as the stock mapper draws them) whatever the vector mode asks.
  vtkDataArray* whole = vtkRaystageScalars::Select(image, this->ScalarMode, this->ArrayAccessMode,
    this->ArrayId, this->ArrayName, vtkRaystageScalars::COMPONENT, 0, error);
  const int components = whole ? whole->GetNumberOfComponents() : 1;
  int& drawn = this->Internals->DrawnComponents;
  drawn = vtkRaystageModuleChoice::ReadsAllComponents(components, property, this->VectorMode)
    ? components
    : 1;
  if (drawn > 1)
  {
    return whole;
  }
  error.clear();
  vtkDataArray* scalars = vtkRaystageScalars::Select(image, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, this->VectorMode,
    this->VectorComponent, error);
  if (!scalars)
  {
    this->Internals->Messages.Error(error);
  }
  return scalars;
}

// The frame.

vtkRaystageFrameSettings vtkRaystageMapper::MakeFrameSettings(vtkVolume* vol)
{
  vtkRaystageFrameSettings settings;
  vtkRaystageModuleSettings& modules = settings.Modules;
  modules.Modes[static_cast<int>(Slot::RayStart)] = this->Jittering ? JITTERED : MIDPOINT;
  modules.Modes[static_cast<int>(Slot::Gradient)] = this->GradientMode;
  modules.Modes[static_cast<int>(Slot::Classification)] = this->ClassificationMode;
  modules.Modes[static_cast<int>(Slot::Shading)] = this->ShadingMode;
  modules.Modes[static_cast<int>(Slot::Compositing)] = this->CompositingMode;
  modules.Modes[static_cast<int>(Slot::Output)] = this->DebugOutput;
  modules.Overrides[static_cast<int>(Slot::Gradient)] = TextOrEmpty(this->GradientShader);
  modules.Overrides[static_cast<int>(Slot::Classification)] =
    TextOrEmpty(this->ClassificationShader);
  modules.Overrides[static_cast<int>(Slot::Shading)] = TextOrEmpty(this->ShadingShader);
  modules.Overrides[static_cast<int>(Slot::Compositing)] = TextOrEmpty(this->CompositingShader);
  modules.GradientArrayName = this->GradientArrayName;
  modules.Components = this->Internals->DrawnComponents;
  modules.IndependentComponents = vol->GetProperty()->GetIndependentComponents() != 0;
  settings.SamplingRate = this->SamplingRate;
  settings.InteractiveSamplingRate = this->InteractiveSamplingRate;
  settings.InteractiveUpdateRate = this->InteractiveUpdateRate;
  settings.EarlyRayTermination = this->EarlyRayTermination;
  settings.ErrorTarget = this->ErrorTarget;
  settings.DepthThreshold = this->DepthThreshold;
  settings.WriteDepth = this->WriteDepth;
  settings.EmptySpaceSkipping = this->EmptySpaceSkipping;
  settings.CollectStatistics = this->CollectStatistics;
  settings.VectorMode = this->VectorMode;
  settings.VectorComponent = this->VectorComponent;
  settings.MaximumTextureMemory = this->MaximumTextureMemory;
  settings.MaximumBrickSize = this->MaximumBrickSize;
  settings.Cropping = this->Cropping != 0;
  settings.CroppingRegionFlags = this->CroppingRegionFlags;
  settings.CroppingRegionPlanes = this->CroppingRegionPlanes;
  settings.WholeExtent = this->WholeExtent;
  settings.TransferFunction2DUnitDistance = this->TransferFunction2DOpacity == OPACITY_PER_STOCK_SAMPLE
    ? this->GetTransferFunction2DUnitDistance(vol->GetProperty())
    : 0.0;
  settings.OwnedExtent = this->OwnedExtent;
  settings.ConnectedProxy = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  // Debug outputs show one stage's image per piece: "over" is what they mean.
  settings.CombinesPieces = this->DebugOutput == FINAL &&
    this->Internals->PiecePasses.CombinesPieces(
      vtkRaystageModules::Find(Slot::Compositing, this->CompositingMode));
  return settings;
}

double vtkRaystageMapper::GetTransferFunction2DUnitDistance(vtkVolumeProperty* property)
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (this->TransferFunction2DOpacity != OPACITY_PER_STOCK_SAMPLE || !image)
  {
    return property ? property->GetScalarOpacityUnitDistance(0) : 1.0;
  }
  // What vtkSmartVolumeMapper gives its GPU mapper at a still render
  // (LockSampleDistanceToInputSpacing, no auto adjustment): on several ranks
  // the whole extent, so that every piece reads the same opacities.
  int extent[6];
  const bool whole = this->WholeExtent[1] >= this->WholeExtent[0];
  std::copy_n(whole ? this->WholeExtent : image->GetExtent(), 6, extent);
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    spacing[axis] = std::abs(image->GetSpacing()[axis]);
  }
  const double distance = this->SpacingAdjustedSampleDistance(spacing, extent);
  return distance > 0.0 && std::isfinite(distance) ? distance : 1.0;
}

void vtkRaystageMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkRaystageModules::RefreshShaderDirectory(); // edited live module files compile now
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkImageData* image = window && vol && vol->GetProperty() ? this->GetInputImage() : nullptr;
  vtkDataArray* scalars = image ? this->SelectScalars(image, vol->GetProperty()) : nullptr;
  if (!window || !vol)
  {
    return;
  }
  this->Internals->Render(window, ren, vol, image, scalars, this->MakeFrameSettings(vol));
}

void vtkRaystageMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkRaystageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingRate: " << this->SamplingRate << "\n";
  os << indent << "ErrorTarget: " << this->ErrorTarget << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "TransferFunction2DOpacity: " << this->TransferFunction2DOpacity << "\n";
  os << indent << "WriteDepth: " << this->WriteDepth << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
  os << indent << "Jittering: " << this->Jittering << "\n";
  os << indent << "DebugOutput: " << this->DebugOutput << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  const std::pair<Slot, int> modes[] = { { Slot::Gradient, this->GradientMode },
    { Slot::Classification, this->ClassificationMode }, { Slot::Shading, this->ShadingMode },
    { Slot::Compositing, this->CompositingMode } };
  for (const auto& mode : modes)
  {
    os << indent << vtkRaystageModules::SlotName(mode.first)
       << "Mode: " << vtkRaystageModules::Find(mode.first, mode.second)->Name << "\n";
  }
  os << indent << "GradientArrayName: " << TextOrEmpty(this->GradientArrayName) << "\n";
  for (const auto& entry : { std::make_pair("GradientShader", this->GradientShader),
         std::make_pair("ClassificationShader", this->ClassificationShader),
         std::make_pair("ShadingShader", this->ShadingShader),
         std::make_pair("CompositingShader", this->CompositingShader) })
  {
    os << indent << entry.first << ": "
       << (entry.second && *entry.second ? "(override)" : "(built in)") << "\n";
  }
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "MaximumTextureMemory: " << this->MaximumTextureMemory << " MiB"
     << (this->MaximumTextureMemory ? "" : " (automatic)") << "\n";
  os << indent << "MaximumBrickSize: " << this->MaximumBrickSize << "\n";
  os << indent << "InteractiveSamplingRate: " << this->InteractiveSamplingRate << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "CollectStatistics: " << this->CollectStatistics << "\n";
  os << indent << "Controller: " << this->GetController() << "\n";
  for (const auto& extent : { std::make_pair("WholeExtent", this->WholeExtent),
         std::make_pair("OwnedExtent", this->OwnedExtent) })
  {
    os << indent << extent.first << ":";
    for (int i = 0; i < 6; ++i)
    {
      os << " " << extent.second[i];
    }
    os << "\n";
  }
  vtkRaystageEntryExitProvider* provider = this->Internals->UserProvider;
  os << indent << "EntryExitProvider: " << (provider ? provider->GetClassName() : "(automatic)")
     << "\n";
  os << indent << "Programs cached: " << this->GetNumberOfCachedPrograms() << " of at most "
     << this->GetProgramCacheCapacity() << "\n";
  os << indent << "NumberOfProgramBuilds: " << this->GetNumberOfProgramBuilds() << "\n";
  os << indent << "StageCaptureCount: " << this->GetStageCaptureCount()
     << (this->IsStageCapturePending() ? " (capture pending)" : "") << "\n";
}
