/**
 * @class   vtkRaystageMessages
 * @brief   A mapper's errors and warnings, through VTK's error output, each said once.
 *
 * The mapper, its planner and its passes report through this: an error is
 * said once until a frame draws again or another error comes (not at every
 * render); a configuration note (the fallbacks a frame took) once per distinct
 * text; a warning every time it is given.
 */
#ifndef vtkRaystageMessages_h
#define vtkRaystageMessages_h

#include <string> // for std::string

class vtkObject;

class vtkRaystageMessages
{
public:
  explicit vtkRaystageMessages(vtkObject* owner)
    : Owner(owner)
  {
  }
  vtkRaystageMessages(const vtkRaystageMessages&) = delete;
  void operator=(const vtkRaystageMessages&) = delete;

  /// vtkErrorWithObjectMacro on the owner, unless it is the last error said.
  void Error(const std::string& message);
  /// vtkWarningWithObjectMacro on the owner.
  void Warning(const std::string& message);
  /// The frame's fallbacks: a warning when non-empty and not the last note.
  void ConfigurationNote(const std::string& note);
  /// A frame was drawn: a later error is news again.
  void ForgetError() { this->LastError.clear(); }

private:
  vtkObject* Owner;
  std::string LastError;
  std::string LastNote;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMessages.h
