/**
 * @class   vtkRaystageShaderLibrary
 * @brief   The GLSL files of shaders/, embedded at build time and looked up by name.
 *
 * A key is the file's path below shaders/ without ".glsl", e.g. "compositing/dvr".
 */
#ifndef vtkRaystageShaderLibrary_h
#define vtkRaystageShaderLibrary_h

#include "RaystageRenderingModule.h" // for export macro

class RAYSTAGERENDERING_EXPORT vtkRaystageShaderLibrary
{
public:
  /// The embedded source of the given shader file, or nullptr if there is none.
  static const char* GetSource(const char* key);
};

#endif
