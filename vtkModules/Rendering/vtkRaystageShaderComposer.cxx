#include "vtkRaystageShaderComposer.h"

#include "vtkOpenGLShaderProperty.h"
#include "vtkRaystageShaderLibrary.h"
#include "vtkShaderProgram.h"

namespace
{
bool FillSlot(std::string& source, const std::string& slot, const std::string& folder,
  const std::string& choice, std::string& error)
{
  const std::string key = folder + "/" + choice;
  const char* module = vtkRaystageShaderLibrary::GetSource(key.c_str());
  if (!module)
  {
    error = "no shader module shaders/" + key + ".glsl for slot " + slot;
    return false;
  }
  vtkShaderProgram::Substitute(source, "//RAYSTAGE::" + slot + "\n", module, false);
  return true;
}
} // namespace

std::string vtkRaystageShaderComposer::ComposeFile(const char* key)
{
  std::string source = vtkRaystageShaderLibrary::GetSource(key);
  vtkShaderProgram::Substitute(
    source, "//RAYSTAGE::Unproject\n", vtkRaystageShaderLibrary::GetSource("unproject"), false);
  return source;
}

std::string vtkRaystageShaderComposer::ComposeRayTraversal(
  const vtkRaystageShaderConfiguration& config, std::string& error)
{
  std::string source = ComposeFile("raycast");
  const bool ok = FillSlot(source, "RayStart", "raystart", config.RayStart, error) &&
    FillSlot(source, "Gradient", "gradient", config.Gradient, error) &&
    FillSlot(source, "Classification", "classification", config.Classification, error) &&
    FillSlot(source, "Shading", "shading", config.Shading, error) &&
    FillSlot(source, "Compositing", "compositing", config.Compositing, error) &&
    FillSlot(source, "Output", "output", config.Output, error);
  return ok ? source : std::string();
}

void vtkRaystageShaderComposer::ApplyUserReplacements(
  std::string& fragmentSource, vtkShaderProperty* property)
{
  if (!property)
  {
    return;
  }
  if (property->HasFragmentShaderCode())
  {
    fragmentSource = property->GetFragmentShaderCode();
  }
  auto* openGLProperty = vtkOpenGLShaderProperty::SafeDownCast(property);
  if (!openGLProperty)
  {
    return;
  }
  for (const auto& replacement : openGLProperty->GetAllShaderReplacements())
  {
    if (replacement.first.ShaderType == vtkShader::Fragment)
    {
      vtkShaderProgram::Substitute(fragmentSource, replacement.first.OriginalValue,
        replacement.second.Replacement, replacement.second.ReplaceAll);
    }
  }
}
