#include "vtkRaystageReferenceRenderer.h"

#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceUtilities.h"
#include "vtkRaystageFunctionTables.h"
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
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "ReferenceGradientOpacity.h"
#include "ReferenceMask.h"
#include "ReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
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

// The property's gradient opacity of component 0 as the mapper reads it (a 1D
// transfer function mode and a function set, not disabled): false without one.
bool MakeGradientOpacity(vtkVolumeProperty* property, vtkImageData* image, const double range[2],
  raystage::ReferenceGradientOpacity& opacity)
{
  if (!property || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    !property->HasGradientOpacity(0) || property->GetDisableGradientOpacity(0))
  {
    return false;
  }
  const double width = range[1] - range[0];
  opacity.Top = width > 0 ? 0.25 * width : 0.25;
  std::vector<double> table(4096);
  vtkRaystageFunctionTables::Sample(
    property->GetGradientOpacity(0), 0.0, opacity.Top, static_cast<int>(table.size()), table.data());
  for (double& g : table)
  {
    g = std::isfinite(g) ? std::min(1.0, std::max(0.0, g)) : 0.0;
  }
  opacity.Table = std::move(table);
  const double* s = image->GetSpacing();
  opacity.Spacing = glm::dvec3(s[0], s[1], s[2]);
  return true;
}

// The reference renderer's mask input (MaskType, blend factor, label rows over
// LabelOpacityDistance), or false with no mask; `error` when it cannot be read.
bool MakeMask(vtkRaystageReferenceRenderer* self, double offset,
  raystage::ReferenceMask& mask, std::string& error)
{
  vtkImageData* input = self->GetMaskInput();
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return false;
  }
  mask.Type = self->GetMaskType() == 0 ? raystage::ReferenceMask::Kind::Binary
                                       : raystage::ReferenceMask::Kind::LabelMap;
  int maskDims[3];
  input->GetDimensions(maskDims);
  mask.Values = raystage::ReferenceVolume(glm::ivec3(maskDims[0], maskDims[1], maskDims[2]),
    vtkRaystageScalars::Read(scalars, vtkRaystageScalars::COMPONENT, 0));
  mask.BlendFactor = self->GetMaskBlendFactor();
  mask.StepLength = self->GetLabelOpacityDistance();
  vtkVolumeProperty* property = self->GetVolumeProperty();
  const std::set<int> labels = property->GetLabelMapLabels();
  const int rows = std::min(4096, labels.empty() ? 1 : std::max(1, *labels.rbegin() + 1));
  mask.Labels.resize(rows);
  for (int row = 1; row < rows && error.empty(); ++row)
  {
    // A label without functions of its own takes component 0's.
    vtkNew<vtkVolumeProperty> label;
    vtkColorTransferFunction* color = property->GetLabelColor(row);
    vtkPiecewiseFunction* opacity = property->GetLabelScalarOpacity(row);
    label->SetColor(color ? color : property->GetRGBTransferFunction(0));
    label->SetScalarOpacity(opacity ? opacity : property->GetScalarOpacity(0));
    vtkRaystageReferenceUtilities::MakeTransferFunction(
      label, 0, mask.StepLength, mask.Labels[row], error, offset);
  }
  mask.Labels[0] = rows > 1 ? mask.Labels[1] : raystage::ReferenceTransferFunction::Constant(
    glm::dvec3(0.0), 0.0, 1.0);
  return error.empty();
}

// One value per point (a component or the magnitude) through component 0's
// functions, with the property's gradient opacity and the mask where given.
// 64-bit integers past 2^53 are read relative to their range's start,
// subtracted exactly (as the mapper uploads them), the functions moved alike.
void RenderOneValue(vtkRaystageReferenceRenderer* self, vtkImageData* image,
  vtkDataArray* scalars, const int dims[3], const raystage::ReferenceCamera& camera,
  std::string& error, raystage::ReferenceResult& result)
{
  double range[2];
  const int mode = self->GetVectorMode(), component = self->GetVectorComponent();
  vtkRaystageScalars::FindFiniteRange(scalars, mode, component, range);
  const vtkRaystageScalars::Normalisation normalisation =
    vtkRaystageScalars::FindNormalisation(scalars, mode, component, range);
  const double offset = normalisation.ExactIntegers ? range[0] : 0.0;
  vtkVolumeProperty* property = self->GetVolumeProperty();
  raystage::ReferenceTransferFunction transferFunction;
  if (!vtkRaystageReferenceUtilities::MakeTransferFunction(property, 0,
        property ? property->GetScalarOpacityUnitDistance(0) : 1.0, transferFunction, error,
        offset))
  {
    return;
  }
  std::vector<double> values = normalisation.ExactIntegers
    ? vtkRaystageScalars::ReadRelative(scalars, mode, component, normalisation)
    : vtkRaystageScalars::Read(scalars, mode, component);
  raystage::ReferenceGradientOpacity opacity; // none: an empty table
  MakeGradientOpacity(property, image, range, opacity);
  std::unique_ptr<raystage::ReferenceClassifier> classifier(
    new raystage::ReferenceGradientOpacityClassifier(
      raystage::ReferenceVolume(glm::ivec3(dims[0], dims[1], dims[2]), values),
      std::move(transferFunction), std::move(opacity)));
  raystage::ReferenceMask mask;
  if (MakeMask(self, offset, mask, error))
  {
    classifier.reset(
      new raystage::ReferenceMaskClassifier(std::move(classifier), std::move(mask), std::move(values)));
  }
  error = error.empty() ? classifier->Check() : error;
  if (error.empty())
  {
    result = raystage::RenderReference(*classifier, camera, SettingsOf(self));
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
    RenderOneValue(self, input, scalars, dims, camera, error, result);
  }
  error = error.empty() ? result.Error : error;
  return error.empty() && result.Image.Width > 0;
}

} // namespace

vtkStandardNewMacro(vtkRaystageReferenceRenderer);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, VolumeMatrix, vtkMatrix4x4);
vtkCxxSetObjectMacro(vtkRaystageReferenceRenderer, MaskInput, vtkImageData);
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
  this->SetMaskInput(nullptr);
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
    if (this->VolumeProperty->HasGradientOpacity(0))
    {
      time = std::max(time, this->VolumeProperty->GetStoredGradientOpacity(0)->GetMTime());
    }
    vtkObject* color = this->VolumeProperty->GetColorChannels(0) == 3
      ? static_cast<vtkObject*>(this->VolumeProperty->GetRGBTransferFunction(0))
      : static_cast<vtkObject*>(this->VolumeProperty->GetGrayTransferFunction(0));
    time = color ? std::max(time, color->GetMTime()) : time;
  }
  time = this->Camera ? std::max(time, this->Camera->GetMTime()) : time;
  time = this->VolumeMatrix ? std::max(time, this->VolumeMatrix->GetMTime()) : time;
  time = this->MaskInput ? std::max(time, this->MaskInput->GetMTime()) : time;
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
  os << indent << "MaskInput: " << this->MaskInput << "\n";
  os << indent << "MaskType: " << this->MaskType << "\n";
  os << indent << "MaskBlendFactor: " << this->MaskBlendFactor << "\n";
  os << indent << "LabelOpacityDistance: " << this->LabelOpacityDistance << "\n";
  os << indent << "LastConvergenceRMSE: " << this->LastConvergenceRMSE << "\n";
  os << indent << "LastSamplesPerVoxel: " << this->LastSamplesPerVoxel << "\n";
  os << indent << "LastConverged: " << this->LastConverged << "\n";
  os << indent << "LastRenderSeconds: " << this->LastRenderSeconds << "\n";
}
