// Helpers shared by the image file formats of the headless library (image_io.cpp,
// image_io_exr.cpp, image_io_hdr.cpp). Not installed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "atmosphere/image.h"
#include "atmosphere/result.h"

namespace atmosphere::image_io_detail {

// The largest image side accepted when reading (guards against absurd headers).
constexpr long kMaxSide = 1 << 16;

// The most bytes an image file may have: stb and OpenEXR decode from memory
// sized by an int, 2^31 - 1 bytes (a 16384 x 16384 RGB float PFM is 3.2 GB and
// beyond it; 8192 x 8192 fits).
constexpr std::size_t kMaxImageFileBytes = 0x7fffffff;

// The whole file, or an error naming it: read in chunks and stopped as soon as
// it exceeds `max_bytes`, so that a FIFO or a device (/dev/zero) is bounded
// too.
Result<std::vector<std::uint8_t>> read_whole_file(const std::string& path,
                                                  std::size_t max_bytes = kMaxImageFileBytes);

// An error naming `path` unless the image is non-empty and holds width * height
// pixels.
Status check_image(const std::string& path, const Image& image);
// The same for `values` stored values of `values_per_pixel` each (an 8-bit
// image's channels).
Status check_image_size(const std::string& path, int width, int height, size_t values,
                        int values_per_pixel);

// Whether any pixel has alpha < 1 (or NaN): such an image needs an alpha channel.
bool has_transparency(const Image& image);

// Radiance RGBE file bytes (stb_image_write's encoder, compiled in image_io.cpp)
// of `rgb`: width * height * 3 floats, rows top to bottom, each value finite and
// in [0, kRgbeLargest]. Empty on failure.
std::vector<std::uint8_t> encode_rgbe_file(int width, int height, const std::vector<float>& rgb);

}  // namespace atmosphere::image_io_detail
