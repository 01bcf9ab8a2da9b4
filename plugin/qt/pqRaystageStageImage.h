/**
 * @class   pqRaystageStageImage
 * @brief   One stage image the Raystage Inspector captured: float RGBA, row 0 at
 *          the bottom, and how a channel of it is shown (raystage::StageToDisplay).
 *
 * In client/server the image may be a reduced one (the captured image's nearest
 * pixels, issue 24): then FullWidth x FullHeight, the captured size, is larger
 * than Width x Height.
 */
#ifndef pqRaystageStageImage_h
#define pqRaystageStageImage_h

#include "StageView.h"

#include <QImage>

#include <string>
#include <vector>

class vtkImageData;
class vtkPVRaystageStageInformation;

struct pqRaystageStageImage
{
  std::string Name;
  int Width = 0;
  int Height = 0;
  std::vector<float> RGBA;
  /// The captured size: larger than Width x Height when a reduced image was gathered.
  int FullWidth = 0;
  int FullHeight = 0;

  /**
   * Copies a stage image (point array "RGBA", 4 floats per pixel) named `name`;
   * false (and this image empty but named) when there is none or it is malformed.
   */
  bool copy(vtkImageData* image, const char* name);

  /// Client/server: a gathered stage (maybe reduced, see vtkPVRaystageStageInformation)
  /// with its captured size; false as copy.
  bool copyGathered(vtkPVRaystageStageInformation* gathered, int stage);

  /// Whether this is a reduced image of a larger capture.
  bool isReduced() const { return this->Width < this->FullWidth || this->Height < this->FullHeight; }

  /// Width x height.
  size_t pixelCount() const { return static_cast<size_t>(this->Width) * this->Height; }

  /// The float RGBA of pixel (x, y), row 0 at the bottom (inside the image).
  const float* pixel(int x, int y) const
  {
    return this->RGBA.data() + 4 * (static_cast<size_t>(y) * this->Width + x);
  }

  /// The float RGBA at pixel (x, y) of the captured (full) image: its nearest pixel in a reduced one.
  const float* fullPixel(int x, int y) const
  {
    return this->pixel(static_cast<int>(static_cast<size_t>(x) * this->Width / this->FullWidth),
      static_cast<int>(static_cast<size_t>(y) * this->Height / this->FullHeight));
  }

  /// The channel as this stage shows it (Auto resolved: RGB or R).
  raystage::StageChannel resolve(raystage::StageChannel channel) const
  {
    return raystage::ResolveChannel(this->Name, channel);
  }

  /// The range a resolved channel is ramped over (raystage::DisplayRange).
  raystage::ChannelRange displayRange(raystage::StageChannel resolved) const;

  /// The image as shown in `channel`, 8-bit RGBA with row 0 at the top; null when empty.
  QImage toQImage(raystage::StageChannel channel) const;
};

#endif
