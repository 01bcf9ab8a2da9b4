#include "pqRaystageStageImage.h"

#include "vtkPVRaystageStageInformation.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>

bool pqRaystageStageImage::copy(vtkImageData* image, const char* name)
{
  *this = pqRaystageStageImage();
  this->Name = name ? name : "";
  vtkFloatArray* rgba =
    image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA")) : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!rgba || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return false;
  }
  this->Width = this->FullWidth = dims[0];
  this->Height = this->FullHeight = dims[1];
  this->RGBA.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * rgba->GetNumberOfTuples());
  return true;
}

bool pqRaystageStageImage::copyGathered(vtkPVRaystageStageInformation* gathered, int stage)
{
  const bool copied = this->copy(gathered->GetStageImage(stage), gathered->GetStageName(stage));
  int full[2];
  gathered->GetStageFullSize(stage, full);
  this->FullWidth = copied ? std::max(full[0], this->Width) : 0;
  this->FullHeight = copied ? std::max(full[1], this->Height) : 0;
  return copied;
}

raystage::ChannelRange pqRaystageStageImage::displayRange(raystage::StageChannel resolved) const
{
  return raystage::DisplayRange(this->RGBA.data(), this->pixelCount(), resolved);
}

QImage pqRaystageStageImage::toQImage(raystage::StageChannel channel) const
{
  if (this->Width <= 0 || this->Height <= 0)
  {
    return QImage();
  }
  const raystage::StageChannel resolved = this->resolve(channel);
  QImage image(this->Width, this->Height, QImage::Format_RGBA8888);
  raystage::StageToDisplay(this->RGBA.data(), this->Width, this->Height, resolved,
    this->displayRange(resolved), image.bits());
  return image;
}
