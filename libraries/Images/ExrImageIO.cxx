#include "ExrImageIO.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <exception>

namespace raystage
{
namespace
{
const char* const ChannelNames[4] = { "R", "G", "B", "A" };

void SetError(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
}

// EXR rows run top to bottom, FloatImage rows bottom to top.
void FlipRows(FloatImage& image)
{
  const std::size_t rowFloats = 4 * static_cast<std::size_t>(image.Width);
  for (int y = 0; y < image.Height / 2; ++y)
  {
    std::swap_ranges(image.At(0, y), image.At(0, y) + rowFloats, image.At(0, image.Height - 1 - y));
  }
}
} // namespace

bool WriteExr(const std::string& path, const FloatImage& image, std::string* error)
{
  if (image.IsEmpty() || image.Pixels.size() != 4 * static_cast<std::size_t>(image.Width) * image.Height)
  {
    SetError(error, "WriteExr: '" + path + "': the image is empty or malformed");
    return false;
  }
  try
  {
    FloatImage flipped = image;
    FlipRows(flipped);
    Imf::Header header(image.Width, image.Height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frameBuffer;
    const std::size_t xStride = 4 * sizeof(float);
    const std::size_t yStride = xStride * image.Width;
    for (int c = 0; c < 4; ++c)
    {
      header.channels().insert(ChannelNames[c], Imf::Channel(Imf::FLOAT));
      frameBuffer.insert(ChannelNames[c],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(flipped.Pixels.data() + c), xStride, yStride));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(image.Height);
  }
  catch (const std::exception& e)
  {
    SetError(error, "WriteExr: '" + path + "': " + e.what());
    return false;
  }
  catch (...)
  {
    SetError(error, "WriteExr: '" + path + "': unknown error");
    return false;
  }
  return true;
}

bool ReadExr(const std::string& path, FloatImage& image, std::string* error)
{
  image = FloatImage();
  try
  {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0 || width * height > (1LL << 31))
    {
      SetError(error, "ReadExr: '" + path + "': unusable data window");
      return false;
    }
    FloatImage result(static_cast<int>(width), static_cast<int>(height));
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < 4; ++c)
    {
      // Slice::Make offsets the base pointer so the data window's origin lands on pixel 0.
      frameBuffer.insert(ChannelNames[c],
        Imf::Slice::Make(Imf::FLOAT, result.Pixels.data() + c, window, 4 * sizeof(float),
          4 * sizeof(float) * result.Width, 1, 1, c == 3 ? 1.0 : 0.0));
    }
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);
    FlipRows(result);
    image = std::move(result);
  }
  catch (const std::exception& e)
  {
    SetError(error, "ReadExr: '" + path + "': " + e.what());
    return false;
  }
  catch (...)
  {
    SetError(error, "ReadExr: '" + path + "': unknown error");
    return false;
  }
  return true;
}
} // namespace raystage
