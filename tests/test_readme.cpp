// The README's parameter example must stay a valid parameter file.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "atmosphere/params.h"

namespace atmosphere {
namespace {

TEST(Readme, JsonExamplesParseAndValidate) {
  std::ifstream in(std::string(ATMOSPHERE_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(in) << "README.md not found";
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  int blocks = 0;
  for (size_t at = readme.find("```json\n"); at != std::string::npos;
       at = readme.find("```json\n", at)) {
    const size_t begin = at + 8;
    const size_t end = readme.find("```", begin);
    ASSERT_NE(end, std::string::npos);
    const auto params = params_from_json(readme.substr(begin, end - begin), "README.md");
    EXPECT_TRUE(params.ok()) << params.message();
    ++blocks;
    at = end + 3;
  }
  EXPECT_GE(blocks, 1);
}

}  // namespace
}  // namespace atmosphere
