/**
 * @class   pqRaystageStageImage
 * @brief   One stage image the Raystage Inspector captured: float RGBA, row 0 at
 *          the bottom, and how a channel of it is shown (raystage::StageToDisplay).
 */
#ifndef pqRaystageStageImage_h
#define pqRaystageStageImage_h

#include "StageView.h"

#include <QImage>

#include <string>
#include <vector>

class vtkImageData;

struct pqRaystageStageImage
{
  std::string Name;
  int Width = 0;
  int Height = 0;
  std::vector<float> RGBA;

  /**
   * Copies a stage image (point array "RGBA", 4 floats per pixel) named `name`;
   * false (and this image empty but named) when there is none or it is malformed.
   */
  bool copy(vtkImageData* image, const char* name);

  /// Width x height.
  size_t pixelCount() const { return static_cast<size_t>(this->Width) * this->Height; }

  /// The float RGBA of pixel (x, y), row 0 at the bottom (inside the image).
  const float* pixel(int x, int y) const
  {
    return this->RGBA.data() + 4 * (static_cast<size_t>(y) * this->Width + x);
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
