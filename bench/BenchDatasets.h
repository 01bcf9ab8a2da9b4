/**
 * @file BenchDatasets.h
 * @brief The volumes raystage-bench renders: generated ones by name, or read
 * from files, each with its transfer function and camera.
 */
#ifndef BenchDatasets_h
#define BenchDatasets_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <string>

namespace raystage_bench
{
struct Dataset
{
  std::string Name;        // short key: results' "dataset"
  std::string Description; // for the Markdown
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  std::string TransferFunction; // a sentence for the Markdown
  double Azimuth = 30.0;
  double Elevation = 20.0;
};

/**
 * A generated dataset: ml41, ml64, ml128, ml256 (Marschner-Lobb), sparse128,
 * sparse256, wavelet128, wavelet256. False for another name.
 */
bool MakeGeneratedDataset(const std::string& name, Dataset& d);

/// A volume file (.vti, .vtk, .mhd/.mha) with ParaView's default transfer function; false and `error` if unusable.
bool ReadDataset(const std::string& path, Dataset& d, std::string& error);
} // namespace raystage_bench

#endif
