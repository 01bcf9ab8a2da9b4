// VTK-HeaderTest-Exclude: vtkRaystageModuleUniforms.cxx
#include "vtkRaystageModuleUniforms.h"

#include "vtkRaystageMatrixUtilities.h"

#include "vtkContourValues.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace
{
void SetLights(vtkShaderProgram* program, vtkRenderer* ren)
{
  using vtkRaystageModuleUniforms::MaxLights;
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
} // namespace

void vtkRaystageModuleUniforms::SetMaterial(vtkShaderProgram* program, vtkVolumeProperty* property)
{
  program->SetUniformf("in_ambient", static_cast<float>(property->GetAmbient()));
  program->SetUniformf("in_diffuse", static_cast<float>(property->GetDiffuse()));
  program->SetUniformf("in_specular", static_cast<float>(property->GetSpecular()));
  program->SetUniformf("in_specularPower", static_cast<float>(property->GetSpecularPower()));
}

void vtkRaystageModuleUniforms::SetLighting(
  vtkShaderProgram* program, const vtkRaystageUniformContext& context)
{
  SetMaterial(program, context.Property);
  SetLights(program, context.Renderer);
}

int vtkRaystageModuleUniforms::UsedIsoValueCount(vtkVolumeProperty* property)
{
  return std::min(property->GetIsoSurfaceValues()->GetNumberOfContours(), MaxIsoValues);
}

void vtkRaystageModuleUniforms::SetIsosurfaces(
  vtkShaderProgram* program, const vtkRaystageUniformContext& context)
{
  program->SetUniformi("in_numIsoValues", UsedIsoValueCount(context.Property));
}

namespace
{
// A vec3 uniform from doubles, or `fallback` in every component without them.
void SetVector3(vtkShaderProgram* program, const char* name, const double* v, double fallback)
{
  const float value[3] = { static_cast<float>(v ? v[0] : fallback),
    static_cast<float>(v ? v[1] : fallback), static_cast<float>(v ? v[2] : fallback) };
  program->SetUniform3f(name, value);
}
}

void vtkRaystageModuleUniforms::SetSkeleton(vtkShaderProgram* program, const SkeletonInputs& inputs)
{
  const float viewportSize[2] = { static_cast<float>(inputs.ViewportSize[0]),
    static_cast<float>(inputs.ViewportSize[1]) };
  program->SetUniform2f("in_viewportSize", viewportSize);
  float linear[9];
  vtkRaystageMatrixUtilities::LinearColumnMajor(inputs.TextureToWorld, linear);
  program->SetUniformMatrix3x3("in_textureToWorldLinear", linear);
  program->SetUniformf("in_samplingRate", static_cast<float>(inputs.SamplingRate));
  const int* dims = inputs.Dimensions;
  const int largest = std::max(dims[0], std::max(dims[1], dims[2]));
  program->SetUniformf(
    "in_sampleCountScale", static_cast<float>(std::sqrt(3.0) * largest * inputs.SamplingRate));
  program->SetUniformi("in_maxSteps", inputs.MaxSteps);
  program->SetUniformf("in_unitDistance", static_cast<float>(inputs.UnitDistance));
  // Texture-space derivatives of the normalised value -> world gradient of the scalar.
  float gradientToWorld[9];
  vtkRaystageMatrixUtilities::InverseTransposeLinear(
    inputs.TextureToWorld, inputs.DataRange[1] - inputs.DataRange[0], gradientToWorld);
  program->SetUniformMatrix3x3("in_gradientToWorld", gradientToWorld);
  SetVector3(program, "in_latticeMin", inputs.LatticeMin, 0.0);
  SetVector3(program, "in_latticeMax", inputs.LatticeMax, 1.0);
  SetVector3(program, "in_ownedMin", inputs.OwnedMin, 0.0);
  SetVector3(program, "in_ownedMax", inputs.OwnedMax, 1.0);
  SetVector3(program, "in_internalFacesLow", inputs.InternalFacesLow, 0.0);
  SetVector3(program, "in_internalFacesHigh", inputs.InternalFacesHigh, 0.0);
}

void vtkRaystageModuleUniforms::StockLookupGradient(
  vtkMatrix4x4* textureToWorld, const int dimensions[3], double matrix[9])
{
  double linear[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear[r][c] = textureToWorld->GetElement(r, c);
    }
  }
  vtkMath::Invert3x3(linear, inverse);
  double span[3];
  for (int i = 0; i < 3; ++i)
  {
    span[i] = dimensions[i] > 1 ? dimensions[i] / (dimensions[i] - 1.0) : 1.0;
  }
  // (L^-T S L^T)[r][c] = sum_i L^-1[i][r] * span[i] * L[c][i]
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double sum = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        sum += inverse[i][r] * span[i] * linear[c][i];
      }
      matrix[3 * r + c] = sum;
    }
  }
}

void vtkRaystageModuleUniforms::CentralDifferenceToStockLookupGradient(
  vtkMatrix4x4* textureToWorld, const double dataRange[2], const int dimensions[3],
  double matrix[9])
{
  double lookup[9], differences[9];
  StockLookupGradient(textureToWorld, dimensions, lookup);
  CentralDifferenceToGradient(textureToWorld, dataRange, dimensions, differences);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      matrix[3 * r + c] = lookup[3 * r] * differences[c] + lookup[3 * r + 1] * differences[3 + c] +
        lookup[3 * r + 2] * differences[6 + c];
    }
  }
}

void vtkRaystageModuleUniforms::SetStockLookupGradient(
  vtkShaderProgram* program, vtkMatrix4x4* textureToWorld, const int dimensions[3])
{
  double matrix[9];
  StockLookupGradient(textureToWorld, dimensions, matrix);
  float columnMajor[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      columnMajor[c * 3 + r] = static_cast<float>(matrix[3 * r + c]);
    }
  }
  program->SetUniformMatrix3x3("in_gradientTo2DAxes", columnMajor);
}

void vtkRaystageModuleUniforms::CentralDifferenceToGradient(vtkMatrix4x4* textureToWorld,
  const double dataRange[2], const int dimensions[3], double matrix[9])
{
  float gradientToWorld[9];
  vtkRaystageMatrixUtilities::InverseTransposeLinear(
    textureToWorld, dataRange[1] - dataRange[0], gradientToWorld);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      matrix[3 * r + c] = gradientToWorld[c * 3 + r] * 0.5 * (dimensions[c] - 1);
    }
  }
}
