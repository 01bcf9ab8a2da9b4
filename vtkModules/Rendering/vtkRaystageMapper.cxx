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
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRaystageMapper);

namespace
{
// Entries of the 1D transfer-function table.
constexpr int TableSize = 4096;
// Upper bound on samples per ray, a guard against absurd sampling rates.
constexpr int MaxStepsPerRay = 16384;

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
{
  this->SetNumberOfInputPorts(2);
}

vtkRaystageMapper::~vtkRaystageMapper() = default;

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

  this->VolumeTexture->ReleaseGraphicsResources(window);
  this->VolumeTexture->SetContext(window);
  this->VolumeTexture->SetMinificationFilter(vtkTextureObject::Linear);
  this->VolumeTexture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->VolumeTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->VolumeTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->VolumeTexture->SetWrapR(vtkTextureObject::ClampToEdge);
  if (!this->VolumeTexture->Create3DFromRaw(this->Dimensions[0], this->Dimensions[1],
        this->Dimensions[2], 1, VTK_FLOAT, values.data()))
  {
    this->ReportError("Raystage: could not create the 3D texture (" +
      std::to_string(this->Dimensions[0]) + " x " + std::to_string(this->Dimensions[1]) + " x " +
      std::to_string(this->Dimensions[2]) + ").");
    return false;
  }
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
  this->TransferFunctionTexture->ReleaseGraphicsResources(window);
  this->TransferFunctionTexture->SetContext(window);
  this->TransferFunctionTexture->SetMinificationFilter(vtkTextureObject::Linear);
  this->TransferFunctionTexture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->TransferFunctionTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->TransferFunctionTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->TransferFunctionTexture->Create2DFromRaw(TableSize, 1, 4, VTK_FLOAT, table.data());
  this->TransferFunctionTime = time;
  return true;
}

bool vtkRaystageMapper::UpdateProxyTriangles(vtkImageData* image)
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
    // No proxy connected (or an unusable one): the plain box of the volume.
    this->DefaultProxy->SetInputData(image);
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

vtkRaystageShaderConfiguration vtkRaystageMapper::GetShaderConfiguration() const
{
  vtkRaystageShaderConfiguration config;
  config.RayStart = this->Jittering ? "jittered" : "midpoint";
  static const char* const outputs[] = { "final", "entry_points", "exit_points", "ray_length" };
  config.Output = outputs[this->DebugOutput];
  return config;
}

vtkOpenGLQuadHelper* vtkRaystageMapper::ReadyRayTraversalProgram(
  vtkOpenGLRenderWindow* window, vtkVolume* vol)
{
  // Compose only when the configuration or the user's replacements changed;
  // otherwise the last outcome (program, or fallback after a failure) stands.
  const vtkRaystageShaderConfiguration config = this->GetShaderConfiguration();
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  const vtkMTimeType propertyTime = shaderProperty ? shaderProperty->GetMTime() : 0;
  const std::string key = config.Key();
  if (key == this->ProgramKey && shaderProperty == this->ProgramShaderProperty &&
    propertyTime == this->ProgramShaderPropertyTime)
  {
    return this->LastGoodProgram;
  }
  this->ProgramKey = key;
  this->ProgramShaderProperty = shaderProperty;
  this->ProgramShaderPropertyTime = propertyTime;

  std::string error;
  std::string source = vtkRaystageShaderComposer::ComposeRayTraversal(config, error);
  if (source.empty())
  {
    this->ReportError("Raystage: " + error);
    return this->LastGoodProgram;
  }
  vtkRaystageShaderComposer::ApplyUserReplacements(source, shaderProperty);
  auto found = this->Programs.find(source);
  if (found == this->Programs.end())
  {
    auto helper = std::unique_ptr<vtkOpenGLQuadHelper>(
      new vtkOpenGLQuadHelper(window, nullptr, source.c_str(), ""));
    found = this->Programs.emplace(source, std::move(helper)).first;
  }
  vtkOpenGLQuadHelper* helper = found->second.get();
  if (!helper->Program)
  {
    this->ReportError("Raystage: the ray-traversal program does not compile; keeping the last "
                      "program that did.");
    return this->LastGoodProgram;
  }
  this->FragmentShaderSource = source;
  this->LastGoodProgram = helper;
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
  program->SetUniformf("in_samplingRate", static_cast<float>(this->SamplingRate));
  program->SetUniformi("in_maxSteps", MaxStepsPerRay);
  program->SetUniformf("in_earlyRayTermination", static_cast<float>(this->EarlyRayTermination));
  const double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  program->SetUniformf("in_unitDistance", static_cast<float>(unitDistance > 0 ? unitDistance : 1));
  // normalised value n -> table coordinate u = (lo + n (hi - lo) - tableLo) / tableRange
  const double tableWidth = this->TableRange[1] - this->TableRange[0];
  const float valueToTable[2] = {
    static_cast<float>((this->DataRange[1] - this->DataRange[0]) / tableWidth),
    static_cast<float>((this->DataRange[0] - this->TableRange[0]) / tableWidth)
  };
  program->SetUniform2f("in_valueToTable", valueToTable);
  program->SetUniformf("in_tableSize", static_cast<float>(TableSize));
  program->SetUniformi("in_entryPoints", this->EntryExitPoints->GetEntryTexture()->GetTextureUnit());
  program->SetUniformi("in_exitPoints", this->EntryExitPoints->GetExitTexture()->GetTextureUnit());
  program->SetUniformi("in_volume", this->VolumeTexture->GetTextureUnit());
  program->SetUniformi("in_transferFunction1D", this->TransferFunctionTexture->GetTextureUnit());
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
    !this->UploadTransferFunction(window, vol->GetProperty()) ||
    !this->UpdateProxyTriangles(image))
  {
    return;
  }
  this->LastError.clear();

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

  if (!this->EntryExitPoints->Render(ren, textureToClip, mirrored))
  {
    return;
  }
  vtkOpenGLQuadHelper* quad = this->ReadyRayTraversalProgram(window, vol);
  if (!quad)
  {
    return;
  }
  window->GetShaderCache()->ReadyShaderProgram(quad->Program);

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  state->vtkglViewport(origin[0], origin[1], size[0], size[1]);
  state->vtkglEnable(GL_BLEND);
  // The program writes premultiplied colour: composite it over the scene.
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);

  this->EntryExitPoints->GetEntryTexture()->Activate();
  this->EntryExitPoints->GetExitTexture()->Activate();
  this->VolumeTexture->Activate();
  this->TransferFunctionTexture->Activate();
  this->SetRayTraversalUniforms(quad->Program, size, vol, textureToWorld, clipToTexture);
  quad->Render();
  this->TransferFunctionTexture->Deactivate();
  this->VolumeTexture->Deactivate();
  this->EntryExitPoints->GetExitTexture()->Deactivate();
  this->EntryExitPoints->GetEntryTexture()->Deactivate();
}

void vtkRaystageMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->VolumeTexture->ReleaseGraphicsResources(window);
  this->TransferFunctionTexture->ReleaseGraphicsResources(window);
  this->EntryExitPoints->ReleaseGraphicsResources(window);
  for (auto& entry : this->Programs)
  {
    entry.second->ReleaseGraphicsResources(window);
  }
  this->Programs.clear();
  this->LastGoodProgram = nullptr;
  this->ProgramKey.clear();
  this->ProgramShaderProperty = nullptr;
  this->UploadedScalars = nullptr;
  this->VolumeUploadTime = 0;
  this->TransferFunctionTime = 0;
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
  os << indent << "Programs cached: " << this->Programs.size() << "\n";
}
