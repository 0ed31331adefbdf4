// `atmosphere-render compare REFERENCE TEST`: two image files compared with the
// snapshot check's statistics and thresholds (snapshot_check.h), the statistics
// printed; exit 0 when the thresholds hold, 3 when the images differ (sizes and
// view-ray masks included), 2 for usage errors, 1 when the report or the diff
// image cannot be written.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "snapshot_check.h"

namespace atmosphere_render {
namespace {

struct CompareArgs {
  std::string reference;
  std::string test;
  std::string thresholds;
  std::string report;
  std::string diff;
  double exposure = atmosphere::kDefaultExposure;
};

int run_compare(CLI::App& app, const CompareArgs& args) {
  const std::string cmd = "compare";
  auto usage = [&](const std::string& message) { return usage_error(cmd, message); };

  SnapshotThresholds thresholds;
  if (app.count("--thresholds") > 0) {
    auto parsed = parse_snapshot_thresholds(args.thresholds);
    if (!parsed) return usage("--thresholds: " + parsed.message());
    thresholds = *parsed;
  }
  if (atmosphere::Status s = check_positive("--exposure", args.exposure, "cd^-1 m^2"); !s) {
    return usage(s.message());
  }
  if (!args.diff.empty() && !holds_display_values(args.diff)) {
    return usage("--diff '" + args.diff + "': the diff image is a PNG (FILE.png)");
  }
  if (!args.report.empty() && args.report == args.diff) {
    return usage("--report and --diff name the same file '" + args.report + "'");
  }

  atmosphere::Result<atmosphere::Image> reference = atmosphere::read_image(args.reference);
  if (!reference) return usage("REFERENCE: " + reference.message());
  atmosphere::Result<atmosphere::Image> test = atmosphere::read_image(args.test);
  if (!test) return usage("TEST: " + test.message());

  // A PNG holds display values: a float image compared with one is first made
  // into the PNG it would be at --exposure.
  const bool display = holds_display_values(args.reference) || holds_display_values(args.test);
  for (auto* image : {&reference, &test}) {
    const std::string& path = image == &reference ? args.reference : args.test;
    if (!display || holds_display_values(path)) continue;
    *image = as_stored(image->value(), ".png", args.exposure);
    if (!*image) return runtime_error(cmd, image->message());
  }

  const SnapshotOutcome outcome =
      compare_snapshot_images(args.test, *test, *reference, display, thresholds);
  SnapshotOutcome reported = outcome;
  reported.golden_path = args.reference;

  int status = outcome.passed() ? kExitOk : kExitImagesDiffer;
  if (!args.diff.empty()) {
    if (outcome.size_mismatch) {
      std::cerr << "atmosphere-render compare: note: no diff image: the sizes differ\n";
    } else if (atmosphere::Status s = atmosphere::write_png(
                   args.diff, snapshot_diff_image(*test, *reference, thresholds.p99));
               !s) {
      status = runtime_error(cmd, "--diff: " + s.message());
    } else {
      reported.diff_path = args.diff;
    }
  }
  std::cout << snapshot_report_text({reported}, thresholds);
  if (!args.report.empty()) {
    const std::string json = snapshot_report_json({reported}, thresholds);
    if (atmosphere::Status s = atmosphere::write_file_atomically(
            args.report, std::vector<std::uint8_t>(json.begin(), json.end()));
        !s) {
      return runtime_error(cmd, "--report: " + s.message());
    }
  }
  return status;
}

}  // namespace

Command add_compare_command(CLI::App& parent) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* app = parent.add_subcommand("compare",
                                        "Compare two images (PNG, PFM, EXR, HDR) with the snapshot "
                                        "check's statistics: exit 0 when the "
                                        "thresholds hold, 3 when the images differ");
  app->add_option("REFERENCE", args->reference,
                  "The reference (golden) image: the relative errors are relative to it")
      ->required();
  app->add_option("TEST", args->test, "The image compared with it")->required();
  app->add_option("--thresholds", args->thresholds,
                  "What must hold, key=value[,...]: mean, p99 (relative luminance error, a "
                  "fraction or N%), mean_de, p99_de (CIEDE2000), alpha_mismatches (pixels); "
                  "default " +
                      to_string(SnapshotThresholds{}));
  app->add_option("--report", args->report, "Write the report as JSON to FILE");
  app->add_option("--diff", args->diff,
                  "Write the diff image (PNG: black 0, yellow at the p99 threshold, red at "
                  "twice it) to FILE.png");
  app->add_option("--exposure", args->exposure,
                  "Exposure a float image is tone-mapped with when compared with a PNG, "
                  "cd^-1 m^2")
      ->capture_default_str();
  return Command{app, [app, args] { return run_compare(*app, *args); }};
}

}  // namespace atmosphere_render
