#include "RaystageCapture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace raystage_toolkit
{
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

double RMSE255(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return 1e9;
  }
  double sum = 0.0;
  const vtkIdType n = pa->GetNumberOfValues();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = pa->GetVariantValue(i).ToDouble() - pb->GetVariantValue(i).ToDouble();
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

void CenterPixel(vtkImageData* image, double rgb[3])
{
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType id = (dims[1] / 2) * dims[0] + dims[0] / 2;
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = image->GetPointData()->GetScalars()->GetComponent(id, c);
  }
}

double MeanDifferenceFrom(vtkImageData* image, const double rgb[3])
{
  vtkDataArray* p = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType t = 0; t < p->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(p->GetComponent(t, c) - 255.0 * rgb[c]);
    }
  }
  return sum / (3.0 * static_cast<double>(p->GetNumberOfTuples()));
}

double SecondsToRender(vtkRenderWindow* window)
{
  const double start = vtkTimerLog::GetUniversalTime();
  window->Render();
  window->WaitForCompletion();
  return vtkTimerLog::GetUniversalTime() - start;
}

double MillisecondsPerFrame(vtkRenderWindow* window, int frames, bool warmUp)
{
  if (warmUp)
  {
    window->Render();
    window->WaitForCompletion();
  }
  std::vector<double> times;
  for (int i = 0; i < frames; ++i)
  {
    times.push_back(1000.0 * SecondsToRender(window));
  }
  std::sort(times.begin(), times.end());
  const std::size_t m = times.size() / 2;
  return times.size() % 2 ? times[m] : 0.5 * (times[m - 1] + times[m]);
}
} // namespace raystage_toolkit
