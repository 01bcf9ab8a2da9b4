// Raystage with its default settings (sampling rate 2, early ray termination
// 0.99, empty-space skipping as shipped) against the CPU reference on each real
// volume in ../shared/data (skipped, exit 125, where the folder is absent):
// 192x192, the transfer function of TestRaystageRealData (MakeProperty over the
// scalar range, unit distance 2 voxels), the float framebuffer over transparent
// black. RMSE must be below 2/255; prints RMSE, max abs and PSNR of each.
#include "RaystageFloatFramebuffer.h"
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdio>
#include <string>


int TestRaystageRealDataAccuracy(int, char*[])
{
  const std::string dir = raystage_test::SharedDataDirectory();
  if (dir.empty())
  {
    std::printf("SKIP: ../shared/data is absent\n");
    return 125;
  }
  int failures = 0, tested = 0;
  for (const raystage_test::SharedVolume& shared : raystage_test::LoadSharedVolumes(dir))
  {
    const char* file = shared.Name.c_str();
    vtkImageData* image = shared.Image;
    vtkVolumeProperty* property = shared.Property;
    vtkNew<vtkRaystageMapper> mapper; // default settings
    mapper->SetInputData(image);
    auto volume = raystage_test::MakeVolume(mapper, property);
    vtkRenderer* renderer;
    auto window = raystage_test::MakeFloatScene(volume, 192, 192, 40, 25, &renderer);
    raystage::FloatImage rendered, expected;
    if (!raystage_test::RenderFloat(renderer, rendered))
    {
      std::printf("%s: FAILED: no float image\n", file);
      ++failures;
      continue;
    }
    auto reference = raystage_test::MakeReferenceOfView(image, volume, renderer, 4.0);
    reference->Update();
    if (!vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected))
    {
      std::printf("%s: FAILED: no reference image\n", file);
      ++failures;
      continue;
    }
    const raystage::ImageComparison cmp = raystage::CompareImages(rendered, expected);
    std::printf("%s: RMSE %.3f/255, max abs %.2f/255, PSNR %.2f dB (sampling rate %g, reference "
                "%g samples per voxel, converged %d); %lld non-finite values\n",
      file, 255.0 * cmp.RMSE, 255.0 * cmp.MaxAbsError, cmp.PSNR, mapper->GetSamplingRate(),
      reference->GetLastSamplesPerVoxel(), reference->GetLastConverged(),
      raystage_test::CountNonFinite(rendered));
    ++tested;
    if (!cmp.Valid || !(cmp.RMSE < 2.0 / 255.0) || raystage_test::CountNonFinite(rendered))
    {
      std::printf("%s: FAILED: RMSE must be below 2/255 (and the image finite)\n", file);
      ++failures;
    }
  }
  if (tested == 0)
  {
    std::printf("SKIP: none of the shared volumes is present\n");
    return 125;
  }
  return failures == 0 ? 0 : 1;
}
