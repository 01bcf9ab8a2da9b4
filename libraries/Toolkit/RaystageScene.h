/**
 * @file RaystageScene.h
 * @brief Windows, volume props, cameras and mappers: the scenes the tests, the
 * demo and the bench render.
 */
#ifndef RaystageScene_h
#define RaystageScene_h

#include "vtkGPUVolumeRayCastMapper.h" // ComparedVolumes::Stock, MakeStockMapper
#include "vtkSmartPointer.h"

class vtkImageData;
class vtkRaystageMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace raystage_toolkit
{
/// A window of the given size (no multisampling) with one dark-blue renderer, returned in `renderer`.
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height, vtkRenderer** renderer);

/// A volume prop using mapper and property.
vtkSmartPointer<vtkVolume> MakeVolume(vtkVolumeMapper* mapper, vtkVolumeProperty* property);

/// Resets the camera on the visible props, then orbits it (degrees).
void FrameCamera(vtkRenderer* renderer, double azimuth, double elevation);

/// The camera put back on the +z axis looking at the origin (30 degree view), then framed and orbited.
void FrameCameraFromFront(vtkRenderer* renderer, double azimuth, double elevation);

/// VTK's stock GPU ray caster at a fixed sample distance (no auto adjustment).
vtkSmartPointer<vtkGPUVolumeRayCastMapper> MakeStockMapper(
  vtkImageData* image, double sampleDistance);

/**
 * Raystage and the stock GPU ray caster on one image and property, at the same
 * sampling: samplesPerVoxel along a ray for Raystage, a sample distance of the
 * smallest spacing / samplesPerVoxel for the stock mapper.
 */
struct ComparedVolumes
{
  vtkSmartPointer<vtkRaystageMapper> Raystage;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> Stock;
  vtkSmartPointer<vtkVolume> RaystageVolume;
  vtkSmartPointer<vtkVolume> StockVolume;
};
ComparedVolumes MakeComparedVolumes(
  vtkImageData* image, vtkVolumeProperty* property, double samplesPerVoxel);

/// The smallest of the image's three spacings.
double MinimumSpacing(vtkImageData* image);
} // namespace raystage_toolkit

#endif
