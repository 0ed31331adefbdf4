// The fixture of the tests that drive a tool (atmosphere-render, atmosphere-demo):
// each test gets its own empty directory, ATMOSPHERE_TEST_OUTPUT_DIR/<group>/<test
// name>, and a scratch directory beside it for the captured stderr.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "support/run_command.h"

namespace atmosphere_test {

// The reference backend with few wavelengths and quadrature nodes: well under a
// second per small render.
inline const std::string kFastReferenceFlags =
    " --backend reference --wavelengths 8 --view-samples 48 --shadow-samples 24 --threads 2";

class CliTest : public ::testing::Test {
 protected:
  // `exe`: the tool's path (empty when it is not built: the test is skipped, and
  // `missing` says why).
  CliTest(std::string exe, std::string group, std::string missing)
      : exe_(std::move(exe)), group_(std::move(group)), missing_(std::move(missing)) {}

  void SetUp() override {
    if (exe_.empty()) GTEST_SKIP() << missing_;
    namespace fs = std::filesystem;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / group_ / info->name()).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scratch_ = dir_ + ".scratch";
  }

  // Runs the tool with `args` (a shell command line's arguments, quoted as needed),
  // after `prefix` (e.g. "xvfb-run ... " or "env -u DISPLAY "), with its stdout
  // captured or redirected to `stdout_path` (run_command).
  CommandResult run_tool(const std::string& args, const std::string& prefix = "",
                         const std::string& stdout_path = "") {
    return run_command(prefix + shell_quote(exe_) + " " + args, scratch_, stdout_path);
  }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  // The names in the test's directory, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      names.push_back(e.path().filename());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string exe_;
  std::string group_;
  std::string missing_;
  std::string dir_;
  std::string scratch_;
};

}  // namespace atmosphere_test
