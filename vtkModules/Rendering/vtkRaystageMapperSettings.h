/**
 * @class   vtkRaystageMapperSettings
 * @brief   vtkRaystageMapper's properties, Raystage's and vtkGPUVolumeRayCastMapper's, as a frame's settings.
 *
 * The mapper's vtkRaystageSettingsTranslator. What a frame is planned from
 * (vtkRaystageFrameSettings) is made here from the mapper's properties. vtkRaystageMapper is a vtkGPUVolumeRayCastMapper;
 * this class also holds what the translation of VTK's API needs and does it,
 * so that the mapper's own code only delegates:
 *
 * - BlendMode and CompositingMode are one setting: each setter sets the other
 *   where the two lists correspond (COMPOSITE DVR, MAXIMUM_INTENSITY MIP,
 *   MINIMUM_INTENSITY MINIP, AVERAGE_INTENSITY AVERAGE_STOCK, ADDITIVE
 *   ADDITIVE_STOCK, ISOSURFACE ISO); SLICE has no module and is warned about.
 * - The sampling rate comes from whichever API was set last: Raystage's
 *   SamplingRate / InteractiveSamplingRate, or VTK's SampleDistance,
 *   AutoAdjustSampleDistances and LockSampleDistanceToInputSpacing. From VTK's,
 *   the sample distance is vtkOpenGLGPUVolumeRayCastMapper's (the input's
 *   SpacingAdjustedSampleDistance when locked, the smallest world spacing over
 *   the time-driven reduction factor when auto-adjusted, else SampleDistance)
 *   and the rate is the smallest spacing over it, the rate at which Raystage
 *   and the stock mapper take the same steps along an axis-aligned ray.
 * - A setting Raystage cannot honour is warned about once, naming it, while it
 *   stays set (said again after it was unset and set again).
 */
#ifndef vtkRaystageMapperSettings_h
#define vtkRaystageMapperSettings_h

#include "vtkRaystageSettingsTranslator.h"

#include <set>    // for std::set
#include <string> // for std::string

class vtkRaystageMessages;

class vtkRaystageMapperSettings : public vtkRaystageSettingsTranslator
{
public:
  explicit vtkRaystageMapperSettings(vtkRaystageMapper* mapper);

  /// The compositing mode of a VTK blend mode; false where there is none (SLICE).
  static bool CompositingOfBlendMode(int blendMode, int& compositingMode);
  /// The VTK blend mode of a compositing mode; false where there is none (first hit, MIDA).
  static bool BlendModeOfCompositing(int compositingMode, int& blendMode);

  void BlendModeSet(int blendMode) override;
  void ModeSet(vtkRaystageSlot slot, int mode) override;
  void SetSamplingFromSampleDistance(bool fromSampleDistance) override;
  bool GetSamplingFromSampleDistance() const override { return this->FromSampleDistance; }
  double GetLastSamplingRate() const override { return this->LastSamplingRate; }
  void UseStockDefaults() override;
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  vtkRaystageFrameSettings Make(vtkVolume* vol, vtkImageData* image) override;
  double StillSampleDistance(vtkImageData* image, const int wholeExtent[6]) override;

private:
  /// The modules' part of the settings.
  void MakeModules(vtkVolume* vol, vtkRaystageFrameSettings& settings);
  /// VTK's settings into `settings`.
  void Apply(vtkVolume* vol, vtkImageData* image, vtkRaystageFrameSettings& settings,
    vtkRaystageMessages& messages);
  /// The sample distance vtkOpenGLGPUVolumeRayCastMapper would take (dataset units).
  double StockSampleDistance(vtkVolume* vol, vtkImageData* image);
  /// vtkOpenGLGPUVolumeRayCastMapper::ComputeReductionFactor's rule, from the last render time.
  void UpdateReductionFactor(double allocatedTime);
  /// The sampling rate of VTK's settings, or `fallback` after saying why it is not usable.
  double SamplingRateFromSampleDistance(vtkVolume* vol, vtkImageData* image, double fallback,
    vtkRaystageMessages& messages);
  /// Warnings for the settings Raystage does not honour.
  void ReportUnsupported(vtkVolume* vol, vtkRaystageMessages& messages);
  /// Says `message` once while `set` holds (keyed by `key`).
  /// One warning each for inputs or property settings a frame does not read.
  void ReportUnreadInputs(vtkVolume* vol, vtkRaystageMessages& messages);
  void ReportOnce(const std::string& key, bool set, const std::string& message,
    vtkRaystageMessages& messages);

  vtkRaystageMapper* Mapper;
  bool FromSampleDistance = false;
  double ReductionFactor = 1.0;
  double LastSamplingRate = 0.0;
  std::set<std::string> Reported;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMapperSettings.h
