// Image files: PNG (tone-mapped sRGB, 8 bits per channel, via stb) and PFM
// (linear float RGB, the standard Portable Float Map layout). Part of the headless
// library (atmosphere::headless).
//
// Every write is atomic: the bytes go to a temporary file in the destination's
// directory, which is then renamed over the destination. A failed write leaves
// neither a half-written destination nor the temporary file behind, and an
// existing destination is left untouched. Errors are values, never exceptions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/image.h"
#include "atmosphere/result.h"

namespace atmosphere {

// An 8-bit image that is already display-encoded (tone-mapped, sRGB transfer
// curve), as written to or read from a PNG, or read back from a GPU's sRGB8
// target. `channels` is 3 (RGB) or 4 (RGBA, straight alpha); rows run top to
// bottom, channels interleaved: pixels.size() == width * height * channels.
struct Srgb8Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<std::uint8_t> pixels;

  Srgb8Image() = default;
  Srgb8Image(int w, int h, int c)
      : width(w), height(h), channels(c), pixels(static_cast<size_t>(w) * h * c) {}
  std::uint8_t* at(int x, int y) {
    return &pixels[(static_cast<size_t>(y) * width + x) * channels];
  }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<size_t>(y) * width + x) * channels];
  }
};

// Which channels a PNG gets.
enum class PngChannels {
  kAuto,  // RGBA if any pixel has alpha < 1 (a fisheye's corners), else RGB
  kRgb,
  kRgba,
};

// Display-encodes a linear sRGB image (cd m^-2): tone_map(rgb, exposure), then
// the sRGB transfer curve, rounded to 8 bits (to_srgb8). Pixels with alpha 0 (no
// ray) become black; with 4 channels the alpha is round(255 * alpha), clamped.
// `channels` is 3 or 4. Non-finite colour values encode as 0.
Srgb8Image encode_srgb8(const Image& image, double exposure = kDefaultExposure, int channels = 4);

// PNG of a linear sRGB image, display-encoded as encode_srgb8 does.
Status write_png(const std::string& path, const Image& image, double exposure = kDefaultExposure,
                 PngChannels channels = PngChannels::kAuto);
// PNG of an already encoded 8-bit image, written as it is.
Status write_png(const std::string& path, const Srgb8Image& image);
// Reads a PNG; `channels` 0 keeps the file's channel count (grey files become RGB,
// grey + alpha become RGBA), 3 or 4 converts.
Result<Srgb8Image> read_png(const std::string& path, int channels = 0);

// PFM ("PF", little-endian, rows bottom to top) of the linear RGB values as
// 32-bit floats, bit for bit; alpha is not stored, and pixels with alpha 0 are
// written as 0.
Status write_pfm(const std::string& path, const Image& image);
// Reads a colour ("PF") or grey ("Pf") PFM of either byte order; alpha is 1.
Result<Image> read_pfm(const std::string& path);

// The file types write_image knows, as lower-case extensions with the dot:
// ".png", ".pfm".
const std::vector<std::string>& image_file_extensions();
// Whether `path` ends in one of image_file_extensions() (case-insensitive).
bool has_image_file_extension(const std::string& path);
// Writes by extension (case-insensitive): .png as write_png(path, image,
// exposure), .pfm as write_pfm; any other name is an error naming the valid ones.
Status write_image(const std::string& path, const Image& image, double exposure = kDefaultExposure);

// Writes `bytes` to `path` atomically (temporary file in the same directory, then
// rename), as every function above does.
Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace atmosphere
