// Native-type volume textures (issue 11): each scalar type, signed and
// unsigned, renders as the same values held in double do (the R32F path),
// with the GPU holding as many bytes per voxel as the input (at most 4); a
// volume with a large offset (1e8 + Marschner-Lobb, double) renders as the
// plain one; a component of an unsigned char vector array stays 1 byte.
#include "RaystageTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>

namespace
{
constexpr int Size = 33;
const double Background[3] = { 0.1, 0.1, 0.15 }; // raystage_test::MakeWindow's

struct Scene : raystage_test::InputScene
{
  vtkIdType TextureBytes() const
  {
    return this->Mapper->GetLastFrameStatistics().ResidentTextureBytes;
  }
};

// The same values as `image`'s scalars, held in double.
vtkSmartPointer<vtkImageData> AsDouble(vtkImageData* image)
{
  auto twin = vtkSmartPointer<vtkImageData>::New();
  twin->CopyStructure(image);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkNew<vtkDoubleArray> values;
  values->DeepCopy(scalars);
  values->SetName("values");
  twin->GetPointData()->SetScalars(values);
  return twin;
}

struct TypeCase
{
  int Type;
  const char* Name;
  double Scale, Shift;
  int BytesPerVoxel;
};

int CheckType(Scene& scene, const TypeCase& c)
{
  auto image = raystage_test::MakeMarschnerLobb(Size, c.Type, c.Scale, c.Shift);
  auto native = scene.Render(image, c.Shift, c.Shift + c.Scale);
  const vtkIdType bytes = scene.TextureBytes();
  auto wide = scene.Render(AsDouble(image), c.Shift, c.Shift + c.Scale);
  const double rmse = raystage_test::RMSE255(native, wide);
  const vtkIdType expected = static_cast<vtkIdType>(Size) * Size * Size * c.BytesPerVoxel;
  std::printf("%-10s texture %lld bytes (%d per voxel expected), RMSE against the same values "
              "in double %.3f/255\n",
    c.Name, static_cast<long long>(bytes), c.BytesPerVoxel, rmse);
  int failures = 0;
  if (bytes != expected)
  {
    std::printf("FAILED: %s should take %lld texture bytes\n", c.Name,
      static_cast<long long>(expected));
    ++failures;
  }
  if (!(rmse <= 0.5) || raystage_test::MeanDifferenceFrom(native, Background) < 5)
  {
    std::printf("FAILED: %s renders differently from its values in double (or blank)\n", c.Name);
    ++failures;
  }
  return failures;
}

int CheckOffset(Scene& scene)
{
  auto plain = scene.Render(raystage_test::MakeMarschnerLobb(Size, VTK_DOUBLE, 1.0, 0.0), 0, 1);
  auto offset = scene.Render(
    raystage_test::MakeMarschnerLobb(Size, VTK_DOUBLE, 1.0, 1e8), 1e8, 1e8 + 1);
  const double rmse = raystage_test::RMSE255(plain, offset);
  std::printf("offset 1e8 + Marschner-Lobb (double): RMSE against the plain volume %.3f/255\n",
    rmse);
  return rmse <= 0.5 ? 0 : (std::printf("FAILED: the offset volume loses its detail\n"), 1);
}

// Component 1 of a 3-component unsigned char array: 1 byte per voxel, as the plain array.
int CheckVectorComponent(Scene& scene)
{
  auto plain = raystage_test::MakeMarschnerLobb(Size, VTK_UNSIGNED_CHAR, 255, 0);
  auto reference = scene.Render(plain, 0, 255);
  auto vectors = vtkSmartPointer<vtkImageData>::New();
  vectors->CopyStructure(plain);
  vtkDataArray* s = plain->GetPointData()->GetScalars();
  vtkNew<vtkUnsignedCharArray> vec;
  vec->SetName("vectors");
  vec->SetNumberOfComponents(3);
  vec->SetNumberOfTuples(s->GetNumberOfTuples());
  for (vtkIdType i = 0; i < vec->GetNumberOfTuples(); ++i)
  {
    vec->SetTuple3(i, 200, s->GetComponent(i, 0), 7);
  }
  vectors->GetPointData()->SetScalars(vec);
  scene.Mapper->SetVectorMode(vtkRaystageMapper::COMPONENT);
  scene.Mapper->SetVectorComponent(1);
  const double rmse = raystage_test::RMSE255(scene.Render(vectors, 0, 255), reference);
  const vtkIdType bytes = scene.TextureBytes();
  scene.Mapper->SetVectorMode(vtkRaystageMapper::NO_VECTOR_MODE);
  std::printf("component 1 of uint8 vectors: texture %lld bytes, RMSE against the plain "
              "array %.3f/255\n",
    static_cast<long long>(bytes), rmse);
  const bool ok = rmse <= 0.01 && bytes == static_cast<vtkIdType>(Size) * Size * Size;
  return ok ? 0 : (std::printf("FAILED: the vector component is not read natively\n"), 1);
}
} // namespace

int TestRaystageNativeTextures(int, char*[])
{
  Scene scene;
  const TypeCase cases[] = { { VTK_SIGNED_CHAR, "int8", 255, -128, 1 },
    { VTK_UNSIGNED_CHAR, "uint8", 255, 0, 1 }, { VTK_SHORT, "int16", 60000, -30000, 2 },
    { VTK_UNSIGNED_SHORT, "uint16", 65535, 0, 2 }, { VTK_INT, "int32", 2e9, -1e9, 4 },
    { VTK_UNSIGNED_INT, "uint32", 4e9, 0, 4 }, { VTK_LONG_LONG, "int64", 1e15, -5e14, 4 },
    { VTK_UNSIGNED_LONG_LONG, "uint64", 1e15, 0, 4 }, { VTK_FLOAT, "float32", 1000, -400, 4 },
    { VTK_DOUBLE, "float64", 1, 0, 4 } };
  int failures = 0;
  for (const TypeCase& c : cases)
  {
    failures += CheckType(scene, c);
  }
  failures += CheckOffset(scene);
  failures += CheckVectorComponent(scene);
  return failures == 0 ? 0 : 1;
}
