#include "StressHarness.h"

#include "ImageMetrics.h"
#include "RaystageToolkit.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace stress
{
namespace
{
std::vector<std::string> errorTexts;
std::vector<std::string> warningTexts;

// "ERROR: In /path/file.cxx, line 12\nvtkRaystageMapper (0x55...): text" -> "vtkRaystageMapper: text"
std::string Clean(const char* text)
{
  std::string s = text ? text : "";
  const size_t newline = s.find('\n');
  if (s.compare(0, 3, "ERR") == 0 || s.compare(0, 4, "Warn") == 0 || s.compare(0, 4, "Gene") == 0)
  {
    s = newline == std::string::npos ? s : s.substr(newline + 1);
  }
  const size_t open = s.find(" (0x"), close = s.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close)
  {
    s = s.substr(0, open) + ": " + s.substr(close + 3);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
  {
    s.pop_back();
  }
  return s;
}

class MessageRecorder : public vtkOutputWindow
{
public:
  static MessageRecorder* New();
  vtkTypeMacro(MessageRecorder, vtkOutputWindow);
  void DisplayText(const char* text) override { std::fprintf(stderr, "%s", text); }
  void DisplayErrorText(const char* text) override
  {
    errorTexts.push_back(Clean(text));
    std::fprintf(stderr, "%s\n", text);
  }
  void DisplayWarningText(const char* text) override
  {
    warningTexts.push_back(Clean(text));
    std::fprintf(stderr, "%s\n", text);
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char* text) override { std::fprintf(stderr, "%s\n", text); }

protected:
  MessageRecorder() = default;
  ~MessageRecorder() override = default;

private:
  MessageRecorder(const MessageRecorder&) = delete;
  void operator=(const MessageRecorder&) = delete;
};
vtkStandardNewMacro(MessageRecorder);
} // namespace

std::vector<Case>& Registry()
{
  static std::vector<Case> cases;
  return cases;
}

Register::Register(const char* group, const char* name, std::function<Outcome()> run, bool slow)
{
  Registry().push_back({ std::string(group) + "." + name, group, slow, std::move(run) });
}

void InstallMessageRecorder()
{
  vtkNew<MessageRecorder> recorder;
  vtkOutputWindow::SetInstance(recorder);
}

const std::vector<std::string>& Errors()
{
  return errorTexts;
}

const std::vector<std::string>& Warnings()
{
  return warningTexts;
}

void ClearMessages()
{
  errorTexts.clear();
  warningTexts.clear();
}

std::string FirstMessage()
{
  if (!errorTexts.empty())
  {
    return errorTexts.front();
  }
  return warningTexts.empty() ? std::string() : warningTexts.front();
}

Scene MakeScene(vtkImageData* image, double lo, double hi, int width, int height)
{
  Scene scene;
  scene.Window = raystage_toolkit::MakeWindow(width, height, &scene.Renderer);
  raystage_toolkit::UseFloatFramebuffer(scene.Renderer);
  scene.Mapper = vtkSmartPointer<vtkRaystageMapper>::New();
  scene.Mapper->SetInputData(image);
  scene.Property = raystage_toolkit::MakeProperty(lo, hi, 0.1);
  scene.Volume = raystage_toolkit::MakeVolume(scene.Mapper, scene.Property);
  scene.Renderer->AddVolume(scene.Volume);
  raystage_toolkit::FrameCamera(scene.Renderer, 30, 20);
  return scene;
}

Frame Render(Scene& scene)
{
  Frame frame;
  raystage_toolkit::RenderFloat(scene.Renderer, frame.Image);
  frame.NonFinite = raystage_toolkit::CountNonFinite(frame.Image);
  const size_t pixels = frame.Image.Pixels.size() / 4;
  size_t covered = 0;
  for (size_t i = 0; i < pixels; ++i)
  {
    covered += frame.Image.Pixels[4 * i + 3] > 0.02f ? 1 : 0;
  }
  frame.Coverage = pixels ? static_cast<double>(covered) / pixels : 0.0;
  return frame;
}

double RMSE255(const Frame& a, const Frame& b)
{
  const double rmse = raystage::ImageRMSE(a.Image, b.Image);
  return std::isfinite(rmse) ? 255.0 * rmse : 1e9;
}

bool RenderStock(Scene& scene, Frame& out)
{
  const auto errors = errorTexts;
  const auto warnings = warningTexts;
  vtkImageData* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
  auto stock = raystage_toolkit::MakeStockMapper(
    image, raystage_toolkit::MinimumSpacing(image) / scene.Mapper->GetSamplingRate());
  stock->SetScalarMode(scene.Mapper->GetScalarMode());
  if (scene.Mapper->GetArrayName() && *scene.Mapper->GetArrayName())
  {
    stock->SelectScalarArray(scene.Mapper->GetArrayName());
  }
  scene.Volume->SetMapper(stock);
  out = Render(scene);
  const bool stockFailed = errorTexts.size() != errors.size() || out.Coverage == 0.0;
  scene.Volume->SetMapper(scene.Mapper);
  stock->ReleaseGraphicsResources(scene.Window);
  errorTexts = errors;
  warningTexts = warnings;
  return !stockFailed;
}

namespace
{
bool Holds(const std::string& text, const std::string& words)
{
  return words.empty() || text.find(words) != std::string::npos;
}

Outcome JudgeImage(Scene& scene, const Frame& frame, const Check& check)
{
  if (!errorTexts.empty())
  {
    return Fail("WRONG", "unexpected error: " + errorTexts.front());
  }
  if (frame.Coverage < check.MinCoverage)
  {
    Frame stock;
    const bool stockDraws = check.CompareStock && RenderStock(scene, stock);
    return Fail("BLACK", Format("volume covers %.1f%% of the view (needs %.1f%%), no message%s",
                           100 * frame.Coverage, 100 * check.MinCoverage,
                           stockDraws ? Format("; stock covers %.1f%%", 100 * stock.Coverage).c_str()
                                      : ""));
  }
  std::string text = Format("covers %.1f%%", 100 * frame.Coverage);
  if (check.Reference)
  {
    const double rmse = RMSE255(frame, *check.Reference);
    text += Format("; vs reference %.2f/255", rmse);
    if (!(rmse < check.ReferenceTolerance))
    {
      return Fail("WRONG", text + Format(" (limit %.1f)", check.ReferenceTolerance));
    }
  }
  if (check.CompareStock)
  {
    Frame stock;
    if (RenderStock(scene, stock))
    {
      const double rmse = RMSE255(frame, stock);
      text += Format("; vs stock %.2f/255", rmse);
      if (!(rmse < check.StockTolerance))
      {
        return Fail("WRONG", text + Format(" (limit %.1f)", check.StockTolerance));
      }
    }
    else
    {
      text += "; stock cannot render it";
    }
  }
  if (!warningTexts.empty())
  {
    text += "; warned: " + warningTexts.front();
  }
  return Ok(text);
}
} // namespace

Outcome JudgeFrame(Scene& scene, const Frame& frame, Expect expect, const Check& check)
{
  if (frame.NonFinite > 0)
  {
    return Fail("NAN", Format("%lld non-finite channel values", frame.NonFinite));
  }
  const std::string message = FirstMessage();
  const bool said = !message.empty() && Holds(message, check.MustSay);
  switch (expect)
  {
    case Expect::Image:
      return JudgeImage(scene, frame, check);
    case Expect::Error:
      if (said)
      {
        return Fail("ERROR", message);
      }
      return frame.Coverage > 0.0
        ? Fail("WRONG", Format("drew %.1f%% and said nothing clear (%s)", 100 * frame.Coverage,
                          message.c_str()))
        : Fail("BLACK", "nothing drawn, no message" + (message.empty() ? "" : ": " + message));
    case Expect::Blank:
      if (frame.Coverage > 0.001)
      {
        return Fail("WRONG", Format("expected nothing, drew %.1f%%", 100 * frame.Coverage));
      }
      return message.empty() ? Ok("blank, as it should be") : Fail("ERROR", message);
    case Expect::ImageOrError:
      if (!errorTexts.empty())
      {
        return Fail("ERROR", errorTexts.front());
      }
      return JudgeImage(scene, frame, check);
    case Expect::Message:
      if (!said)
      {
        return Fail(frame.Coverage > 0 ? "WRONG" : "BLACK", "no clear message: " + message);
      }
      return errorTexts.empty()
        ? Ok(Format("covers %.1f%%; warned: %s", 100 * frame.Coverage, message.c_str()))
        : Fail("ERROR", message);
  }
  return Fail("WRONG", "unknown expectation");
}

Check AgainstStock()
{
  Check check;
  check.CompareStock = true;
  return check;
}

Check AgainstReference(const Frame& reference, double tolerance)
{
  Check check;
  check.Reference = &reference;
  check.ReferenceTolerance = tolerance;
  return check;
}

Outcome JudgeAgainstFresh(Scene& scene, const Frame& frame, Scene& fresh)
{
  fresh.Renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
  const Frame expected = Render(fresh);
  return JudgeFrame(scene, frame, Expect::Image, AgainstReference(expected, 0.5));
}

Outcome Judge(Scene& scene, Expect expect, const Check& check)
{
  const Frame frame = Render(scene);
  return JudgeFrame(scene, frame, expect, check);
}

vtkSmartPointer<vtkImageData> MakeVolume(int n, int scalarType)
{
  return raystage_toolkit::MakeMarschnerLobb(n, scalarType);
}

vtkSmartPointer<vtkImageData> MakeBlob(int nx, int ny, int nz, int scalarType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("values");
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i, ++id)
      {
        auto centred = [](int v, int n) { return n > 1 ? 2.0 * v / (n - 1) - 1.0 : 0.0; };
        const double x = centred(i, nx), y = centred(j, ny), z = centred(k, nz);
        scalars->SetTuple1(id, 0.6 * std::exp(-(x * x + y * y + z * z)) + 0.2 * (x + 1.0));
      }
    }
  }
  return image;
}

Outcome Ok(const std::string& message)
{
  return { "OK", message };
}

Outcome Fail(const std::string& kind, const std::string& message)
{
  return { kind, message };
}

std::string Format(const char* format, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}
} // namespace stress
