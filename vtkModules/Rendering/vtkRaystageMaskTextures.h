/**
 * @class   vtkRaystageMaskTextures
 * @brief   The mapper's mask input as a texture, and the label map's per-label functions.
 *
 * What shaders/parts/mask/binary.glsl and label_map.glsl read, for a
 * vtkGPUVolumeRayCastMapper's SetMaskInput / SetMaskType / SetMaskBlendFactor
 * (vtkRaystageMapper is one): the mask image's point scalars as an R32F
 * texture read at the nearest point (the mask must have the volume's
 * dimensions), and for a label map a table of a row per label 0 .. the largest
 * label the property names (vtkVolumeProperty::GetLabelMapLabels), row l
 * holding GetLabelColor(l) and GetLabelScalarOpacity(l), or component 0's
 * functions where the label has none, over the volume's data range, as
 * vtkOpenGLVolumeMaskTransferFunction2D builds it. Label gradient opacities
 * (SetLabelGradientOpacity) are not read.
 */
#ifndef vtkRaystageMaskTextures_h
#define vtkRaystageMaskTextures_h

#include "vtkRaystageResource.h" // for vtkRaystageResource

#include "vtkType.h" // for vtkMTimeType

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkAbstractVolumeMapper;
class vtkVolumeProperty;

class vtkRaystageMaskTextures : public vtkRaystageResource
{
public:
  static constexpr int TableSize = 1024; ///< entries per label row
  static constexpr int MaximumRows = 4096;

  /// What a mapper asks for (vtkRaystageShaderConfiguration::Mask).
  enum Kind
  {
    NONE = 0,
    BINARY = 1,
    LABEL_MAP = 2
  };

  /// The mask of a vtkGPUVolumeRayCastMapper (its mask input with scalars), else NONE.
  static int KindOf(vtkAbstractVolumeMapper* mapper);
  /// Fills the context's Mask, MaskKind and MaskBlendFactor from the mapper.
  static void FillContext(vtkAbstractVolumeMapper* mapper, vtkRaystageResourceContext& context);

  ///@{
  /// The resource set's interface (vtkRaystageResource).
  bool Prepare(const vtkRaystageResourceContext& context) override;
  void Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context) override;
  void Unbind() override;
  ///@}
  void Release(vtkWindow* window) override;

private:
  bool UploadMask(const vtkRaystageResourceContext& context, std::string& error);
  void UploadLabels(const vtkRaystageResourceContext& context);

  vtkNew<vtkTextureObject> Labels;
  vtkMTimeType MaskTime = 0;
  vtkDataArray* UploadedArray = nullptr; // identity only
  vtkMTimeType LabelTime = 0;
  double LabelRange[2] = { 0, 0 };
  int Rows = 1;
  int Dimensions[3] = { 0, 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMaskTextures.h
