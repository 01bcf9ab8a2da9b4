/**
 * @file    vtkRaystageModuleUniforms.h
 * @brief   The uniforms of the built-in modules that declare their own (vtkRaystageModule::SetUniforms).
 */
#ifndef vtkRaystageModuleUniforms_h
#define vtkRaystageModuleUniforms_h

class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolumeProperty;

/// What a module's uniforms are made from (vtkRaystageModule::SetUniforms).
struct vtkRaystageUniformContext
{
  vtkRenderer* Renderer = nullptr;
  vtkVolumeProperty* Property = nullptr;
  const double* DataRange = nullptr; ///< the range the volume's values are normalised over
  vtkImageData* Image = nullptr;            ///< the image drawn (its dimensions and spacing)
  vtkMatrix4x4* TextureToWorld = nullptr;   ///< texture -> data -> world
  vtkMatrix4x4* PropMatrix = nullptr;       ///< the volume prop's matrix (data -> world)
};

namespace vtkRaystageModuleUniforms
{
/// What the skeleton's own uniforms are made from.
struct SkeletonInputs
{
  vtkMatrix4x4* TextureToWorld = nullptr;
  const int* ViewportSize = nullptr;
  const int* Dimensions = nullptr;
  const double* DataRange = nullptr;
  double SamplingRate = 1.0;
  int MaxSteps = 1;
  double UnitDistance = 1.0;
  const double* LatticeMin = nullptr; ///< the whole dataset's box, texture space
  const double* LatticeMax = nullptr;
  const double* OwnedMin = nullptr; ///< the piece's own box (no ghost layers), texture space
  const double* OwnedMax = nullptr;
  const double* InternalFacesLow = nullptr; ///< 1 for faces shared with another piece
  const double* InternalFacesHigh = nullptr;
};

/**
 * shaders/raycast.glsl's uniforms: in_viewportSize, in_textureToWorldLinear,
 * in_samplingRate, in_sampleCountScale, in_maxSteps, in_unitDistance,
 * in_gradientToWorld, in_latticeMin, in_latticeMax, in_ownedMin, in_ownedMax, in_internalFacesLow,
 * in_internalFacesHigh.
 */
void SetSkeleton(vtkShaderProgram* program, const SkeletonInputs& inputs);

/**
 * The C++ twin of gradient/central_difference.glsl: the row-major matrix that
 * takes per-point central differences of the normalised values (v[i+1] -
 * v[i-1] per axis) to the world gradient the shader computes,
 * in_gradientToWorld * diag((n - 1) / 2).
 */
void CentralDifferenceToGradient(vtkMatrix4x4* textureToWorld, const double dataRange[2],
  const int dimensions[3], double matrix[9]);

/**
 * The row-major 3x3 that takes the world gradient of the scalar (what
 * rs_gradient returns) to the gradient whose magnitude the stock mapper's 2D
 * transfer-function lookup reads. vtkOpenGLGPUVolumeRayCastMapper's
 * computeGradient (vtkVolumeShaderComposer.h) steps in_cellStep = 1 / (n - 1)
 * of its texture coordinates either side of the sample, but its texels are
 * 1 / n apart, so its central difference spans n / (n - 1) voxels each way
 * while it divides by two voxels: along index axis i it reads n_i / (n_i - 1)
 * times the one-voxel central difference (exactly so where the data are
 * linear over the stencil). In world terms L^-T diag(n / (n - 1)) L^T, L the
 * linear part of texture -> world; an axis of fewer than 2 points keeps 1.
 */
void StockLookupGradient(vtkMatrix4x4* textureToWorld, const int dimensions[3], double matrix[9]);

/**
 * StockLookupGradient times CentralDifferenceToGradient: central differences
 * to the gradient the 2D lookup reads (transfer_function_2d.glsl over
 * gradient/central_difference.glsl). The 2D block bounds use it.
 */
void CentralDifferenceToStockLookupGradient(vtkMatrix4x4* textureToWorld,
  const double dataRange[2], const int dimensions[3], double matrix[9]);

/// in_gradientTo2DAxes (transfer_function_2d.glsl): StockLookupGradient, column-major.
void SetStockLookupGradient(
  vtkShaderProgram* program, vtkMatrix4x4* textureToWorld, const int dimensions[3]);

/**
 * The isosurface values ISO compositing takes: the first MaxIsoValues of the
 * property's list (the mapper warns when there are more). They are a 1D
 * texture (vtkRaystageIsoValueTable), so the limit is 1024, the smallest
 * GL_MAX_TEXTURE_SIZE OpenGL 3.2 allows; a step's binary search over them
 * takes at most 10 texel reads.
 */
constexpr int MaxIsoValues = 1024;
/// The lights the shading modules take (their uniform arrays' size).
constexpr int MaxLights = 8;

/// How many of the property's isosurface values ISO compositing uses.
int UsedIsoValueCount(vtkVolumeProperty* property);

/// in_ambient, in_diffuse, in_specular, in_specularPower: the property's (component 0).
void SetMaterial(vtkShaderProgram* program, vtkVolumeProperty* property);

/// The shading modules: in_ambient, in_diffuse, in_specular, in_specularPower and the lights.
void SetLighting(vtkShaderProgram* program, const vtkRaystageUniformContext& context);

/// compositing/iso: in_numIsoValues (the values are the vtkRaystageIsoValueTable texture).
void SetIsosurfaces(vtkShaderProgram* program, const vtkRaystageUniformContext& context);
} // namespace vtkRaystageModuleUniforms

#endif
// VTK-HeaderTest-Exclude: vtkRaystageModuleUniforms.h
