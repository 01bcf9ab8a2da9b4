/**
 * @class   vtkRaystageStepLengths
 * @brief   The per-block step lengths of an error target, as a texture for shaders/parts/step/adaptive.glsl.
 *
 * For vtkRaystageMapper::ErrorTarget: from the block grid's value ranges and
 * difference bounds (vtkRaystageVisibleBlocks) and the 1D table, the longest
 * step (voxel lengths) each block may take so that a ray's quadrature error
 * stays within its share of the target (raystage::ChooseStepLengths, the model
 * in libraries/Core/ErrorTargetSteps.h), uploaded as an R32F 3D texture of one
 * texel per block. Rebuilt only when the volume, the table, its mapping, the
 * target or a voxel's length over the unit distance changed.
 */
#ifndef vtkRaystageStepLengths_h
#define vtkRaystageStepLengths_h

#include "vtkNew.h"
#include "vtkTextureObject.h" // for vtkNew<vtkTextureObject>

#include <string> // for std::string
#include <vector> // for std::vector

class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkRaystageVisibleBlocks;
class vtkShaderProgram;
class vtkWindow;

class vtkRaystageStepLengths
{
public:
  vtkRaystageStepLengths() = default;
  ~vtkRaystageStepLengths() = default;
  vtkRaystageStepLengths(const vtkRaystageStepLengths&) = delete;
  void operator=(const vtkRaystageStepLengths&) = delete;

  /// Samples per voxel of the lattice the strides are taken on: the shortest step.
  static constexpr double FinestRate = 16.0;

  /// What the lengths are made from.
  struct Inputs
  {
    double Target = 0.0;           ///< the error target, 1/255 units
    double VoxelOverUnit = 1.0; ///< a voxel's world length over the opacity unit distance
    const std::vector<float>* Table = nullptr; ///< the 1D table's RGBA entries
    unsigned long TableTime = 0;
    double ValueToTable[2] = { 1.0, 0.0 };
    int VolumeVersion = 0; ///< changes with each volume upload
    bool PreIntegrated = false; ///< the classification (its model constant)
  };

  /// Rebuilds and uploads when stale; false without a block grid or on upload failure.
  bool Update(vtkOpenGLRenderWindow* window, vtkRaystageVisibleBlocks& blocks, const Inputs& inputs);

  /// in_stepLength (the texture activated); Unbind deactivates it.
  void Bind(vtkShaderProgram* program);
  void Unbind();

  /// Per block (x fastest), voxel lengths; empty before the first Update.
  const std::vector<float>& GetLengths() const { return this->Lengths; }
  int GetNumberOfUpdates() const { return this->Updates; }

  /// The box's longest world diagonal over its diagonal in voxels, over `unitDistance`.
  static double VoxelOverUnit(
    vtkMatrix4x4* textureToWorld, const int dimensions[3], double unitDistance);

  void Release(vtkWindow* window);

private:
  bool Upload(vtkOpenGLRenderWindow* window, const int blocks[3]);

  vtkNew<vtkTextureObject> Texture;
  std::vector<float> Lengths;
  std::string Key;
  int Updates = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStepLengths.h
