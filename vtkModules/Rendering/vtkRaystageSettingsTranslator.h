/**
 * @class   vtkRaystageSettingsTranslator
 * @brief   What vtkRaystageMapper asks of the translation of its properties into a frame's settings.
 *
 * The interface vtkRaystageMapper holds (made by New, implemented by
 * vtkRaystageMapperSettings, which reads the mapper): the mapper's own code
 * only delegates to it, and depends on this header alone.
 */
#ifndef vtkRaystageSettingsTranslator_h
#define vtkRaystageSettingsTranslator_h

#include "vtkRaystageFramePlanner.h" // for vtkRaystageFrameSettings

#include <memory> // for std::unique_ptr

enum class vtkRaystageSlot;
class vtkImageData;
class vtkRaystageMapper;
class vtkRenderer;
class vtkVolume;

class vtkRaystageSettingsTranslator
{
public:
  /// The translator of `mapper`'s properties (a vtkRaystageMapperSettings).
  static std::unique_ptr<vtkRaystageSettingsTranslator> New(vtkRaystageMapper* mapper);
  virtual ~vtkRaystageSettingsTranslator() = default;

  /// vtkVolumeMapper::SetBlendMode's value: the compositing mode follows.
  virtual void BlendModeSet(int blendMode) = 0;
  /// A mode setter's value (vtkRaystageMapper::SetCompositingMode: the blend mode follows).
  virtual void ModeSet(vtkRaystageSlot slot, int mode) = 0;
  /// Whether VTK's sample-distance settings (true) or the Raystage rates choose the sampling.
  virtual void SetSamplingFromSampleDistance(bool fromSampleDistance) = 0;
  virtual bool GetSamplingFromSampleDistance() const = 0;
  /// The samples per voxel the last frame was asked for.
  virtual double GetLastSamplingRate() const = 0;
  /// The stock mapper's defaults (vtkRaystageMapper::UseStockDefaults).
  virtual void UseStockDefaults() = 0;

  /// vtkGPUVolumeRayCastMapper::Render's frame: its events and render time around GPURender.
  virtual void Render(vtkRenderer* ren, vtkVolume* vol) = 0;
  /// What the frame is planned from; what cannot be honoured is warned about.
  virtual vtkRaystageFrameSettings Make(vtkVolume* vol, vtkImageData* image) = 0;
  /// The sample distance of vtkSmartVolumeMapper's GPU mapper at a still render (ParaView's
  /// Volume): the SpacingAdjustedSampleDistance of the spacing and of `wholeExtent` if set.
  virtual double StillSampleDistance(vtkImageData* image, const int wholeExtent[6]) = 0;

protected:
  vtkRaystageSettingsTranslator() = default;

private:
  vtkRaystageSettingsTranslator(const vtkRaystageSettingsTranslator&) = delete;
  void operator=(const vtkRaystageSettingsTranslator&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageSettingsTranslator.h
