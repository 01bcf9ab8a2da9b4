// VTK-HeaderTest-Exclude: vtkRaystageStockLighting.cxx
#include "vtkRaystageStockLighting.h"

#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModuleUniforms.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTransform.h"

#include <algorithm>
#include <vector>

namespace
{
using vtkRaystageStockLighting::MaxLights;

// One switched-on light as the stock mapper passes it to its shader.
struct StockLight
{
  float Ambient[3], Diffuse[3], Specular[3];
  float Direction[3]; ///< view space: the focal point minus the position, unit
  float Position[3];  ///< view space
  float Attenuation[3];
  float ConeAngle, Exponent;
};

template <class T>
void ToFloat3(const T* in, float out[3])
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<float>(in[c]);
  }
}

StockLight MakeStockLight(vtkLight* light, vtkTransform* view)
{
  StockLight stock;
  const double intensity = light->GetIntensity();
  for (int c = 0; c < 3; ++c)
  {
    stock.Ambient[c] = static_cast<float>(light->GetAmbientColor()[c] * intensity);
    stock.Diffuse[c] = static_cast<float>(light->GetDiffuseColor()[c] * intensity);
    stock.Specular[c] = static_cast<float>(light->GetSpecularColor()[c] * intensity);
  }
  double focal[3], position[3], direction[3];
  light->GetTransformedFocalPoint(focal);
  light->GetTransformedPosition(position);
  vtkMath::Subtract(focal, position, direction);
  vtkMath::Normalize(direction);
  ToFloat3(view->TransformNormal(direction), stock.Direction);
  ToFloat3(view->TransformPoint(position), stock.Position);
  ToFloat3(light->GetAttenuationValues(), stock.Attenuation);
  stock.ConeAngle = static_cast<float>(light->GetConeAngle());
  stock.Exponent = static_cast<float>(light->GetExponent());
  return stock;
}

// The switched-on lights, positional ones first (the stock mapper's order), at most MaxLights.
std::vector<StockLight> CollectLights(vtkRenderer* ren, int& positional)
{
  vtkTransform* view = ren->GetActiveCamera()->GetModelViewTransformObject();
  std::vector<StockLight> positionals, directionals;
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = ren->GetLights();
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() > 0)
    {
      (light->GetPositional() ? positionals : directionals).push_back(MakeStockLight(light, view));
    }
  }
  positional = std::min(static_cast<int>(positionals.size()), MaxLights);
  positionals.insert(positionals.end(), directionals.begin(), directionals.end());
  positionals.resize(std::min(static_cast<int>(positionals.size()), MaxLights));
  return positionals;
}

void SetLightArrays(vtkShaderProgram* program, const std::vector<StockLight>& lights)
{
  float ambient[MaxLights][3] = {}, diffuse[MaxLights][3] = {}, specular[MaxLights][3] = {};
  float direction[MaxLights][3] = {}, position[MaxLights][3] = {}, attenuation[MaxLights][3] = {};
  float cone[MaxLights] = {}, exponent[MaxLights] = {};
  for (size_t i = 0; i < lights.size(); ++i)
  {
    const StockLight& l = lights[i];
    std::copy(l.Ambient, l.Ambient + 3, ambient[i]);
    std::copy(l.Diffuse, l.Diffuse + 3, diffuse[i]);
    std::copy(l.Specular, l.Specular + 3, specular[i]);
    std::copy(l.Direction, l.Direction + 3, direction[i]);
    std::copy(l.Position, l.Position + 3, position[i]);
    std::copy(l.Attenuation, l.Attenuation + 3, attenuation[i]);
    cone[i] = l.ConeAngle;
    exponent[i] = l.Exponent;
  }
  program->SetUniform3fv("in_stockLightAmbient", MaxLights, ambient);
  program->SetUniform3fv("in_stockLightDiffuse", MaxLights, diffuse);
  program->SetUniform3fv("in_stockLightSpecular", MaxLights, specular);
  program->SetUniform3fv("in_stockLightDirection", MaxLights, direction);
  program->SetUniform3fv("in_stockLightPosition", MaxLights, position);
  program->SetUniform3fv("in_stockLightAttenuation", MaxLights, attenuation);
  program->SetUniform1fv("in_stockLightConeAngle", MaxLights, cone);
  program->SetUniform1fv("in_stockLightExponent", MaxLights, exponent);
}

// The lights, their count and kind, and the renderer's two-sided lighting.
void SetLights(vtkShaderProgram* program, vtkRenderer* ren)
{
  int positional = 0;
  const std::vector<StockLight> lights = CollectLights(ren, positional);
  SetLightArrays(program, lights);
  program->SetUniformi("in_stockNumLights", static_cast<int>(lights.size()));
  program->SetUniformi("in_stockNumPositionalLights", positional);
  program->SetUniformi(
    "in_stockDefaultLighting", vtkRaystageStockLighting::CountLights(ren).DefaultLighting ? 1 : 0);
  program->SetUniformi("in_twoSidedLighting", ren->GetTwoSidedLighting() ? 1 : 0);
}

// The stock mapper reads its gradient one cell step (1 / (n - 1) of its texel
// coordinates u = (t (n - 1) + 0.5) / n) either side: n / (n - 1)^2 in t.
void SetGradientSteps(vtkShaderProgram* program, vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  float step[3];
  for (int a = 0; a < 3; ++a)
  {
    step[a] = dims[a] > 1 ? static_cast<float>(dims[a] / ((dims[a] - 1.0) * (dims[a] - 1.0))) : 0.0f;
  }
  program->SetUniform3f("in_stockCellStep", step);
  float spacing[3];
  ToFloat3(image->GetSpacing(), spacing);
  program->SetUniform3f("in_stockCellSpacing", spacing);
}

// The matrix the stock mapper's shader applies to its gradient as
// in_textureToEye: BindTransformations composes V^T P T (V^T: the camera's
// transposed, OpenGL-ready model-view matrix; P the prop's, T texture -> data)
// and hands it to GLSL untransposed, so the shader reads (V^T P T)^T =
// T^T P^T V, whose linear part is (P T)^T V: the view rotation first, then the
// box's extents along the view axes. Column-major for GLSL.
void SetGradientToEye(
  vtkShaderProgram* program, vtkMatrix4x4* textureToWorld, vtkMatrix4x4* view)
{
  float columnMajor[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double sum = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        sum += textureToWorld->GetElement(k, r) * view->GetElement(k, c);
      }
      columnMajor[c * 3 + r] = static_cast<float>(sum);
    }
  }
  program->SetUniformMatrix3x3("in_stockGradientToEye", columnMajor);
}

// The gradient's matrix, t -> texel coordinate -> view (the sample's position),
// t -> data and the camera in data coordinates (the headlight's directions).
void SetMatrices(vtkShaderProgram* program, const vtkRaystageUniformContext& context)
{
  vtkCamera* camera = context.Renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> textureToEye, texelToTexture, sampleToEye, textureToData, dataToProp;
  vtkMatrix4x4::Multiply4x4(
    camera->GetModelViewTransformMatrix(), context.TextureToWorld, textureToEye);
  SetGradientToEye(program, context.TextureToWorld, camera->GetModelViewTransformMatrix());
  int dims[3];
  context.Image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    texelToTexture->SetElement(a, a, (dims[a] - 1.0) / dims[a]);
    texelToTexture->SetElement(a, 3, 0.5 / dims[a]);
  }
  vtkMatrix4x4::Multiply4x4(textureToEye, texelToTexture, sampleToEye);
  float columnMajor[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(sampleToEye, columnMajor);
  program->SetUniformMatrix4x4("in_stockSampleToEye", columnMajor);
  vtkRaystageProxyGeometry::ComputeTextureToData(context.Image, textureToData);
  vtkRaystageMatrixUtilities::ToColumnMajor(textureToData, columnMajor);
  program->SetUniformMatrix4x4("in_stockTextureToData", columnMajor);
  vtkMatrix4x4::Invert(context.PropMatrix, dataToProp);
  double cameraWorld[4] = { 0, 0, 0, 1 }, cameraData[4];
  camera->GetPosition(cameraWorld);
  dataToProp->MultiplyPoint(cameraWorld, cameraData);
  float cameraPosition[3];
  ToFloat3(cameraData, cameraPosition);
  program->SetUniform3f("in_stockCameraData", cameraPosition);
}
} // namespace

vtkRaystageStockLighting::Lights vtkRaystageStockLighting::CountLights(vtkRenderer* renderer)
{
  Lights counted;
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = renderer->GetLights();
  lights->InitTraversal(it);
  // As ReplaceShaderValues: the first light switched on starts the default
  // lighting, which any later light (on or off), an intensity other than 1 or
  // a type other than headlight ends.
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() > 0)
    {
      counted.DefaultLighting = counted.DefaultLighting || counted.Count == 0;
      ++counted.Count;
      counted.Positional += light->GetPositional() ? 1 : 0;
    }
    if (counted.DefaultLighting &&
      (counted.Count > 1 || light->GetIntensity() != 1.0 ||
        light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
    {
      counted.DefaultLighting = false;
    }
  }
  return counted;
}

void vtkRaystageStockLighting::SetUniforms(
  vtkShaderProgram* program, const vtkRaystageUniformContext& context)
{
  vtkRaystageModuleUniforms::SetMaterial(program, context.Property);
  SetLights(program, context.Renderer);
  SetGradientSteps(program, context.Image);
  SetMatrices(program, context);
}
