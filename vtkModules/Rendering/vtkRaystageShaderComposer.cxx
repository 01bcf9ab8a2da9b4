#include "vtkRaystageShaderComposer.h"

#include "vtkOpenGLShaderProperty.h"
#include "vtkRaystageShaderLibrary.h"
#include "vtkShaderProgram.h"

#include <regex>
#include <sstream>

namespace
{
const vtkRaystageSlot AllSlots[] = { vtkRaystageSlot::RayStart, vtkRaystageSlot::Gradient,
  vtkRaystageSlot::Classification, vtkRaystageSlot::Shading, vtkRaystageSlot::Compositing,
  vtkRaystageSlot::Output, vtkRaystageSlot::Skipping };

// The GLSL version the skeleton is written for. The composer writes the
// #version line itself (instead of leaving //VTK::System::Dec to VTK's shader
// cache) so the text it returns is exactly the text the driver compiles, and
// the line numbers in a compile log are the ones a reader sees.
const char* const VersionLine = "#version 150\n";

// A directive making the next line number `nextLine` of source string `source`.
// GLSL before 3.30 numbers the line after "#line n" as n + 1.
std::string LineDirective(int nextLine, int source)
{
  return "#line " + std::to_string(nextLine - 1) + " " + std::to_string(source) + "\n";
}

int CountLines(const std::string& text, size_t end)
{
  int lines = 1;
  for (size_t i = 0; i < end && i < text.size(); ++i)
  {
    lines += text[i] == '\n' ? 1 : 0;
  }
  return lines;
}

// Expands "//RAYSTAGE::Include(key)" lines of a module with the library part
// `key`, each numbered as its own source string; the module's own numbering
// resumes after it.
void ExpandIncludes(std::string& module, int moduleSource, std::vector<std::string>& names)
{
  static const std::string tag = "//RAYSTAGE::Include(";
  size_t at;
  while ((at = module.find(tag)) != std::string::npos)
  {
    const size_t close = module.find(')', at);
    const size_t lineEnd = module.find('\n', at);
    if (close == std::string::npos)
    {
      break;
    }
    const std::string key = module.substr(at + tag.size(), close - at - tag.size());
    const char* part = vtkRaystageShaderLibrary::GetSource(key.c_str());
    const int includeSource = static_cast<int>(names.size());
    names.push_back("shaders/" + key + ".glsl (included)");
    const int resumeLine = CountLines(module, at) + 1;
    const std::string expansion = LineDirective(1, includeSource) +
      (part ? part : "#error no shader part " + key + "\n") +
      LineDirective(resumeLine, moduleSource);
    module.replace(at, (lineEnd == std::string::npos ? module.size() : lineEnd + 1) - at, expansion);
  }
}

// Puts the slot's module in place of its //RAYSTAGE::<Slot> line, followed by
// a marker at which the skeleton's numbering is restored (RestoreSkeletonLines).
bool FillSlot(std::string& source, vtkRaystageSlot slot,
  const vtkRaystageShaderConfiguration& config, vtkRaystageComposedShader& result)
{
  const int number = static_cast<int>(slot);
  const std::string& userText = config.Overrides[number];
  std::string module;
  if (!userText.empty())
  {
    module = userText;
    result.SourceNames[number] =
      std::string("the ") + vtkRaystageShaderComposer::SlotName(slot) + "Shader override";
  }
  else
  {
    const std::string key =
      std::string(vtkRaystageShaderComposer::SlotFolder(slot)) + "/" + config.Choice(slot);
    const char* text = vtkRaystageShaderLibrary::GetSource(key.c_str());
    if (!text)
    {
      result.Error = "no shader module shaders/" + key + ".glsl for slot " +
        vtkRaystageShaderComposer::SlotName(slot);
      return false;
    }
    module = text;
    result.SourceNames[number] = "shaders/" + key + ".glsl";
  }
  if (module.back() != '\n')
  {
    module += '\n';
  }
  ExpandIncludes(module, number, result.SourceNames);
  const std::string slotTag = std::string("//RAYSTAGE::") + vtkRaystageShaderComposer::SlotName(slot);
  vtkShaderProgram::Substitute(source, slotTag + "\n",
    slotTag + ": " + result.SourceNames[number] + "\n" + LineDirective(1, number) + module +
      "//RAYSTAGE::ResumeSkeleton\n",
    false);
  return true;
}

// Replaces each resume marker with a #line directive naming its true line in
// the skeleton's source string (0), so skeleton errors match the text.
void RestoreSkeletonLines(std::string& source)
{
  static const std::string marker = "//RAYSTAGE::ResumeSkeleton\n";
  size_t at;
  while ((at = source.find(marker)) != std::string::npos)
  {
    source.replace(at, marker.size(), LineDirective(CountLines(source, at) + 1, 0));
  }
}
} // namespace

const std::string& vtkRaystageShaderConfiguration::Choice(vtkRaystageSlot slot) const
{
  switch (slot)
  {
    case vtkRaystageSlot::RayStart:
      return this->RayStart;
    case vtkRaystageSlot::Gradient:
      return this->Gradient;
    case vtkRaystageSlot::Classification:
      return this->Classification;
    case vtkRaystageSlot::Shading:
      return this->Shading;
    case vtkRaystageSlot::Compositing:
      return this->Compositing;
    case vtkRaystageSlot::Skipping:
      return this->Skipping;
    default:
      return this->Output;
  }
}

std::string vtkRaystageShaderConfiguration::Key() const
{
  std::string key;
  for (vtkRaystageSlot slot : AllSlots)
  {
    key += this->Choice(slot) + "|";
  }
  for (const std::string& text : this->Overrides)
  {
    key += std::to_string(text.size()) + ":" + text + "|";
  }
  return key;
}

const char* vtkRaystageShaderComposer::SlotName(vtkRaystageSlot slot)
{
  static const char* const names[] = { "Skeleton", "RayStart", "Gradient", "Classification",
    "Shading", "Compositing", "Output", "Skipping" };
  return names[static_cast<int>(slot)];
}

const char* vtkRaystageShaderComposer::SlotFolder(vtkRaystageSlot slot)
{
  static const char* const folders[] = { "", "raystart", "gradient", "classification", "shading",
    "compositing", "output", "skipping" };
  return folders[static_cast<int>(slot)];
}

std::string vtkRaystageShaderComposer::ComposeFile(const char* key)
{
  std::string source = vtkRaystageShaderLibrary::GetSource(key);
  vtkShaderProgram::Substitute(
    source, "//RAYSTAGE::Unproject\n", vtkRaystageShaderLibrary::GetSource("unproject"), false);
  return source;
}

vtkRaystageComposedShader vtkRaystageShaderComposer::ComposeRayTraversal(
  const vtkRaystageShaderConfiguration& config)
{
  vtkRaystageComposedShader result;
  result.SourceNames.assign(8, std::string());
  result.SourceNames[0] = "shaders/raycast.glsl";
  std::string source = ComposeFile("raycast");
  // The statistics outputs count samples; every other program compiles the
  // counting out.
  const bool statistics = config.Output == "statistics" || config.Output == "sample_count";
  vtkShaderProgram::Substitute(source, "//VTK::System::Dec\n",
    std::string(VersionLine) + (statistics ? "#define RS_STATISTICS\n" : ""), false);
  vtkShaderProgram::Substitute(source, "//VTK::Output::Dec\n", "out vec4 fragOutput0;\n", false);
  for (vtkRaystageSlot slot : AllSlots)
  {
    if (!FillSlot(source, slot, config, result))
    {
      return result;
    }
  }
  RestoreSkeletonLines(source);
  result.Source = source;
  return result;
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

std::string vtkRaystageShaderComposer::DescribeCompileLog(
  const std::string& log, const std::vector<std::string>& sourceNames)
{
  // Mesa writes "0:12(5): error: ...", NVIDIA "0(12) : error ...".
  static const std::regex location(R"(^\s*(?:ERROR:\s*)?(\d+)(?::(\d+)\(\d+\)|\((\d+)\))\s*:?\s*(.*)$)");
  std::istringstream lines(log);
  std::ostringstream out;
  std::string line;
  while (std::getline(lines, line))
  {
    std::smatch match;
    if (std::regex_match(line, match, location))
    {
      const size_t source = std::stoul(match[1].str());
      const std::string number = match[2].matched ? match[2].str() : match[3].str();
      const std::string name =
        source < sourceNames.size() ? sourceNames[source] : "source " + std::to_string(source);
      out << name << ", line " << number << ": " << match[4].str() << "\n";
    }
    else if (!line.empty())
    {
      out << line << "\n";
    }
  }
  return out.str();
}
