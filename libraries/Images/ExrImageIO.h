/**
 * @file ExrImageIO.h
 * @brief Float RGBA images to and from OpenEXR files (channels R, G, B, A).
 *
 * Plain C++ over the OpenEXR library: no VTK, no OpenGL. Nothing throws: failures
 * return false with a message.
 */
#ifndef RaystageExrImageIO_h
#define RaystageExrImageIO_h

#include "FloatImage.h"

#include <string>

namespace raystage
{
/**
 * Writes 32-bit float channels R, G, B, A (ZIP compressed, lossless). The file's
 * top row is the image's last row, so viewers show it upright.
 */
bool WriteExr(const std::string& path, const FloatImage& image, std::string* error = nullptr);

/**
 * Reads the R, G, B, A channels (float or half, converted to float) of a scan-line
 * or tiled EXR file. A missing R, G or B channel reads 0, a missing A reads 1.
 * On failure `image` is left empty.
 */
bool ReadExr(const std::string& path, FloatImage& image, std::string* error = nullptr);
} // namespace raystage

#endif
