// Image files: PFM round trips bit for bit, PNGs read back as written, the
// display encoding (tone map + sRGB curve) of known values, and atomic writes that
// never leave a half-written file or a temporary behind.
#include <gtest/gtest.h>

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

#include "atmosphere/image_io.h"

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
  ASSERT_EQ(read->width, 7);
  ASSERT_EQ(read->height, 5);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(same_bits(read->at(x, y)[c], image.at(x, y)[c]))
            << "pixel " << x << "," << y << " channel " << c;
      }
      EXPECT_EQ(read->at(x, y).a, 1.0f);
    }
  }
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
  const std::vector<std::uint8_t> png = file_bytes(dir + "/a.png");
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  const std::vector<std::uint8_t> pfm = file_bytes(dir + "/b.PFM");
  EXPECT_EQ(std::string(pfm.begin(), pfm.begin() + 3), "PF\n");
  EXPECT_TRUE(has_image_file_extension("x/y.Png"));
  EXPECT_FALSE(has_image_file_extension("x.png/y"));

  for (const char* name : {"c.jpg", "d", "e.png.txt"}) {
    const Status bad = write_image(dir + "/" + name, image);
    ASSERT_FALSE(bad.ok()) << name;
    EXPECT_NE(bad.message().find(".png"), std::string::npos) << bad.message();
    EXPECT_NE(bad.message().find(".pfm"), std::string::npos) << bad.message();
  }
  EXPECT_EQ(entries(dir).size(), 2u);
}

TEST(ImageIo, WritingIntoAMissingDirectoryFailsAndLeavesNothing) {
  const std::string dir = test_dir();
  const std::string missing = dir + "/no/such/dir";
  for (const std::string& name : {missing + "/sky.png", missing + "/sky.pfm"}) {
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
  fs::create_directory(dir + "/taken.png");
  fs::create_directory(dir + "/taken.pfm");
  for (const std::string& name : {dir + "/taken.png", dir + "/taken.pfm"}) {
    const Status status = write_image(name, test_image(3, 3));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find(name), std::string::npos) << status.message();
  }
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"taken.pfm", "taken.png"}));
  EXPECT_TRUE(fs::is_empty(dir + "/taken.png"));

  // An empty image is refused before anything is created.
  EXPECT_FALSE(write_png(dir + "/empty.png", Image()).ok());
  EXPECT_FALSE(write_pfm(dir + "/empty.pfm", Image()).ok());
  EXPECT_EQ(entries(dir).size(), 2u);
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

}  // namespace
}  // namespace atmosphere
