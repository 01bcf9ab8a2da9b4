// VTK-HeaderTest-Exclude: vtkRaystageMessages.cxx
#include "vtkRaystageMessages.h"

#include "vtkObject.h"
#include "vtkSetGet.h"

void vtkRaystageMessages::Error(const std::string& message)
{
  if (message != this->LastError)
  {
    this->LastError = message;
    vtkErrorWithObjectMacro(this->Owner, << message);
  }
}

void vtkRaystageMessages::Warning(const std::string& message)
{
  vtkWarningWithObjectMacro(this->Owner, << message);
}

void vtkRaystageMessages::ConfigurationNote(const std::string& note)
{
  if (!note.empty() && note != this->LastNote)
  {
    vtkWarningWithObjectMacro(this->Owner, << note);
  }
  this->LastNote = note;
}
