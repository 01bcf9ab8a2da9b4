// VTK-HeaderTest-Exclude: vtkRaystageShaderFolder.cxx
#include "vtkRaystageShaderFolder.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

vtkRaystageShaderFolder& vtkRaystageShaderFolder::Instance()
{
  static vtkRaystageShaderFolder folder;
  return folder;
}

vtkRaystageShaderFolder::vtkRaystageShaderFolder()
{
  const char* path = std::getenv("RAYSTAGE_SHADER_DIR");
  this->SetPath(path ? path : "");
}

void vtkRaystageShaderFolder::SetPath(const std::string& path)
{
  if (path != this->Path)
  {
    this->Path = path;
    this->Files.clear();
    ++this->Version;
    this->Refresh();
  }
}

unsigned long vtkRaystageShaderFolder::Refresh()
{
  if (this->Path.empty())
  {
    return this->Version;
  }
  std::map<std::string, File> seen;
  std::error_code error;
  for (fs::recursive_directory_iterator it(this->Path, error), end; !error && it != end;
       it.increment(error))
  {
    if (!it->is_regular_file(error) || it->path().extension() != ".glsl")
    {
      continue;
    }
    fs::path relative = fs::relative(it->path(), this->Path, error);
    const std::string name = relative.replace_extension().generic_string();
    File file{ it->last_write_time(error), it->file_size(error), {} };
    auto known = this->Files.find(name);
    if (known != this->Files.end() && known->second.Time == file.Time &&
      known->second.Size == file.Size)
    {
      seen[name] = std::move(known->second);
      continue;
    }
    std::ifstream in(it->path());
    std::ostringstream text;
    text << in.rdbuf();
    file.Text = text.str();
    seen[name] = std::move(file);
    ++this->Version; // added or changed
  }
  if (seen.size() != this->Files.size())
  {
    ++this->Version; // some were removed (or added: counted twice, which is harmless)
  }
  this->Files = std::move(seen);
  return this->Version;
}

const char* vtkRaystageShaderFolder::Find(const std::string& file) const
{
  auto found = this->Files.find(file);
  return found != this->Files.end() ? found->second.Text.c_str() : nullptr;
}
