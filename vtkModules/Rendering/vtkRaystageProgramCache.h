/**
 * @class   vtkRaystageProgramCache
 * @brief   The ray-traversal programs of a mapper: bounded, least recently used first out.
 *
 * Programs are kept by their fragment source, and a configuration key names
 * the source it was composed to, so a configuration seen before composes
 * nothing. A new source is compiled once: the fragment shader's log, read
 * against the composer's #line numbering, says which slot and line are wrong.
 * Programs that failed are remembered too (not compiled again every frame).
 * The cache holds at most Capacity programs; the least recently used go first.
 * Each program draws one quad over the viewport (DrawQuad).
 */
#ifndef vtkRaystageProgramCache_h
#define vtkRaystageProgramCache_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <list>
#include <map>
#include <string>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkShaderProperty;
class vtkWindow;
struct vtkRaystageComposedShader;
struct vtkRaystageShaderConfiguration;

class vtkRaystageProgramCache
{
public:
  /// One cached program: its fragment source and, if it compiled, the program.
  struct Entry
  {
    std::string Source;
    vtkSmartPointer<vtkShaderProgram> Program; ///< nullptr: it did not compile or link
    std::string Error;                          ///< why not, by slot and line
  };

  explicit vtkRaystageProgramCache(size_t capacity = 16);
  ~vtkRaystageProgramCache();
  vtkRaystageProgramCache(const vtkRaystageProgramCache&) = delete;
  void operator=(const vtkRaystageProgramCache&) = delete;

  /**
   * The program of a configuration with the user's replacements of
   * `shaderProperty` applied: cached, or composed and compiled now. A
   * configuration that does not compose or compile sets `error` and gives,
   * with `fallBack`, the last good program of the calls with fallBack
   * (nullptr without one). Those calls also set the last good program. A
   * program that does not compile is said once: when it is compiled, and
   * again only when a fallBack call comes back to it after another program.
   * `built` (if given) says whether the configuration's own program is the
   * one returned.
   */
  vtkShaderProgram* Get(vtkOpenGLRenderWindow* window, const vtkRaystageShaderConfiguration& config,
    vtkShaderProperty* shaderProperty, bool fallBack, std::string& error, bool* built = nullptr);

  /// The source of the last good program (see Get), or "".
  const std::string& GetLastGoodSource() const { return this->LastGoodSource; }

  /// The entry a configuration key was composed to (and marks it used), or nullptr.
  const Entry* FindByKey(const std::string& key);

  /// The entry of a source, compiled now if it is new; the key then names it.
  const Entry* Build(
    vtkOpenGLRenderWindow* window, const std::string& key, const vtkRaystageComposedShader& composed);

  /**
   * Binds a program of the cache for drawing. The shader cache skips binding
   * the program it bound last (by pointer), but a program can be unbound
   * behind its back between passes, or a new one made at a freed one's
   * address: its uniforms would then go nowhere (GL_INVALID_OPERATION).
   * False when it cannot be bound.
   */
  static bool Use(vtkOpenGLRenderWindow* window, vtkShaderProgram* program);

  /// Draws a quad over the current viewport with a program of the cache, already bound.
  void DrawQuad(vtkShaderProgram* program);

  /// Programs compiled so far (failed ones included).
  int GetNumberOfBuilds() const { return this->Builds; }

  /// Programs held now (at most the capacity).
  int GetNumberOfPrograms() const { return static_cast<int>(this->Entries.size()); }

  size_t GetCapacity() const { return this->Capacity; }

  /// Drops every program (they are compiled again when next used).
  void Release(vtkWindow* window);

private:
  Entry Compile(vtkOpenGLRenderWindow* window, const vtkRaystageComposedShader& composed);
  void ReportFailure(const Entry& entry, bool fallBack, bool compiledNow, std::string& error);
  void EvictBeyondCapacity(vtkWindow* window);

  std::string LastGoodKey;
  std::string LastGoodSource;
  std::string LastFailedSource; // the fallBack calls' failing program last said
  size_t Capacity;
  int Builds = 0;
  std::list<Entry> Entries; // most recently used first
  std::map<std::string, std::list<Entry>::iterator> BySource;
  std::map<std::string, std::string> SourceByKey;
  void ReleaseQuadVAO(vtkShaderProgram* program);

  vtkNew<vtkOpenGLBufferObject> QuadBuffer;
  std::map<vtkShaderProgram*, vtkSmartPointer<vtkOpenGLVertexArrayObject>> QuadVAOs;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageProgramCache.h
