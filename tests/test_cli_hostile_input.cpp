// The tools against hostile input files (atmosphere/text_input.h's limits), run
// as a user runs them: JSON nested at any depth (parameter file, fog file, sweep
// spec), endless files (/dev/zero, a FIFO fed without end) and files over the
// size limit all exit 2 with a message naming the path and the limit; huge keys,
// values and numbers give messages whose every line stays short; a sweep's
// state and manifests are read with the same limits. The inputs are
// generated here (over-limit files are sparse), so the whole runs in seconds.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere/text_input.h"
#include "support/cli_test.h"
#include "support/message_lines.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere::kMaxExcerptChars;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
const std::string kNested =
    "nested too deeply (limit " + std::to_string(atmosphere::kMaxJsonNestingDepth) + ")";
const std::string kSpec =
    R"({"preset": "earth", "camera": "equirect", "size": "32x16", "axes": [{"field": "yaw_deg", "values": [0, 90]}]})";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t longest_line(const std::string& text) {
  size_t longest = 0;
  for (const auto& line : atmosphere::testing::lines_of(text)) {
    longest = std::max(longest, line.size());
  }
  return longest;
}

std::string nested_array(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// `text` with the first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class CliHostileInput : public atmosphere_test::CliTest {
 protected:
  CliHostileInput() : CliTest(kExe, "cli_hostile_input", "atmosphere-render is not built") {}

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(out(name), std::ios::binary) << text;
    return out(name);
  }
  // A file of `bytes` bytes that takes no disk space (its size is what counts).
  std::string sparse(const std::string& name, std::uintmax_t bytes) const {
    std::ofstream(out(name), std::ios::binary) << "{";
    fs::resize_file(out(name), bytes);
    return out(name);
  }
  // Runs the tool and prints how long it took (no timed assertion: the work is
  // bounded by construction).
  CommandResult timed(const std::string& what, const std::string& args) {
    const auto start = std::chrono::steady_clock::now();
    CommandResult r = run_tool(args);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << what << ": exit " << r.exit_code << ", " << s << " s, stderr " << r.err.size()
              << " bytes\n";
    return r;
  }
  CommandResult render_params(const std::string& what, const std::string& path) {
    return timed(what, "render --params " + shell_quote(path) + " --size 8x8 -o " +
                           shell_quote(out("sky.png")));
  }
  CommandResult sweep(const std::string& what, const std::string& spec) {
    return timed(what, "sweep " + shell_quote(spec) + " --dry-run");
  }
  std::string earth() const {
    return read_text(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/earth.json");
  }
  // earth.json with the value of bottom_radius_m replaced by `value`.
  std::string earth_radius(const std::string& value) const {
    return replaced(earth(), "\"bottom_radius_m\": 6360000.0", "\"bottom_radius_m\": " + value);
  }
};

TEST_F(CliHostileInput, NestingDeeperThanTheLimitExitsTwoAtAnyDepth) {
  for (size_t depth : {size_t{10000}, size_t{1000000}}) {
    const std::string n = std::to_string(depth);
    const std::string params = write("nested-" + n + ".json", earth_radius(nested_array(depth)));
    CommandResult r = render_params("params nested " + n, params);
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(params + ": arrays and objects " + kNested + " at line 2, column "),
              std::string::npos)
        << r.err.substr(0, 300);

    const std::string fog = write("fog-" + n + ".json",
                                  "{\"mode\": \"exp\", \"density_per_m\": " + nested_array(depth) +
                                      ", \"colour\": [1, 1, 1]}");
    r = timed("fog nested " + n, "render --fog-params " + shell_quote(fog) + " --size 8x8 -o " +
                                     shell_quote(out("f.png")));
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(fog + ": arrays and objects " + kNested), std::string::npos)
        << r.err.substr(0, 300);

    const std::string spec =
        write("spec-" + n + ".json", replaced(kSpec, "[0, 90]", nested_array(depth)));
    r = sweep("spec nested " + n, spec);
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(spec + ": arrays and objects " + kNested), std::string::npos)
        << r.err.substr(0, 300);
  }
  EXPECT_FALSE(fs::exists(out("sky.png")));
}

TEST_F(CliHostileInput, EndlessAndOversizedFilesExitTwoNamingTheLimit) {
  const std::string params_limit =
      "larger than the limit of 16 MiB (16777216 bytes) for a parameter file";
  CommandResult r = render_params("params /dev/zero", "/dev/zero");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot read parameter file \"/dev/zero\": " + params_limit + " (read "),
            std::string::npos)
      << r.err;
  r = timed("fog /dev/zero",
            "render --fog-params /dev/zero --size 8x8 -o " + shell_quote(out("f.png")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(params_limit), std::string::npos) << r.err;
  r = sweep("spec /dev/zero", "/dev/zero");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot read sweep spec \"/dev/zero\": larger than the limit of 64 MiB "
                       "(67108864 bytes) for a sweep spec (read "),
            std::string::npos)
      << r.err;

  // A FIFO whose writer would write 1 GB: the tool stops reading at the limit
  // (and the writer gets SIGPIPE).
  const std::string fifo = out("endless.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  r = atmosphere_test::run_command("(head -c 1000000000 /dev/zero > " + shell_quote(fifo) +
                                       " 2>/dev/null &); " + shell_quote(kExe) +
                                       " render --params " + shell_quote(fifo) + " --size 8x8 -o " +
                                       shell_quote(out("sky.png")),
                                   scratch_);
  std::cout << "params FIFO: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s\n";
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(params_limit + " (read "), std::string::npos) << r.err;

  // Files one byte over the limits.
  const std::string over = sparse("over.json", atmosphere::kMaxParameterFileBytes + 1);
  r = render_params("params 16 MiB + 1", over);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot read parameter file \"" + over + "\": " + params_limit +
                       " (it has 16777217 bytes)"),
            std::string::npos)
      << r.err;
  const std::string spec = sparse("over-spec.json", (std::uintmax_t{64} << 20) + 1);
  r = sweep("spec 64 MiB + 1", spec);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("for a sweep spec (it has 67108865 bytes)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("sky.png")));
}

// Each hostile case against the same errors with one-character keys and
// values: every line of the message may grow by at most `excerpts` excerpts (a
// key is quoted in its path and in the message).
struct Case {
  std::string what;
  std::string hostile;  // the file's text
  std::string small;    // the same errors with small keys and values
  size_t excerpts = 2;
};

TEST_F(CliHostileInput, HugeKeysAndValuesGiveShortMessages) {
  // 1 MB each (the library's test has the 10 MB key): an echo would make a
  // megabyte-long line.
  const std::string big(1 << 20, 'v');
  const std::string digits(1000000, '7');
  std::string array = "[0";
  while (array.size() < (1u << 20)) array += ",0";
  array += "]";
  const auto with_key = [&](const std::string& k) {
    return "{\"" + k + "\": 1," + earth().substr(earth().find('{') + 1);
  };
  const std::vector<Case> params = {
      {"params: a 1 MB unknown key", with_key(big), with_key("x")},
      {"params: a 1 MB top-level array", array, "[0]"},
      {"params: a 1 MB string for a number", earth_radius("\"" + big + "\""),
       earth_radius("\"x\"")},
      {"params: a million-digit number", earth_radius(digits), earth_radius("7e400")},
  };
  for (const Case& c : params) {
    const CommandResult small = render_params(c.what + " (small)", write("small.json", c.small));
    const CommandResult r = render_params(c.what, write("hostile.json", c.hostile));
    EXPECT_EQ(r.exit_code, 2) << c.what;
    EXPECT_EQ(small.exit_code, 2) << c.what;
    EXPECT_LE(longest_line(r.err), longest_line(small.err) + c.excerpts * kMaxExcerptChars)
        << c.what << ":\n"
        << r.err.substr(0, 400);
  }

  // The sweep spec: every key and string it reads, and its numbers; problems
  // that do not hide one another share a spec. `v` stands for the value.
  const auto spec = [&](const std::string& extra, const std::string& v) {
    std::string text = extra;
    for (size_t at = text.find('@'); at != std::string::npos; at = text.find('@', at + v.size())) {
      text.replace(at, 1, v);
    }
    return replaced(kSpec, "\"preset\": \"earth\"", "\"preset\": \"earth\", " + text);
  };
  const auto both = [&](const std::string& what, const std::string& extra, const std::string& v,
                        const std::string& small_v) {
    return Case{what, spec(extra, v), spec(extra, small_v)};
  };
  const auto axes = [&](const std::string& axes_json, const std::string& v,
                        const std::string& small_v) {
    const auto with = [&](const std::string& value) {
      std::string text = axes_json;
      for (size_t at = text.find('@'); at != std::string::npos;
           at = text.find('@', at + value.size())) {
        text.replace(at, 1, value);
      }
      return replaced(kSpec, "[{\"field\": \"yaw_deg\", \"values\": [0, 90]}]", text);
    };
    return Case{"spec: huge axes", with(v), with(small_v), 3};
  };
  const std::string s = "\"@\"";  // a string of the value
  std::vector<Case> specs = {
      both("spec: huge top-level keys and strings",
           "\"@\": 1, \"scene\": " + s + ", \"backend\": " + s + ", \"combine\": " + s +
               ", \"quality\": " + s + ", \"outputs\": [" + s +
               "], \"check\": {\"@\": 1, "
               "\"golden_format\": " +
               s + "}, \"contact_sheet\": {\"@\": 1}",
           big, "x"),
      both("spec: huge numbers and arrays",
           "\"fov_deg\": " + array + ", \"wavelengths\": " + digits +
               ", \"contact_sheet\": {\"columns\": " + array + "}",
           "", ""),
      {"spec: a 1 MB top-level array", array, "[0]"},
      both("spec: a 1 MB scattering_orders", "\"scattering_orders\": " + s, big, "x"),
      both("spec: a 1 MB array as the orders", "\"scattering_orders\": @", array, "[0]"),
      both("spec: a 1 MB threshold string", "\"check\": {\"thresholds\": " + s + "}", big, "x"),
      both("spec: a 1 MB threshold key", "\"check\": {\"thresholds\": {\"@\": 1}}", big, "x"),
      both("spec: a 1 MB threshold value", "\"check\": {\"thresholds\": {\"mean\": @}}", array,
           "[0]"),
      both("spec: a 1 MB fog path", "\"fog\": " + s, big, "x"),
      both("spec: a 1 MB params path", "\"params\": " + s, big, "x"),
      axes("[{\"field\": " + s +
               ", \"values\": [0]}, {\"field\": \"yaw_deg\", \"@\": 1, "
               "\"values\": [0, [@]]}, {\"field\": \"quality\", \"values\": [" +
               s + "]}]",
           big, "x"),
  };
  // The settings kSpec has: their values replaced.
  for (const char* field : {"camera", "size", "preset"}) {
    const std::string prefix = "\"" + std::string(field) + "\": \"";
    specs.push_back({std::string("spec: a 1 MB ") + field, replaced(kSpec, prefix, prefix + big),
                     replaced(kSpec, prefix, prefix + "x")});
  }
  for (const Case& c : specs) {
    const CommandResult small = sweep(c.what + " (small)", write("small-spec.json", c.small));
    const CommandResult r = sweep(c.what, write("hostile-spec.json", c.hostile));
    EXPECT_EQ(r.exit_code, 2) << c.what << "\n" << r.err.substr(0, 400);
    EXPECT_EQ(small.exit_code, 2) << c.what << "\n" << small.err;
    // The same problems, each line at most `excerpts` excerpts longer.
    EXPECT_EQ(atmosphere::testing::lines_of(r.err).size(),
              atmosphere::testing::lines_of(small.err).size())
        << c.what << "\n"
        << small.err;
    EXPECT_LE(longest_line(r.err), longest_line(small.err) + c.excerpts * kMaxExcerptChars)
        << c.what << ":\n"
        << r.err.substr(0, 400);
  }
}

// The files a sweep reads back: its directory's state (sweep.json) and the
// manifests --merge reads, nested too deeply or endless.
TEST_F(CliHostileInput, SweepStateAndManifestsAreReadWithTheLimits) {
  const std::string spec = write("spec.json", kSpec);
  fs::create_directories(out("deep"));
  write("deep/sweep.json", nested_array(100000));  // 200 KB, under the state's 1 MiB
  CommandResult r =
      timed("state nested", "sweep " + shell_quote(spec) + " -o " + shell_quote(out("deep")));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("holds a sweep of another spec (" + out("deep/sweep.json") +
                       ": arrays and objects " + kNested),
            std::string::npos)
      << r.err.substr(0, 400);

  fs::create_directories(out("endless"));
  fs::create_symlink("/dev/zero", out("endless/sweep.json"));
  r = timed("state /dev/zero", "sweep " + shell_quote(spec) + " -o " + shell_quote(out("endless")));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("larger than the limit of 1 MiB (1048576 bytes) for a sweep state (read "),
            std::string::npos)
      << r.err.substr(0, 400);

  // A manifest nested too deeply is skipped with a warning; the merge then
  // misses the points (exit 1), having rendered nothing.
  write("deep/manifest.json", "{\"points\": " + nested_array(1000000) + "}");
  r = timed("manifest nested",
            "sweep " + shell_quote(spec) + " --merge " + shell_quote(out("deep")));
  EXPECT_EQ(r.exit_code, 1) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("warning: " + out("deep/manifest.json") + ": arrays and objects " + kNested),
            std::string::npos)
      << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("; skipped"), std::string::npos) << r.err.substr(0, 400);
  EXPECT_LE(longest_line(r.err), 400u) << r.err.substr(0, 400);
}

}  // namespace
