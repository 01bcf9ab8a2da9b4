#include "vtkRaystageReferenceRenderer.h"

#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceUtilities.h"
#include "vtkRaystageScalars.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "ReferenceRenderer.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace
{
// texture -> data -> world, as vtkRaystageMapper composes it (no volume matrix: identity).
void ComputeTextureToWorld(vtkImageData* image, vtkMatrix4x4* volumeMatrix, vtkMatrix4x4* result)
{
  vtkNew<vtkMatrix4x4> textureToData;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToData);
  if (volumeMatrix)
  {
    vtkMatrix4x4::Multiply4x4(volumeMatrix, textureToData, result);
  }
  else
  {
    result->DeepCopy(textureToData);
  }
}

raystage::ReferenceSettings SettingsOf(vtkRaystageReferenceRenderer* renderer)
{
  raystage::ReferenceSettings settings;
  settings.SamplesPerVoxel = renderer->GetSamplesPerVoxel();
  settings.Automatic = renderer->GetAutomaticConvergence();
  settings.Tolerance = renderer->GetConvergenceTolerance();
  settings.MaximumSamplesPerVoxel = renderer->GetMaximumSamplesPerVoxel();
  settings.Threads = renderer->GetNumberOfThreads();
  return settings;
}

void WarnNotConverged(vtkRaystageReferenceRenderer* renderer, const raystage::ReferenceResult& result)
{
  vtkWarningWithObjectMacro(renderer,
    << "not converged at the cap of " << result.SamplesPerVoxel
    << " samples per voxel: halving the step still changes the image by RMSE "
    << result.ConvergenceRMSE << " (tolerance " << renderer->GetConvergenceTolerance() << ").");
}

// One value per point (a component or the magnitude) through component 0's
// functions. 64-bit integers past 2^53 are read relative to their range's
// start, subtracted exactly (as the mapper uploads them), the functions moved alike.
void RenderOneValue(vtkRaystageReferenceRenderer* self, vtkDataArray* scalars,
  const int dims[3], const raystage::ReferenceCamera& camera, std::string& error,
  raystage::ReferenceResult& result)
{
  double range[2];
  const int mode = self->GetVectorMode(), component = self->GetVectorComponent();
  vtkRaystageScalars::FindFiniteRange(scalars, mode, component, range);
  const vtkRaystageScalars::Normalisation normalisation =
    vtkRaystageScalars::FindNormalisation(scalars, mode, component, range);
  const double offset = normalisation.ExactIntegers ? range[0] : 0.0;
  vtkVolumeProperty* property = self->GetVolumeProperty();
  raystage::ReferenceTransferFunction transferFunction;
  if (vtkRaystageReferenceUtilities::MakeTransferFunction(property, 0,
        property ? property->GetScalarOpacityUnitDistance(0) : 1.0, transferFunction, error,
        offset))
  {
    const raystage::ReferenceVolume volume(glm::ivec3(dims[0], dims[1], dims[2]),
      normalisation.ExactIntegers
        ? vtkRaystageScalars::ReadRelative(scalars, mode, component, normalisation)
        : vtkRaystageScalars::Read(scalars, mode, component));
    result = raystage::RenderReference(volume, transferFunction, camera, SettingsOf(self));
  }
}

// The image of the scalars: one value per point through component 0's functions,
// or several components drawn together as vtkRaystageMapper draws them
// (vtkRaystageReferenceUtilities::DrawsAllComponents).
bool RenderScalars(vtkRaystageReferenceRenderer* self, vtkImageData* input, vtkDataArray* scalars,
  std::string& error, raystage::ReferenceResult& result)
{
  int dims[3];
  input->GetDimensions(dims);
  vtkNew<vtkMatrix4x4> textureToWorld;
  ComputeTextureToWorld(input, self->GetVolumeMatrix(), textureToWorld);
  raystage::ReferenceCamera camera = vtkRaystageReferenceUtilities::MakeCamera(
    self->GetCamera(), self->GetWidth(), self->GetHeight(), textureToWorld);
  if (self->GetProxyGeometry())
  {
    std::vector<double> positions, textureCoordinates;
    vtkRaystageProxyGeometry::GetTriangleCorners(
      self->GetProxyGeometry(), input, positions, textureCoordinates);
    camera.Proxy = std::make_shared<raystage::ProxyTriangles>(
      raystage::MakeProxyTriangles(positions, textureCoordinates));
  }
  vtkVolumeProperty* property = self->GetVolumeProperty();
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    const double distance = self->GetTransferFunction2DUnitDistance() > 0
      ? self->GetTransferFunction2DUnitDistance()
      : property->GetScalarOpacityUnitDistance(0);
    const auto classifier = vtkRaystageReferenceUtilities::MakeTransferFunction2DClassifier(input,
      vtkRaystageScalars::Read(scalars, self->GetVectorMode(), self->GetVectorComponent()),
      property, distance, error);
    if (classifier)
    {
      result = raystage::RenderReference(*classifier, camera, SettingsOf(self));
    }
  }
  else if (vtkRaystageReferenceUtilities::DrawsAllComponents(
             scalars, self->GetVolumeProperty(), self->GetVectorMode()))
  {
    const auto classifier = vtkRaystageReferenceUtilities::MakeComponentClassifier(
      scalars, dims, self->GetVolumeProperty(), error);
    if (classifier)
    {
      result = raystage::RenderReference(*classifier, camera, SettingsOf(self));
    }
  }
  else
  {
    RenderOneValue(self, scalars, dims, camera, error, result);
  }
  error = error.empty() ? result.Error : error;
  return error.empty() && result.Image.Width > 0;
}

} // namespace

vtkStandardNewMacro(vtkRaystageReferenceRenderer);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, VolumeMatrix, vtkMatrix4x4);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, ProxyGeometry, vtkPolyData);

vtkRaystageReferenceRenderer::vtkRaystageReferenceRenderer()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // The point scalars unless SetInputArrayToProcess chooses another array.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkRaystageReferenceRenderer::~vtkRaystageReferenceRenderer()
{
  this->SetVolumeProperty(nullptr);
  this->SetCamera(nullptr);
  this->SetVolumeMatrix(nullptr);
  this->SetProxyGeometry(nullptr);
}

void vtkRaystageReferenceRenderer::SetVolume(vtkVolume* volume)
{
  if (!volume)
  {
    return;
  }
  this->SetVolumeProperty(volume->GetProperty());
  vtkNew<vtkMatrix4x4> matrix;
  matrix->DeepCopy(volume->GetMatrix());
  this->SetVolumeMatrix(matrix);
}

void vtkRaystageReferenceRenderer::SetFromRenderer(vtkRenderer* renderer)
{
  if (!renderer)
  {
    return;
  }
  this->SetCamera(renderer->GetActiveCamera());
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  this->SetWidth(size[0]);
  this->SetHeight(size[1]);
}

vtkMTimeType vtkRaystageReferenceRenderer::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->VolumeProperty)
  {
    time = std::max(time, this->VolumeProperty->GetMTime());
    if (this->VolumeProperty->GetScalarOpacity(0))
    {
      time = std::max(time, this->VolumeProperty->GetScalarOpacity(0)->GetMTime());
    }
    vtkObject* color = this->VolumeProperty->GetColorChannels(0) == 3
      ? static_cast<vtkObject*>(this->VolumeProperty->GetRGBTransferFunction(0))
      : static_cast<vtkObject*>(this->VolumeProperty->GetGrayTransferFunction(0));
    time = color ? std::max(time, color->GetMTime()) : time;
  }
  time = this->Camera ? std::max(time, this->Camera->GetMTime()) : time;
  time = this->VolumeMatrix ? std::max(time, this->VolumeMatrix->GetMTime()) : time;
  time = this->ProxyGeometry ? std::max(time, this->ProxyGeometry->GetMTime()) : time;
  return time;
}

int vtkRaystageReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRaystageReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

int vtkRaystageReferenceRenderer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The output is an image of the view, not a piece of the input: ask for all of it.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

vtkDataArray* vtkRaystageReferenceRenderer::SelectScalars(
  vtkImageData* image, vtkInformationVector** inputVector)
{
  // The checks of vtkRaystageMapper (vtkRaystageScalars) on the input array to process.
  std::string error = vtkRaystageScalars::CheckImage(image);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars =
    error.empty() ? this->GetInputArrayToProcess(0, inputVector, association) : nullptr;
  if (error.empty())
  {
    // Components drawn together are read whatever the vector mode says.
    const bool all = vtkRaystageReferenceUtilities::DrawsAllComponents(
      scalars, this->VolumeProperty, this->VectorMode);
    error = vtkRaystageScalars::CheckArray(image, scalars,
      association != vtkDataObject::FIELD_ASSOCIATION_POINTS,
      all ? vtkRaystageScalars::COMPONENT : this->VectorMode, all ? 0 : this->VectorComponent);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return nullptr;
  }
  return scalars;
}

int vtkRaystageReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->LastConvergenceRMSE = 0.0;
  this->LastSamplesPerVoxel = 0.0;
  this->LastConverged = false;
  if (!input || !output)
  {
    vtkErrorMacro(<< "needs a vtkImageData input.");
    return 0;
  }
  if (!this->Camera || !this->VolumeProperty)
  {
    vtkErrorMacro(<< "needs a camera and a volume property.");
    return 0;
  }
  vtkDataArray* scalars = this->SelectScalars(input, inputVector);
  if (!scalars)
  {
    return 0;
  }
  std::string error;
  raystage::ReferenceResult result;
  if (!RenderScalars(this, input, scalars, error, result))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (this->AutomaticConvergence && !result.Converged)
  {
    WarnNotConverged(this, result);
  }
  this->LastConvergenceRMSE = result.ConvergenceRMSE;
  this->LastSamplesPerVoxel = result.SamplesPerVoxel;
  this->LastConverged = result.Converged;
  this->LastRenderSeconds = result.Seconds;
  output->ShallowCopy(vtkRaystageReferenceUtilities::ToImageData(result.Image));
  return 1;
}

void vtkRaystageReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "VolumeMatrix: " << this->VolumeMatrix << "\n";
  os << indent << "ProxyGeometry: " << this->ProxyGeometry << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "SamplesPerVoxel: " << this->SamplesPerVoxel << "\n";
  os << indent << "AutomaticConvergence: " << this->AutomaticConvergence << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "MaximumSamplesPerVoxel: " << this->MaximumSamplesPerVoxel << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "TransferFunction2DUnitDistance: " << this->TransferFunction2DUnitDistance
     << "\n";
  os << indent << "LastConvergenceRMSE: " << this->LastConvergenceRMSE << "\n";
  os << indent << "LastSamplesPerVoxel: " << this->LastSamplesPerVoxel << "\n";
  os << indent << "LastConverged: " << this->LastConverged << "\n";
  os << indent << "LastRenderSeconds: " << this->LastRenderSeconds << "\n";
}
