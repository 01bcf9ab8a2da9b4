/**
 * @file RaystageCapture.h
 * @brief 8-bit window captures (read back, written as PNG, compared) and frame timing.
 */
#ifndef RaystageCapture_h
#define RaystageCapture_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace raystage_toolkit
{
/// Renders and reads the window's back buffer as RGB.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);

/// Writes an image (a capture) as PNG.
void WritePNG(vtkImageData* image, const std::string& path);

/// Root-mean-square difference of two RGB captures, in units of 1/255 (1e9 if they do not match).
double RMSE255(vtkImageData* a, vtkImageData* b);

/// The RGB of the centre pixel of a capture (0-255).
void CenterPixel(vtkImageData* image, double rgb[3]);

/// Mean absolute difference of all channels from rgb (0-1), in units of 1/255: tells an image from a blank one.
double MeanDifferenceFrom(vtkImageData* image, const double rgb[3]);

/// Seconds one Render of the window takes, glFinish'd (WaitForCompletion) before reading the clock.
double SecondsToRender(vtkRenderWindow* window);

/// Median milliseconds per frame over `frames` renders (each as SecondsToRender), after one warm-up render.
double MillisecondsPerFrame(vtkRenderWindow* window, int frames, bool warmUp = true);
} // namespace raystage_toolkit

#endif
