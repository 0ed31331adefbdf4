// `atmosphere-render bench`: the run-time-versus-error sweep over the quality
// knobs (bench.h), written as CSV, markdown, a Pareto plot (PNG, gnuplot) and,
// with --json, the table the library ships (atmosphere/data/quality_table.json).
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/quality_presets.h"
#include "bench.h"
#include "bench_report.h"
#include "cli_common.h"
#include "commands.h"

namespace atmosphere_render {
namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  bool quick = false;
  std::string out_dir = ".";
  std::string csv;
  std::string markdown;
  std::string plot;
  bool no_plot = false;
  std::string json;
  std::string reference_cache;
  // Hidden, for the tool's own tests: a smaller frame and suite.
  std::string frame_size = "1280x720";
  std::string suite;
};

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string directory_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

bool is_directory(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

atmosphere::Status write_text(const std::string& path, const std::string& text) {
  return atmosphere::write_file_atomically(path,
                                           std::vector<std::uint8_t>(text.begin(), text.end()));
}

int run_bench_command(CLI::App& app, BenchArgs& args) {
  const std::string cmd = "bench";
  auto usage = [&](const std::string& message) { return usage_error(cmd, message); };

  // The suite and the frame.
  SuiteSize suite_size = args.quick ? SuiteSize::kQuick : SuiteSize::kFull;
  if (!args.suite.empty()) {
    if (args.suite == "full") {
      suite_size = SuiteSize::kFull;
    } else if (args.suite == "quick") {
      suite_size = SuiteSize::kQuick;
    } else if (args.suite == "tiny") {
      suite_size = SuiteSize::kTiny;
    } else {
      return usage("--suite: unknown suite '" + args.suite + "'; valid: full, quick, tiny");
    }
  }
  auto frame = parse_size(args.frame_size, "--frame-size");
  if (!frame) return usage(frame.message());

  // The outputs: every name checked before the sweep, which takes minutes.
  if (args.no_plot && app.count("--plot") > 0) {
    return usage("--plot and --no-plot are mutually exclusive");
  }
  const std::string out_dir = args.out_dir.empty() ? "." : args.out_dir;
  auto in_out_dir = [&](const std::string& given, const char* name) {
    return given.empty() ? (fs::path(out_dir) / name).string() : given;
  };
  const std::string csv = in_out_dir(args.csv, "bench.csv");
  const std::string markdown = in_out_dir(args.markdown, "bench.md");
  const std::string views = in_out_dir("", "bench_views.csv");
  const std::string plot = args.no_plot ? "" : in_out_dir(args.plot, "bench.png");
  if (!plot.empty() && !ends_with(lower(plot), ".png")) {
    return usage("--plot: '" + plot + "' must end in .png (the plot is a PNG image)");
  }
  std::vector<std::pair<std::string, std::string>> outputs = {
      {"--csv", csv}, {"--markdown", markdown}, {"the per-view CSV", views}};
  if (!plot.empty()) outputs.emplace_back("--plot", plot);
  if (!args.json.empty()) outputs.emplace_back("--json", args.json);
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      std::error_code ec_i, ec_j;
      const fs::path a = fs::weakly_canonical(outputs[i].second, ec_i);
      const fs::path b = fs::weakly_canonical(outputs[j].second, ec_j);
      if (outputs[i].second == outputs[j].second || (!ec_i && !ec_j && a == b)) {
        return usage(outputs[j].first + " and " + outputs[i].first + " name the same file '" +
                     outputs[i].second + "'; give each output its own name");
      }
    }
  }
  if (!is_directory(out_dir)) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec || !is_directory(out_dir)) {
      return runtime_error(cmd, "cannot make the output directory '" + out_dir +
                                    "': " + (ec ? ec.message() : std::string("not a directory")));
    }
  }
  for (const auto& [flag, path] : outputs) {
    if (fs::is_directory(path)) {
      return runtime_error(cmd, flag + ": '" + path + "' is a directory; give a file name");
    }
    const std::string directory = directory_of(path);
    if (!is_directory(directory)) {
      return runtime_error(
          cmd, "cannot write '" + path + "': the directory '" + directory + "' does not exist");
    }
  }
  if (!plot.empty() && find_gnuplot().empty()) {
    return runtime_error(cmd,
                         "gnuplot is not installed, and the Pareto plot needs it (Debian: "
                         "apt-get install gnuplot-nox; scripts/setup.sh installs it); or pass "
                         "--no-plot");
  }
  if (!args.reference_cache.empty() && !is_directory(args.reference_cache)) {
    std::error_code ec;
    fs::create_directories(args.reference_cache, ec);
    if (ec || !is_directory(args.reference_cache)) {
      return runtime_error(
          cmd, "--reference-cache: cannot make the directory '" + args.reference_cache + "'");
    }
  }

  BenchOptions options;
  options.configs = bench_configs(args.quick);
  options.suite = bench_suite(suite_size);
  options.frame_width = frame->width;
  options.frame_height = frame->height;
  options.reference_cache = args.reference_cache;
  options.log = [](const std::string& line) { std::cerr << "bench: " << line << "\n"; };
  const std::string suite_name = suite_size == SuiteSize::kFull    ? "full"
                                 : suite_size == SuiteSize::kQuick ? "quick"
                                                                   : "tiny";
  std::cerr << "bench: " << options.configs.size() << " configurations, " << options.suite.size()
            << " views (" << suite_name << " suite), frames " << args.frame_size << "\n";

  auto result = run_bench(options);
  if (!result) return runtime_error(cmd, result.message());

  std::vector<atmosphere::QualityMeasurement> rows;
  for (const BenchRow& row : result->rows) rows.push_back(row.measured);
  const std::string size_text = std::to_string(frame->width) + "x" + std::to_string(frame->height);
  for (const auto& [path, text] : std::vector<std::pair<std::string, std::string>>{
           {csv, bench_csv(*result)},
           {markdown, bench_markdown(*result, size_text, suite_name)},
           {views, bench_views_csv(*result)}}) {
    if (atmosphere::Status s = write_text(path, text); !s) return runtime_error(cmd, s.message());
    std::cout << "wrote " << path << "\n";
  }
  if (!args.json.empty()) {
    if (atmosphere::Status s = write_text(args.json, atmosphere::quality_table_to_json(rows)); !s) {
      return runtime_error(cmd, s.message());
    }
    std::cout << "wrote " << args.json << "\n";
  }
  if (!plot.empty()) {
    const std::string title = "atmosphere-render bench: " + size_text + " demo scene, " +
                              suite_name + " suite, " + std::to_string(rows.size()) +
                              " configurations";
    if (atmosphere::Status s = write_pareto_plot(plot, *result, title); !s) {
      return runtime_error(cmd, s.message());
    }
    std::cout << "wrote " << plot << "\n";
  }
  char summary[128];
  std::snprintf(summary, sizeof summary, "%zu configurations in %.0f s (reference %.0f s)\n",
                rows.size(), result->total_seconds, result->reference_seconds);
  std::cout << summary;
  return kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& parent) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* app = parent.add_subcommand(
      "bench",
      "Measure run time against error over the quality knobs (GL backend) and write a CSV, "
      "a markdown table and a Pareto plot");
  app->add_flag("--quick", args->quick,
                "A reduced sweep: the presets and the default over a small suite (minutes)");
  app->add_option("--out-dir", args->out_dir,
                  "Directory for the outputs not named otherwise (bench.csv, bench.md, "
                  "bench.png, bench_views.csv); made if missing")
      ->capture_default_str();
  app->add_option("--csv", args->csv, "The rows as CSV (default: OUT_DIR/bench.csv)");
  app->add_option("--markdown", args->markdown,
                  "The presets, the Pareto front, the targets and every row as markdown "
                  "(default: OUT_DIR/bench.md)");
  app->add_option("--plot", args->plot,
                  "The Pareto plot, time against error on log axes, PNG via gnuplot "
                  "(default: OUT_DIR/bench.png)");
  app->add_flag("--no-plot", args->no_plot, "Write no plot (no gnuplot needed)");
  app->add_option("--json", args->json,
                  "The rows as a JSON array (the form of the library's "
                  "atmosphere/data/quality_table.json)");
  app->add_option("--reference-cache", args->reference_cache,
                  "Directory that keeps the reference images between runs, keyed by their "
                  "inputs (clear it when the reference integrator changes)");
  // For the tool's tests: a tiny frame and suite keep a run to seconds.
  app->add_option("--frame-size", args->frame_size)->group("");
  app->add_option("--suite", args->suite)->group("");
  return Command{app, [app, args] { return run_bench_command(*app, *args); }};
}

}  // namespace atmosphere_render
