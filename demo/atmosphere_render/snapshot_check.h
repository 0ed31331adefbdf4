// Snapshot checks: a rendered image compared with a stored ("golden") image of
// the same name, with the statistics of atmosphere/image_compare.h (relative
// luminance error and CIEDE2000) judged against thresholds, for
// `atmosphere-render sweep --check` and `atmosphere-render compare`.
//
// Which values are compared follows the golden's file format:
// - a float golden (.pfm, .exr, .hdr) holds radiance (linear sRGB, cd m^-2): the
//   statistics are those of the radiance, the colour difference at the
//   golden's own exposure (compare_images' automatic choice);
// - a PNG golden holds tone-mapped display values rounded to 8 bits: the
//   statistics are those of the display-linear values (the inverse sRGB curve of
//   the 8-bit codes), the colour difference of the colours as displayed.
// Either way the actual image first goes through the golden's format (written
// and read back, a PNG at the golden's exposure), so that it is quantised as the
// golden was: an unchanged render compares equal to its own golden.
//
// docs/snapshot_checks.md explains the thresholds' defaults, the reports and the
// diff image.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/image.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/image_io.h"
#include "atmosphere/result.h"
#include "cli_common.h"  // kExitImagesDiffer

namespace atmosphere_render {

// What a snapshot must hold: each statistic at most its threshold (a value equal
// to the threshold holds; a threshold of 0 demands an exact match).
//
// Defaults, between the noise of a render and a change of the sky (measured in
// docs/snapshot_checks.md): the platform noise of a render (another Mesa/LLVM,
// CPU or GPU; the project's golden tests bound it at 1e-3 relative on 99.5% of
// the pixels) is at most ~0.13% mean and 0.1% p99 relative luminance error; a
// PNG golden adds its 8-bit rounding, where noise moves a value across a
// rounding boundary: one code step is up to 1.7% relative luminance where every
// channel is >= 128 (6.2% near the luminance floor) and up to 1.25 CIEDE2000
// (a dark grey's green channel). The means
// sit 4x above what noise of 3e-3 on every channel gives, the p99s above one
// PNG step; a 2% change of the Rayleigh scattering, 5% of the aerosols or 1
// degree of sun azimuth fails them.
struct SnapshotThresholds {
  double mean = 0.005;       // mean relative luminance error (fraction: 0.005 is 0.5%)
  double p99 = 0.02;         // 99th percentile of the relative luminance error (fraction)
  double mean_de = 0.5;      // mean CIEDE2000
  double p99_de = 2.0;       // 99th percentile of CIEDE2000
  int alpha_mismatches = 0;  // pixels with a view ray (alpha > 0) in one image only
};

// "key=value[,key=value...]" with the keys mean and p99 (a fraction, or a
// percentage with '%': p99=0.05 and p99=5% are the same), mean_de and p99_de
// (CIEDE2000, no '%') and alpha_mismatches (a count), each at most once, each
// value finite and >= 0; keys left out keep their value in `base`. E.g.
// "mean=1%,p99=5%,mean_de=1,p99_de=2". Errors name the key and what is valid.
atmosphere::Result<SnapshotThresholds> parse_snapshot_thresholds(const std::string& text,
                                                                 SnapshotThresholds base = {});
// The same from a JSON object (a sweep spec's "check" thresholds), e.g.
// {"mean": "1%", "p99": 0.05, "p99_de": 2, "alpha_mismatches": 0}: mean and p99 a
// number (fraction) or a string "N%", mean_de and p99_de numbers,
// alpha_mismatches an integer. `where` starts each message (e.g. "check").
atmosphere::Result<SnapshotThresholds> parse_snapshot_thresholds_json(const nlohmann::json& object,
                                                                      const std::string& where,
                                                                      SnapshotThresholds base = {});
// The text form, every key, e.g. "mean=0.5%,p99=2%,mean_de=0.5,p99_de=1,alpha_mismatches=0".
std::string to_string(const SnapshotThresholds& thresholds);

struct SnapshotOutcome {
  std::string name;         // the snapshot's name (e.g. the sweep point's)
  std::string golden_path;  // the stored image
  std::string actual_path;  // written on failure (empty otherwise): the actual image
  std::string diff_path;    // written on failure when the sizes agree: the diff image
  bool golden_missing = false;
  bool size_mismatch = false;
  bool display_values = false;  // compared as a PNG's display values (else radiance)
  int width = 0, height = 0;    // the actual image's size
  int golden_width = 0, golden_height = 0;
  atmosphere::ImageDifference difference;  // all 0 unless both images were compared
  // Why the snapshot does not hold, one line each, e.g. "p99 relative luminance
  // error 7.1% > 5%"; empty when it holds.
  std::vector<std::string> failures;
  // A failure at run time (the actual image cannot be prepared, a failure image
  // cannot be written); empty if none. It does not make the images differ.
  std::string error;
  bool passed() const { return failures.empty() && error.empty(); }
};

// Whether a file of this name holds display values (a PNG, by the extension,
// case-insensitive) rather than radiance (.pfm, .exr, .hdr).
bool holds_display_values(const std::string& path);
// Where a check writes its failure images, beside the golden: dir/NAME.png ->
// dir/NAME.actual.png and dir/NAME.png.diff.png (dir/NAME.pfm ->
// dir/NAME.actual.pfm and dir/NAME.pfm.diff.png, so that goldens of one name in
// two formats keep apart).
std::string snapshot_actual_path(const std::string& golden_path);
std::string snapshot_diff_path(const std::string& golden_path);

// Checks `actual` (linear sRGB, cd m^-2, alpha 0 where there is no view ray)
// against the golden at `golden_path` (.png, .pfm, .exr or .hdr). A PNG golden is
// taken to be written at `png_exposure` (the exposure the actual image is
// encoded with). With `write_failure_images`, a failing check writes the actual
// image (in the golden's format) and, when the sizes agree, the diff image beside
// the golden (atomically; the actual also for a missing golden, if its directory
// exists), and a passing check removes those two files left by an earlier
// failure.
SnapshotOutcome check_snapshot(const std::string& name, const atmosphere::Image& actual,
                               const std::string& golden_path, const SnapshotThresholds& t,
                               bool write_failure_images = true,
                               double png_exposure = atmosphere::kDefaultExposure);

// Writes `actual` as the golden (its format by the extension, a PNG at
// `png_exposure`), atomically, creating the directory if needed, and removes the
// failure images an earlier check left beside it (--update).
atmosphere::Status update_snapshot(const atmosphere::Image& actual, const std::string& golden_path,
                                   double png_exposure = atmosphere::kDefaultExposure);

// Compares two images that hold the same kind of values (both radiance, or both
// display values) and judges them; no files are read or written.
SnapshotOutcome compare_snapshot_images(const std::string& name, const atmosphere::Image& test,
                                        const atmosphere::Image& reference, bool display_values,
                                        const SnapshotThresholds& t);

// `image` as a file of `extension`'s format would hold it (".png": tone-mapped
// at `png_exposure`, 8-bit, read back as display values; ".pfm": no alpha, alpha-0
// pixels 0; ...): written to a temporary file and read back with
// atmosphere::read_image, which reads the goldens.
atmosphere::Result<atmosphere::Image> as_stored(const atmosphere::Image& image,
                                                const std::string& extension,
                                                double png_exposure = atmosphere::kDefaultExposure);

// The diff image: per pixel, the relative luminance error e of `test` against
// `reference` over `scale` (the p99 threshold): black at 0, rising to yellow
// (255, 255, 0) at e = scale, to red (255, 0, 0) at 2 scale and above (scale 0:
// red wherever e > 0); magenta (255, 0, 255) where one image has a view ray and
// the other not; dark blue (0, 0, 96) where neither has one. Same size required.
// The luminance floor is CompareOptions' (the same number for radiance and
// display values).
atmosphere::Srgb8Image snapshot_diff_image(const atmosphere::Image& test,
                                           const atmosphere::Image& reference, double scale);

// The reports of a set of outcomes: text (one line per snapshot, the failures
// under it, a summary line first) and JSON (docs/snapshot_checks.md lists the
// fields).
std::string snapshot_report_text(const std::vector<SnapshotOutcome>& outcomes,
                                 const SnapshotThresholds& t);
std::string snapshot_report_json(const std::vector<SnapshotOutcome>& outcomes,
                                 const SnapshotThresholds& t);

// 0 when every outcome holds, kExitImagesDiffer when any image differs, 1 when
// any outcome has a run-time error (that wins: the check did not finish).
int snapshot_exit_code(const std::vector<SnapshotOutcome>& outcomes);

}  // namespace atmosphere_render
