/**
 * @file    vtkRaystageResource.h
 * @brief   What a GPU resource of the ray traversal is, and the set that holds those modules need.
 *
 * A module's record lists the resources it reads (vtkRaystageModule::Resources,
 * as factories); the resource set makes each one the first time a frame's
 * modules need it and updates, binds, unbinds and releases them through one
 * interface: no switch over kinds of resource. Each resource knows when it is
 * stale: Prepare compares what it was built from with the frame's inputs (a
 * resource made from another compares that one's version: GetVersion changes
 * at each rebuild). Release makes the next Prepare rebuild.
 */
#ifndef vtkRaystageResource_h
#define vtkRaystageResource_h

#include "vtkNew.h"
#include "vtkTextureObject.h" // for vtkNew<vtkTextureObject>

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <utility> // for std::pair
#include <vector> // for std::vector

class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkRaystageTransferFunctionTable;
class vtkRaystageVolumeTexture;
class vtkShaderProgram;
class vtkVolumeProperty;
class vtkWindow;

/// What a frame gives its resources to be prepared and bound with.
struct vtkRaystageResourceContext
{
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkImageData* Image = nullptr;
  vtkVolumeProperty* Property = nullptr;
  vtkMatrix4x4* PropMatrix = nullptr;     ///< the volume prop's matrix
  vtkMatrix4x4* TextureToWorld = nullptr; ///< texture -> data -> world
  double SamplingRate = 1.0;              ///< samples per voxel this frame
  double UnitDistance = 1.0;              ///< the scalar opacity unit distance
  const char* GradientArrayName = nullptr;
  /// The resources every frame has (made before the modules' ones).
  const vtkRaystageVolumeTexture* Volume = nullptr;
  const vtkRaystageTransferFunctionTable* Table1D = nullptr;
  /// The mapper's mask input (vtkRaystageMaskTextures): the image, its kind, the blend factor.
  vtkImageData* Mask = nullptr;
  int MaskKind = 0;
  double MaskBlendFactor = 1.0;
  /// Warnings a resource has for the user (reported once by the mapper).
  std::vector<std::string>* Warnings = nullptr;
};

/// A GPU resource: a texture (or more), its version, and one interface for the set.
class vtkRaystageResource
{
public:
  vtkRaystageResource() = default;
  virtual ~vtkRaystageResource() = default;
  vtkRaystageResource(const vtkRaystageResource&) = delete;
  void operator=(const vtkRaystageResource&) = delete;

  /// Changes at each rebuild: what depends on this resource compares it.
  int GetVersion() const { return this->Version; }
  /// Rebuilds so far.
  int GetNumberOfUploads() const { return this->Version; }
  bool IsReady() const { return this->Texture->GetHandle() != 0; }

  ///@{
  /**
   * The interface of the resource set, for the resources modules list: rebuild
   * if stale (false when the resource cannot be made, so nothing is drawn),
   * bind for a ray-traversal program (textures and uniforms), unbind.
   */
  virtual bool Prepare(const vtkRaystageResourceContext& context);
  virtual void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context);
  virtual void Unbind() { this->Texture->Deactivate(); }
  ///@}
  virtual void Release(vtkWindow* window);

protected:
  /// Activates the texture and sets the sampler uniform `name` to its unit.
  void BindTexture(vtkShaderProgram* program, const char* name);
  /// A linear, clamped texture made anew for the window.
  void ResetTexture(vtkOpenGLRenderWindow* window);

  int Version = 0;
  vtkNew<vtkTextureObject> Texture;
};

/// Makes a resource of one kind: what a module's record lists, and the key the set keeps it by.
using vtkRaystageResourceFactory = std::unique_ptr<vtkRaystageResource> (*)();

/// The factory of resource type T (the key of its kind).
template <class T>
std::unique_ptr<vtkRaystageResource> vtkRaystageMakeResource()
{
  return std::unique_ptr<vtkRaystageResource>(new T);
}

/// The resources of one mapper's modules, one of each kind, made when first needed.
class vtkRaystageResourceSet
{
public:
  vtkRaystageResourceSet();
  ~vtkRaystageResourceSet();
  vtkRaystageResourceSet(const vtkRaystageResourceSet&) = delete;
  void operator=(const vtkRaystageResourceSet&) = delete;

  /// Prepares the resources of these kinds (made on first use); false if one cannot be made.
  bool Prepare(const std::vector<vtkRaystageResourceFactory>& kinds,
    const vtkRaystageResourceContext& context);
  void Bind(const std::vector<vtkRaystageResourceFactory>& kinds, vtkShaderProgram* program,
    const vtkRaystageResourceContext& context);
  void Unbind(const std::vector<vtkRaystageResourceFactory>& kinds);
  void Release(vtkWindow* window);

  /// The resource of a kind, or nullptr when no frame has needed it yet.
  vtkRaystageResource* Find(vtkRaystageResourceFactory kind) const;
  template <class T>
  T* Find() const
  {
    return static_cast<T*>(this->Find(&vtkRaystageMakeResource<T>));
  }

private:
  vtkRaystageResource* Get(vtkRaystageResourceFactory kind);

  // In the order first needed (binding order, so texture units are as before).
  std::vector<std::pair<vtkRaystageResourceFactory, std::unique_ptr<vtkRaystageResource>>> Made;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageResource.h
