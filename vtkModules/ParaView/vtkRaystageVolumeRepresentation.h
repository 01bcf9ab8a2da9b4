/**
 * @class   vtkRaystageVolumeRepresentation
 * @brief   ParaView's "Raystage" representation of image data: the volume
 *          representation with vtkRaystageMapper as its mapper.
 *
 * Everything ParaView's volume representation has (lookup table, scalar
 * opacity function and unit distance, array selection, Ambient / Diffuse /
 * Specular / SpecularPower, IsosurfaceValues, TransferFunction2D, ...) is
 * reused as is: it fills the vtkVolumeProperty that vtkRaystageMapper reads.
 * The mapper's own settings (sampling, the ray-traversal modules, the per-slot
 * GLSL overrides) are forwarded. The volume representation's BlendMode and
 * Shade do not apply: CompositingMode and ShadingMode are Raystage's switches
 * (ParaView's panel hides BlendMode and Shade for Raystage). Input port 1 takes
 * an optional proxy geometry (a RaystageProxyGeometry output from the pipeline
 * browser).
 *
 * @sa vtkSMRaystageVolumeRepresentationProxy
 */
#ifndef vtkRaystageVolumeRepresentation_h
#define vtkRaystageVolumeRepresentation_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h" // for vtkNew

#include <string> // for std::string

class vtkPolyData;
class vtkRaystageMapper;

class RAYSTAGEPARAVIEW_EXPORT vtkRaystageVolumeRepresentation : public vtkImageVolumeRepresentation
{
public:
  static vtkRaystageVolumeRepresentation* New();
  vtkTypeMacro(vtkRaystageVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Forwarded to vtkRaystageMapper.
  void SetSamplingRate(double rate);
  void SetEarlyRayTermination(double threshold);
  void SetJittering(bool jitter);
  void SetDebugOutput(int output);
  ///@}

  ///@{
  /// The ray-traversal modules, forwarded to vtkRaystageMapper (see its enums).
  void SetGradientMode(int mode);
  void SetClassificationMode(int mode);
  void SetShadingMode(int mode);
  void SetCompositingMode(int mode);
  void SetGradientArrayName(const char* name);
  ///@}

  ///@{
  /**
   * Per-slot GLSL overrides, forwarded to vtkRaystageMapper (empty: the
   * built-in module).
   */
  void SetGradientShader(const char* text);
  void SetClassificationShader(const char* text);
  void SetShadingShader(const char* text);
  void SetCompositingShader(const char* text);
  ///@}

  ///@{
  /// Speed features, forwarded to vtkRaystageMapper.
  void SetEmptySpaceSkipping(bool skip);
  void SetInteractiveSamplingRate(double rate);
  void SetCollectStatistics(bool collect);
  ///@}

  /**
   * The mapper's last frame statistics as "key=value" lines (see
   * vtkRaystageFrameStatistics). Valid until the next call.
   */
  const char* GetFrameStatistics();

  /**
   * The ray-traversal fragment shader of the mapper's last render, as compiled
   * (empty before the first render). Valid until the next render.
   */
  const char* GetFragmentShaderSource();

  /// The mapper that renders this representation.
  vtkRaystageMapper* GetRaystageMapper();

protected:
  vtkRaystageVolumeRepresentation();
  ~vtkRaystageVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void UpdateMapperParameters() override;

  vtkNew<vtkPolyData> ProxyCache;

  std::string FrameStatisticsText; // what GetFrameStatistics returns

private:
  vtkRaystageVolumeRepresentation(const vtkRaystageVolumeRepresentation&) = delete;
  void operator=(const vtkRaystageVolumeRepresentation&) = delete;
};

#endif
