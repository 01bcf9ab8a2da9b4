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
#include <vector>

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
 * sparse256, wavelet128, wavelet256, and the size datasets (SizeDatasetInfo).
 * False for another name.
 */
bool MakeGeneratedDataset(const std::string& name, Dataset& d);

/// What a size dataset is, known without making it (the parent of the size rows holds no data).
struct SizeDatasetInfo
{
  std::string Name;
  int Dimensions[3] = { 0, 0, 0 };
  int ScalarType = 0; // VTK_UNSIGNED_CHAR, ...
};

/**
 * The size datasets, generated in code: sparse512u8, sparse1024u8 (the sparse
 * volume as unsigned char), ml1024u16 (Marschner-Lobb as unsigned short:
 * dense), long2100u8 (2100 x 96 x 96 sparse unsigned char: an axis past 2048)
 * and sparse64u8 (small, for the tests). False for another name.
 */
bool FindSizeDataset(const std::string& name, SizeDatasetInfo& info);

/// The dataset group "sizes": sparse512u8, sparse1024u8, ml1024u16, long2100u8.
std::vector<std::string> SizeGroupNames();

/**
 * Replaces the dataset's transfer function with the first preset of a
 * ParaView preset JSON file (raystage_toolkit::MakePresetProperty; the
 * dataset's opacity unit distance is kept). False and `error` if unusable.
 */
bool ApplyPresetFile(const std::string& path, Dataset& d, std::string& error);

/// A generated dataset by name with --tf applied if given; false and `error` if not possible.
bool MakeBenchDataset(
  const std::string& name, const std::string& presetFile, Dataset& d, std::string& error);

/// A volume file (.vti, .vtk, .mhd/.mha) with ParaView's default transfer function; false and `error` if unusable.
bool ReadDataset(const std::string& path, Dataset& d, std::string& error);
} // namespace raystage_bench

#endif
