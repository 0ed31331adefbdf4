// Image files: PNG (tone-mapped sRGB, 8 bits per channel, via stb), and the linear
// float formats PFM (the standard Portable Float Map layout), OpenEXR (.exr, 32-bit
// float, via the OpenEXR library) and Radiance RGBE (.hdr, shared-exponent 8-bit
// mantissas). The linear formats hold linear sRGB values in cd m^-2 (the Image's
// units). Part of the headless library (atmosphere::headless).
//
// Every write is atomic: the bytes go to a temporary file in the destination's
// directory, which is then renamed over the destination. A failed write leaves
// neither a half-written destination nor the temporary file behind, and an
// existing destination is left untouched. A destination that is a symbolic link
// is written through to the file it points to (see write_file_atomically).
// Errors are values, never exceptions.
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

// OpenEXR (scan lines, ZIP compression, lossless) of the linear RGB values as
// 32-bit floats, bit for bit, in channels R, G, B, plus A when any pixel has alpha
// < 1 (a fisheye's corners, a cubemap cross's empty squares); pixels with alpha 0
// are written as 0 in every channel. The camera's alpha is a 0/1 ray mask, for
// which EXR's premultiplied convention and straight alpha agree. The header
// carries the sRGB (Rec. 709) primaries and D65 white as `chromaticities` and
// whiteLuminance 1 (an RGB value of (1,1,1) is 1 cd m^-2).
Status write_exr(const std::string& path, const Image& image);
// Reads an OpenEXR file's first part (scan lines or tiles, any compression):
// channels R, G, B or Y (grey), with an optional A, each half or float and not
// subsampled; other channels (layers such as Z) are ignored. Alpha is 1 without
// an A channel. Anything else (no R, G, B or Y; unsigned-int or subsampled
// channels; deep data; a damaged or truncated file) is an error naming the file.
Result<Image> read_exr(const std::string& path);

// The largest value a Radiance RGBE pixel can hold in this writer (the shared
// exponent byte is at most 255, i.e. values below 2^127).
constexpr float kRgbeLargest = 1.0e38f;
// Radiance RGBE (.hdr, "#?RADIANCE", FORMAT=32-bit_rle_rgbe, run-length encoded
// scan lines, rows top to bottom, via stb_image_write). RGBE stores non-negative
// values only: each pixel keeps 8-bit mantissas under the exponent of its largest
// channel, so a channel's error is at most half of 2^e / 256 where 2^(e-1) <=
// max(r, g, b) < 2^e (1/256 of the pixel's largest channel; plus float rounding)
// as read_hdr decodes.
// Negative values and non-finite values are written as 0, values above
// kRgbeLargest as kRgbeLargest; pixels with alpha 0 are written as 0 (the format
// has no alpha).
Status write_hdr(const std::string& path, const Image& image);
// Reads a Radiance RGBE file (new-style run-length encoded or flat scan lines, the
// standard "-Y H +X W" orientation), divides by the product of its EXPOSURE
// lines, and decodes each mantissa m at the centre of its interval, (m + 0.5) *
// 2^(e - 136), as Radiance does; alpha is 1. Written by hand rather than with
// stb_image, which reads a truncated file as zeros instead of failing. XYZE files,
// other orientations, old-style run lengths and damaged or truncated files are
// errors naming the file.
Result<Image> read_hdr(const std::string& path);

// Reads by extension (case-insensitive): .pfm, .exr and .hdr as their linear
// values (cd m^-2); .png as display-linear values in [0, 1] (the inverse sRGB
// curve of each 8-bit value) with its alpha: a PNG carries tone-mapped display
// values, not radiance, so they cannot be compared with a float image's values.
Result<Image> read_image(const std::string& path);

// The file types write_image knows, as lower-case extensions with the dot:
// ".png", ".pfm", ".exr", ".hdr".
const std::vector<std::string>& image_file_extensions();
// Whether `path` ends in one of image_file_extensions() (case-insensitive).
bool has_image_file_extension(const std::string& path);
// Writes by extension (case-insensitive): .png as write_png(path, image,
// exposure), .pfm as write_pfm, .exr as write_exr, .hdr as write_hdr; any other
// name is an error naming the valid ones.
Status write_image(const std::string& path, const Image& image, double exposure = kDefaultExposure);

// Writes `bytes` to `path` atomically (temporary file in the same directory, then
// rename), as every function above does. Where `path` is a symbolic link (or a
// chain of them), the file at its end is replaced, atomically beside it, and the
// link stays a link; a dangling link creates the file it names. An existing file
// keeps its permission bits. Refused, with the file left as it is and an error
// saying why: an existing file without write permission (make it writable or
// remove it), a directory, a FIFO, a device or a socket (/dev/stdout included),
// and "-" (outputs are files; "./-" names a file called "-").
Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace atmosphere
