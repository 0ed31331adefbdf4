// Radiance RGBE (.hdr) files. Writing uses stb_image_write's encoder (reached
// through encode_rgbe_file; it truncates each mantissa, as Radiance's own writer
// does). Reading is done here rather than by stb_image, which reads a truncated
// file as zeros and decodes mantissas at the bottom of their interval: this reader
// fails on damaged or short files, naming them, and decodes at the interval's
// centre as Radiance does, which halves the error of a truncating encoder.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "headless/image_io_internal.h"

namespace atmosphere {
namespace {

using image_io_detail::kMaxSide;

// A value RGBE can store: finite, non-negative, at most kRgbeLargest.
float storable(float v) {
  if (!std::isfinite(v) || !(v > 0.0f)) return 0.0f;
  return std::min(v, kRgbeLargest);
}

// One pixel's linear values from its RGBE bytes.
glm::vec4 decode_rgbe(const std::uint8_t* rgbe, double scale) {
  if (rgbe[3] == 0) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  const double step = std::ldexp(1.0, static_cast<int>(rgbe[3]) - (128 + 8)) * scale;
  return glm::vec4(static_cast<float>((rgbe[0] + 0.5) * step),
                   static_cast<float>((rgbe[1] + 0.5) * step),
                   static_cast<float>((rgbe[2] + 0.5) * step), 1.0f);
}

// Reads the text header: lines up to an empty line, then the resolution line.
class HeaderReader {
 public:
  explicit HeaderReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
  // The next line without its newline; false at the end of the file or for a
  // line longer than any header line (binary data).
  bool line(std::string& out) {
    out.clear();
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') {
      if (out.size() > 4096) return false;
      out.push_back(static_cast<char>(bytes_[pos_++]));
    }
    if (pos_ >= bytes_.size()) return false;
    ++pos_;
    return true;
  }
  size_t position() const { return pos_; }

 private:
  const std::vector<std::uint8_t>& bytes_;
  size_t pos_ = 0;
};

}  // namespace

Status write_hdr(const std::string& path, const Image& image) {
  const Status ok = image_io_detail::check_image(path, image);
  if (!ok) return ok;
  std::vector<float> rgb(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    const bool ray = p.a > 0.0f;
    for (int c = 0; c < 3; ++c) rgb[i * 3 + static_cast<size_t>(c)] = ray ? storable(p[c]) : 0.0f;
  }
  const std::vector<std::uint8_t> bytes =
      image_io_detail::encode_rgbe_file(image.width, image.height, rgb);
  if (bytes.empty()) return Error{"cannot write '" + path + "': Radiance HDR encoding failed"};
  return write_file_atomically(path, bytes);
}

Result<Image> read_hdr(const std::string& path) {
  auto loaded = image_io_detail::read_whole_file(path);
  if (!loaded) return Error{loaded.message()};
  const std::vector<std::uint8_t>& bytes = *loaded;
  const std::string bad = "cannot read '" + path + "': not a valid Radiance HDR file: ";

  HeaderReader header(bytes);
  std::string line;
  if (!header.line(line) || line.rfind("#?", 0) != 0) {
    return Error{bad + "it does not start with #? (as #?RADIANCE)"};
  }
  double scale = 1.0;  // 1 / the product of the EXPOSURE lines
  for (;;) {
    if (!header.line(line)) return Error{bad + "the header has no end (an empty line)"};
    if (line.empty()) break;
    if (line.rfind("FORMAT=", 0) == 0 && line != "FORMAT=32-bit_rle_rgbe") {
      return Error{bad + "'" + line + "' is not supported; valid: FORMAT=32-bit_rle_rgbe"};
    }
    if (line.rfind("EXPOSURE=", 0) == 0) {
      char* end = nullptr;
      const double exposure = std::strtod(line.c_str() + 9, &end);
      while (end != nullptr && std::isspace(static_cast<unsigned char>(*end))) ++end;
      if (end == nullptr || *end != '\0' || !std::isfinite(exposure) || exposure <= 0.0) {
        return Error{bad + "bad exposure line '" + line + "'"};
      }
      scale /= exposure;
    }
  }
  if (!header.line(line)) return Error{bad + "no resolution line after the header"};
  long width = 0, height = 0;
  {
    char* end = nullptr;
    const char* text = line.c_str();
    if (line.rfind("-Y ", 0) != 0) {
      return Error{bad + "resolution line '" + line +
                   "' is not supported; valid: the standard orientation -Y H +X W"};
    }
    height = std::strtol(text + 3, &end, 10);
    while (*end == ' ') ++end;
    if (std::string(end).rfind("+X ", 0) != 0) {
      return Error{bad + "resolution line '" + line +
                   "' is not supported; valid: the standard orientation -Y H +X W"};
    }
    const char* w = end + 3;
    width = std::strtol(w, &end, 10);
    if (end == w || *end != '\0') return Error{bad + "bad resolution line '" + line + "'"};
  }
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    return Error{bad + "size " + std::to_string(width) + "x" + std::to_string(height) +
                 " outside 1.." + std::to_string(kMaxSide)};
  }

  Image image(static_cast<int>(width), static_cast<int>(height));
  size_t pos = header.position();
  const auto truncated = [&](long row) {
    return Error{bad + "the file ends in scan line " + std::to_string(row + 1) + " of " +
                 std::to_string(height)};
  };
  std::vector<std::uint8_t> scanline(static_cast<size_t>(width) * 4);
  // Run-length encoding exists for widths 8..32767; other lines are always flat.
  const bool can_be_rle = width >= 8 && width <= 0x7fff;
  for (long y = 0; y < height; ++y) {
    const bool rle = can_be_rle && bytes.size() - pos >= 4 && bytes[pos] == 2 &&
                     bytes[pos + 1] == 2 && (bytes[pos + 2] & 0x80) == 0;
    if (rle) {
      const long length = (static_cast<long>(bytes[pos + 2]) << 8) | bytes[pos + 3];
      if (length != width) {
        return Error{bad + "scan line " + std::to_string(y + 1) + " says it is " +
                     std::to_string(length) + " pixels wide, the image " + std::to_string(width)};
      }
      pos += 4;
      // Each of the four components in turn: runs (count > 128: count - 128
      // copies of one byte) and dumps (count 1..128 literal bytes).
      for (int c = 0; c < 4; ++c) {
        long x = 0;
        while (x < width) {
          if (pos >= bytes.size()) return truncated(y);
          int count = bytes[pos++];
          const bool run = count > 128;
          if (run) count -= 128;
          if (count == 0 || count > width - x) {
            return Error{bad + "bad run length in scan line " + std::to_string(y + 1)};
          }
          if (bytes.size() - pos < (run ? 1u : static_cast<size_t>(count))) return truncated(y);
          for (int k = 0; k < count; ++k, ++x) {
            scanline[static_cast<size_t>(x) * 4 + static_cast<size_t>(c)] =
                run ? bytes[pos] : bytes[pos + static_cast<size_t>(k)];
          }
          pos += run ? 1u : static_cast<size_t>(count);
        }
      }
    } else {
      if (bytes.size() - pos < scanline.size()) return truncated(y);
      std::copy(bytes.begin() + static_cast<long>(pos),
                bytes.begin() + static_cast<long>(pos + scanline.size()), scanline.begin());
      pos += scanline.size();
      for (long x = 0; x < width; ++x) {
        const std::uint8_t* p = &scanline[static_cast<size_t>(x) * 4];
        if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
          return Error{bad + "old-style run-length encoding (scan line " + std::to_string(y + 1) +
                       ") is not supported"};
        }
      }
    }
    for (long x = 0; x < width; ++x) {
      image.at(static_cast<int>(x), static_cast<int>(y)) =
          decode_rgbe(&scanline[static_cast<size_t>(x) * 4], scale);
    }
  }
  return image;
}

}  // namespace atmosphere
