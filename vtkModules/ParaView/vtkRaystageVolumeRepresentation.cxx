#include "vtkRaystageVolumeRepresentation.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "vtkRaystageMapper.h"
#include "vtkRaystageStageFiles.h"

#include "vtkAbstractArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkProcessGroup.h"
#include "vtkProcessModule.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVSession.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkRaystageVolumeRepresentation);

namespace
{
// The ranks rendering together with this process (1 in builtin sessions and on the client).
int RanksOfThisProcess()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

// Whether this process renders the volume: not the client of a pvserver, whose copy of
// the representation draws nothing (the server's warnings reach its Output Messages).
bool RendersHere()
{
  vtkProcessModule* module = vtkProcessModule::GetProcessModule();
  auto* session = module ? vtkPVSession::SafeDownCast(module->GetActiveSession()) : nullptr;
  return !session || session->HasProcessRole(vtkPVSession::RENDER_SERVER);
}
}

vtkRaystageVolumeRepresentation::vtkRaystageVolumeRepresentation()
{
  auto mapper = vtkSmartPointer<vtkRaystageMapper>::New();
  // A 2D function's box as stock Volume draws it: its alpha per Volume's
  // still-render sample distance, not per the unit distance (issue 24).
  mapper->SetTransferFunction2DOpacity(vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE);
  this->VolumeMapper = mapper;
  this->SetNumberOfInputPorts(2);
  this->ProxyPiece = vtkSmartPointer<vtkPolyData>::New();
}

vtkRaystageVolumeRepresentation::~vtkRaystageVolumeRepresentation()
{
  if (this->ObservedRenderer)
  {
    this->ObservedRenderer->RemoveObserver(this->RendererObserver);
  }
}

vtkRaystageMapper* vtkRaystageVolumeRepresentation::GetRaystageMapper()
{
  return vtkRaystageMapper::SafeDownCast(this->VolumeMapper);
}

int vtkRaystageVolumeRepresentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRaystageVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* proxy = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  // A new object for each update, as the superclass does for the image: the
  // view's copy of the previous piece stays as it was delivered.
  this->ProxyPiece = vtkSmartPointer<vtkPolyData>::New();
  if (proxy)
  {
    this->ProxyPiece->ShallowCopy(proxy);
  }
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  this->KeepGhostLayers(input);
  this->FindRanksWithData();
  return 1;
}

void vtkRaystageVolumeRepresentation::FindRanksWithData()
{
  // Every rank updates its pipeline together with the others, but only the
  // ranks with data render the volume: the mapper's collectives must involve
  // just those (a serial reader leaves the others empty).
  this->RanksWithData = nullptr;
  vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
  const int ranks = global ? global->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    return;
  }
  auto* image = vtkImageData::SafeDownCast(this->Cache);
  const int mine = image && image->GetNumberOfPoints() > 0 ? 1 : 0;
  std::vector<int> all(ranks);
  global->AllGather(&mine, all.data(), 1);
  vtkNew<vtkProcessGroup> group;
  group->Initialize(global);
  group->RemoveAllProcessIds();
  for (int rank = 0; rank < ranks; ++rank)
  {
    if (all[rank])
    {
      group->AddProcessId(rank);
    }
  }
  const int withData = group->GetNumberOfProcessIds();
  if (withData == ranks)
  {
    this->RanksWithData = global;
  }
  else if (withData > 1)
  {
    // Collective on all ranks; those without data get nullptr.
    this->RanksWithData.TakeReference(global->CreateSubController(group));
  }
  // One rank with data: its piece is the whole and nothing is combined.
}

void vtkRaystageVolumeRepresentation::KeepGhostLayers(vtkImageData* input)
{
  // The superclass crops ghost cells away; it keeps the piece's own extent.
  auto* owned = vtkImageData::SafeDownCast(this->Cache);
  if (!owned)
  {
    return;
  }
  owned->GetExtent(this->OwnedExtent);
  if (input && input->HasAnyGhostCells() && RanksOfThisProcess() > 1)
  {
    // Raystage reads the ghost layers (gradients and interpolation across the
    // shared faces) and casts rays only through the owned extent; the data
    // bounds the view orders the pieces by stay the owned ones.
    vtkNew<vtkImageData> withGhosts;
    withGhosts->ShallowCopy(input);
    if (this->UseSeparateOpacityArray)
    {
      // As the superclass does for its own copy: the colour and the opacity
      // as the 2-component "<colour>_and_opacity" array the mapper draws.
      this->AppendOpacityComponent(withGhosts);
    }
    this->Cache = withGhosts.GetPointer();
    this->DataSize = withGhosts->GetActualMemorySize();
  }
}

int vtkRaystageVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (RanksOfThisProcess() > 1 && inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    // One layer of the neighbouring pieces, for gradients at the shared faces.
    vtkInformation* in = inputVector[0]->GetInformationObject(0);
    const auto key = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS();
    in->Set(key, std::max(in->Has(key) ? in->Get(key) : 0, 1));
  }
  return 1;
}

int vtkRaystageVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // Delivered as the image (the view's mode, no redistribution): each
    // rendering rank gets the proxy of the image piece it renders.
    vtkPVView::SetPiece(inInfo, this, this->ProxyPiece, 0, ProxyGeometryPiece);
    if (RanksOfThisProcess() > 1)
    {
      // The mapper combines the ranks' pieces with collectives in its render:
      // IceT must not skip a rank whose piece looks empty.
      outInfo->Set(vtkPVRenderView::RENDER_EMPTY_IMAGES(), 1);
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    vtkAlgorithmOutput* proxy =
      vtkPVRenderView::GetPieceProducer(inInfo, this, ProxyGeometryPiece);
    this->GetRaystageMapper()->SetProxyGeometryConnection(proxy);
  }
  return 1;
}

void vtkRaystageVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  // Pieces on several ranks: one sample lattice over the whole extent, and
  // the ranks' images combined where "over" is not exact.
  this->GetRaystageMapper()->SetWholeExtent(this->WholeExtent);
  this->GetRaystageMapper()->SetOwnedExtent(this->OwnedExtent);
  this->GetRaystageMapper()->SetController(this->RanksWithData);
  // The base class forwards the vector mode only to ParaView's own mappers. As
  // there, MapScalars off or MultiComponentsMapping on (IndependentComponents
  // off) draws 2 or 4 components together (luminance-alpha, direct RGBA: the
  // mapper's multi-component classifications); otherwise the colour map's
  // magnitude or component is the value.
  vtkColorTransferFunction* ctf =
    this->Property ? this->Property->GetRGBTransferFunction(0) : nullptr;
  if (ctf)
  {
    const bool independent = this->Property->GetIndependentComponents() != 0;
    vtkRaystageMapper* mapper = this->GetRaystageMapper();
    mapper->SetVectorMode(independent && ctf->GetVectorMode() == vtkScalarsToColors::MAGNITUDE
        ? vtkRaystageMapper::MAGNITUDE
        : vtkRaystageMapper::COMPONENT);
    mapper->SetVectorComponent(independent ? ctf->GetVectorComponent() : 0);
  }
  if (RendersHere())
  {
    this->ReportIgnoredSettings();
    this->ReportUnmappedComponents();
    this->ReportWrappedMagnitude();
  }
}

void vtkRaystageVolumeRepresentation::ReportOnce(
  const std::string& key, bool set, const char* message)
{
  if (!set)
  {
    this->Reported.erase(key);
  }
  else if (this->Reported.insert(key).second)
  {
    vtkWarningMacro(<< message);
  }
}

void vtkRaystageVolumeRepresentation::ReportIgnoredSettings()
{
  // The superclass hides the volume when no array is selected.
  this->ReportOnce("ColorArray", !this->Actor->GetVisibility(),
    "Raystage draws nothing without a colour array (Solid Color): colour the display "
    "by a point array.");
  this->ReportOnce("BlendMode",
    this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND,
    "BlendMode is ignored by Raystage: use CompositingMode.");
  this->ReportOnce("VolumeAnisotropy", this->Property->GetScatteringAnisotropy() != 0.0,
    "VolumeAnisotropy is ignored by Raystage.");
  this->ReportOnce("ColorArray2", this->UseTransfer2D && !this->UseGradientForTransfer2D,
    "Raystage's 2D transfer function reads the gradient magnitude: a second array "
    "(UseGradientForTransfer2D off) is ignored.");
  this->ReportOnce("GlobalIllumination",
    this->GlobalIlluminationReach != 0.0f || this->VolumetricScatteringBlending != 0.0f,
    "GlobalIlluminationReach and VolumetricScatteringBlending are ignored by Raystage.");
}

void vtkRaystageVolumeRepresentation::ReportUnmappedComponents()
{
  // As the stock mapper's, dependent components are 2 (luminance-alpha) or 4 (RGBA).
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetRaystageMapper()->GetInput());
  vtkDataArray* scalars = image ? this->GetInputArrayToProcess(0, image) : nullptr;
  // A separate opacity array is drawn as the superclass's 2-component
  // "<colour>_and_opacity" array (luminance-alpha), whatever the colour array holds.
  const int components =
    this->UseSeparateOpacityArray ? 2 : (scalars ? scalars->GetNumberOfComponents() : 1);
  this->ReportOnce("DependentComponents",
    this->Property && !this->Property->GetIndependentComponents() && components != 2 &&
      components != 4 && components > 1,
    "MapScalars off (or MultiComponentsMapping on) draws 2 components (colour map of the "
    "first, opacity of the second) or 4 (direct RGBA); this array's other count of "
    "components is drawn by its first component through the colour map.");
}

void vtkRaystageVolumeRepresentation::ReportWrappedMagnitude()
{
  // ParaView's Volume (vtkSmartVolumeMapper's vtkImageMagnitude) computes the magnitude
  // in the array's own type: past the type's maximum it wraps, in rings. Raystage draws
  // the magnitude the colour map's range is of.
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetRaystageMapper()->GetInput());
  vtkDataArray* scalars = image ? this->GetInputArrayToProcess(0, image) : nullptr;
  vtkColorTransferFunction* ctf =
    this->Property ? this->Property->GetRGBTransferFunction(0) : nullptr;
  const bool magnitude = scalars && ctf && this->Property->GetIndependentComponents() &&
    !this->UseSeparateOpacityArray && scalars->GetNumberOfComponents() > 1 &&
    ctf->GetVectorMode() == vtkScalarsToColors::MAGNITUDE;
  const int type = scalars ? scalars->GetDataType() : VTK_FLOAT;
  const bool wraps = magnitude && type != VTK_FLOAT && type != VTK_DOUBLE &&
    scalars->GetRange(-1)[1] > scalars->GetDataTypeMax();
  std::ostringstream message;
  if (wraps)
  {
    message << "Raystage draws the magnitude of the " << scalars->GetNumberOfComponents()
            << "-component " << scalars->GetDataTypeAsString() << " array '"
            << (scalars->GetName() ? scalars->GetName() : "") << "' (up to "
            << scalars->GetRange(-1)[1] << ", as the colour map's range); ParaView's Volume "
            << "representation computes it in " << scalars->GetDataTypeAsString()
            << ", which wraps past " << scalars->GetDataTypeMax()
            << ": its image differs (rings where the magnitude crosses a multiple of "
            << scalars->GetDataTypeMax() + 1 << "). See the README, Multi-component volumes.";
  }
  this->ReportOnce("WrappedMagnitude", wraps, message.str().c_str());
}

void vtkRaystageVolumeRepresentation::SetBlendMode(int mode)
{
  if (mode != this->BlendMode)
  {
    this->BlendMode = mode;
    this->Modified();
  }
}

void vtkRaystageVolumeRepresentation::SetGlobalIlluminationReach(float reach)
{
  this->Superclass::SetGlobalIlluminationReach(reach);
  this->GlobalIlluminationReach = reach;
}

void vtkRaystageVolumeRepresentation::SetVolumetricScatteringBlending(float blending)
{
  this->Superclass::SetVolumetricScatteringBlending(blending);
  this->VolumetricScatteringBlending = blending;
}

void vtkRaystageVolumeRepresentation::SetSamplingRate(double rate)
{
  this->GetRaystageMapper()->SetSamplingRate(rate);
}

void vtkRaystageVolumeRepresentation::SetEarlyRayTermination(double threshold)
{
  this->GetRaystageMapper()->SetEarlyRayTermination(threshold);
}

void vtkRaystageVolumeRepresentation::SetWriteDepth(bool write)
{
  this->GetRaystageMapper()->SetWriteDepth(write);
}

void vtkRaystageVolumeRepresentation::SetDepthThreshold(double threshold)
{
  this->GetRaystageMapper()->SetDepthThreshold(threshold);
}

void vtkRaystageVolumeRepresentation::SetJittering(bool jitter)
{
  this->GetRaystageMapper()->SetJittering(jitter);
}

void vtkRaystageVolumeRepresentation::SetDebugOutput(int output)
{
  this->GetRaystageMapper()->SetDebugOutput(output);
}

void vtkRaystageVolumeRepresentation::SetGradientMode(int mode)
{
  this->GetRaystageMapper()->SetGradientMode(mode);
}

void vtkRaystageVolumeRepresentation::SetClassificationMode(int mode)
{
  this->GetRaystageMapper()->SetClassificationMode(mode);
}

void vtkRaystageVolumeRepresentation::SetShadingMode(int mode)
{
  this->GetRaystageMapper()->SetShadingMode(mode);
}

void vtkRaystageVolumeRepresentation::SetCompositingMode(int mode)
{
  this->GetRaystageMapper()->SetCompositingMode(mode);
}

void vtkRaystageVolumeRepresentation::SetGradientArrayName(const char* name)
{
  this->GetRaystageMapper()->SetGradientArrayName(name);
}

void vtkRaystageVolumeRepresentation::SetGradientShader(const char* text)
{
  this->GetRaystageMapper()->SetGradientShader(text);
}

void vtkRaystageVolumeRepresentation::SetClassificationShader(const char* text)
{
  this->GetRaystageMapper()->SetClassificationShader(text);
}

void vtkRaystageVolumeRepresentation::SetShadingShader(const char* text)
{
  this->GetRaystageMapper()->SetShadingShader(text);
}

void vtkRaystageVolumeRepresentation::SetCompositingShader(const char* text)
{
  this->GetRaystageMapper()->SetCompositingShader(text);
}

void vtkRaystageVolumeRepresentation::SetEmptySpaceSkipping(bool skip)
{
  this->GetRaystageMapper()->SetEmptySpaceSkipping(skip);
}

void vtkRaystageVolumeRepresentation::SetInteractiveSamplingRate(double rate)
{
  this->GetRaystageMapper()->SetInteractiveSamplingRate(rate);
}

void vtkRaystageVolumeRepresentation::SetCollectStatistics(bool collect)
{
  this->GetRaystageMapper()->SetCollectStatistics(collect);
}

const char* vtkRaystageVolumeRepresentation::GetFrameStatistics()
{
  const vtkRaystageFrameStatistics& s = this->GetRaystageMapper()->GetLastFrameStatistics();
  std::ostringstream text;
  text << "RaysCast=" << s.RaysCast << "\nSamplesTaken=" << s.SamplesTaken
       << "\nSamplesInNonEmptyBlocks=" << s.SamplesInNonEmptyBlocks
       << "\nTextureSamples=" << s.TextureSamples
       << "\nEntryExitMilliseconds=" << s.EntryExitMilliseconds
       << "\nRayTraversalMilliseconds=" << s.RayTraversalMilliseconds
       << "\nSamplingRate=" << s.SamplingRate << "\nInteractive=" << s.Interactive
       << "\nEmptySpaceSkipped=" << s.EmptySpaceSkipped
       << "\nEmptyBlockFraction=" << s.EmptyBlockFraction
       << "\nEntryExitRenders=" << s.EntryExitRenders << "\nVolumeUploads=" << s.VolumeUploads
       << "\nTransferFunctionUploads=" << s.TransferFunctionUploads
       << "\nOccupancyUpdates=" << s.OccupancyUpdates
       << "\nResidentTextureBytes=" << s.ResidentTextureBytes << "\nBricks=" << s.Bricks
       << "\nResidentBricks=" << s.ResidentBricks
       << "\nTextureBytesAllRanks=" << s.TextureBytesAllRanks
       << "\nTextureBytesLargestRank=" << s.TextureBytesLargestRank << "\n";
  this->FrameStatisticsText = text.str();
  return this->FrameStatisticsText.c_str();
}

void vtkRaystageVolumeRepresentation::TracePixel(int x, int y)
{
  if (x >= 0 && y >= 0)
  {
    this->GetRaystageMapper()->TracePixel(x, y);
  }
}

void vtkRaystageVolumeRepresentation::CaptureStages()
{
  this->GetRaystageMapper()->CaptureStages();
}

void vtkRaystageVolumeRepresentation::SetStageExportDirectory(const char* dir)
{
  const std::string folder = dir ? dir : "";
  if (folder != this->StageExportDirectory)
  {
    this->StageExportDirectory = folder;
    this->Modified();
  }
}

int vtkRaystageVolumeRepresentation::GetStageCaptureCount()
{
  return this->GetRaystageMapper()->GetStageCaptureCount();
}

bool vtkRaystageVolumeRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (renderView && !this->ObservedRenderer)
  {
    this->ObservedRenderer = renderView->GetRenderer();
    this->RendererObserver = this->ObservedRenderer->AddObserver(
      vtkCommand::EndEvent, this, &vtkRaystageVolumeRepresentation::WriteCapturedStages);
  }
  return this->Superclass::AddToView(view);
}

bool vtkRaystageVolumeRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (renderView && this->ObservedRenderer == renderView->GetRenderer())
  {
    this->ObservedRenderer->RemoveObserver(this->RendererObserver);
    this->ObservedRenderer = nullptr;
  }
  return this->Superclass::RemoveFromView(view);
}

void vtkRaystageVolumeRepresentation::WriteCapturedStages()
{
  vtkRaystageMapper* mapper = this->GetRaystageMapper();
  const int count = mapper->GetStageCaptureCount();
  if (count == this->WrittenCaptureCount || this->StageExportDirectory.empty())
  {
    this->WrittenCaptureCount = count;
    return;
  }
  this->WrittenCaptureCount = count;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  const std::string folder = this->StageExportDirectory +
    (rank > 0 ? "/rank" + std::to_string(rank) : std::string());
  std::string error;
  if (!raystage_toolkit::WriteStages(mapper, folder, error))
  {
    vtkErrorMacro(<< "Raystage: the captured stages were not written: " << error);
  }
}

const char* vtkRaystageVolumeRepresentation::GetLastRayTrace()
{
  vtkTable* trace = this->GetRaystageMapper()->GetLastRayTrace();
  std::ostringstream text;
  text.precision(9);
  for (vtkIdType c = 0; trace && c < trace->GetNumberOfColumns(); ++c)
  {
    text << (c ? "," : "") << trace->GetColumnName(c);
  }
  text << (trace ? "\n" : "");
  for (vtkIdType row = 0; trace && row < trace->GetNumberOfRows(); ++row)
  {
    for (vtkIdType c = 0; c < trace->GetNumberOfColumns(); ++c)
    {
      text << (c ? "," : "") << trace->GetValue(row, c).ToDouble();
    }
    text << "\n";
  }
  vtkFieldData* fields = trace ? trace->GetFieldData() : nullptr;
  for (int a = 0; fields && a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    text << "# " << array->GetName() << "=";
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      text << (c ? " " : "") << array->GetVariantValue(c).ToString();
    }
    text << "\n";
  }
  this->LastRayTraceText = text.str();
  return this->LastRayTraceText.c_str();
}

const char* vtkRaystageVolumeRepresentation::GetFragmentShaderSource()
{
  return this->GetRaystageMapper()->GetFragmentShaderSource().c_str();
}

void vtkRaystageVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProxyPiece points: " << this->ProxyPiece->GetNumberOfPoints() << "\n";
  os << indent << "StageExportDirectory: "
     << (this->StageExportDirectory.empty() ? "(none)" : this->StageExportDirectory) << "\n";
  os << indent << "RaystageMapper:\n";
  this->GetRaystageMapper()->PrintSelf(os, indent.GetNextIndent());
}
