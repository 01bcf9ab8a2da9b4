#include "vtkRaystageMapper.h"

#include "vtkRaystageMapperInternals.h"
#include "vtkRaystageModuleChoice.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageSettingsTranslator.h"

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
  , Settings(vtkRaystageSettingsTranslator::New(this))
{
  this->SetNumberOfInputPorts(PROXY_GEOMETRY_PORT + 1);
  this->SetGradientArrayName("Gradient");
  this->UseJittering = 1; // Raystage's default (vtkGPUVolumeRayCastMapper's is off)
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
  if (port == PROXY_GEOMETRY_PORT)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkRaystageMapper::SetProxyGeometryConnection(vtkAlgorithmOutput* output)
{
  // Not through vtkGPUVolumeRayCastMapper's, which counts the port as a volume's.
  this->vtkAlgorithm::SetInputConnection(PROXY_GEOMETRY_PORT, output);
}

void vtkRaystageMapper::SetProxyGeometryData(vtkPolyData* proxy)
{
  this->SetInputDataObject(PROXY_GEOMETRY_PORT, proxy);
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
      this->Settings->ModeSet(SlotValue, mode);                                                 \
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
  this->Settings->SetSamplingFromSampleDistance(false);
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
  this->Settings->SetSamplingFromSampleDistance(false);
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
// vtkGPUVolumeRayCastMapper's API (vtkRaystageSettingsTranslator).

void vtkRaystageMapper::SetBlendMode(int mode)
{
  this->Superclass::SetBlendMode(mode);
  this->Settings->BlendModeSet(mode);
}

#define RAYSTAGE_SAMPLE_DISTANCE_SETTER(Name, Type)                                                \
  void vtkRaystageMapper::Set##Name(Type value)                                                    \
  {                                                                                                \
    this->Superclass::Set##Name(value);                                                            \
    this->Settings->SetSamplingFromSampleDistance(true);                                        \
  }
RAYSTAGE_SAMPLE_DISTANCE_SETTER(SampleDistance, float)
RAYSTAGE_SAMPLE_DISTANCE_SETTER(AutoAdjustSampleDistances, vtkTypeBool)
RAYSTAGE_SAMPLE_DISTANCE_SETTER(LockSampleDistanceToInputSpacing, vtkTypeBool)
#undef RAYSTAGE_SAMPLE_DISTANCE_SETTER

bool vtkRaystageMapper::GetSamplingFromSampleDistance() const
{
  return this->Settings->GetSamplingFromSampleDistance();
}

double vtkRaystageMapper::GetLastSamplingRate() const
{
  return this->Settings->GetLastSamplingRate();
}

void vtkRaystageMapper::UseStockDefaults()
{
  this->Settings->UseStockDefaults();
}

int vtkRaystageMapper::IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty*)
{
  return vtkOpenGLRenderWindow::SafeDownCast(window) ? 1 : 0;
}

void vtkRaystageMapper::GetReductionRatio(double ratio[3])
{
  ratio[0] = ratio[1] = ratio[2] = 1.0;
}

void vtkRaystageMapper::PreRender(vtkRenderer*, vtkVolume*, double[6], double[2], int, unsigned)
{
  this->Internals->Messages.Error("Raystage does not render AMR blocks (PreRender).");
}
void vtkRaystageMapper::RenderBlock(vtkRenderer*, vtkVolume*, unsigned int) {}
void vtkRaystageMapper::PostRender(vtkRenderer*, int) {}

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
  // Non-finite bounds, or a box the camera culls before Render (smaller than its near
  // plane allows), say why here.
  auto* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  for (const std::string& error : { vtkRaystageScalars::CheckBounds(input, bounds),
         input ? vtkRaystageScalars::CheckGeometry(input) : std::string() })
  {
    if (!error.empty())
    {
      this->Internals->Messages.Error(error);
    }
  }
  return bounds;
}

vtkImageData* vtkRaystageMapper::GetInputImage()
{
  for (int port : { 0, PROXY_GEOMETRY_PORT })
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

//------------------------------------------------------------------------------
// The frame.

double vtkRaystageMapper::GetTransferFunction2DUnitDistance(vtkVolumeProperty* property)
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (this->TransferFunction2DOpacity != OPACITY_PER_STOCK_SAMPLE || !image)
  {
    return property ? property->GetScalarOpacityUnitDistance(0) : 1.0;
  }
  return this->Settings->StillSampleDistance(image, this->WholeExtent);
}

void vtkRaystageMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->Settings->Render(ren, vol); // events and the render time around GPURender
}

void vtkRaystageMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  vtkRaystageModules::RefreshShaderDirectory(); // edited live module files compile now
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkImageData* image = window && vol && vol->GetProperty() ? this->GetInputImage() : nullptr;
  vtkDataArray* scalars = image ? this->SelectScalars(image, vol->GetProperty()) : nullptr;
  if (!window || !vol)
  {
    return;
  }
  this->Internals->Render(window, ren, vol, image, scalars, this->Settings->Make(vol, image));
}

void vtkRaystageMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkRaystageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingRate: " << this->SamplingRate << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "TransferFunction2DOpacity: " << this->TransferFunction2DOpacity << "\n";
  os << indent << "WriteDepth: " << this->WriteDepth << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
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
