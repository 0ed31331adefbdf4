// Image files: PFM and OpenEXR round trips bit for bit, Radiance RGBE within its
// derived precision, PNGs read back as written, the display encoding (tone map +
// sRGB curve) of known values, read_image's dispatch, readers that reject damaged
// files naming them, and atomic writes that never leave a half-written file or a
// temporary behind, write through symbolic links, keep a file's permissions and
// refuse read-only files, directories and special files.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/image_io.h"
#include "headless/image_io_internal.h"

namespace atmosphere {
namespace {

namespace fs = std::filesystem;

// A fresh, empty directory for one test.
std::string test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / "image_io" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// An image whose values exercise the float format: zero, negative zero,
// subnormals, large and tiny values, and a per-pixel pattern.
Image test_image(int width, int height) {
  Image image(width, height);
  const float specials[] = {0.0f,
                            -0.0f,
                            std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::min(),
                            std::numeric_limits<float>::max(),
                            1.0e-30f,
                            3.14159265f,
                            -2.5f};
  int i = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x, ++i) {
      image.at(x, y) = glm::vec4(specials[i % 8], 1000.0f * static_cast<float>(x) + 0.1f,
                                 static_cast<float>(y) / 7.0f, 1.0f);
    }
  }
  return image;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// `read` has `written`'s size and colour bit for bit, and alpha 1 (a file
// without an alpha channel).
void expect_same_rgb_bits(const Image& read, const Image& written) {
  ASSERT_EQ(read.width, written.width);
  ASSERT_EQ(read.height, written.height);
  for (int y = 0; y < read.height; ++y) {
    for (int x = 0; x < read.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(same_bits(read.at(x, y)[c], written.at(x, y)[c]))
            << "pixel " << x << "," << y << " channel " << c;
      }
      EXPECT_EQ(read.at(x, y).a, 1.0f);
    }
  }
}

TEST(ImageIo, PfmRoundTripIsBitExact) {
  const std::string dir = test_dir();
  const Image image = test_image(7, 5);
  const std::string path = dir + "/image.pfm";
  const Status written = write_pfm(path, image);
  ASSERT_TRUE(written.ok()) << written.message();

  const std::vector<std::uint8_t> bytes = file_bytes(path);
  const std::string header = "PF\n7 5\n-1.0\n";
  ASSERT_EQ(bytes.size(), header.size() + 7 * 5 * 3 * 4);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + static_cast<long>(header.size())), header);
  // The first stored row is the bottom one, little-endian: pixel (0, 4)'s green.
  const float green = image.at(0, 4).g;
  std::uint32_t bits = 0;
  std::memcpy(&bits, &green, sizeof bits);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(bytes[header.size() + 4 + k], static_cast<std::uint8_t>(bits >> (8 * k)));
  }

  const Result<Image> read = read_pfm(path);
  ASSERT_TRUE(read.ok()) << read.message();
  expect_same_rgb_bits(*read, image);
}

TEST(ImageIo, PfmWritesPixelsWithoutARayAsBlack) {
  const std::string dir = test_dir();
  Image image(2, 1);
  image.at(0, 0) = glm::vec4(5.0f, 6.0f, 7.0f, 0.0f);
  image.at(1, 0) = glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);
  ASSERT_TRUE(write_pfm(dir + "/a.pfm", image).ok());
  const Result<Image> read = read_pfm(dir + "/a.pfm");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(read->at(1, 0), glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
}

TEST(ImageIo, ReadsBigEndianAndGreyPfm) {
  const std::string dir = test_dir();
  // 2x1 grey, big-endian (positive scale): 1.0f = 3f800000, -2.0f = c0000000.
  std::string bytes = "Pf\n2 1\n1.0\n";
  bytes += std::string("\x3f\x80\x00\x00", 4) + std::string("\xc0\x00\x00\x00", 4);
  write_bytes(dir + "/grey.pfm", bytes);
  const Result<Image> read = read_pfm(dir + "/grey.pfm");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->at(0, 0), glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  EXPECT_EQ(read->at(1, 0), glm::vec4(-2.0f, -2.0f, -2.0f, 1.0f));
}

// Reading an image is bounded as a parameter file is (item 3 of issue 11):
// stopped as soon as the limit is passed, on a device too.
TEST(ImageIo, ReadingIsBoundedWhileReading) {
  constexpr std::size_t kLimit = std::size_t{4} << 20;
  const auto zero = image_io_detail::read_whole_file("/dev/zero", kLimit);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.message().find("cannot read '/dev/zero': larger than the limit of 4194304 bytes "
                                "for an image file (read 5242880 bytes before stopping)"),
            std::string::npos)
      << zero.message();
  const std::string path = test_dir() + "/limit.bin";
  write_bytes(path, std::string(kLimit, 'x'));
  const auto at_limit = image_io_detail::read_whole_file(path, kLimit);
  ASSERT_TRUE(at_limit.ok()) << at_limit.message();
  EXPECT_EQ(at_limit->size(), kLimit);
  // A regular file over the limit is refused from its size, unread.
  const auto over = image_io_detail::read_whole_file(path, kLimit - 1);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.message().find("(read 0 bytes before stopping)"), std::string::npos)
      << over.message();
}

TEST(ImageIo, RejectsBadPfm) {
  const std::string dir = test_dir();
  write_bytes(dir + "/magic.pfm", "P6\n1 1\n255\nabc");
  write_bytes(dir + "/short.pfm", "PF\n2 2\n-1.0\n" + std::string(12, '\0'));
  write_bytes(dir + "/size.pfm", "PF\n0 2\n-1.0\n");
  write_bytes(dir + "/scale.pfm", "PF\n1 1\n0\n" + std::string(12, '\0'));
  for (const char* name : {"magic", "short", "size", "scale"}) {
    const Result<Image> read = read_pfm(dir + "/" + name + ".pfm");
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_NE(read.message().find("not a valid PFM"), std::string::npos) << read.message();
  }
  const Result<Image> missing = read_pfm(dir + "/missing.pfm");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("missing.pfm"), std::string::npos) << missing.message();
}

// Encoded values computed here from the definitions: tone map 1 - exp(-e L), then
// the IEC 61966-2-1 curve, rounded to 8 bits.
TEST(ImageIo, ToneMapAndSrgbEncodingOfKnownValues) {
  const double exposure = 2.0e-4;
  Image image(5, 1);
  const double half = std::log(2.0) / exposure;                     // tone maps to 0.5
  const double linear_segment = -std::log(1.0 - 0.002) / exposure;  // tone maps to 0.002
  image.at(0, 0) =
      glm::vec4(0.0f, static_cast<float>(half), static_cast<float>(linear_segment), 1.0f);
  image.at(1, 0) = glm::vec4(1.0e30f, -5.0f, std::nanf(""), 1.0f);
  image.at(2, 0) = glm::vec4(1.0e6f, 1.0e6f, 1.0e6f, 0.0f);  // no ray: black, transparent
  image.at(3, 0) = glm::vec4(static_cast<float>(half), 0.0f, 0.0f, 0.5f);
  image.at(4, 0) = glm::vec4(static_cast<float>(half), 0.0f, 0.0f, 1.0f);

  const Srgb8Image encoded = encode_srgb8(image, exposure, 4);
  ASSERT_EQ(encoded.channels, 4);
  // 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536 -> 187.52 -> 188.
  const auto expected_half =
      static_cast<int>(std::lround(255.0 * (1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055)));
  EXPECT_EQ(expected_half, 188);
  const std::uint8_t* p = encoded.at(0, 0);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], expected_half);
  EXPECT_EQ(p[2], 7);  // 12.92 * 0.002 * 255 = 6.59
  EXPECT_EQ(p[3], 255);
  p = encoded.at(1, 0);
  EXPECT_EQ(p[0], 255);  // saturates
  EXPECT_EQ(p[1], 0);    // negative clamps to 0
  EXPECT_EQ(p[2], 0);    // NaN encodes as 0
  p = encoded.at(2, 0);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 0);
  EXPECT_EQ(p[3], 0);
  EXPECT_EQ(encoded.at(3, 0)[3], 128);  // round(127.5)
  EXPECT_EQ(encoded.at(3, 0)[0], expected_half);

  const Srgb8Image rgb = encode_srgb8(image, exposure, 3);
  ASSERT_EQ(rgb.channels, 3);
  ASSERT_EQ(rgb.pixels.size(), 5u * 3u);
  EXPECT_EQ(rgb.at(4, 0)[0], expected_half);
}

TEST(ImageIo, PngIsWrittenAndReadBack) {
  const std::string dir = test_dir();
  Image image(6, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      image.at(x, y) =
          glm::vec4(1000.0f * static_cast<float>(x), 3000.0f * static_cast<float>(y), 500.0f, 1.0f);
    }
  }
  const std::string rgb_path = dir + "/rgb.png";
  const Status written = write_png(rgb_path, image, kDefaultExposure);
  ASSERT_TRUE(written.ok()) << written.message();
  const Result<Srgb8Image> read = read_png(rgb_path);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->width, 6);
  EXPECT_EQ(read->height, 4);
  EXPECT_EQ(read->channels, 3);  // every pixel opaque: RGB
  EXPECT_EQ(read->pixels, encode_srgb8(image, kDefaultExposure, 3).pixels);

  // A transparent pixel makes it RGBA; that pixel is black with alpha 0.
  image.at(2, 1).a = 0.0f;
  const std::string rgba_path = dir + "/rgba.png";
  ASSERT_TRUE(write_png(rgba_path, image, kDefaultExposure).ok());
  const Result<Srgb8Image> rgba = read_png(rgba_path);
  ASSERT_TRUE(rgba.ok()) << rgba.message();
  ASSERT_EQ(rgba->channels, 4);
  EXPECT_EQ(rgba->pixels, encode_srgb8(image, kDefaultExposure, 4).pixels);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(rgba->at(2, 1)[c], 0);
  EXPECT_EQ(rgba->at(3, 1)[3], 255);

  // Forced channel counts.
  ASSERT_TRUE(write_png(dir + "/forced.png", image, kDefaultExposure, PngChannels::kRgb).ok());
  EXPECT_EQ(read_png(dir + "/forced.png")->channels, 3);
  EXPECT_EQ(read_png(dir + "/forced.png", 4)->channels, 4);
}

TEST(ImageIo, Srgb8PngIsWrittenAsItIs) {
  const std::string dir = test_dir();
  Srgb8Image image(3, 2, 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>(37 * i + 11);
  }
  ASSERT_TRUE(write_png(dir + "/srgb8.png", image).ok());
  const Result<Srgb8Image> read = read_png(dir + "/srgb8.png");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->channels, 4);
  EXPECT_EQ(read->pixels, image.pixels);

  Srgb8Image wrong(3, 2, 3);
  wrong.pixels.pop_back();
  EXPECT_FALSE(write_png(dir + "/wrong.png", wrong).ok());
  EXPECT_FALSE(fs::exists(dir + "/wrong.png"));
}

TEST(ImageIo, WriteImageChoosesByExtension) {
  const std::string dir = test_dir();
  const Image image = test_image(4, 3);
  ASSERT_TRUE(write_image(dir + "/a.png", image).ok());
  ASSERT_TRUE(write_image(dir + "/b.PFM", image).ok());
  ASSERT_TRUE(write_image(dir + "/c.Exr", image).ok());
  ASSERT_TRUE(write_image(dir + "/d.hdr", image).ok());
  const std::vector<std::uint8_t> png = file_bytes(dir + "/a.png");
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  const std::vector<std::uint8_t> pfm = file_bytes(dir + "/b.PFM");
  EXPECT_EQ(std::string(pfm.begin(), pfm.begin() + 3), "PF\n");
  const std::vector<std::uint8_t> exr = file_bytes(dir + "/c.Exr");
  ASSERT_GE(exr.size(), 4u);
  EXPECT_EQ(std::vector<std::uint8_t>(exr.begin(), exr.begin() + 4),
            (std::vector<std::uint8_t>{0x76, 0x2f, 0x31, 0x01}));  // the OpenEXR magic
  const std::vector<std::uint8_t> hdr = file_bytes(dir + "/d.hdr");
  EXPECT_EQ(std::string(hdr.begin(), hdr.begin() + 11), "#?RADIANCE\n");
  EXPECT_TRUE(has_image_file_extension("x.EXR"));
  EXPECT_TRUE(has_image_file_extension("x.hdr"));
  EXPECT_TRUE(has_image_file_extension("x/y.Png"));
  EXPECT_FALSE(has_image_file_extension("x.png/y"));

  for (const char* name : {"c.jpg", "d", "e.png.txt"}) {
    const Status bad = write_image(dir + "/" + name, image);
    ASSERT_FALSE(bad.ok()) << name;
    for (const char* ext : {".png", ".pfm", ".exr", ".hdr"}) {
      EXPECT_NE(bad.message().find(ext), std::string::npos) << bad.message();
    }
  }
  EXPECT_EQ(entries(dir).size(), 4u);
}

TEST(ImageIo, WritingIntoAMissingDirectoryFailsAndLeavesNothing) {
  const std::string dir = test_dir();
  const std::string missing = dir + "/no/such/dir";
  for (const std::string& name :
       {missing + "/sky.png", missing + "/sky.pfm", missing + "/sky.exr", missing + "/sky.hdr"}) {
    const Status status = write_image(name, test_image(2, 2));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find(name), std::string::npos) << status.message();
    EXPECT_NE(status.message().find("does not exist"), std::string::npos) << status.message();
  }
  EXPECT_FALSE(fs::exists(dir + "/no"));
  EXPECT_TRUE(entries(dir).empty());
}

TEST(ImageIo, AFailedWriteLeavesNoTemporaryFile) {
  const std::string dir = test_dir();
  // The destination is a directory: the temporary file is written, the rename
  // fails, and the temporary must be gone.
  const std::vector<std::string> taken = {"taken.exr", "taken.hdr", "taken.pfm", "taken.png"};
  for (const std::string& name : taken) {
    fs::create_directory(dir + "/" + name);
    const Status status = write_image(dir + "/" + name, test_image(9, 3));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find(name), std::string::npos) << status.message();
    EXPECT_TRUE(fs::is_empty(dir + "/" + name));
  }
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, taken);

  // An empty image is refused before anything is created.
  EXPECT_FALSE(write_png(dir + "/empty.png", Image()).ok());
  EXPECT_FALSE(write_pfm(dir + "/empty.pfm", Image()).ok());
  EXPECT_FALSE(write_exr(dir + "/empty.exr", Image()).ok());
  EXPECT_FALSE(write_hdr(dir + "/empty.hdr", Image()).ok());
  EXPECT_EQ(entries(dir).size(), 4u);
}

TEST(ImageIo, OverwritingReplacesTheFileWhole) {
  const std::string dir = test_dir();
  const std::string path = dir + "/sky.pfm";
  ASSERT_TRUE(write_pfm(path, test_image(8, 8)).ok());
  ASSERT_TRUE(write_pfm(path, test_image(2, 1)).ok());
  const Result<Image> read = read_pfm(path);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->width, 2);
  EXPECT_EQ(read->height, 1);
  EXPECT_EQ(file_bytes(path).size(), std::string("PF\n2 1\n-1.0\n").size() + 2 * 12);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"sky.pfm"});
}

TEST(ImageIo, OverwritingAnExrOrHdrReplacesTheFileWhole) {
  const std::string dir = test_dir();
  for (const std::string name : {"sky.exr", "sky.hdr"}) {
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(write_image(path, test_image(32, 16)).ok());
    ASSERT_TRUE(write_image(path, test_image(3, 2)).ok());
    const Result<Image> read = read_image(path);
    ASSERT_TRUE(read.ok()) << read.message();
    EXPECT_EQ(read->width, 3);
    EXPECT_EQ(read->height, 2);
  }
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"sky.exr", "sky.hdr"}));
}

TEST(ImageIo, ExrRoundTripIsBitExact) {
  const std::string dir = test_dir();
  const Image image = test_image(7, 5);  // every pixel opaque: an RGB file
  const std::string path = dir + "/image.exr";
  const Status written = write_exr(path, image);
  ASSERT_TRUE(written.ok()) << written.message();
  const Result<Image> read = read_exr(path);
  ASSERT_TRUE(read.ok()) << read.message();
  expect_same_rgb_bits(*read, image);
}

TEST(ImageIo, ExrStoresAlphaWhenAPixelHasNoRay) {
  const std::string dir = test_dir();
  Image image = test_image(4, 3);
  image.at(1, 1) = glm::vec4(5.0f, 6.0f, 7.0f, 0.0f);  // no ray: written as 0 everywhere
  image.at(2, 1).a = 0.25f;                            // fractional alpha kept as it is
  ASSERT_TRUE(write_exr(dir + "/a.exr", image).ok());
  const Result<Image> read = read_exr(dir + "/a.exr");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->at(1, 1), glm::vec4(0.0f));
  EXPECT_EQ(read->at(2, 1), image.at(2, 1));
  EXPECT_EQ(read->at(0, 0), image.at(0, 0));
  EXPECT_EQ(read->at(3, 2), image.at(3, 2));
}

// Writes an EXR the library never writes itself: the given channels, all of one
// type, each channel k of pixel i holding (i + 1) * (k + 1) / 4.
void write_custom_exr(const std::string& path, int width, int height,
                      const std::vector<std::string>& channels, Imf::PixelType type,
                      Imath::V2i origin = Imath::V2i(0, 0)) {
  Imf::Header header(Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(width - 1, height - 1)),
                     Imath::Box2i(origin, origin + Imath::V2i(width - 1, height - 1)));
  Imf::FrameBuffer frame;
  static std::vector<std::vector<char>> storage;  // outlives the write below
  storage.assign(channels.size(), std::vector<char>(static_cast<size_t>(width) * height * 4));
  for (size_t k = 0; k < channels.size(); ++k) {
    header.channels().insert(channels[k], Imf::Channel(type));
    for (int i = 0; i < width * height; ++i) {
      const float value = static_cast<float>(i + 1) * static_cast<float>(k + 1) / 4.0f;
      char* slot = storage[k].data() + static_cast<size_t>(i) * 4;
      if (type == Imf::HALF) {
        const half h(value);
        std::memcpy(slot, &h, sizeof h);
      } else if (type == Imf::FLOAT) {
        std::memcpy(slot, &value, sizeof value);
      } else {
        const auto u = static_cast<std::uint32_t>(i);
        std::memcpy(slot, &u, sizeof u);
      }
    }
    frame.insert(channels[k],
                 Imf::Slice::Make(type, storage[k].data(), header.dataWindow(), 4, 4 * width));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

TEST(ImageIo, ReadsHalfGreyAndOffsetExrFiles) {
  const std::string dir = test_dir();
  // Half RGBA (values k * (i + 1) / 4 are exact in half): alpha from the file.
  write_custom_exr(dir + "/half.exr", 3, 2, {"R", "G", "B", "A"}, Imf::HALF);
  const Result<Image> half_image = read_exr(dir + "/half.exr");
  ASSERT_TRUE(half_image.ok()) << half_image.message();
  EXPECT_EQ(half_image->at(0, 0), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  EXPECT_EQ(half_image->at(2, 1), glm::vec4(1.5f, 3.0f, 4.5f, 6.0f));
  // Float grey: R = G = B = Y, alpha 1; a data window away from the origin.
  write_custom_exr(dir + "/grey.exr", 2, 2, {"Y"}, Imf::FLOAT, Imath::V2i(-5, 7));
  const Result<Image> grey = read_exr(dir + "/grey.exr");
  ASSERT_TRUE(grey.ok()) << grey.message();
  ASSERT_EQ(grey->width, 2);
  EXPECT_EQ(grey->at(1, 0), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(grey->at(1, 1), glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  // Extra layers are ignored.
  write_custom_exr(dir + "/layers.exr", 1, 1, {"B", "G", "R", "Z"}, Imf::FLOAT);
  const Result<Image> layers = read_exr(dir + "/layers.exr");
  ASSERT_TRUE(layers.ok()) << layers.message();
  EXPECT_EQ(layers->at(0, 0), glm::vec4(0.75f, 0.5f, 0.25f, 1.0f));
  // read_image dispatches by extension.
  const Result<Image> dispatched = read_image(dir + "/half.exr");
  ASSERT_TRUE(dispatched.ok()) << dispatched.message();
  EXPECT_EQ(dispatched->pixels, half_image->pixels);
}

TEST(ImageIo, RejectsBadExr) {
  const std::string dir = test_dir();
  write_bytes(dir + "/magic.exr", "PF\n1 1\n-1.0\n" + std::string(12, '\0'));
  write_custom_exr(dir + "/uint.exr", 2, 2, {"R", "G", "B"}, Imf::UINT);
  write_custom_exr(dir + "/depth.exr", 2, 2, {"Z"}, Imf::FLOAT);
  ASSERT_TRUE(write_exr(dir + "/whole.exr", test_image(64, 32)).ok());
  const std::vector<std::uint8_t> whole = file_bytes(dir + "/whole.exr");
  for (const size_t keep : {whole.size() / 2, whole.size() - 1, size_t{40}}) {
    write_bytes(dir + "/cut" + std::to_string(keep) + ".exr",
                std::string(whole.begin(), whole.begin() + static_cast<long>(keep)));
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"magic", "magic number"},
      {"uint", "unsigned integers"},
      {"depth", "it has: Z"},
      {"cut" + std::to_string(whole.size() / 2), ""},
      {"cut" + std::to_string(whole.size() - 1), ""},
      {"cut40", ""}};
  for (const auto& [name, why] : cases) {
    const std::string path = dir + "/" + name + ".exr";
    const Result<Image> read = read_exr(path);
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_NE(read.message().find(path), std::string::npos) << read.message();
    EXPECT_NE(read.message().find("not a valid OpenEXR file"), std::string::npos) << read.message();
    EXPECT_NE(read.message().find(why), std::string::npos) << read.message();
  }
  const Result<Image> missing = read_exr(dir + "/missing.exr");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("missing.exr"), std::string::npos) << missing.message();
}

// The bound on one channel's RGBE error, from how the two ends code it. stb's
// writer takes e from frexp(max(r, g, b)) (2^(e-1) <= max < 2^e) and stores the
// mantissa m = trunc(v * 256 / 2^e) in 8 bits, computing v * 256 / 2^e in float
// (error below 256 * 2^-23 = 2^-15 of a step). read_hdr decodes (m + 0.5) * step,
// step = 2^e / 256, the centre of m's interval, so |decoded - v| <= (0.5 + 2^-15)
// steps, plus the decoded value's rounding to float (2^-24 relative).
double rgbe_bound(const glm::vec4& pixel, float value) {
  const float largest = std::max({pixel.r, pixel.g, pixel.b});
  if (largest < 1.0e-32f) return 0.0;  // stored as exact zero
  int e = 0;
  (void)std::frexp(largest, &e);
  const double step = std::ldexp(1.0, e - 8);
  return (0.5 + std::ldexp(1.0, -15)) * step + std::ldexp(std::fabs(double{value}), -24);
}

TEST(ImageIo, HdrRoundTripIsWithinTheRgbeBound) {
  const std::string dir = test_dir();
  // Widths 40 (run-length encoded scan lines) and 5 (flat ones: RLE needs 8+).
  for (const int width : {40, 5}) {
    Image image(width, 6);
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < width; ++x) {
        const float scale = std::pow(10.0f, static_cast<float>(y) - 2.0f);  // 0.01 .. 1000
        image.at(x, y) = glm::vec4(scale * (1.0f + 0.37f * static_cast<float>(x)),
                                   scale * 0.5f * static_cast<float>(x % 3), scale * 0.001f, 1.0f);
      }
    }
    image.at(0, 0) = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    image.at(1, 0) = glm::vec4(3.0e4f, 3.0e4f, 3.0e4f, 1.0f);  // a run in RLE files
    image.at(2, 0) = glm::vec4(3.0e4f, 3.0e4f, 3.0e4f, 1.0f);
    image.at(3, 0) = glm::vec4(3.0e4f, 3.0e4f, 3.0e4f, 1.0f);
    const std::string path = dir + "/sky" + std::to_string(width) + ".hdr";
    const Status written = write_hdr(path, image);
    ASSERT_TRUE(written.ok()) << written.message();
    const Result<Image> read = read_hdr(path);
    ASSERT_TRUE(read.ok()) << read.message();
    ASSERT_EQ(read->width, width);
    ASSERT_EQ(read->height, 6);
    double worst = 0.0;  // the largest error as a fraction of its bound
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < width; ++x) {
        const glm::vec4& want = image.at(x, y);
        const glm::vec4& got = read->at(x, y);
        EXPECT_EQ(got.a, 1.0f);
        for (int c = 0; c < 3; ++c) {
          const double bound = rgbe_bound(want, want[c]);
          const double error = std::fabs(double{got[c]} - want[c]);
          EXPECT_LE(error, bound) << "pixel " << x << "," << y << " channel " << c;
          if (bound > 0.0) worst = std::max(worst, error / bound);
        }
      }
    }
    EXPECT_EQ(read->at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    // The bound is not loose: some channel comes close to it.
    EXPECT_GT(worst, 0.5) << "width " << width;
  }
}

TEST(ImageIo, HdrWritesWhatRgbeCannotHoldAsZeroOrTheLargest) {
  const std::string dir = test_dir();
  Image image(4, 1);
  image.at(0, 0) = glm::vec4(-1.0f, 2.0f, std::nanf(""), 1.0f);
  image.at(1, 0) = glm::vec4(std::numeric_limits<float>::infinity(), 1.0f, 1.0f, 1.0f);
  image.at(2, 0) = glm::vec4(4.0f, 4.0f, 4.0f, 0.0f);  // no ray
  image.at(3, 0) = glm::vec4(std::numeric_limits<float>::max(), 0.0f, 0.0f, 1.0f);
  ASSERT_TRUE(write_hdr(dir + "/a.hdr", image).ok());
  const Result<Image> read = read_hdr(dir + "/a.hdr");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_LT(read->at(0, 0).r, 0.01f);  // half a step of 2 at most
  EXPECT_NEAR(read->at(0, 0).g, 2.0f, 2.0f / 256.0f);
  EXPECT_LT(read->at(0, 0).b, 0.01f);
  // Infinity is written as 0, which decodes to half a step: the pixel's largest is
  // 1 = 0.5 * 2^1, so e = 1 and the step is 2^1 / 256.
  EXPECT_EQ(read->at(1, 0).r, 0.5f * 2.0f / 256.0f);
  EXPECT_NEAR(read->at(1, 0).g, 1.0f, 1.0f / 256.0f);
  EXPECT_EQ(read->at(2, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_NEAR(read->at(3, 0).r / kRgbeLargest, 1.0, 1.0 / 256.0);
}

TEST(ImageIo, HdrHonoursTheExposureLine) {
  const std::string dir = test_dir();
  Image image(2, 1);
  image.at(0, 0) = glm::vec4(8.0f, 4.0f, 2.0f, 1.0f);  // exact in RGBE but for the half step
  image.at(1, 0) = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
  ASSERT_TRUE(write_hdr(dir + "/one.hdr", image).ok());
  std::vector<std::uint8_t> bytes = file_bytes(dir + "/one.hdr");
  std::string text(bytes.begin(), bytes.end());
  const size_t line = text.find("EXPOSURE=");
  ASSERT_NE(line, std::string::npos);
  text.replace(line, text.find('\n', line) - line, "EXPOSURE=2\nEXPOSURE=0.25");
  write_bytes(dir + "/half.hdr", text);
  const Result<Image> one = read_hdr(dir + "/one.hdr");
  const Result<Image> scaled = read_hdr(dir + "/half.hdr");
  ASSERT_TRUE(one.ok()) << one.message();
  ASSERT_TRUE(scaled.ok()) << scaled.message();
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(scaled->at(0, 0)[c], one->at(0, 0)[c] * 2.0f);  // divided by 2 * 0.25
  }
}

TEST(ImageIo, RejectsBadHdr) {
  const std::string dir = test_dir();
  ASSERT_TRUE(write_hdr(dir + "/whole.hdr", test_image(16, 4)).ok());
  const std::vector<std::uint8_t> whole_bytes = file_bytes(dir + "/whole.hdr");
  const std::string whole(whole_bytes.begin(), whole_bytes.end());
  const size_t data = whole.find("+X 16\n") + 6;
  ASSERT_LT(data, whole.size());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = whole;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  write_bytes(dir + "/magic.hdr", "PF\n1 1\n-1.0\n" + std::string(12, '\0'));
  write_bytes(dir + "/xyze.hdr", replaced("32-bit_rle_rgbe", "32-bit_rle_xyze"));
  write_bytes(dir + "/flipped.hdr", replaced("-Y 4 +X 16", "+Y 4 +X 16"));
  write_bytes(dir + "/exposure.hdr", replaced("EXPOSURE=          1.0", "EXPOSURE=-1.0"));
  write_bytes(dir + "/header.hdr", whole.substr(0, 30));
  write_bytes(dir + "/cut.hdr", whole.substr(0, whole.size() - 1));
  write_bytes(dir + "/nodata.hdr", whole.substr(0, data));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"magic", "#?"},
      {"xyze", "FORMAT=32-bit_rle_xyze"},
      {"flipped", "orientation"},
      {"exposure", "exposure"},
      {"header", "header has no end"},
      {"cut", "the file ends in scan line 4 of 4"},
      {"nodata", "the file ends in scan line 1 of 4"}};
  for (const auto& [name, why] : cases) {
    const std::string path = dir + "/" + name + ".hdr";
    const Result<Image> read = read_hdr(path);
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_NE(read.message().find(path), std::string::npos) << read.message();
    EXPECT_NE(read.message().find("not a valid Radiance HDR file"), std::string::npos)
        << read.message();
    EXPECT_NE(read.message().find(why), std::string::npos) << read.message();
  }
}

TEST(ImageIo, ReadImageDecodesPngToDisplayLinearValues) {
  const std::string dir = test_dir();
  Srgb8Image png(3, 1, 4);
  const std::uint8_t values[] = {0, 10, 128, 255, 255, 188, 7, 128, 40, 41, 42, 0};
  std::copy(std::begin(values), std::end(values), png.pixels.begin());
  ASSERT_TRUE(write_png(dir + "/a.png", png).ok());
  const Result<Image> read = read_image(dir + "/a.png");
  ASSERT_TRUE(read.ok()) << read.message();
  ASSERT_EQ(read->width, 3);
  for (int x = 0; x < 3; ++x) {
    for (int c = 0; c < 3; ++c) {
      const std::uint8_t v = values[x * 4 + c];
      EXPECT_FLOAT_EQ(read->at(x, 0)[c], static_cast<float>(srgb_decode(v / 255.0)));
      EXPECT_EQ(to_srgb8(read->at(x, 0)[c]), v);  // the curve inverts the encoding
    }
    EXPECT_FLOAT_EQ(read->at(x, 0).a, static_cast<float>(values[x * 4 + 3] / 255.0));
  }
  EXPECT_EQ(read->at(0, 0).r, 0.0f);
  EXPECT_EQ(read->at(1, 0).r, 1.0f);

  ASSERT_TRUE(write_pfm(dir + "/b.pfm", test_image(2, 2)).ok());
  const Result<Image> pfm = read_image(dir + "/b.PFM");
  ASSERT_FALSE(pfm.ok());  // a missing file, named
  EXPECT_NE(pfm.message().find("b.PFM"), std::string::npos) << pfm.message();
  EXPECT_TRUE(read_image(dir + "/b.pfm").ok());
  const Result<Image> unknown = read_image(dir + "/b.jpg");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find(".exr"), std::string::npos) << unknown.message();
}

// The permission bits of `path` (not following a link).
mode_t mode_of(const std::string& path) {
  struct stat info {};
  EXPECT_EQ(::lstat(path.c_str(), &info), 0) << path;
  return info.st_mode & 07777;
}

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }
std::string text_of(const std::string& path) {
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  return {bytes.begin(), bytes.end()};
}

TEST(AtomicWrite, WritesThroughALinkToItsTargetAndKeepsTheLink) {
  const std::string dir = test_dir();
  fs::create_directory(dir + "/elsewhere");
  write_bytes(dir + "/elsewhere/sky.png", "old");
  fs::create_symlink("elsewhere/sky.png", dir + "/link.png");  // relative, as ln -s makes it
  ASSERT_TRUE(write_file_atomically(dir + "/link.png", bytes_of("new")).ok());
  EXPECT_TRUE(fs::is_symlink(dir + "/link.png"));
  EXPECT_EQ(fs::read_symlink(dir + "/link.png"), "elsewhere/sky.png");
  EXPECT_EQ(text_of(dir + "/elsewhere/sky.png"), "new");
  // No temporary file beside the link or beside the target.
  EXPECT_EQ(entries(dir).size(), 2u);
  EXPECT_EQ(entries(dir + "/elsewhere"), std::vector<std::string>{"sky.png"});

  // The image writers go the same way.
  ASSERT_TRUE(write_pfm(dir + "/link.png", test_image(3, 2)).ok());
  EXPECT_TRUE(fs::is_symlink(dir + "/link.png"));
  const Result<Image> read = read_pfm(dir + "/elsewhere/sky.png");
  ASSERT_TRUE(read.ok()) << read.message();
  expect_same_rgb_bits(*read, test_image(3, 2));
}

TEST(AtomicWrite, FollowsAChainOfLinksAndCreatesADanglingLinksTarget) {
  const std::string dir = test_dir();
  fs::create_directory(dir + "/a");
  fs::create_directory(dir + "/b");
  write_bytes(dir + "/b/final.json", "{}");
  // first -> a/second (relative to dir) -> ../b/final.json (relative to a/), and one absolute.
  fs::create_symlink("../b/final.json", dir + "/a/second");
  fs::create_symlink("a/second", dir + "/first");
  fs::create_symlink(dir + "/first", dir + "/absolute");
  ASSERT_TRUE(write_file_atomically(dir + "/absolute", bytes_of("chained")).ok());
  EXPECT_EQ(text_of(dir + "/b/final.json"), "chained");
  for (const std::string link : {"/absolute", "/first", "/a/second"}) {
    EXPECT_TRUE(fs::is_symlink(dir + link)) << link;
  }
  EXPECT_EQ(entries(dir + "/b"), std::vector<std::string>{"final.json"});

  // A dangling link: its target is created, the link kept.
  fs::create_symlink("b/new.png", dir + "/dangling");
  ASSERT_TRUE(write_file_atomically(dir + "/dangling", bytes_of("created")).ok());
  EXPECT_TRUE(fs::is_symlink(dir + "/dangling"));
  EXPECT_EQ(text_of(dir + "/b/new.png"), "created");

  // A dangling link into a missing directory, and a loop: errors naming the path.
  fs::create_symlink("no/such/dir/x.png", dir + "/nowhere");
  const Status nowhere = write_file_atomically(dir + "/nowhere", bytes_of("x"));
  ASSERT_FALSE(nowhere.ok());
  EXPECT_NE(nowhere.message().find("nowhere"), std::string::npos) << nowhere.message();
  EXPECT_NE(nowhere.message().find("does not exist"), std::string::npos) << nowhere.message();
  fs::create_symlink("loop2", dir + "/loop1");
  fs::create_symlink("loop1", dir + "/loop2");
  const Status loop = write_file_atomically(dir + "/loop1", bytes_of("x"));
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.message().find("loop1"), std::string::npos) << loop.message();
  EXPECT_TRUE(fs::is_symlink(dir + "/loop1"));
  EXPECT_EQ(entries(dir).size(), 8u);  // a, b and six links: no temporary file
}

TEST(AtomicWrite, RefusesAReadOnlyFileAndLeavesItUntouched) {
  const std::string dir = test_dir();
  const std::string path = dir + "/kept.png";
  write_bytes(path, "precious");
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const Status status = write_image(path, test_image(2, 2));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(path), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("read-only"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("chmod u+w"), std::string::npos) << status.message();
  EXPECT_EQ(text_of(path), "precious");
  EXPECT_EQ(mode_of(path), 0444u);
  // Through a link too: the link's own mode (0777) does not count, its target's does.
  fs::create_symlink("kept.png", dir + "/link.png");
  const Status linked = write_image(dir + "/link.png", test_image(2, 2));
  ASSERT_FALSE(linked.ok());
  EXPECT_NE(linked.message().find("a link to"), std::string::npos) << linked.message();
  EXPECT_EQ(text_of(path), "precious");
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"kept.png", "link.png"}));
}

TEST(AtomicWrite, KeepsTheReplacedFilesPermissionBits) {
  const std::string dir = test_dir();
  const std::string path = dir + "/shared.pfm";
  for (const mode_t mode : {0600u, 0640u, 0664u, 0755u}) {
    write_bytes(path, "old");
    ASSERT_EQ(::chmod(path.c_str(), mode), 0);
    ASSERT_TRUE(write_pfm(path, test_image(2, 2)).ok());
    EXPECT_EQ(mode_of(path), mode) << std::oct << mode;
    EXPECT_TRUE(read_pfm(path).ok());
  }
  // A new file gets the umask's default: 0666 less the umask.
  const mode_t umask_now = ::umask(022);
  ASSERT_TRUE(write_pfm(dir + "/new.pfm", test_image(2, 2)).ok());
  ::umask(umask_now);
  EXPECT_EQ(mode_of(dir + "/new.pfm"), 0644u);
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"new.pfm", "shared.pfm"}));
}

TEST(AtomicWrite, RefusesDirectoriesSpecialFilesAndStdout) {
  const std::string dir = test_dir();
  fs::create_directory(dir + "/folder.png");
  const Status folder = write_file_atomically(dir + "/folder.png", bytes_of("x"));
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.message().find("is a directory"), std::string::npos) << folder.message();
  EXPECT_TRUE(fs::is_empty(dir + "/folder.png"));

  ASSERT_EQ(::mkfifo((dir + "/pipe.png").c_str(), 0644), 0);
  const Status fifo = write_file_atomically(dir + "/pipe.png", bytes_of("x"));
  ASSERT_FALSE(fifo.ok());
  EXPECT_NE(fifo.message().find("is a FIFO"), std::string::npos) << fifo.message();
  EXPECT_TRUE(fs::is_fifo(dir + "/pipe.png"));

  const Status device = write_file_atomically("/dev/null", bytes_of("x"));
  ASSERT_FALSE(device.ok());
  EXPECT_NE(device.message().find("character device"), std::string::npos) << device.message();
  EXPECT_TRUE(fs::is_character_file("/dev/null"));

  const Status dash = write_file_atomically("-", bytes_of("x"));
  ASSERT_FALSE(dash.ok());
  EXPECT_NE(dash.message().find("not stdout"), std::string::npos) << dash.message();
  EXPECT_FALSE(fs::exists("-"));

  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"folder.png", "pipe.png"}));
}

TEST(AtomicWrite, AReadOnlyDirectoryIsAClearErrorWithNothingLeft) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may create files in a read-only directory";
  const std::string dir = test_dir();
  fs::create_directory(dir + "/locked");
  fs::permissions(dir + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
  const Status status = write_file_atomically(dir + "/locked/sky.png", bytes_of("x"));
  fs::permissions(dir + "/locked", fs::perms::owner_all);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cannot create a file in the directory"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("Permission denied"), std::string::npos) << status.message();
  EXPECT_TRUE(fs::is_empty(dir + "/locked"));
}

}  // namespace
}  // namespace atmosphere
