#include "vtkRaystageRayTraceTable.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkRaystageRayTraceTable);

namespace
{
/// Splits `text` at `separator`, keeping empty pieces.
std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> pieces;
  std::string piece;
  std::istringstream stream(text);
  while (std::getline(stream, piece, separator))
  {
    pieces.push_back(piece);
  }
  if (!text.empty() && text.back() == separator)
  {
    pieces.emplace_back();
  }
  return pieces;
}

/// Whether `text` is one whole number (strtod accepts it, nothing left over).
bool ParseNumber(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

/// Adds a double column per header name.
void AddColumns(const std::string& header, vtkTable* table)
{
  for (const std::string& name : Split(header, ','))
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name.c_str());
    table->AddColumn(column);
  }
}

/// Appends one sample row; false with `error` on a wrong count or a non-number.
bool AddRow(const std::string& line, int lineNumber, vtkTable* table, std::string& error)
{
  const std::vector<std::string> values = Split(line, ',');
  if (static_cast<vtkIdType>(values.size()) != table->GetNumberOfColumns())
  {
    error = "line " + std::to_string(lineNumber) + " has " + std::to_string(values.size()) +
      " values, the header " + std::to_string(table->GetNumberOfColumns()) + " names";
    return false;
  }
  for (size_t c = 0; c < values.size(); ++c)
  {
    double value = 0;
    if (!ParseNumber(values[c], value))
    {
      error = "line " + std::to_string(lineNumber) + ": \"" + values[c] + "\" is not a number";
      return false;
    }
    vtkDoubleArray::SafeDownCast(table->GetColumn(static_cast<vtkIdType>(c)))
      ->InsertNextValue(value);
  }
  return true;
}

/// Adds the field of a "# name=value" line: numbers as one tuple, else the string.
bool AddField(const std::string& line, int lineNumber, vtkTable* table, std::string& error)
{
  const size_t equals = line.find('=');
  if (equals == std::string::npos || equals == 2)
  {
    error = "line " + std::to_string(lineNumber) + ": a field line without name=value";
    return false;
  }
  const std::string name = line.substr(2, equals - 2);
  const std::string value = line.substr(equals + 1);
  std::vector<double> numbers;
  bool numeric = !value.empty();
  for (const std::string& piece : Split(value, ' '))
  {
    double number = 0;
    numeric = numeric && ParseNumber(piece, number);
    numbers.push_back(number);
  }
  if (numeric)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(static_cast<int>(numbers.size()));
    array->InsertNextTuple(numbers.data());
    table->GetFieldData()->AddArray(array);
    return true;
  }
  vtkNew<vtkStringArray> array;
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
  return true;
}
}

vtkRaystageRayTraceTable::vtkRaystageRayTraceTable()
{
  this->SetNumberOfInputPorts(0);
}

vtkRaystageRayTraceTable::~vtkRaystageRayTraceTable() = default;

void vtkRaystageRayTraceTable::SetTraceText(const char* text)
{
  const std::string value = text ? text : "";
  if (value != this->TraceText)
  {
    this->TraceText = value;
    this->Modified();
  }
}

bool vtkRaystageRayTraceTable::ParseTrace(
  const std::string& text, vtkTable* table, std::string& error)
{
  table->Initialize();
  std::istringstream stream(text);
  std::string line;
  int lineNumber = 0;
  bool ok = true;
  while (ok && std::getline(stream, line))
  {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (line.empty())
    {
      continue;
    }
    if (line.rfind("# ", 0) == 0)
    {
      ok = AddField(line, lineNumber, table, error);
    }
    else if (table->GetNumberOfColumns() == 0)
    {
      AddColumns(line, table);
    }
    else
    {
      ok = AddRow(line, lineNumber, table, error);
    }
  }
  if (!ok)
  {
    table->Initialize();
  }
  return ok;
}

int vtkRaystageRayTraceTable::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  std::string error;
  if (!vtkRaystageRayTraceTable::ParseTrace(this->TraceText, output, error))
  {
    vtkErrorMacro("TraceText is not a Raystage ray trace: " << error);
  }
  return 1;
}

void vtkRaystageRayTraceTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TraceText: " << this->TraceText.size() << " characters\n";
}
