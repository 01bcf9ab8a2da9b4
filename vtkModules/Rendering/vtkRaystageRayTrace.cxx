// VTK-HeaderTest-Exclude: vtkRaystageRayTrace.cxx
#include "vtkRaystageRayTrace.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtk_glew.h"

#include <vector>

namespace
{
// The layout of shaders/output/trace.glsl, in vec4s.
constexpr int HeaderVec4s = 8;
constexpr int RecordVec4s = 5;

const char* const Columns[] = { "Index", "T", "WorldDistance", "TextureX", "TextureY",
  "TextureZ", "Scalar", "ScalarData", "GradientX", "GradientY", "GradientZ", "StepsSkippedBefore",
  "ClassifiedR", "ClassifiedG", "ClassifiedB", "ClassifiedA", "AccumulatedR", "AccumulatedG",
  "AccumulatedB", "AccumulatedA" };
constexpr int ColumnCount = sizeof(Columns) / sizeof(Columns[0]);

// One sample's record as the table's row, in the order of Columns.
void RecordToRow(const float* r, const double dataRange[2], double row[ColumnCount])
{
  const double values[ColumnCount] = { r[0], r[1], r[2], r[4], r[5], r[6], r[3],
    dataRange[0] + r[3] * (dataRange[1] - dataRange[0]), r[8], r[9], r[10], r[7], r[12], r[13],
    r[14], r[15], r[16], r[17], r[18], r[19] };
  for (int c = 0; c < ColumnCount; ++c)
  {
    row[c] = values[c];
  }
}

void AddField(vtkTable* table, const char* name, const double* values, int n)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(n);
  array->InsertNextTuple(values);
  table->GetFieldData()->AddArray(array);
}

void AddStringField(vtkTable* table, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
}

std::string EndReason(int code, const std::string& compositingEnds)
{
  switch (code)
  {
    case 1:
      return "ExitReached";
    case 2:
      return compositingEnds;
    case 3:
      return "StepLimit";
    default:
      return "NoRay"; // the pixel was discarded: no proxy, or opaque geometry in front
  }
}

// The header's figures as field data.
void AddHeaderFields(vtkTable* table, const float* h, const int pixel[2],
  const std::string& compositingEnds)
{
  AddStringField(table, "EndReason", EndReason(static_cast<int>(h[2]), compositingEnds));
  const double skipped = h[1], steps = h[3], first = h[4], last = h[5], seen = h[6];
  const double pixelXY[2] = { static_cast<double>(pixel[0]), static_cast<double>(pixel[1]) };
  const double finalRGBA[4] = { h[8], h[9], h[10], h[11] };
  const double origin[3] = { h[12], h[13], h[14] }, step[3] = { h[16], h[17], h[18] };
  const double stepWorld = h[15], offset = h[19], gradient = h[7];
  AddField(table, "StepsSkipped", &skipped, 1);
  AddField(table, "Pixel", pixelXY, 2);
  AddField(table, "FinalRGBA", finalRGBA, 4);
  AddField(table, "FirstStep", &first, 1);
  AddField(table, "LastStep", &last, 1);
  AddField(table, "LatticeSteps", &steps, 1);
  AddField(table, "SamplesSeen", &seen, 1);
  AddField(table, "Origin", origin, 3);
  AddField(table, "Step", step, 3);
  AddField(table, "StepWorld", &stepWorld, 1);
  AddField(table, "Offset", &offset, 1);
  AddField(table, "GradientCompiled", &gradient, 1);
}
} // namespace

vtkRaystageRayTrace::vtkRaystageRayTrace() = default;

vtkRaystageRayTrace::~vtkRaystageRayTrace() = default;

bool vtkRaystageRayTrace::IsSupported(vtkOpenGLRenderWindow* window)
{
  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);
  return (major > 4 || (major == 4 && minor >= 3)) ||
    glewIsSupported("GL_ARB_shader_storage_buffer_object");
}

bool vtkRaystageRayTrace::Begin(vtkShaderProgram* program, int maxSteps, std::string& error)
{
  const std::vector<float> zeros(4 * (HeaderVec4s + RecordVec4s * Capacity), 0.0f);
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, zeros.size() * sizeof(float), zeros.data(),
    GL_DYNAMIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Buffer);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (glGetError() != GL_NO_ERROR)
  {
    error = "Raystage: the ray trace buffer could not be made";
    return false;
  }
  program->SetUniformi("in_traceCapacity", Capacity);
  program->SetUniformi("in_maxStepsTrace", maxSteps);
  return true;
}

vtkSmartPointer<vtkTable> vtkRaystageRayTrace::Read(
  const double dataRange[2], const int pixel[2], const std::string& compositingEnds)
{
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> header(4 * HeaderVec4s);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, header.size() * sizeof(float), header.data());
  const int count = std::max(0, std::min(Capacity, static_cast<int>(header[0])));
  std::vector<float> records(4 * RecordVec4s * static_cast<size_t>(count));
  if (count > 0)
  {
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, header.size() * sizeof(float),
      records.size() * sizeof(float), records.data());
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);

  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name : Columns)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfValues(count);
    table->AddColumn(column);
  }
  double row[ColumnCount];
  for (int k = 0; k < count; ++k)
  {
    RecordToRow(records.data() + 4 * RecordVec4s * k, dataRange, row);
    for (int c = 0; c < ColumnCount; ++c)
    {
      vtkDoubleArray::SafeDownCast(table->GetColumn(c))->SetValue(k, row[c]);
    }
  }
  AddHeaderFields(table, header.data(), pixel, compositingEnds);
  return table;
}

void vtkRaystageRayTrace::Release(vtkWindow*)
{
  if (this->Buffer)
  {
    glDeleteBuffers(1, &this->Buffer);
    this->Buffer = 0;
  }
}
