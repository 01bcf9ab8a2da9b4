/**
 * @class   vtkRaystageVolumeRepresentation
 * @brief   ParaView's "Raystage" representation of image data: the volume
 *          representation with vtkRaystageMapper as its mapper.
 *
 * Everything ParaView's volume representation has (lookup table, scalar
 * opacity function and unit distance, array selection, ...) is reused as is; the
 * mapper's own settings are forwarded. Input port 1 takes an optional proxy
 * geometry (a RaystageProxyGeometry output from the pipeline browser).
 */
#ifndef vtkRaystageVolumeRepresentation_h
#define vtkRaystageVolumeRepresentation_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h" // for vtkNew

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

  /// The mapper that renders this representation.
  vtkRaystageMapper* GetRaystageMapper();

protected:
  vtkRaystageVolumeRepresentation();
  ~vtkRaystageVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void UpdateMapperParameters() override;

  vtkNew<vtkPolyData> ProxyCache;

private:
  vtkRaystageVolumeRepresentation(const vtkRaystageVolumeRepresentation&) = delete;
  void operator=(const vtkRaystageVolumeRepresentation&) = delete;
};

#endif
