// OpenEXR files through the OpenEXR library (the format's reference
// implementation). Both directions go through memory streams: the encoded file is
// built in memory, then written with write_file_atomically(), and a file is read
// whole before decoding, so a truncated file is an error rather than a partial
// read. OpenEXR reports errors by exceptions; they are caught here and returned
// as values.
#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfTestFile.h>
#include <ImfVersion.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <vector>

#include "atmosphere/image_io.h"
#include "headless/image_io_internal.h"

namespace atmosphere {
namespace {

using image_io_detail::check_image;
using image_io_detail::kMaxSide;

// An OpenEXR output stream into a byte vector (OpenEXR seeks back to write the
// scan-line offset table, so this is a random-access buffer, not an append).
class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const size_t end = position_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<size_t>(n));
    position_ = end;
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t pos) override { position_ = static_cast<size_t>(pos); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
  size_t position_ = 0;
};

// An OpenEXR input stream over a file's bytes; reading past the end throws, as
// OpenEXR expects of a stream, which turns a truncated file into an error.
class MemoryIStream : public Imf::IStream {
 public:
  MemoryIStream(const std::string& name, const std::vector<std::uint8_t>& bytes)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || position_ + static_cast<size_t>(n) > bytes_.size()) {
      throw std::runtime_error("unexpected end of file");
    }
    std::memcpy(c, bytes_.data() + position_, static_cast<size_t>(n));
    position_ += static_cast<size_t>(n);
    return position_ < bytes_.size();
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t pos) override { position_ = static_cast<size_t>(pos); }

 private:
  const std::vector<std::uint8_t>& bytes_;
  size_t position_ = 0;
};

// Whether the channel list holds `name`, checking it is usable: an error message
// in `why` for a channel that exists but cannot be read as floats.
bool usable_channel(const Imf::ChannelList& channels, const char* name, std::string& why) {
  const Imf::Channel* channel = channels.findChannel(name);
  if (channel == nullptr) return false;
  if (channel->type != Imf::HALF && channel->type != Imf::FLOAT) {
    why = std::string("channel ") + name + " holds unsigned integers; half or float are valid";
    return false;
  }
  if (channel->xSampling != 1 || channel->ySampling != 1) {
    why = std::string("channel ") + name + " is subsampled; only full-resolution channels are read";
    return false;
  }
  return true;
}

std::string channel_names(const Imf::ChannelList& channels) {
  std::string names;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    if (!names.empty()) names += ", ";
    names += it.name();
  }
  return names.empty() ? "none" : names;
}

}  // namespace

Status write_exr(const std::string& path, const Image& image) {
  const Status ok = check_image(path, image);
  if (!ok) return ok;
  const bool alpha = image_io_detail::has_transparency(image);
  const int stride = alpha ? 4 : 3;
  // Interleaved floats, pixels without a ray zeroed (as PFM writes them).
  std::vector<float> values(image.pixels.size() * static_cast<size_t>(stride));
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    const bool ray = p.a > 0.0f;
    float* q = &values[i * static_cast<size_t>(stride)];
    q[0] = ray ? p.r : 0.0f;
    q[1] = ray ? p.g : 0.0f;
    q[2] = ray ? p.b : 0.0f;
    if (alpha) q[3] = ray ? p.a : 0.0f;
  }
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::addChromaticities(header, Imf::Chromaticities());  // Rec. 709 = sRGB primaries, D65
    Imf::addWhiteLuminance(header, 1.0f);                   // (1,1,1) is 1 cd m^-2
    const char* names[] = {"R", "G", "B", "A"};
    Imf::FrameBuffer frame;
    const size_t x_stride = sizeof(float) * static_cast<size_t>(stride);
    const size_t y_stride = x_stride * static_cast<size_t>(image.width);
    for (int c = 0; c < stride; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() + c),
                                        x_stride, y_stride));
    }
    MemoryOStream stream;
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    }  // the destructor completes the file (the offset table)
    return write_file_atomically(path, stream.bytes());
  } catch (const std::exception& e) {
    return Error{"cannot write '" + path + "': OpenEXR encoding failed: " + e.what()};
  }
}

Result<Image> read_exr(const std::string& path) {
  auto loaded = image_io_detail::read_whole_file(path);
  if (!loaded) return Error{loaded.message()};
  const std::vector<std::uint8_t>& bytes = *loaded;
  const std::string bad = "cannot read '" + path + "': not a valid OpenEXR file: ";
  if (bytes.size() < 4 || !Imf::isImfMagic(reinterpret_cast<const char*>(bytes.data()))) {
    return Error{bad + "it does not start with the OpenEXR magic number"};
  }
  try {
    MemoryIStream stream(path, bytes);
    Imf::InputFile file(stream);
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const long width = static_cast<long>(window.max.x) - window.min.x + 1;
    const long height = static_cast<long>(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
      return Error{bad + "data window " + std::to_string(width) + "x" + std::to_string(height) +
                   " outside 1.." + std::to_string(kMaxSide)};
    }
    const Imf::ChannelList& channels = header.channels();
    std::string why;
    const bool rgb = usable_channel(channels, "R", why) && usable_channel(channels, "G", why) &&
                     usable_channel(channels, "B", why);
    const bool grey = !rgb && why.empty() && usable_channel(channels, "Y", why);
    if (why.empty()) (void)usable_channel(channels, "A", why);  // only its type matters
    if (!why.empty()) return Error{bad + why};
    if (!rgb && !grey) {
      return Error{bad + "it has no R, G, B or Y channels (it has: " + channel_names(channels) +
                   ")"};
    }

    Image image(static_cast<int>(width), static_cast<int>(height));
    std::vector<float> values(image.pixels.size() * 4, 0.0f);
    const size_t x_stride = 4 * sizeof(float);
    const size_t y_stride = x_stride * static_cast<size_t>(width);
    Imf::FrameBuffer frame;
    auto add = [&](const char* name, int offset, double fill) {
      frame.insert(name, Imf::Slice::Make(Imf::FLOAT, values.data() + offset, window, x_stride,
                                          y_stride, 1, 1, fill));
    };
    if (rgb) {
      add("R", 0, 0.0);
      add("G", 1, 0.0);
      add("B", 2, 0.0);
    } else {
      add("Y", 0, 0.0);
    }
    add("A", 3, 1.0);  // a missing A channel is filled with 1
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      const float* v = &values[i * 4];
      image.pixels[i] = rgb ? glm::vec4(v[0], v[1], v[2], v[3]) : glm::vec4(v[0], v[0], v[0], v[3]);
    }
    return image;
  } catch (const std::exception& e) {
    return Error{bad + e.what()};
  }
}

}  // namespace atmosphere
