// `atmosphere-render bench`, run as a user runs it: bad input exits with 2 (or 1
// for an output that cannot be written) before any measuring, with a message
// naming what is wrong, and leaves no file behind; `bench --quick` (here over the
// hidden tiny frame and suite, seconds instead of minutes) writes CSV, markdown,
// the per-view CSV, the Pareto plot and JSON, with exactly the documented keys,
// one row per configuration, and no temporary file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/quality_presets.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
// The hidden test-sized run: 64x36 frames, one sky view and one scene view.
const std::string kTiny = " --frame-size 64x36 --suite tiny";

class CliBench : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kExe.empty()) GTEST_SKIP() << "atmosphere-render is not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / "cli_bench" / info->name()).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  CommandResult bench(const std::string& args) {
    return atmosphere_test::run_command(shell_quote(kExe) + " bench " + args, dir_ + ".scratch");
  }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      names.push_back(fs::relative(e.path(), dir_).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

const std::vector<std::string> kKeys = {"config",
                                        "quality",
                                        "default",
                                        "frame_ms",
                                        "empty_pass_ms",
                                        "ratio",
                                        "tables_ms",
                                        "mean_luminance_error",
                                        "p99_luminance_error",
                                        "mean_ciede2000",
                                        "p99_ciede2000"};

TEST_F(CliBench, BadInputIsAUsageErrorAndWritesNothing) {
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::string o = " --out-dir " + shell_quote(out("o"));
  const Case cases[] = {
      {"--plot " + shell_quote(out("plot.jpg")) + o, "must end in .png"},
      {"--no-plot --plot " + shell_quote(out("p.png")) + o, "mutually exclusive"},
      {"--csv " + shell_quote(out("a")) + " --markdown " + shell_quote(out("a")) + o,
       "name the same file"},
      {"--json " + shell_quote(out("o/bench.csv")) + o, "name the same file"},
      {"--suite huge" + o, "unknown suite 'huge'"},
      {"--frame-size 0x36" + o, "--frame-size"},
      {"--frobnicate" + o, "frobnicate"},
      {"--quick extra" + o, "extra"},
  };
  for (const Case& c : cases) {
    const CommandResult r = bench(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(entries().empty()) << c.args;
  }
}

TEST_F(CliBench, AnOutputThatCannotBeWrittenFailsBeforeMeasuring) {
  const CommandResult r = bench("--quick" + kTiny + " --out-dir " + shell_quote(out("o")) +
                                " --json " + shell_quote(out("missing/t.json")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the directory '" + out("missing") + "' does not exist"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("reference 1/"), std::string::npos) << "it measured first:\n" << r.err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"o"}));  // the out dir is made, empty
  const CommandResult dir = bench("--quick" + kTiny + " --out-dir " + shell_quote(out("o")) +
                                  " --csv " + shell_quote(out("o")));
  EXPECT_EQ(dir.exit_code, 1) << dir.err;
  EXPECT_NE(dir.err.find("is a directory"), std::string::npos) << dir.err;
}

TEST_F(CliBench, QuickWritesEveryFileWithTheDocumentedKeys) {
  const CommandResult r =
      bench("--quick" + kTiny + " --out-dir " + shell_quote(out("run")) + " --json " +
            shell_quote(out("table.json")) + " --markdown " + shell_quote(out("table.md")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"run", "run/bench.csv", "run/bench.png",
                                                 "run/bench_views.csv", "table.json", "table.md"}));

  // The configurations: the default and the presets, each once.
  std::vector<std::string> expected_configs = {atmosphere::to_string(atmosphere::RenderQuality{})};
  for (const std::string& name : atmosphere::quality_preset_names()) {
    const std::string c = atmosphere::to_string(atmosphere::quality_preset(name).value());
    if (std::find(expected_configs.begin(), expected_configs.end(), c) == expected_configs.end()) {
      expected_configs.push_back(c);
    }
  }

  // JSON: an array of objects with exactly the keys.
  const nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(read_text(out("table.json")), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << read_text(out("table.json"));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), expected_configs.size());
  int defaults = 0;
  std::vector<std::string> presets;
  for (size_t i = 0; i < j.size(); ++i) {
    const nlohmann::ordered_json& row = j[i];
    std::vector<std::string> keys;
    for (const auto& [key, value] : row.items()) keys.push_back(key);
    EXPECT_EQ(keys, kKeys) << row.dump();
    EXPECT_EQ(row["config"], expected_configs[i]);
    ASSERT_TRUE(row["quality"].is_string() || row["quality"].is_null()) << row.dump();
    if (row["quality"].is_string()) presets.push_back(row["quality"]);
    ASSERT_TRUE(row["default"].is_boolean());
    defaults += row["default"].get<bool>() ? 1 : 0;
    for (size_t k = 3; k < kKeys.size(); ++k) {
      ASSERT_TRUE(row[kKeys[k]].is_number()) << kKeys[k] << ": " << row.dump();
      EXPECT_GE(row[kKeys[k]].get<double>(), 0.0) << kKeys[k];
    }
    EXPECT_GT(row["frame_ms"].get<double>(), 0.0);
    EXPECT_GT(row["empty_pass_ms"].get<double>(), 0.0);
    EXPECT_NEAR(row["ratio"].get<double>(),
                row["frame_ms"].get<double>() / row["empty_pass_ms"].get<double>(),
                2e-3 * row["ratio"].get<double>());
    EXPECT_LE(row["tables_ms"].get<double>(), row["frame_ms"].get<double>());
    EXPECT_GT(row["p99_ciede2000"].get<double>(), 0.0);
  }
  EXPECT_EQ(defaults, 1);
  std::sort(presets.begin(), presets.end());
  EXPECT_EQ(presets, (std::vector<std::string>{"default", "fast", "high"}));
  // ... which the library reads as its own table.
  const auto parsed = atmosphere::parse_quality_table_json(read_text(out("table.json")));
  ASSERT_TRUE(parsed.ok()) << parsed.message();

  // CSV: the same columns, one row per configuration.
  const std::vector<std::string> csv = lines_of(read_text(out("run/bench.csv")));
  ASSERT_EQ(csv.size(), 1 + expected_configs.size());
  std::string header;
  for (const std::string& k : kKeys) header += (header.empty() ? "" : ",") + k;
  EXPECT_EQ(csv[0], header);
  for (size_t i = 1; i < csv.size(); ++i) {
    EXPECT_EQ(std::count(csv[i].begin(), csv[i].end(), ','), 10) << csv[i];
    EXPECT_EQ(csv[i].rfind(expected_configs[i - 1] + ",", 0), 0u) << csv[i];
  }
  // The per-view CSV: every configuration on both views.
  EXPECT_EQ(lines_of(read_text(out("run/bench_views.csv"))).size(),
            1 + 2 * expected_configs.size());

  // Markdown: the tables, every configuration in the full one.
  const std::string md = read_text(out("table.md"));
  EXPECT_NE(md.find("| config | preset | ratio | frame ms | tables ms | mean dL | p99 dL | "
                    "mean dE00 | p99 dE00 | front |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### Targets, on the library default"), std::string::npos) << md;
  for (const std::string& c : expected_configs) {
    EXPECT_NE(md.find("| `" + c + "` |"), std::string::npos) << c;
  }
  EXPECT_NE(md.find("**fast**"), std::string::npos) << md;

  // The plot is a PNG.
  const auto png = atmosphere::read_png(out("run/bench.png"));
  ASSERT_TRUE(png.ok()) << png.message();
  EXPECT_GT(png->width, 600);

  // Progress went to stderr, the files to stdout.
  EXPECT_NE(r.out.find("wrote " + out("table.json")), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("config 1/"), std::string::npos) << r.err;
}

}  // namespace
