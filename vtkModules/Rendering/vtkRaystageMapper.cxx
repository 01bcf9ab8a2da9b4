#include "vtkRaystageMapper.h"

#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageShaderComposer.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkContourValues.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkShader.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "PreIntegration.h"
#include "vtkRaystageEmptySpace.h"
#include "vtkDoubleArray.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderTimer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRaystageMapper);

namespace
{
// Entries of the 1D transfer-function table.
constexpr int TableSize = 4096;
// Upper bound on samples per ray, a guard against absurd sampling rates.
constexpr int MaxStepsPerRay = 16384;
// Entries per axis of the pre-integration table.
constexpr int PreIntegrationSize = 256;
// Isosurfaces and lights the shaders take (their uniform arrays' sizes).
constexpr int MaxIsoValues = 8;
constexpr int MaxLights = 8;

// File names of each mode, in the order of the mapper's enums.
const char* const GradientFiles[] = { "none", "forward_difference", "backward_difference",
  "central_difference", "sobel", "precomputed" };
const char* const ClassificationFiles[] = { "intensity", "transfer_function_1d",
  "transfer_function_2d", "pre_integrated" };
const char* const ShadingFiles[] = { "none", "lambert", "phong", "blinn_phong" };
const char* const CompositingFiles[] = { "dvr", "mip", "minip", "average", "additive", "iso",
  "first_hit_point", "first_hit_normal", "mida" };
const char* const OutputFiles[] = { "final", "entry_points", "exit_points", "ray_length",
  "sample_count" };

bool CompositingShades(int mode)
{
  return mode == vtkRaystageMapper::DVR || mode == vtkRaystageMapper::ISO ||
    mode == vtkRaystageMapper::MIDA;
}

bool Mentions(const char* text, const char* word)
{
  return text && std::strstr(text, word) != nullptr;
}

std::string TextOrEmpty(const char* text)
{
  return text ? text : "";
}

// The 3x3 inverse transpose of a matrix's linear part, column-major for GLSL,
// scaled: what takes a gradient (a covector) from the matrix's input space to
// its output space.
void InverseTransposeLinear(vtkMatrix4x4* m, double scale, float out[9])
{
  vtkNew<vtkMatrix3x3> linear;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear->SetElement(r, c, m->GetElement(r, c));
    }
  }
  linear->Invert();
  linear->Transpose();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c * 3 + r] = static_cast<float>(scale * linear->GetElement(r, c));
    }
  }
}

void SetLinearTextureParameters(vtkTextureObject* texture, vtkOpenGLRenderWindow* window)
{
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
}

// Reads one scalar per tuple (a component or the magnitude) as double.
struct ScalarReader
{
  vtkDataArray* Array;
  int Mode;
  int Component;

  double operator()(vtkIdType tuple) const
  {
    if (this->Mode != vtkRaystageMapper::MAGNITUDE)
    {
      return this->Array->GetComponent(tuple, this->Component);
    }
    double sum = 0.0;
    for (int c = 0; c < this->Array->GetNumberOfComponents(); ++c)
    {
      const double v = this->Array->GetComponent(tuple, c);
      sum += v * v;
    }
    return std::sqrt(sum);
  }
};

// The finite range of the values; NaN and Inf are left out.
void FiniteRange(const std::vector<float>& values, double range[2])
{
  range[0] = std::numeric_limits<double>::max();
  range[1] = std::numeric_limits<double>::lowest();
  for (float v : values)
  {
    if (std::isfinite(v))
    {
      range[0] = std::min(range[0], static_cast<double>(v));
      range[1] = std::max(range[1], static_cast<double>(v));
    }
  }
  if (range[0] > range[1])
  {
    range[0] = range[1] = 0.0;
  }
}

double LinearDeterminant(vtkMatrix4x4* m)
{
  return vtkMath::Determinant3x3(m->GetElement(0, 0), m->GetElement(0, 1), m->GetElement(0, 2),
    m->GetElement(1, 0), m->GetElement(1, 1), m->GetElement(1, 2), m->GetElement(2, 0),
    m->GetElement(2, 1), m->GetElement(2, 2));
}

// Appends a polygon's texture coordinates as a triangle fan.
void AppendFan(vtkDataArray* tcoords, vtkIdType count, const vtkIdType* ids, std::vector<float>& out)
{
  for (vtkIdType i = 1; i + 1 < count; ++i)
  {
    for (vtkIdType id : { ids[0], ids[i], ids[i + 1] })
    {
      double t[3];
      tcoords->GetTuple(id, t);
      out.insert(out.end(), { static_cast<float>(t[0]), static_cast<float>(t[1]),
                              static_cast<float>(t[2]) });
    }
  }
}
} // namespace

vtkRaystageMapper::vtkRaystageMapper()
  : EmptySpace(new vtkRaystageEmptySpace)
  , EntryExitTimer(new vtkOpenGLRenderTimer)
  , RayTraversalTimer(new vtkOpenGLRenderTimer)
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

void vtkRaystageMapper::ReportConfigurationNote(const std::string& message)
{
  if (!message.empty() && message != this->LastConfigurationNote)
  {
    vtkWarningMacro(<< message);
  }
  this->LastConfigurationNote = message;
}

void vtkRaystageMapper::ReportError(const std::string& message)
{
  if (message != this->LastError)
  {
    this->LastError = message;
    vtkErrorMacro(<< message);
  }
}

vtkDataArray* vtkRaystageMapper::SelectScalars(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() == 0)
  {
    this->ReportError("Raystage: the input image is empty.");
    return nullptr;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    this->ReportError("Raystage renders 3D images; the input has dimensions " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) + ".");
    return nullptr;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(image, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    this->ReportError("Raystage: the input has no point scalars to render.");
    return nullptr;
  }
  if (cellFlag)
  {
    this->ReportError(std::string("Raystage renders point data; '") +
      (scalars->GetName() ? scalars->GetName() : "") + "' is cell data.");
    return nullptr;
  }
  if (scalars->GetDataType() == VTK_BIT)
  {
    this->ReportError("Raystage: bit arrays are not supported; convert to unsigned char.");
    return nullptr;
  }
  const int components = scalars->GetNumberOfComponents();
  if (components > 1 && this->VectorMode == NO_VECTOR_MODE)
  {
    this->ReportError("Raystage: the scalars have " + std::to_string(components) +
      " components; choose a component or the magnitude (VectorMode).");
    return nullptr;
  }
  if (this->VectorMode == COMPONENT && this->VectorComponent >= components)
  {
    this->ReportError("Raystage: component " + std::to_string(this->VectorComponent) +
      " does not exist in an array of " + std::to_string(components) + " components.");
    return nullptr;
  }
  return scalars;
}

bool vtkRaystageMapper::UploadVolume(
  vtkOpenGLRenderWindow* window, vtkImageData* image, vtkDataArray* scalars)
{
  const vtkMTimeType dataTime = std::max(image->GetMTime(), scalars->GetMTime());
  const int mode = scalars->GetNumberOfComponents() == 1 ? COMPONENT : this->VectorMode;
  const int component = scalars->GetNumberOfComponents() == 1 ? 0 : this->VectorComponent;
  if (this->VolumeTexture->GetHandle() && dataTime <= this->VolumeUploadTime &&
    scalars == this->UploadedScalars && mode == this->UploadedVectorMode &&
    component == this->UploadedVectorComponent)
  {
    return true;
  }
  image->GetDimensions(this->Dimensions);
  const vtkIdType count = scalars->GetNumberOfTuples();
  std::vector<float> values(count);
  const ScalarReader read{ scalars, mode, component };
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      values[i] = static_cast<float>(read(i));
    }
  });
  FiniteRange(values, this->DataRange);
  const double lo = this->DataRange[0];
  const double scale = this->DataRange[1] > lo ? 1.0 / (this->DataRange[1] - lo) : 0.0;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      // Non-finite voxels become the lowest value: nothing NaN reaches the GPU.
      const float v = values[i];
      values[i] = std::isfinite(v) ? static_cast<float>((v - lo) * scale) : 0.0f;
    }
  });

  SetLinearTextureParameters(this->VolumeTexture, window);
  if (!this->VolumeTexture->Create3DFromRaw(this->Dimensions[0], this->Dimensions[1],
        this->Dimensions[2], 1, VTK_FLOAT, values.data()))
  {
    this->ReportError("Raystage: could not create the 3D texture (" +
      std::to_string(this->Dimensions[0]) + " x " + std::to_string(this->Dimensions[1]) + " x " +
      std::to_string(this->Dimensions[2]) + ").");
    return false;
  }
  // The block grid for empty-space skipping, once per volume.
  this->EmptySpace->SetVolume(std::move(values), this->Dimensions);
  this->TransferFunction2DTime = 0; // its mapping depends on the data range
  ++this->Statistics.VolumeUploads;
  this->VolumeUploadTime = dataTime;
  this->UploadedScalars = scalars;
  this->UploadedVectorMode = mode;
  this->UploadedVectorComponent = component;
  return true;
}

bool vtkRaystageMapper::UploadTransferFunction(
  vtkOpenGLRenderWindow* window, vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkColorTransferFunction* color =
    property->GetColorChannels(0) == 3 ? property->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  vtkMTimeType time = std::max(property->GetMTime(), opacity->GetMTime());
  time = std::max(time, color ? color->GetMTime() : gray->GetMTime());
  if (this->TransferFunctionTexture->GetHandle() && time <= this->TransferFunctionTime)
  {
    return true;
  }
  // The table spans both functions' ranges; beyond them the end values hold.
  const double* opacityRange = opacity->GetRange();
  const double* colorRange = color ? color->GetRange() : gray->GetRange();
  this->TableRange[0] = std::min(opacityRange[0], colorRange[0]);
  this->TableRange[1] = std::max(opacityRange[1], colorRange[1]);
  if (!(this->TableRange[1] > this->TableRange[0]))
  {
    this->TableRange[1] = this->TableRange[0] + 1.0;
  }
  std::vector<float> rgb(3 * TableSize), alpha(TableSize), gray1(TableSize);
  if (color)
  {
    color->GetTable(this->TableRange[0], this->TableRange[1], TableSize, rgb.data());
  }
  else
  {
    gray->GetTable(this->TableRange[0], this->TableRange[1], TableSize, gray1.data());
  }
  opacity->GetTable(this->TableRange[0], this->TableRange[1], TableSize, alpha.data());
  std::vector<float> table(4 * TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      table[4 * i + c] = color ? rgb[3 * i + c] : gray1[i];
    }
    table[4 * i + 3] = std::isfinite(alpha[i]) ? std::min(std::max(alpha[i], 0.f), 1.f) : 0.f;
  }
  SetLinearTextureParameters(this->TransferFunctionTexture, window);
  this->TransferFunctionTexture->Create2DFromRaw(TableSize, 1, 4, VTK_FLOAT, table.data());
  this->TransferFunctionTime = time;
  this->TransferFunctionTable = std::move(table);
  ++this->Statistics.TransferFunctionUploads;
  return true;
}

bool vtkRaystageMapper::UploadTransferFunction2D(
  vtkOpenGLRenderWindow* window, vtkVolumeProperty* property, vtkImageData* image)
{
  vtkImageData* function = property->GetTransferFunction2D();
  vtkDataArray* rgba = function ? function->GetPointData()->GetScalars() : nullptr;
  if (!rgba || rgba->GetNumberOfComponents() != 4)
  {
    return false;
  }
  const vtkMTimeType time = std::max(function->GetMTime(), rgba->GetMTime());
  if (this->TransferFunction2DTexture->GetHandle() && time <= this->TransferFunction2DTime)
  {
    return true;
  }
  int dims[3];
  double origin[3], spacing[3];
  function->GetDimensions(dims);
  function->GetOrigin(origin);
  function->GetSpacing(spacing);
  std::vector<float> texels(4 * static_cast<size_t>(dims[0]) * dims[1]);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(texels.size() / 4); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double v = rgba->GetComponent(i, c);
      texels[4 * i + c] = std::isfinite(v) ? static_cast<float>(std::min(std::max(v, 0.0), 1.0)) : 0.f;
    }
  }
  SetLinearTextureParameters(this->TransferFunction2DTexture, window);
  this->TransferFunction2DTexture->Create2DFromRaw(dims[0], dims[1], 4, VTK_FLOAT, texels.data());
  std::vector<float> opacity(texels.size() / 4);
  for (size_t i = 0; i < opacity.size(); ++i)
  {
    opacity[i] = texels[4 * i + 3];
  }
  // The second axis is VTK's (and ParaView's) normalised gradient magnitude:
  // |grad f| in data units per mean voxel size, over a quarter of the data
  // range (what vtkOpenGLGPUVolumeRayCastMapper and ParaView's 2D transfer
  // function editor use, with ParaView's default axis range [0, 1]).
  const double range = this->DataRange[1] - this->DataRange[0];
  const double* voxel = image->GetSpacing();
  const double meanVoxel = (std::abs(voxel[0]) + std::abs(voxel[1]) + std::abs(voxel[2])) / 3.0;
  const double gradientToAxis = range > 0 ? meanVoxel / (0.25 * range) : 1.0;
  if (spacing[0] == 1.0 && spacing[1] == 1.0 && origin[0] == 0.0 && origin[1] == 0.0)
  {
    // An image without geometry (VTK's convention): the value over the data
    // range and the normalised gradient magnitude span the texture.
    this->ValueTo2D[0] = 1.0;
    this->ValueTo2D[1] = 0.0;
    this->GradientTo2D[0] = gradientToAxis;
    this->GradientTo2D[1] = 0.0;
  }
  else
  {
    // ParaView's vtkPVTransferFunction2D: pixel i covers [o + i s, o + (i + 1) s]
    // of the axes (data value, normalised gradient magnitude).
    const double width = dims[0] * spacing[0], height = dims[1] * spacing[1];
    this->ValueTo2D[0] = range / width;
    this->ValueTo2D[1] = (this->DataRange[0] - origin[0]) / width;
    this->GradientTo2D[0] = gradientToAxis / height;
    this->GradientTo2D[1] = -origin[1] / height;
  }
  this->EmptySpace->SetTransferFunction2D(
    std::move(opacity), dims[0], dims[1], this->ValueTo2D, this->GradientTo2D, time);
  this->TransferFunction2DTime = time;
  return true;
}

bool vtkRaystageMapper::UploadPreIntegration(
  vtkOpenGLRenderWindow* window, double stepLength, double unitDistance)
{
  if (this->PreIntegrationTexture->GetHandle() &&
    this->PreIntegrationTime >= this->TransferFunctionTime &&
    this->PreIntegrationStep == stepLength && this->PreIntegrationUnitDistance == unitDistance)
  {
    return true;
  }
  raystage::TransferFunctionTable tf;
  tf.Entries.resize(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    tf.Entries[i] = glm::vec4(this->TransferFunctionTable[4 * i], this->TransferFunctionTable[4 * i + 1],
      this->TransferFunctionTable[4 * i + 2], this->TransferFunctionTable[4 * i + 3]);
  }
  const std::vector<glm::vec4> table =
    raystage::ComputePreIntegrationTable(tf, PreIntegrationSize, stepLength, unitDistance);
  SetLinearTextureParameters(this->PreIntegrationTexture, window);
  this->PreIntegrationTexture->Create2DFromRaw(
    PreIntegrationSize, PreIntegrationSize, 4, VTK_FLOAT, const_cast<glm::vec4*>(table.data()));
  this->PreIntegrationTime = this->TransferFunctionTime;
  this->PreIntegrationStep = stepLength;
  this->PreIntegrationUnitDistance = unitDistance;
  return true;
}

bool vtkRaystageMapper::UploadGradientVolume(vtkOpenGLRenderWindow* window, vtkImageData* image)
{
  vtkDataArray* gradients = this->GradientArrayName
    ? image->GetPointData()->GetArray(this->GradientArrayName)
    : nullptr;
  if (!gradients || gradients->GetNumberOfComponents() != 3 ||
    gradients->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return false;
  }
  if (this->GradientTexture->GetHandle() && gradients == this->UploadedGradients &&
    gradients->GetMTime() <= this->GradientUploadTime)
  {
    return true;
  }
  const vtkIdType count = gradients->GetNumberOfTuples();
  std::vector<float> values(3 * count);
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double v = gradients->GetComponent(i, c);
        values[3 * i + c] = std::isfinite(v) ? static_cast<float>(v) : 0.f;
      }
    }
  });
  SetLinearTextureParameters(this->GradientTexture, window);
  if (!this->GradientTexture->Create3DFromRaw(this->Dimensions[0], this->Dimensions[1],
        this->Dimensions[2], 3, VTK_FLOAT, values.data()))
  {
    return false;
  }
  this->UploadedGradients = gradients;
  this->GradientUploadTime = gradients->GetMTime();
  return true;
}

bool vtkRaystageMapper::UploadModuleTextures(vtkOpenGLRenderWindow* window, vtkImageData* image,
  vtkVolume* vol, vtkMatrix4x4* textureToWorld, const vtkRaystageShaderConfiguration& config)
{
  if (config.Classification == "transfer_function_2d" &&
    !this->UploadTransferFunction2D(window, vol->GetProperty(), image))
  {
    return false;
  }
  if (config.Gradient == "precomputed" && !this->UploadGradientVolume(window, image))
  {
    return false;
  }
  if (config.Classification == "pre_integrated")
  {
    // The table is made for the nominal step: the world size of a voxel (the
    // geometric mean over the axes) over the sampling rate.
    double voxelVolume = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double length = std::sqrt(std::pow(textureToWorld->GetElement(0, axis), 2) +
        std::pow(textureToWorld->GetElement(1, axis), 2) +
        std::pow(textureToWorld->GetElement(2, axis), 2));
      voxelVolume *= length / std::max(this->Dimensions[axis] - 1, 1);
    }
    const double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
    this->UploadPreIntegration(window, std::cbrt(voxelVolume) / this->SamplingRateInUse,
      unitDistance > 0 ? unitDistance : 1.0);
  }
  return true;
}

void vtkRaystageMapper::UpdateDefaultProxyPlanes(bool tight)
{
  if (!tight)
  {
    if (this->DefaultProxy->GetTexturePlanes())
    {
      this->DefaultProxy->SetTexturePlanes(nullptr);
    }
    this->TightPlanesClassification = -1;
    return;
  }
  // The planes change only with a classification; an equal hull leaves the
  // proxy (and so the entry/exit textures) untouched.
  const int classification = this->EmptySpace->GetNumberOfClassifications();
  if (classification == this->TightPlanesClassification)
  {
    return;
  }
  vtkNew<vtkDoubleArray> planes;
  planes->SetNumberOfComponents(4);
  const std::vector<double>& tightPlanes = this->EmptySpace->GetTightPlanes();
  for (size_t i = 0; i + 3 < tightPlanes.size(); i += 4)
  {
    planes->InsertNextTuple(&tightPlanes[i]);
  }
  if (!this->DefaultProxy->HasTexturePlanes(planes))
  {
    this->DefaultProxy->SetTexturePlanes(planes);
  }
  this->TightPlanesClassification = classification;
}

bool vtkRaystageMapper::UpdateProxyTriangles(vtkImageData* image, bool tight)
{
  vtkPolyData* proxy = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  vtkDataArray* tcoords = proxy
    ? proxy->GetPointData()->GetArray(vtkRaystageProxyGeometry::TextureCoordinatesName())
    : nullptr;
  if (proxy && !tcoords && proxy->GetNumberOfPoints() > 0)
  {
    this->ReportError("Raystage: the proxy geometry has no 3-component 'TextureCoordinates' "
                      "point array; using the box of the volume.");
  }
  if (!tcoords || tcoords->GetNumberOfComponents() != 3)
  {
    // No proxy connected (or an unusable one): the box of the volume, or with
    // empty-space skipping the hull of the blocks that can be visible.
    this->DefaultProxy->SetInputData(image);
    this->UpdateDefaultProxyPlanes(tight);
    this->DefaultProxy->Update();
    proxy = this->DefaultProxy->GetOutput();
    tcoords = proxy->GetPointData()->GetArray(vtkRaystageProxyGeometry::TextureCoordinatesName());
  }
  const vtkMTimeType time = std::max(proxy->GetMTime(), image->GetMTime());
  if (time > this->ProxyTime || proxy != this->UploadedProxy)
  {
    std::vector<float> triangles;
    vtkCellArray* polys = proxy->GetPolys();
    vtkIdType count;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    {
      AppendFan(tcoords, count, ids, triangles);
    }
    this->EntryExitPoints->SetProxyTriangles(triangles);
    this->ProxyTime = time;
    this->UploadedProxy = proxy;
  }
  return true;
}

bool vtkRaystageMapper::CanSkipEmptySpace(const vtkRaystageShaderConfiguration& config) const
{
  // Only where invisible samples add nothing: not MIP, MinIP, Average (they
  // read every value), ISO (a crossing may lie between invisible samples),
  // MIDA (its maximum counts invisible values); not with user modules, which
  // may read anything.
  const bool compositingAllows = config.Compositing == "dvr" || config.Compositing == "additive" ||
    config.Compositing == "first_hit_point" || config.Compositing == "first_hit_normal";
  // 2D: the block ranges of the gradient magnitude hold for central differences.
  const bool classificationAllows = config.Classification == "transfer_function_1d" ||
    config.Classification == "pre_integrated" || config.Classification == "intensity" ||
    (config.Classification == "transfer_function_2d" && config.Gradient == "central_difference");
  const auto classificationOverride = static_cast<int>(vtkRaystageSlot::Classification);
  const auto compositingOverride = static_cast<int>(vtkRaystageSlot::Compositing);
  return this->EmptySpaceSkipping && compositingAllows && classificationAllows &&
    config.Overrides[classificationOverride].empty() && config.Overrides[compositingOverride].empty();
}

void vtkRaystageMapper::ValueToTable(double valueToTable[2]) const
{
  // normalised value n -> table coordinate u = (lo + n (hi - lo) - tableLo) / tableRange
  const double tableWidth = this->TableRange[1] - this->TableRange[0];
  valueToTable[0] = (this->DataRange[1] - this->DataRange[0]) / tableWidth;
  valueToTable[1] = (this->DataRange[0] - this->TableRange[0]) / tableWidth;
}

vtkRaystageShaderConfiguration vtkRaystageMapper::GetShaderConfiguration(
  vtkImageData* image, vtkVolume* vol)
{
  vtkRaystageShaderConfiguration config;
  std::string note;
  config.RayStart = this->Jittering ? "jittered" : "midpoint";
  config.Output = OutputFiles[this->DebugOutput];
  config.Compositing = CompositingFiles[this->CompositingMode];
  config.Classification = ClassificationFiles[this->ClassificationMode];
  if (this->ClassificationMode == TRANSFER_FUNCTION_2D)
  {
    vtkImageData* function = vol->GetProperty()->GetTransferFunction2D();
    vtkDataArray* rgba = function ? function->GetPointData()->GetScalars() : nullptr;
    if (!rgba || rgba->GetNumberOfComponents() != 4)
    {
      note += "Raystage: TransferFunction2D classification needs an RGBA 2D transfer function "
              "(vtkVolumeProperty::SetTransferFunction2D); using the 1D transfer function. ";
      config.Classification = "transfer_function_1d";
    }
  }
  const bool shades = CompositingShades(this->CompositingMode);
  config.Shading = shades ? ShadingFiles[this->ShadingMode] : "none";

  config.Overrides[static_cast<int>(vtkRaystageSlot::Gradient)] = TextOrEmpty(this->GradientShader);
  config.Overrides[static_cast<int>(vtkRaystageSlot::Classification)] =
    TextOrEmpty(this->ClassificationShader);
  config.Overrides[static_cast<int>(vtkRaystageSlot::Shading)] =
    shades ? TextOrEmpty(this->ShadingShader) : "";
  config.Overrides[static_cast<int>(vtkRaystageSlot::Compositing)] =
    TextOrEmpty(this->CompositingShader);

  // A gradient is compiled in only when a module reads one.
  const bool needsGradient = config.Shading != "none" ||
    config.Classification == "transfer_function_2d" || this->CompositingMode == FIRST_HIT_NORMAL ||
    Mentions(this->ClassificationShader, "rs_gradient") ||
    Mentions(this->CompositingShader, "rs_gradient") ||
    (shades && Mentions(this->ShadingShader, "rs_gradient"));
  config.Gradient = "none";
  if (needsGradient)
  {
    int mode = this->GradientMode;
    if (mode == GRADIENT_NONE)
    {
      note += "Raystage: GradientMode None, but the shading, classification or compositing needs "
              "a gradient; using central differences. ";
      mode = CENTRAL_DIFFERENCE;
    }
    vtkDataArray* gradients = this->GradientArrayName
      ? image->GetPointData()->GetArray(this->GradientArrayName)
      : nullptr;
    if (mode == PRECOMPUTED && (!gradients || gradients->GetNumberOfComponents() != 3))
    {
      note += std::string("Raystage: GradientMode Precomputed needs a 3-component point array '") +
        (this->GradientArrayName ? this->GradientArrayName : "") +
        "' (apply RaystageGradient); using central differences. ";
      mode = CENTRAL_DIFFERENCE;
    }
    config.Gradient = GradientFiles[mode];
  }
  config.Skipping = this->CanSkipEmptySpace(config) ? "empty_blocks" : "none";
  this->ReportConfigurationNote(note);
  return config;
}

const std::string& vtkRaystageMapper::GetFragmentShaderSource() const
{
  static const std::string none;
  return this->LastGoodProgram ? this->LastGoodProgram->first : none;
}

vtkOpenGLQuadHelper* vtkRaystageMapper::ReadyRayTraversalProgram(vtkOpenGLRenderWindow* window,
  vtkVolume* vol, const vtkRaystageShaderConfiguration& config)
{
  const ProgramEntry* entry = this->FindOrBuildProgram(window, vol, config);
  if (entry && entry->second && entry->second->Program)
  {
    this->LastGoodProgram = entry;
  }
  // A program that failed was reported when it was built; the last good one stays.
  return this->LastGoodProgram ? this->LastGoodProgram->second.get() : nullptr;
}

const vtkRaystageMapper::ProgramEntry* vtkRaystageMapper::FindOrBuildProgram(
  vtkOpenGLRenderWindow* window, vtkVolume* vol, const vtkRaystageShaderConfiguration& config)
{
  // Compose only for a configuration (or user replacement) not seen before.
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  const std::string key = config.Key() + "#" +
    std::to_string(reinterpret_cast<uintptr_t>(shaderProperty)) + "#" +
    std::to_string(shaderProperty ? shaderProperty->GetMTime() : 0);
  auto known = this->ProgramsByKey.find(key);
  if (known != this->ProgramsByKey.end())
  {
    return known->second;
  }
  vtkRaystageComposedShader composed = vtkRaystageShaderComposer::ComposeRayTraversal(config);
  if (!composed.Error.empty())
  {
    this->ReportError("Raystage: " + composed.Error);
    this->ProgramsByKey[key] = nullptr;
    return nullptr;
  }
  vtkRaystageShaderComposer::ApplyUserReplacements(composed.Source, shaderProperty);
  auto found = this->Programs.find(composed.Source);
  if (found == this->Programs.end())
  {
    found = this->Programs.emplace(composed.Source, this->BuildProgram(window, composed)).first;
  }
  this->ProgramsByKey[key] = &*found;
  return &*found;
}

std::unique_ptr<vtkOpenGLQuadHelper> vtkRaystageMapper::BuildProgram(
  vtkOpenGLRenderWindow* window, const vtkRaystageComposedShader& composed)
{
  ++this->NumberOfProgramBuilds;
  // Compile the fragment shader alone first: its log, read against the
  // modules' #line numbering, says which slot and line are wrong (VTK's shader
  // cache would only dump the whole text).
  vtkNew<vtkShader> probe;
  probe->SetType(vtkShader::Fragment);
  probe->SetSource(composed.Source);
  const bool compiled = probe->Compile();
  const std::string log = probe->GetError();
  probe->Cleanup();
  if (!compiled)
  {
    this->ReportError("Raystage: the ray-traversal program does not compile; keeping the last "
                      "program that did.\n" +
      vtkRaystageShaderComposer::DescribeCompileLog(log, composed.SourceNames));
    return nullptr;
  }
  auto helper = std::unique_ptr<vtkOpenGLQuadHelper>(
    new vtkOpenGLQuadHelper(window, nullptr, composed.Source.c_str(), ""));
  if (!helper->Program)
  {
    this->ReportError("Raystage: the ray-traversal program does not link; keeping the last "
                      "program that did.");
  }
  return helper;
}

void vtkRaystageMapper::SetRayTraversalUniforms(vtkShaderProgram* program, const int size[2],
  vtkVolume* vol, vtkMatrix4x4* textureToWorld, vtkMatrix4x4* clipToTexture)
{
  const float viewportSize[2] = { static_cast<float>(size[0]), static_cast<float>(size[1]) };
  program->SetUniform2f("in_viewportSize", viewportSize);
  float toTexture[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(clipToTexture, toTexture);
  program->SetUniformMatrix4x4("in_clipToTexture", toTexture);
  float linear[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear[c * 3 + r] = static_cast<float>(textureToWorld->GetElement(r, c));
    }
  }
  program->SetUniformMatrix3x3("in_textureToWorldLinear", linear);
  const float dims[3] = { static_cast<float>(this->Dimensions[0]),
    static_cast<float>(this->Dimensions[1]), static_cast<float>(this->Dimensions[2]) };
  program->SetUniform3f("in_volumeDimensions", dims);
  program->SetUniformf("in_samplingRate", static_cast<float>(this->SamplingRateInUse));
  const int largest = std::max(this->Dimensions[0], std::max(this->Dimensions[1], this->Dimensions[2]));
  program->SetUniformf("in_sampleCountScale",
    static_cast<float>(std::sqrt(3.0) * largest * this->SamplingRateInUse));
  this->EmptySpace->SetUniforms(program);
  program->SetUniformi("in_maxSteps", MaxStepsPerRay);
  program->SetUniformf("in_earlyRayTermination", static_cast<float>(this->EarlyRayTermination));
  const double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  program->SetUniformf("in_unitDistance", static_cast<float>(unitDistance > 0 ? unitDistance : 1));
  double toTable[2];
  this->ValueToTable(toTable);
  const float valueToTable[2] = { static_cast<float>(toTable[0]), static_cast<float>(toTable[1]) };
  program->SetUniform2f("in_valueToTable", valueToTable);
  program->SetUniformf("in_tableSize", static_cast<float>(TableSize));
  program->SetUniformi("in_entryPoints", this->EntryExitPoints->GetEntryTexture()->GetTextureUnit());
  program->SetUniformi("in_exitPoints", this->EntryExitPoints->GetExitTexture()->GetTextureUnit());
  program->SetUniformi("in_volume", this->VolumeTexture->GetTextureUnit());
  program->SetUniformi("in_transferFunction1D", this->TransferFunctionTexture->GetTextureUnit());
  const float dataRange[2] = { static_cast<float>(this->DataRange[0]),
    static_cast<float>(this->DataRange[1]) };
  program->SetUniform2f("in_dataRange", dataRange);
  // Texture-space derivatives of the normalised value -> world gradient of the scalar.
  float gradientToWorld[9];
  InverseTransposeLinear(textureToWorld, this->DataRange[1] - this->DataRange[0], gradientToWorld);
  program->SetUniformMatrix3x3("in_gradientToWorld", gradientToWorld);
}

void vtkRaystageMapper::SetModuleUniforms(
  vtkShaderProgram* program, vtkRenderer* ren, vtkVolume* vol)
{
  vtkVolumeProperty* property = vol->GetProperty();
  if (this->TransferFunction2DTexture->GetHandle())
  {
    program->SetUniformi(
      "in_transferFunction2D", this->TransferFunction2DTexture->GetTextureUnit());
    const float valueTo2D[2] = { static_cast<float>(this->ValueTo2D[0]),
      static_cast<float>(this->ValueTo2D[1]) };
    const float gradientTo2D[2] = { static_cast<float>(this->GradientTo2D[0]),
      static_cast<float>(this->GradientTo2D[1]) };
    program->SetUniform2f("in_valueTo2D", valueTo2D);
    program->SetUniform2f("in_gradientTo2D", gradientTo2D);
  }
  if (this->PreIntegrationTexture->GetHandle())
  {
    program->SetUniformi("in_preIntegration", this->PreIntegrationTexture->GetTextureUnit());
    program->SetUniformf("in_preIntegrationSize", static_cast<float>(PreIntegrationSize));
    program->SetUniformf("in_preIntegrationStep", static_cast<float>(this->PreIntegrationStep));
  }
  if (this->GradientTexture->GetHandle())
  {
    program->SetUniformi("in_gradientVolume", this->GradientTexture->GetTextureUnit());
    float precomputedToWorld[9];
    InverseTransposeLinear(vol->GetMatrix(), 1.0, precomputedToWorld);
    program->SetUniformMatrix3x3("in_precomputedToWorld", precomputedToWorld);
  }

  // Isosurfaces, normalised like the volume.
  float isoValues[MaxIsoValues] = { 0 };
  vtkContourValues* contours = property->GetIsoSurfaceValues();
  const int isoCount = std::min(contours->GetNumberOfContours(), MaxIsoValues);
  const double range = this->DataRange[1] - this->DataRange[0];
  for (int i = 0; i < isoCount; ++i)
  {
    isoValues[i] = static_cast<float>(
      range > 0 ? (contours->GetValue(i) - this->DataRange[0]) / range : 0.0);
  }
  program->SetUniform1fv("in_isoValues", MaxIsoValues, isoValues);
  program->SetUniformi("in_numIsoValues", isoCount);

  program->SetUniformf("in_ambient", static_cast<float>(property->GetAmbient()));
  program->SetUniformf("in_diffuse", static_cast<float>(property->GetDiffuse()));
  program->SetUniformf("in_specular", static_cast<float>(property->GetSpecular()));
  program->SetUniformf("in_specularPower", static_cast<float>(property->GetSpecularPower()));
  this->SetLightUniforms(program, ren);
}

void vtkRaystageMapper::SetLightUniforms(vtkShaderProgram* program, vtkRenderer* ren)
{
  float directions[MaxLights][3] = { { 0 } };
  float colors[MaxLights][3] = { { 0 } };
  int count = 0;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || count == MaxLights)
    {
      continue;
    }
    // Every light acts as a directional light along position -> focal point.
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    double towards[3] = { position[0] - focal[0], position[1] - focal[1], position[2] - focal[2] };
    if (vtkMath::Normalize(towards) == 0.0)
    {
      continue;
    }
    const double* color = light->GetDiffuseColor();
    for (int c = 0; c < 3; ++c)
    {
      directions[count][c] = static_cast<float>(towards[c]);
      colors[count][c] = static_cast<float>(color[c] * light->GetIntensity());
    }
    ++count;
  }
  program->SetUniform3fv("in_lightDirection", MaxLights, directions);
  program->SetUniform3fv("in_lightColor", MaxLights, colors);
  program->SetUniformi("in_numLights", count);
}

std::vector<vtkTextureObject*> vtkRaystageMapper::ModuleTextures(
  const vtkRaystageShaderConfiguration& config)
{
  std::vector<vtkTextureObject*> textures;
  if (config.Classification == "transfer_function_2d")
  {
    textures.push_back(this->TransferFunction2DTexture);
  }
  if (config.Classification == "pre_integrated")
  {
    textures.push_back(this->PreIntegrationTexture);
  }
  if (config.Gradient == "precomputed")
  {
    textures.push_back(this->GradientTexture);
  }
  return textures;
}

void vtkRaystageMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window || !vol || !vol->GetProperty())
  {
    return;
  }
  for (int port = 0; port < 2; ++port)
  {
    if (this->GetNumberOfInputConnections(port) > 0 && this->GetInputAlgorithm(port, 0))
    {
      this->GetInputAlgorithm(port, 0)->Update();
    }
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!image)
  {
    this->ReportError("Raystage renders vtkImageData; the input is " +
      std::string(this->GetInputDataObject(0, 0)
          ? this->GetInputDataObject(0, 0)->GetClassName()
          : "missing") +
      ".");
    return;
  }
  vtkDataArray* scalars = this->SelectScalars(image);
  if (!scalars || !this->UploadVolume(window, image, scalars) ||
    !this->UploadTransferFunction(window, vol->GetProperty()))
  {
    return;
  }
  this->LastError.clear();
  this->ReadTimers();

  // Coarser sampling while the view is interacted with.
  this->Statistics.Interactive = window->GetDesiredUpdateRate() >= this->InteractiveUpdateRate;
  this->SamplingRateInUse =
    this->Statistics.Interactive ? this->InteractiveSamplingRate : this->SamplingRate;
  this->Statistics.SamplingRate = this->SamplingRateInUse;

  vtkRaystageShaderConfiguration config = this->GetShaderConfiguration(image, vol);

  // texture -> data -> world -> clip, composed in double so huge or tiny
  // coordinates cancel before anything reaches the GPU in float.
  vtkNew<vtkMatrix4x4> textureToData, textureToWorld, textureToClip, clipToTexture, textureToView;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToData);
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), textureToData, textureToWorld);
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  vtkMatrix4x4::Multiply4x4(worldToClip, textureToWorld, textureToClip);
  vtkMatrix4x4::Invert(textureToClip, clipToTexture);
  vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), textureToWorld, textureToView);
  const bool mirrored = LinearDeterminant(textureToView) < 0.0;

  if (!this->UploadModuleTextures(window, image, vol, textureToWorld, config))
  {
    this->ReportError("Raystage: could not upload the textures of the " + config.Classification +
      " classification / " + config.Gradient + " gradient.");
    return;
  }
  this->ClassifyBlocks(window, config, textureToWorld);
  if (this->Statistics.EmptyBlockFraction == 0.0)
  {
    config.Skipping = "none"; // nothing to skip: do not pay for looking
  }
  const bool skipping = config.Skipping == "empty_blocks";
  this->Statistics.EmptySpaceSkipped = skipping;
  this->UpdateProxyTriangles(image, skipping && !this->EmptySpace->GetTightPlanes().empty());

  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  // Lazy entry/exit: redrawn only when what they depend on changed.
  std::vector<double> entryExitKey = this->MakeEntryExitKey(ren, vol, textureToClip, size, origin);
  this->Statistics.EntryExitRedrawn = entryExitKey != this->EntryExitKey;
  if (this->Statistics.EntryExitRedrawn)
  {
    this->EntryExitTimer->ReusableStart();
    const bool drawn = this->EntryExitPoints->Render(ren, textureToClip, mirrored);
    this->EntryExitTimer->ReusableStop();
    if (!drawn)
    {
      this->EntryExitKey.clear();
      return;
    }
    this->EntryExitKey = std::move(entryExitKey);
    ++this->Statistics.EntryExitRenders;
  }
  vtkOpenGLQuadHelper* quad = this->ReadyRayTraversalProgram(window, vol, config);
  if (!quad)
  {
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  state->vtkglViewport(origin[0], origin[1], size[0], size[1]);
  state->vtkglEnable(GL_BLEND);
  // The program writes premultiplied colour: composite it over the scene.
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->RayTraversalTimer->ReusableStart();
  this->DrawRayTraversal(window, ren, vol, quad, config, size, textureToWorld, clipToTexture);
  this->RayTraversalTimer->ReusableStop();
  if (this->CollectStatistics)
  {
    this->RunStatisticsPass(window, ren, vol, config, textureToWorld, clipToTexture, size);
  }
}

void vtkRaystageMapper::ClassifyBlocks(vtkOpenGLRenderWindow* window,
  const vtkRaystageShaderConfiguration& config, vtkMatrix4x4* textureToWorld)
{
  // What a central difference of normalised values becomes in the shader:
  // in_gradientToWorld * diag((n - 1) / 2) (see central_difference.glsl).
  float gradientToWorld[9];
  InverseTransposeLinear(textureToWorld, this->DataRange[1] - this->DataRange[0], gradientToWorld);
  double differenceToGradient[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      differenceToGradient[3 * r + c] = gradientToWorld[c * 3 + r] * 0.5 * (this->Dimensions[c] - 1);
    }
  }
  this->EmptySpace->SetDifferenceToGradient(differenceToGradient);
  double valueToTable[2];
  this->ValueToTable(valueToTable);
  this->EmptySpace->Classify(window, config.Classification, this->TransferFunctionTable,
    this->TransferFunctionTime, valueToTable, PreIntegrationSize);
  this->Statistics.EmptyBlockFraction = this->EmptySpace->GetEmptyFraction();
  this->Statistics.OccupancyUpdates = this->EmptySpace->GetNumberOfClassifications();
}

std::vector<double> vtkRaystageMapper::MakeEntryExitKey(vtkRenderer* ren, vtkVolume* vol,
  vtkMatrix4x4* textureToClip, const int size[2], const int origin[2])
{
  // Everything the entry/exit textures depend on: the camera and volume
  // (textureToClip), the viewport, the proxy, and the opaque scene whose depth
  // clips the rays (the other visible props' redraw times).
  std::vector<double> key(textureToClip->GetData(), textureToClip->GetData() + 16);
  key.insert(key.end(), { static_cast<double>(size[0]), static_cast<double>(size[1]),
                          static_cast<double>(origin[0]), static_cast<double>(origin[1]),
                          static_cast<double>(this->ProxyTime) });
  vtkMTimeType scene = 0;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop != vol && prop->GetVisibility())
    {
      scene = std::max(scene, prop->GetRedrawMTime());
    }
  }
  key.push_back(static_cast<double>(scene));
  key.push_back(static_cast<double>(props->GetNumberOfItems()));
  return key;
}

void vtkRaystageMapper::DrawRayTraversal(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, vtkOpenGLQuadHelper* quad, const vtkRaystageShaderConfiguration& config,
  const int size[2], vtkMatrix4x4* textureToWorld, vtkMatrix4x4* clipToTexture)
{
  window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);

  std::vector<vtkTextureObject*> textures = this->ModuleTextures(config);
  textures.insert(textures.end(),
    { this->EntryExitPoints->GetEntryTexture(), this->EntryExitPoints->GetExitTexture(),
      this->VolumeTexture.Get(), this->TransferFunctionTexture.Get() });
  if (this->EmptySpace->GetDistanceTexture()->GetHandle())
  {
    textures.push_back(this->EmptySpace->GetDistanceTexture());
  }
  for (vtkTextureObject* texture : textures)
  {
    texture->Activate();
  }
  this->SetRayTraversalUniforms(quad->Program, size, vol, textureToWorld, clipToTexture);
  this->SetModuleUniforms(quad->Program, ren, vol);
  quad->Render();
  for (vtkTextureObject* texture : textures)
  {
    texture->Deactivate();
  }
}

void vtkRaystageMapper::RunStatisticsPass(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const vtkRaystageShaderConfiguration& config, vtkMatrix4x4* textureToWorld,
  vtkMatrix4x4* clipToTexture, const int size[2])
{
  vtkRaystageShaderConfiguration counting = config;
  counting.Output = "statistics";
  const ProgramEntry* entry = this->FindOrBuildProgram(window, vol, counting);
  vtkOpenGLQuadHelper* quad = entry ? entry->second.get() : nullptr;
  if (!quad || !quad->Program)
  {
    return;
  }
  int textureSize[2] = { static_cast<int>(this->StatisticsTexture->GetWidth()),
    static_cast<int>(this->StatisticsTexture->GetHeight()) };
  if (!this->StatisticsTexture->GetHandle() || textureSize[0] != size[0] ||
    textureSize[1] != size[1])
  {
    this->StatisticsTexture->ReleaseGraphicsResources(window);
    this->StatisticsTexture->SetContext(window);
    this->StatisticsTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->StatisticsTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->StatisticsTexture->Allocate2D(size[0], size[1], 4, VTK_FLOAT);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->StatisticsFramebuffer->SetContext(window);
  this->StatisticsFramebuffer->Bind();
  this->StatisticsFramebuffer->AddColorAttachment(0, this->StatisticsTexture);
  this->StatisticsFramebuffer->ActivateDrawBuffers(1);
  this->StatisticsFramebuffer->ActivateReadBuffer(0);
  {
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    vtkOpenGLState::ScopedglClearColor savedClear(state);
    state->vtkglViewport(0, 0, size[0], size[1]);
    state->vtkglDisable(GL_BLEND);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    this->DrawRayTraversal(window, ren, vol, quad, counting, size, textureToWorld, clipToTexture);
  }
  std::vector<float> counts(4 * static_cast<size_t>(size[0]) * size[1]);
  glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_FLOAT, counts.data());
  state->PopFramebufferBindings();

  vtkRaystageFrameStatistics& stats = this->Statistics;
  stats.RaysCast = stats.SamplesTaken = stats.SamplesInNonEmptyBlocks = stats.TextureSamples = 0;
  for (size_t i = 0; i < counts.size(); i += 4)
  {
    stats.SamplesTaken += static_cast<vtkIdType>(counts[i]);
    stats.SamplesInNonEmptyBlocks += static_cast<vtkIdType>(counts[i + 1]);
    stats.TextureSamples += static_cast<vtkIdType>(counts[i + 2]);
    stats.RaysCast += counts[i + 3] > 0.5f ? 1 : 0;
  }
}

void vtkRaystageMapper::ReadTimers()
{
  // Results of earlier frames, read without waiting for the GPU.
  this->Statistics.EntryExitMilliseconds = 1000.0 * this->EntryExitTimer->GetReusableElapsedSeconds();
  this->Statistics.RayTraversalMilliseconds =
    1000.0 * this->RayTraversalTimer->GetReusableElapsedSeconds();
}

void vtkRaystageMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->VolumeTexture->ReleaseGraphicsResources(window);
  this->TransferFunctionTexture->ReleaseGraphicsResources(window);
  this->TransferFunction2DTexture->ReleaseGraphicsResources(window);
  this->PreIntegrationTexture->ReleaseGraphicsResources(window);
  this->GradientTexture->ReleaseGraphicsResources(window);
  this->EntryExitPoints->ReleaseGraphicsResources(window);
  for (auto& entry : this->Programs)
  {
    if (entry.second) // nullptr: a program that did not compile
    {
      entry.second->ReleaseGraphicsResources(window);
    }
  }
  this->Programs.clear();
  this->ProgramsByKey.clear();
  this->LastGoodProgram = nullptr;
  this->EmptySpace->ReleaseGraphicsResources(window);
  this->StatisticsTexture->ReleaseGraphicsResources(window);
  this->StatisticsFramebuffer->ReleaseGraphicsResources(window);
  this->EntryExitTimer->ReleaseGraphicsResources();
  this->RayTraversalTimer->ReleaseGraphicsResources();
  this->EntryExitKey.clear();
  this->UploadedScalars = nullptr;
  this->VolumeUploadTime = 0;
  this->TransferFunctionTime = 0;
  this->TransferFunction2DTime = 0;
  this->PreIntegrationTime = 0;
  this->PreIntegrationStep = 0;
  this->UploadedGradients = nullptr;
  this->ProxyTime = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkRaystageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingRate: " << this->SamplingRate << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "Jittering: " << this->Jittering << "\n";
  os << indent << "DebugOutput: " << this->DebugOutput << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "GradientMode: " << GradientFiles[this->GradientMode] << "\n";
  os << indent << "ClassificationMode: " << ClassificationFiles[this->ClassificationMode] << "\n";
  os << indent << "ShadingMode: " << ShadingFiles[this->ShadingMode] << "\n";
  os << indent << "CompositingMode: " << CompositingFiles[this->CompositingMode] << "\n";
  os << indent << "GradientArrayName: " << (this->GradientArrayName ? this->GradientArrayName : "(none)")
     << "\n";
  for (const auto& entry : { std::make_pair("GradientShader", this->GradientShader),
         std::make_pair("ClassificationShader", this->ClassificationShader),
         std::make_pair("ShadingShader", this->ShadingShader),
         std::make_pair("CompositingShader", this->CompositingShader) })
  {
    os << indent << entry.first << ": " << (entry.second && *entry.second ? "(override)" : "(built in)")
       << "\n";
  }
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "InteractiveSamplingRate: " << this->InteractiveSamplingRate << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "CollectStatistics: " << this->CollectStatistics << "\n";
  os << indent << "Programs cached: " << this->Programs.size() << "\n";
  os << indent << "NumberOfProgramBuilds: " << this->NumberOfProgramBuilds << "\n";
}
