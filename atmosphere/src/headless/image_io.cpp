// Image files: PNG through stb (the implementations are compiled here, static, so
// they cannot clash with another copy of stb in a program), PFM by hand, and the
// dispatch by extension. OpenEXR is in image_io_exr.cpp, Radiance RGBE in
// image_io_hdr.cpp (whose encoder is stb's, reached through encode_rgbe_file
// below). Every write goes through write_file_atomically() (atomic_file_write.cpp).
#include "atmosphere/image_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#pragma GCC diagnostic pop

#include "atmosphere/text_input.h"
#include "headless/image_io_internal.h"

namespace atmosphere {
namespace {

// stb's write callback: appends to the std::vector<std::uint8_t> in `context`.
// Not inlined: inlined into stb's encoders with their constant sizes, GCC 12
// reports a false -Wstringop-overflow.
__attribute__((noinline)) void append_to_bytes(void* context, void* data, int size) {
  if (size <= 0) return;
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* begin = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), begin, begin + size);
}

}  // namespace

namespace image_io_detail {

Result<std::vector<std::uint8_t>> read_whole_file(const std::string& path, std::size_t max_bytes) {
  const auto too_large = [&](std::size_t read) {
    return Error{"cannot read '" + excerpt(path) + "': larger than the limit of " +
                 std::to_string(max_bytes) + " bytes for an image file (read " +
                 std::to_string(read) + " bytes before stopping)"};
  };
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) return too_large(0);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Error{"cannot read '" + path + "': " + std::strerror(errno)};
  }
  std::vector<std::uint8_t> bytes;
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  while (in) {
    const std::size_t at = bytes.size();
    bytes.resize(at + kChunk);
    in.read(reinterpret_cast<char*>(bytes.data() + at), static_cast<std::streamsize>(kChunk));
    bytes.resize(at + static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes) return too_large(bytes.size());
  }
  if (in.bad()) return Error{"cannot read '" + path + "': read error"};
  return bytes;
}

Status check_image(const std::string& path, const Image& image) {
  return check_image_size(path, image.width, image.height, image.pixels.size(), 1);
}

Status check_image_size(const std::string& path, int width, int height, size_t values,
                        int values_per_pixel) {
  if (width <= 0 || height <= 0) {
    return Error{"cannot write '" + path + "': the image is empty (" + std::to_string(width) + "x" +
                 std::to_string(height) + ")"};
  }
  const size_t need = static_cast<size_t>(width) * static_cast<size_t>(height) *
                      static_cast<size_t>(values_per_pixel);
  if (values != need) {
    return Error{"cannot write '" + path + "': the image holds " + std::to_string(values) +
                 " values where " + std::to_string(width) + "x" + std::to_string(height) +
                 " needs " + std::to_string(need)};
  }
  return Status::ok_status();
}

bool has_transparency(const Image& image) {
  return std::any_of(image.pixels.begin(), image.pixels.end(),
                     [](const glm::vec4& p) { return !(p.a >= 1.0f); });
}

std::vector<std::uint8_t> encode_rgbe_file(int width, int height, const std::vector<float>& rgb) {
  std::vector<std::uint8_t> bytes;
  if (rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) return bytes;
  if (stbi_write_hdr_to_func(append_to_bytes, &bytes, width, height, 3, rgb.data()) == 0)
    bytes.clear();
  return bytes;
}

}  // namespace image_io_detail

namespace {

using image_io_detail::check_image;
using image_io_detail::kMaxSide;
using image_io_detail::read_whole_file;

std::string base_name_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string lower_extension(const std::string& path) {
  const std::string base = base_name_of(path);
  const size_t dot = base.find_last_of('.');
  if (dot == std::string::npos || dot == 0) return "";
  std::string ext = base.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string extension_list() {
  std::string list;
  for (const std::string& ext : image_file_extensions()) {
    if (!list.empty()) list += ", ";
    list += ext;
  }
  return list;
}

void append_float_le(std::vector<std::uint8_t>& out, float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}

float read_float(const std::uint8_t* p, bool little_endian) {
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) {
    const int shift = little_endian ? 8 * i : 8 * (3 - i);
    bits |= static_cast<std::uint32_t>(p[i]) << shift;
  }
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::uint8_t encode_channel(double tone_mapped) {
  if (!std::isfinite(tone_mapped)) return 0;
  return to_srgb8(std::clamp(tone_mapped, 0.0, 1.0));
}

std::uint8_t encode_alpha(float alpha) {
  if (!std::isfinite(alpha)) return 0;
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(double{alpha}, 0.0, 1.0)));
}

}  // namespace

const std::vector<std::string>& image_file_extensions() {
  static const std::vector<std::string> extensions = {".png", ".pfm", ".exr", ".hdr"};
  return extensions;
}

bool has_image_file_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  const auto& known = image_file_extensions();
  return std::find(known.begin(), known.end(), ext) != known.end();
}

Srgb8Image encode_srgb8(const Image& image, double exposure, int channels) {
  channels = channels == 3 ? 3 : 4;
  Srgb8Image out(image.width, image.height, channels);
  const size_t count = std::min(
      image.pixels.size(), static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (size_t i = 0; i < count; ++i) {
    const glm::vec4& p = image.pixels[i];
    std::uint8_t* q = &out.pixels[i * static_cast<size_t>(channels)];
    if (p.a > 0.0f) {
      const glm::dvec3 mapped = tone_map(glm::dvec3(p.r, p.g, p.b), exposure);
      q[0] = encode_channel(mapped.r);
      q[1] = encode_channel(mapped.g);
      q[2] = encode_channel(mapped.b);
    } else {
      q[0] = q[1] = q[2] = 0;
    }
    if (channels == 4) q[3] = encode_alpha(p.a);
  }
  return out;
}

Status write_png(const std::string& path, const Srgb8Image& image) {
  if (image.channels < 1 || image.channels > 4) {
    return Error{"cannot write '" + path + "': a PNG has 1 to 4 channels, not " +
                 std::to_string(image.channels)};
  }
  const Status ok = image_io_detail::check_image_size(path, image.width, image.height,
                                                      image.pixels.size(), image.channels);
  if (!ok) return ok;
  std::vector<std::uint8_t> bytes;
  if (stbi_write_png_to_func(append_to_bytes, &bytes, image.width, image.height, image.channels,
                             image.pixels.data(), image.width * image.channels) == 0) {
    return Error{"cannot write '" + path + "': PNG encoding failed"};
  }
  return write_file_atomically(path, bytes);
}

Status write_png(const std::string& path, const Image& image, double exposure,
                 PngChannels channels) {
  const Status ok = check_image(path, image);
  if (!ok) return ok;
  if (!std::isfinite(exposure) || exposure <= 0.0) {
    return Error{"cannot write '" + path + "': exposure must be finite and > 0, not " +
                 std::to_string(exposure)};
  }
  int count = 4;
  if (channels == PngChannels::kRgb) {
    count = 3;
  } else if (channels == PngChannels::kAuto) {
    count = image_io_detail::has_transparency(image) ? 4 : 3;
  }
  return write_png(path, encode_srgb8(image, exposure, count));
}

Result<Srgb8Image> read_png(const std::string& path, int channels) {
  if (channels != 0 && channels != 3 && channels != 4) {
    return Error{"cannot read '" + path + "': channels must be 0, 3 or 4, not " +
                 std::to_string(channels)};
  }
  auto bytes = read_whole_file(path);
  if (!bytes) return Error{bytes.message()};
  if (bytes->size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    return Error{"cannot read '" + path + "': file too large"};
  }
  int width = 0, height = 0, in_file = 0;
  if (stbi_info_from_memory(bytes->data(), static_cast<int>(bytes->size()), &width, &height,
                            &in_file) == 0) {
    return Error{"cannot read '" + path + "': not a PNG (" + stbi_failure_reason() + ")"};
  }
  int wanted = channels;
  if (wanted == 0) wanted = (in_file == 2 || in_file == 4) ? 4 : 3;
  stbi_uc* data = stbi_load_from_memory(bytes->data(), static_cast<int>(bytes->size()), &width,
                                        &height, &in_file, wanted);
  if (data == nullptr) {
    return Error{"cannot read '" + path + "': " + stbi_failure_reason()};
  }
  Srgb8Image image(width, height, wanted);
  std::memcpy(image.pixels.data(), data, image.pixels.size());
  stbi_image_free(data);
  return image;
}

Status write_pfm(const std::string& path, const Image& image) {
  const Status ok = check_image(path, image);
  if (!ok) return ok;
  const std::string header =
      "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(header.size() + image.pixels.size() * 12);
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      const bool ray = p.a > 0.0f;
      append_float_le(bytes, ray ? p.r : 0.0f);
      append_float_le(bytes, ray ? p.g : 0.0f);
      append_float_le(bytes, ray ? p.b : 0.0f);
    }
  }
  return write_file_atomically(path, bytes);
}

Result<Image> read_pfm(const std::string& path) {
  auto loaded = read_whole_file(path);
  if (!loaded) return Error{loaded.message()};
  const std::vector<std::uint8_t>& bytes = *loaded;
  const std::string bad = "cannot read '" + path + "': not a valid PFM file: ";

  // The header: three whitespace-separated fields (magic, "W H", scale), then
  // exactly one whitespace character before the binary data.
  size_t pos = 0;
  auto skip_space = [&]() {
    while (pos < bytes.size() && std::isspace(bytes[pos])) ++pos;
  };
  auto token = [&]() {
    skip_space();
    std::string t;
    while (pos < bytes.size() && !std::isspace(bytes[pos]) && t.size() < 64) {
      t.push_back(static_cast<char>(bytes[pos++]));
    }
    return t;
  };
  const std::string magic = token();
  if (magic != "PF" && magic != "Pf") return Error{bad + "it does not start with PF or Pf"};
  const int channels = magic == "PF" ? 3 : 1;
  long width = 0, height = 0;
  double scale = 0.0;
  {
    const std::string w = token(), h = token(), s = token();
    char* end = nullptr;
    width = std::strtol(w.c_str(), &end, 10);
    if (w.empty() || *end != '\0') return Error{bad + "bad width '" + w + "'"};
    height = std::strtol(h.c_str(), &end, 10);
    if (h.empty() || *end != '\0') return Error{bad + "bad height '" + h + "'"};
    scale = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(scale) || scale == 0.0) {
      return Error{bad + "bad scale '" + s + "' (negative: little-endian, positive: big)"};
    }
  }
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    return Error{bad + "size " + std::to_string(width) + "x" + std::to_string(height) +
                 " outside 1.." + std::to_string(kMaxSide)};
  }
  if (pos >= bytes.size() || !std::isspace(bytes[pos])) {
    return Error{bad + "no whitespace after the header"};
  }
  ++pos;
  const size_t need = static_cast<size_t>(width) * static_cast<size_t>(height) * channels * 4;
  if (bytes.size() - pos < need) {
    return Error{bad + "it holds " + std::to_string(bytes.size() - pos) + " bytes of data where " +
                 std::to_string(need) + " are needed"};
  }
  const bool little_endian = scale < 0.0;
  Image image(static_cast<int>(width), static_cast<int>(height));
  const std::uint8_t* data = bytes.data() + pos;
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // rows are stored bottom to top
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = data + (static_cast<size_t>(row) * image.width + x) * channels * 4;
      glm::vec4& out = image.at(x, y);
      if (channels == 3) {
        out = glm::vec4(read_float(p, little_endian), read_float(p + 4, little_endian),
                        read_float(p + 8, little_endian), 1.0f);
      } else {
        const float v = read_float(p, little_endian);
        out = glm::vec4(v, v, v, 1.0f);
      }
    }
  }
  return image;
}

Status write_image(const std::string& path, const Image& image, double exposure) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return write_png(path, image, exposure);
  if (ext == ".pfm") return write_pfm(path, image);
  if (ext == ".exr") return write_exr(path, image);
  if (ext == ".hdr") return write_hdr(path, image);
  if (ext.empty()) {
    return Error{"cannot write '" + path +
                 "': the name has no image file extension; valid: " + extension_list()};
  }
  return Error{"cannot write '" + path + "': unknown image file extension '" + ext +
               "'; valid extensions: " + extension_list()};
}

Result<Image> read_png_linear(const std::string& path) {
  auto png = read_png(path, 4);
  if (!png) return Error{png.message()};
  Image image(png->width, png->height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = png->at(x, y);
      image.at(x, y) = glm::vec4(static_cast<float>(srgb_decode(p[0] / 255.0)),
                                 static_cast<float>(srgb_decode(p[1] / 255.0)),
                                 static_cast<float>(srgb_decode(p[2] / 255.0)),
                                 static_cast<float>(p[3] / 255.0));
    }
  }
  return image;
}

Result<Image> read_image(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return read_png_linear(path);
  if (ext == ".pfm") return read_pfm(path);
  if (ext == ".exr") return read_exr(path);
  if (ext == ".hdr") return read_hdr(path);
  return Error{"cannot read '" + path + "': " +
               (ext.empty() ? std::string("the name has no image file extension")
                            : "unknown image file extension '" + ext + "'") +
               "; valid: " + extension_list()};
}

}  // namespace atmosphere
