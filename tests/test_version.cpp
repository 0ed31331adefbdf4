// version.h and version(): the generated macros, the library's run-time version
// and CMake's project(VERSION) (passed in as ATMOSPHERE_PROJECT_VERSION*) agree.
#include <gtest/gtest.h>

#include <string>

#include "atmosphere/version.h"

namespace {

TEST(Version, HeaderMacrosAreTheProjectVersion) {
  EXPECT_EQ(ATMOSPHERE_VERSION_MAJOR, ATMOSPHERE_PROJECT_VERSION_MAJOR);
  EXPECT_EQ(ATMOSPHERE_VERSION_MINOR, ATMOSPHERE_PROJECT_VERSION_MINOR);
  EXPECT_EQ(ATMOSPHERE_VERSION_PATCH, ATMOSPHERE_PROJECT_VERSION_PATCH);
  EXPECT_STREQ(ATMOSPHERE_VERSION_STRING, ATMOSPHERE_PROJECT_VERSION);
  EXPECT_EQ(ATMOSPHERE_VERSION, ATMOSPHERE_PROJECT_VERSION_MAJOR * 10000 +
                                    ATMOSPHERE_PROJECT_VERSION_MINOR * 100 +
                                    ATMOSPHERE_PROJECT_VERSION_PATCH);
}

TEST(Version, LibraryVersionIsTheProjectVersion) {
  const atmosphere::Version version = atmosphere::version();
  EXPECT_EQ(version.major, ATMOSPHERE_PROJECT_VERSION_MAJOR);
  EXPECT_EQ(version.minor, ATMOSPHERE_PROJECT_VERSION_MINOR);
  EXPECT_EQ(version.patch, ATMOSPHERE_PROJECT_VERSION_PATCH);
  ASSERT_NE(version.string, nullptr);
  EXPECT_STREQ(version.string, ATMOSPHERE_PROJECT_VERSION);
}

TEST(Version, StringIsTheNumbers) {
  const atmosphere::Version version = atmosphere::version();
  EXPECT_EQ(std::string(version.string), std::to_string(version.major) + "." +
                                             std::to_string(version.minor) + "." +
                                             std::to_string(version.patch));
}

}  // namespace
