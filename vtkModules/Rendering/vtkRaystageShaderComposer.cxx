#include "vtkRaystageShaderComposer.h"

#include "vtkRaystageGradientOpacityTable.h"
#include "vtkRaystageMaskTextures.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageShaderFolder.h"

#include "vtkOpenGLShaderProperty.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

namespace
{
// Where the text of a module file came from, for messages: the live shader
// folder's file when it has one, else the embedded shaders/ file.
std::string ModuleFileName(const std::string& file)
{
  const bool live = vtkRaystageShaderFolder::Instance().Find(file) != nullptr;
  return (live ? vtkRaystageShaderFolder::Instance().GetPath() + "/" : std::string("shaders/")) +
    file + ".glsl";
}

// The GLSL version the skeleton is written for. The composer writes the
// #version line itself (instead of leaving //VTK::System::Dec to VTK's shader
// cache) so the text it returns is exactly the text the driver compiles, and
// the line numbers in a compile log are the ones a reader sees.
const char* const VersionLine = "#version 150\n";

// Line numbers of source string n start at n * LinesPerSource: a driver that
// reports source 0 for an error found after parsing (Mesa does for semantic
// errors such as an unknown function) still names the line's source.
constexpr int LinesPerSource = 100000;

// A directive making the next line number `nextLine` of source string `source`.
// GLSL before 3.30 numbers the line after "#line n" as n + 1.
std::string LineDirective(int nextLine, int source)
{
  return "#line " + std::to_string(source * LinesPerSource + nextLine - 1) + " " +
    std::to_string(source) + "\n";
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

// The one include mechanism: each "//RAYSTAGE::Include(key)" line of a text
// becomes the part shaders/<key>.glsl the first time a program includes it and
// nothing after that (`included` holds the keys already in the program). With
// `names`, each part is numbered as a source string of its own and the text's
// numbering (source `textSource`) resumes after it.
void ExpandIncludes(std::string& text, int textSource, std::set<std::string>& included,
  std::vector<std::string>* names)
{
  static const std::string tag = "//RAYSTAGE::Include(";
  size_t at;
  while ((at = text.find(tag)) != std::string::npos)
  {
    const size_t close = text.find(')', at);
    const size_t lineEnd = text.find('\n', at);
    if (close == std::string::npos)
    {
      break;
    }
    const std::string key = text.substr(at + tag.size(), close - at - tag.size());
    std::string expansion;
    if (included.insert(key).second)
    {
      const char* part = vtkRaystageModules::GetSource(key);
      expansion = part ? part : "#error no shader part " + key + "\n";
      if (names)
      {
        const int partSource = static_cast<int>(names->size());
        names->push_back(ModuleFileName(key) + " (included)");
        expansion = LineDirective(1, partSource) + expansion +
          LineDirective(CountLines(text, at) + 1, textSource);
      }
    }
    text.replace(at, (lineEnd == std::string::npos ? text.size() : lineEnd + 1) - at, expansion);
  }
}

// The text of a slot: the user's override or the module's file.
bool SlotText(vtkRaystageSlot slot, const vtkRaystageShaderConfiguration& config,
  std::string& text, vtkRaystageComposedShader& result)
{
  const int number = static_cast<int>(slot);
  const vtkRaystageModule* module = config.Get(slot);
  if (!config.Override(slot).empty())
  {
    text = config.Override(slot);
    result.SourceNames[number] = std::string("the ") + vtkRaystageModules::SlotName(slot) +
      "Shader override";
    return true;
  }
  const char* source = module ? vtkRaystageModules::GetSource(module->File) : nullptr;
  if (!source)
  {
    result.Error = "no shader module " +
      (module ? "shaders/" + module->File + ".glsl" : std::string("chosen")) + " for slot " +
      vtkRaystageModules::SlotName(slot);
    return false;
  }
  text = source;
  result.SourceNames[number] = ModuleFileName(module->File);
  return true;
}

// Puts the slot's text in place of its //RAYSTAGE::<Slot> line, followed by
// a marker at which the skeleton's numbering is restored (RestoreSkeletonLines).
bool FillSlot(std::string& source, vtkRaystageSlot slot,
  const vtkRaystageShaderConfiguration& config, std::set<std::string>& included,
  vtkRaystageComposedShader& result)
{
  std::string module;
  if (!SlotText(slot, config, module, result))
  {
    return false;
  }
  if (module.empty() || module.back() != '\n')
  {
    module += '\n';
  }
  const int number = static_cast<int>(slot);
  ExpandIncludes(module, number, included, &result.SourceNames);
  const std::string slotTag = std::string("//RAYSTAGE::") + vtkRaystageModules::SlotName(slot);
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

// The skeleton's own parts (the volume sampler): each include line becomes the
// part as a source string of its own, and the skeleton's numbering resumes
// after it (RestoreSkeletonLines). A bricked volume gets parts/volume/bricked in
// place of parts/volume/single; a program that writes depth parts/depth/write for parts/depth/none;
// error-targeted steps parts/step/adaptive for parts/step/fixed.
void ExpandSkeletonIncludes(std::string& source, const vtkRaystageShaderConfiguration& config,
  std::set<std::string>& included, vtkRaystageComposedShader& result)
{
  if (config.Bricked)
  {
    vtkShaderProgram::Substitute(
      source, "//RAYSTAGE::Include(parts/volume/single)", "//RAYSTAGE::Include(parts/volume/bricked)", false);
  }
  if (config.GradientOpacity)
  {
    vtkShaderProgram::Substitute(source, "//RAYSTAGE::Include(parts/gradient_opacity/none)",
      "//RAYSTAGE::Include(parts/gradient_opacity/table)", false);
  }
  if (config.Mask != 0)
  {
    vtkShaderProgram::Substitute(source, "//RAYSTAGE::Include(parts/mask/none)",
      config.Mask == 1 ? "//RAYSTAGE::Include(parts/mask/binary)"
                       : "//RAYSTAGE::Include(parts/mask/label_map)", false);
  }
  if (config.WritesDepth)
  {
    vtkShaderProgram::Substitute(
      source, "//RAYSTAGE::Include(parts/depth/none)", "//RAYSTAGE::Include(parts/depth/write)", false);
  }
  static const char* const peelParts[] = { "none", "outside", "between", "remaining", "unpeeled" };
  vtkShaderProgram::Substitute(source, "//RAYSTAGE::Include(parts/peel/none)",
    std::string("//RAYSTAGE::Include(parts/peel/") + peelParts[static_cast<int>(config.Peel)] + ")",
    false);
  if (config.AdaptiveSteps)
  {
    vtkShaderProgram::Substitute(
      source, "//RAYSTAGE::Include(parts/step/fixed)", "//RAYSTAGE::Include(parts/step/adaptive)", false);
  }
  static const std::string tag = "\n//RAYSTAGE::Include(";
  size_t at;
  while ((at = source.find(tag)) != std::string::npos)
  {
    const size_t start = at + 1;
    const size_t close = source.find(')', start);
    const size_t lineEnd = source.find('\n', start);
    if (close == std::string::npos || lineEnd == std::string::npos)
    {
      break;
    }
    const std::string key = source.substr(start + tag.size() - 1, close - start - tag.size() + 1);
    std::string expansion;
    if (included.insert(key).second)
    {
      const char* part = vtkRaystageModules::GetSource(key);
      const int partSource = static_cast<int>(result.SourceNames.size());
      result.SourceNames.push_back(ModuleFileName(key) + " (included)");
      expansion = LineDirective(1, partSource) +
        (part ? std::string(part) : "#error no shader part " + key + "\n") +
        "//RAYSTAGE::ResumeSkeleton\n";
    }
    source.replace(start, lineEnd + 1 - start, expansion);
  }
}

// The ray trace variant: the trace part after the skipping slot and the
// skeleton's //RAYSTAGE::Trace* comment lines as calls into it (one line each,
// so the numbering stays); without Trace the comments stay comments.
void InsertTraceCalls(std::string& source, const vtkRaystageShaderConfiguration& config)
{
  if (!config.Trace)
  {
    return;
  }
  vtkShaderProgram::Substitute(source, VersionLine,
    std::string(VersionLine) + "#extension GL_ARB_shader_storage_buffer_object : require\n", false);
  vtkShaderProgram::Substitute(
    source, "//RAYSTAGE::TraceDec\n", "//RAYSTAGE::Include(parts/trace)\n", false);
  static const std::pair<const char*, const char*> calls[] = {
    { "//RAYSTAGE::TraceSkip\n", "rs_traceSkip(skip);\n" },
    { "//RAYSTAGE::TraceSample\n", "rs_traceSample(i, t, value, acc, ray);\n" },
    { "//RAYSTAGE::TraceStop\n", "rs_traceStop();\n" },
    { "//RAYSTAGE::TraceEnd\n", "rs_traceEnd(result, ray);\n" },
    { "//RAYSTAGE::TraceRay\n", "rs_traceRay(ray, numSteps);\n" },
  };
  for (const auto& call : calls)
  {
    vtkShaderProgram::Substitute(source, call.first, call.second, false);
  }
}

// In the trace part: whether a gradient module is compiled in (rs_gradient exists).
void MarkTraceGradient(std::string& source, const vtkRaystageShaderConfiguration& config)
{
  const vtkRaystageModule* gradient = config.Get(vtkRaystageSlot::Gradient);
  const bool compiled = !config.Override(vtkRaystageSlot::Gradient).empty() ||
    (gradient && gradient->Mode != vtkRaystageModes::GRADIENT_NONE);
  vtkShaderProgram::Substitute(source, "//RAYSTAGE::TraceGradient\n",
    compiled ? "#define RS_TRACE_GRADIENT\n" : "\n", false);
}

// The slots in the order their tags appear in the skeleton: a part included by
// two modules lands in the first of them, before both use it.
std::vector<vtkRaystageSlot> SlotsInTextOrder(const std::string& skeleton)
{
  std::vector<std::pair<size_t, vtkRaystageSlot>> found;
  for (int number = 1; number < vtkRaystageSlotCount; ++number)
  {
    const auto slot = static_cast<vtkRaystageSlot>(number);
    const size_t at =
      skeleton.find(std::string("\n//RAYSTAGE::") + vtkRaystageModules::SlotName(slot) + "\n");
    found.emplace_back(at, slot);
  }
  std::sort(found.begin(), found.end());
  std::vector<vtkRaystageSlot> slots;
  for (const auto& entry : found)
  {
    slots.push_back(entry.second);
  }
  return slots;
}
} // namespace

unsigned vtkRaystageShaderConfiguration::Needs() const
{
  unsigned needs = RS_NEEDS_NOTHING;
  for (const vtkRaystageModule* module : this->Modules)
  {
    needs |= module ? module->Needs : RS_NEEDS_NOTHING;
  }
  return needs;
}

std::vector<vtkRaystageResourceFactory> vtkRaystageShaderConfiguration::Resources() const
{
  std::vector<vtkRaystageResourceFactory> kinds;
  for (const vtkRaystageModule* module : this->Modules)
  {
    if (!module)
    {
      continue; // the skeleton's place
    }
    for (vtkRaystageResourceFactory kind : module->Resources)
    {
      if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
      {
        kinds.push_back(kind);
      }
    }
  }
  if (this->GradientOpacity)
  {
    kinds.push_back(&vtkRaystageMakeResource<vtkRaystageGradientOpacityTable>);
  }
  if (this->Mask != 0)
  {
    kinds.push_back(&vtkRaystageMakeResource<vtkRaystageMaskTextures>);
  }
  return kinds;
}

std::string vtkRaystageShaderConfiguration::Key() const
{
  std::string key;
  for (const vtkRaystageModule* module : this->Modules)
  {
    key += (module ? module->File : std::string()) + "|";
  }
  for (const std::string& text : this->Overrides)
  {
    key += std::to_string(text.size()) + ":" + text + "|";
  }
  return key + (this->Bricked ? "bricked" : "single") + (this->Trace ? "|trace" : "") +
    (this->WritesDepth ? "|depth" : "") + "|peel" + std::to_string(static_cast<int>(this->Peel)) +
    (this->GradientOpacity ? "|gradientopacity" : "") +
    (this->Mask ? "|mask" + std::to_string(this->Mask) : "") +
    (this->AdaptiveSteps ? "|adaptive" : "");
}

std::string vtkRaystageShaderComposer::ComposeFile(const char* key)
{
  const char* text = vtkRaystageModules::GetSource(key);
  std::string source = text ? text : "";
  std::set<std::string> included;
  ExpandIncludes(source, 0, included, nullptr);
  return source;
}

std::string vtkRaystageShaderComposer::ComposeQuadVertexShader()
{
  std::string source = ComposeFile("passes/quad_vertex");
  vtkShaderProgram::Substitute(source, "//VTK::System::Dec\n", VersionLine, false);
  return source;
}

vtkRaystageComposedShader vtkRaystageShaderComposer::ComposeRayTraversal(
  const vtkRaystageShaderConfiguration& config)
{
  vtkRaystageComposedShader result;
  result.SourceNames.assign(vtkRaystageSlotCount, std::string());
  result.SourceNames[0] = ModuleFileName("raycast");
  std::string source = vtkRaystageModules::GetSource("raycast");
  vtkShaderProgram::Substitute(source, "//VTK::System::Dec\n", VersionLine, false);
  vtkShaderProgram::Substitute(source, "//VTK::Output::Dec\n", "out vec4 fragOutput0;\n", false);
  InsertTraceCalls(source, config);
  std::set<std::string> included;
  ExpandSkeletonIncludes(source, config, included, result);
  MarkTraceGradient(source, config);
  for (vtkRaystageSlot slot : SlotsInTextOrder(source))
  {
    if (!FillSlot(source, slot, config, included, result))
    {
      return result;
    }
  }
  RestoreSkeletonLines(source);
  result.Source = source;
  const vtkRaystagePeel peel = config.Peel;
  result.Outputs = peel == vtkRaystagePeel::Outside || peel == vtkRaystagePeel::Between ||
      peel == vtkRaystagePeel::Unpeeled
    ? 2
    : 1;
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
      // The line number says the source (LineDirective); the driver's number may not.
      const long number = std::stol(match[2].matched ? match[2].str() : match[3].str());
      const size_t source = number >= LinesPerSource ? static_cast<size_t>(number / LinesPerSource)
                                                     : std::stoul(match[1].str());
      const std::string name =
        source < sourceNames.size() ? sourceNames[source] : "source " + std::to_string(source);
      out << name << ", line " << number % LinesPerSource << ": " << match[4].str() << "\n";
    }
    else if (!line.empty())
    {
      out << line << "\n";
    }
  }
  return out.str();
}
