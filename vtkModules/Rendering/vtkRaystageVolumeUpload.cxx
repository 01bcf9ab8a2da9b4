// VTK-HeaderTest-Exclude: vtkRaystageVolumeUpload.cxx
#include "vtkRaystageVolumeUpload.h"

#include "vtkRaystageScalars.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <vector>

namespace
{
// Slab buffers stay below this many bytes (at least one xy-layer).
constexpr size_t SlabBytes = size_t(32) << 20;

// out[i] = value of tuple first + i (one component) minus the type's minimum.
struct ShiftWorker
{
  template <typename ArrayT, typename T>
  void operator()(ArrayT* array, int component, vtkIdType first, vtkIdType count,
    double typeMinimum, T* out) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array, first, first + count);
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        out[i] = static_cast<T>(static_cast<double>(tuples[i][component]) - typeMinimum);
      }
    });
  }
};

template <typename T>
void ReadShifted(vtkDataArray* scalars, int component, vtkIdType first, vtkIdType count,
  double typeMinimum, T* out)
{
  ShiftWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, component, first, count, typeMinimum, out))
  {
    worker(scalars, component, first, count, typeMinimum, out);
  }
}

unsigned int InternalFormat(int texelType, int components = 1)
{
  static const unsigned int formats[3][4] = { { GL_R8, GL_RG8, GL_RGB8, GL_RGBA8 },
    { GL_R16, GL_RG16, GL_RGB16, GL_RGBA16 }, { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F } };
  const int row = texelType == VTK_UNSIGNED_CHAR ? 0 : (texelType == VTK_UNSIGNED_SHORT ? 1 : 2);
  return formats[row][std::min(std::max(components, 1), 4) - 1];
}

unsigned int PixelFormat(int components)
{
  static const unsigned int formats[4] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  return formats[std::min(std::max(components, 1), 4) - 1];
}

// out[i * n + c] = component c of tuple first + i minus the type's minimum (all n components).
struct InterleavedShiftWorker
{
  template <typename ArrayT, typename T>
  void operator()(ArrayT* array, vtkIdType first, vtkIdType count, double typeMinimum, T* out) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array, first, first + count);
    const int n = array->GetNumberOfComponents();
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < n; ++c)
        {
          out[i * n + c] = static_cast<T>(static_cast<double>(tuples[i][c]) - typeMinimum);
        }
      }
    });
  }
};

template <typename T>
void ReadInterleavedShifted(
  vtkDataArray* scalars, vtkIdType first, vtkIdType count, double typeMinimum, T* out)
{
  InterleavedShiftWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, first, count, typeMinimum, out))
  {
    worker(scalars, first, count, typeMinimum, out);
  }
}

// Every component normalised over its own range, interleaved (float texels of ALL_COMPONENTS).
void ReadInterleavedNormalised(vtkDataArray* scalars, const vtkRaystageVolumeFormat& format,
  vtkIdType first, vtkIdType count, float* out)
{
  std::vector<float> channel(count);
  for (int c = 0; c < format.Components; ++c)
  {
    vtkRaystageScalars::ReadNormalisedTuples(scalars, vtkRaystageScalars::COMPONENT, c,
      format.ComponentNormalisations[c], first, count, channel.data());
    for (vtkIdType i = 0; i < count; ++i)
    {
      out[i * format.Components + c] = channel[i];
    }
  }
}

// The format of ALL_COMPONENTS: each component's range (its own, or the shared one), scale
// and shift.
vtkRaystageVolumeFormat ChooseComponentsFormat(
  vtkDataArray* scalars, const vtkRaystageSharedRanges* shared)
{
  vtkRaystageVolumeFormat format;
  const int type = scalars->GetDataType();
  const bool small = type == VTK_CHAR || type == VTK_SIGNED_CHAR || type == VTK_UNSIGNED_CHAR ||
    type == VTK_SHORT || type == VTK_UNSIGNED_SHORT;
  const bool eightBit = scalars->GetDataTypeSize() == 1;
  format.Components = std::min(std::max(scalars->GetNumberOfComponents(), 1), 4);
  format.SourceType = type;
  format.TexelType = !small ? VTK_FLOAT : (eightBit ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT);
  format.BytesPerVoxel = format.Components * (!small ? 4 : (eightBit ? 1 : 2));
  format.TypeMinimum = (!small || type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT)
    ? 0.0
    : scalars->GetDataTypeMin();
  const double maxCode = eightBit ? 255.0 : 65535.0;
  for (int c = 0; c < format.Components; ++c)
  {
    double* range = format.ComponentRange[c];
    if (shared && shared->HasComponent[c])
    {
      range[0] = shared->Components[c][0];
      range[1] = shared->Components[c][1];
    }
    else
    {
      vtkRaystageScalars::FindFiniteRange(scalars, vtkRaystageScalars::COMPONENT, c, range);
    }
    format.ComponentNormalisations[c] =
      vtkRaystageScalars::FindNormalisation(scalars, vtkRaystageScalars::COMPONENT, c, range);
    const double width = range[1] - range[0];
    format.ComponentScale[c] = !small ? 1.0 : (width > 0 ? maxCode / width : 0.0);
    format.ComponentShift[c] = !small ? 0.0 : (width > 0 ? (format.TypeMinimum - range[0]) / width : 0.0);
  }
  format.Scale = format.ComponentScale[0];
  format.Shift = format.ComponentShift[0];
  format.Normalisation = format.ComponentNormalisations[0];
  return format;
}

unsigned int TexelDataType(int texelType)
{
  return texelType == VTK_UNSIGNED_CHAR
    ? GL_UNSIGNED_BYTE
    : (texelType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
}

// Whether the array's own memory is already the texels (one unsigned 8/16-bit component).
bool IsTexelMemory(vtkDataArray* scalars, const vtkRaystageVolumeFormat& format)
{
  return !format.IsNormalised() && format.TypeMinimum == 0.0 &&
    scalars->GetNumberOfComponents() == format.Components &&
    scalars->GetDataType() == format.TexelType &&
    scalars->HasStandardMemoryLayout();
}

// The interleaved texels of every component (ALL_COMPONENTS).
void ReadComponentTexels(vtkDataArray* scalars, const vtkRaystageVolumeFormat& format,
  vtkIdType first, vtkIdType count, void* slab)
{
  if (format.IsNormalised())
  {
    ReadInterleavedNormalised(scalars, format, first, count, static_cast<float*>(slab));
  }
  else if (format.TexelType == VTK_UNSIGNED_CHAR)
  {
    ReadInterleavedShifted(
      scalars, first, count, format.TypeMinimum, static_cast<unsigned char*>(slab));
  }
  else
  {
    ReadInterleavedShifted(
      scalars, first, count, format.TypeMinimum, static_cast<unsigned short*>(slab));
  }
}
} // namespace

void vtkRaystageVolumeUpload::ReadTexels(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, const double vtkNotUsed(range)[2], const vtkRaystageVolumeFormat& format,
  vtkIdType first, vtkIdType count, void* slab)
{
  const int component = vtkRaystageScalars::ReadComponent(scalars, vectorMode, vectorComponent);
  if (format.Components > 1)
  {
    ReadComponentTexels(scalars, format, first, count, slab);
  }
  else if (format.IsNormalised())
  {
    vtkRaystageScalars::ReadNormalisedTuples(scalars, vectorMode, vectorComponent,
      format.Normalisation, first, count, static_cast<float*>(slab));
  }
  else if (format.TexelType == VTK_UNSIGNED_CHAR)
  {
    ReadShifted(scalars, component, first, count, format.TypeMinimum,
      static_cast<unsigned char*>(slab));
  }
  else
  {
    ReadShifted(scalars, component, first, count, format.TypeMinimum,
      static_cast<unsigned short*>(slab));
  }
}

bool vtkRaystageVolumeUpload::ReadsInPlace(
  vtkDataArray* scalars, const vtkRaystageVolumeFormat& format)
{
  return IsTexelMemory(scalars, format);
}

unsigned int vtkRaystageVolumeUpload::GetPixelType(const vtkRaystageVolumeFormat& format)
{
  return TexelDataType(format.TexelType);
}

//------------------------------------------------------------------------------
bool vtkRaystageSharedRanges::operator==(const vtkRaystageSharedRanges& other) const
{
  if (this->Value[0] != other.Value[0] || this->Value[1] != other.Value[1])
  {
    return false;
  }
  for (int c = 0; c < 4; ++c)
  {
    if (this->HasComponent[c] != other.HasComponent[c] ||
      (this->HasComponent[c] &&
        (this->Components[c][0] != other.Components[c][0] ||
          this->Components[c][1] != other.Components[c][1])))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkRaystageUnpackAlignment::vtkRaystageUnpackAlignment()
{
  GLint saved = 1;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &saved);
  this->Saved = saved;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

vtkRaystageUnpackAlignment::~vtkRaystageUnpackAlignment()
{
  glPixelStorei(GL_UNPACK_ALIGNMENT, this->Saved);
}

//------------------------------------------------------------------------------
vtkRaystageVolumeFormat vtkRaystageVolumeUpload::ChooseFormat(vtkDataArray* scalars,
  int vectorMode, int vectorComponent, const double range[2], const vtkRaystageSharedRanges* shared)
{
  if (scalars && vectorMode == ALL_COMPONENTS && scalars->GetNumberOfComponents() > 1)
  {
    return ChooseComponentsFormat(scalars, shared);
  }
  vtkRaystageVolumeFormat format;
  const int type = scalars ? scalars->GetDataType() : VTK_FLOAT;
  const bool small = type == VTK_CHAR || type == VTK_SIGNED_CHAR || type == VTK_UNSIGNED_CHAR ||
    type == VTK_SHORT || type == VTK_UNSIGNED_SHORT;
  if (!small || vtkRaystageScalars::ReadsMagnitude(scalars, vectorMode))
  {
    // R32F, normalised on the CPU
    format.Normalisation =
      vtkRaystageScalars::FindNormalisation(scalars, vectorMode, vectorComponent, range);
    return format;
  }
  const bool eightBit = scalars->GetDataTypeSize() == 1;
  format.TexelType = eightBit ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT;
  format.BytesPerVoxel = eightBit ? 1 : 2;
  format.TypeMinimum = (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT)
    ? 0.0
    : scalars->GetDataTypeMin();
  // texel t = (v - TypeMinimum) / maxCode; normalised n = (v - range[0]) / width.
  const double maxCode = eightBit ? 255.0 : 65535.0;
  const double width = range[1] - range[0];
  format.Scale = width > 0 ? maxCode / width : 0.0;
  format.Shift = width > 0 ? (format.TypeMinimum - range[0]) / width : 0.0;
  return format;
}

bool vtkRaystageVolumeUpload::Allocate(
  vtkTextureObject* texture, const vtkRaystageVolumeFormat& format, const int size[3])
{
  texture->SetInternalFormat(InternalFormat(format.TexelType, format.Components));
  texture->SetFormat(PixelFormat(format.Components));
  texture->SetDataType(TexelDataType(format.TexelType));
  return texture->Allocate3D(size[0], size[1], size[2], format.Components, format.TexelType);
}

void vtkRaystageVolumeUpload::UploadRegion(vtkTextureObject* texture, vtkDataArray* scalars,
  int vectorMode, int vectorComponent, const double range[2],
  const vtkRaystageVolumeFormat& format, const int dims[3], const int first[3],
  const int size[3], const int offset[3])
{
  const vtkIdType layer = static_cast<vtkIdType>(dims[0]) * dims[1];
  const bool direct = IsTexelMemory(scalars, format);
  const int depth = direct
    ? size[2]
    : static_cast<int>(std::max<size_t>(1, SlabBytes / (layer * format.BytesPerVoxel)));
  std::vector<unsigned char> slab(direct ? 0 : layer * format.BytesPerVoxel * std::min(depth, size[2]));
  texture->Activate(); // a unit of its own: binding on the active unit would replace another's
  vtkRaystageUnpackAlignment alignment;
  glPixelStorei(GL_UNPACK_ROW_LENGTH, dims[0]);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, dims[1]);
  for (int z = 0; z < size[2]; z += depth)
  {
    const int count = std::min(depth, size[2] - z);
    const vtkIdType firstTuple = layer * (first[2] + z);
    const unsigned char* bytes = direct
      ? static_cast<const unsigned char*>(scalars->GetVoidPointer(0)) +
        firstTuple * format.BytesPerVoxel
      : slab.data();
    if (!direct)
    {
      ReadTexels(
        scalars, vectorMode, vectorComponent, range, format, firstTuple, layer * count, slab.data());
    }
    const size_t corner =
      (static_cast<size_t>(first[1]) * dims[0] + first[0]) * format.BytesPerVoxel;
    glTexSubImage3D(GL_TEXTURE_3D, 0, offset[0], offset[1], offset[2] + z, size[0], size[1],
      count, PixelFormat(format.Components), TexelDataType(format.TexelType), bytes + corner);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  texture->Deactivate();
}
