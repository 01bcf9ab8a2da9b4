/**
 * @class   vtkRaystageShaderFolder
 * @brief   Live module files: a folder laid out as shaders/ whose .glsl files replace the embedded ones.
 *
 * With a folder set (vtkRaystageModules::SetShaderDirectory, or the
 * RAYSTAGE_SHADER_DIR environment variable at start-up), a module's text is
 * read from <folder>/<file>.glsl where that file exists ("compositing/dvr",
 * "raycast" for the skeleton) and from the embedded copy otherwise. Refresh,
 * called once per frame by vtkRaystageMapper, looks at the files' times and
 * sizes, re-reads those that changed and bumps the version, so the program
 * cache composes and compiles the changed source at the next render (and keeps
 * the last good program when it does not compile).
 */
#ifndef vtkRaystageShaderFolder_h
#define vtkRaystageShaderFolder_h

#include <filesystem>
#include <map>
#include <string>

class vtkRaystageShaderFolder
{
public:
  /// The process's folder (one for all mappers, as the embedded modules are).
  static vtkRaystageShaderFolder& Instance();

  void SetPath(const std::string& path);
  const std::string& GetPath() const { return this->Path; }

  /// Re-reads the files that were added, changed or removed; returns the version.
  unsigned long Refresh();
  unsigned long GetVersion() const { return this->Version; }

  /// The text of <folder>/<file>.glsl as last refreshed, or nullptr.
  const char* Find(const std::string& file) const;

private:
  vtkRaystageShaderFolder();

  struct File
  {
    std::filesystem::file_time_type Time;
    std::uintmax_t Size = 0;
    std::string Text;
  };
  std::string Path;
  std::map<std::string, File> Files; // by module file name ("compositing/dvr")
  unsigned long Version = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageShaderFolder.h
