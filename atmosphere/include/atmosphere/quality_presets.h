// Whole quality levels: every knob a caller sets for one trade of run time
// against error (the renderer's QualitySettings, the view-ray samples of the
// draw and composite options, and the colour's wavelengths), the presets
// `fast`, `default` and `high`, and the cheapest level that meets an error
// budget, chosen from the measured table that ships with the library
// (atmosphere/data/quality_table.json, written by `atmosphere-render bench
// --json`; the README says how to regenerate it).
//
//   Result<QualityChoice> choice = pick_quality(parse_error_budget("mean=1%,p99_de=2").value());
//   if (!choice) { log(choice.message()); ... }  // names the budget and the best achievable
//   choice->quality.apply(renderer);              // set_quality and set_colour
//   choice->quality.apply(draw_options); choice->quality.apply(composite_options);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atmosphere/quality.h"
#include "atmosphere/renderer.h"
#include "atmosphere/result.h"

namespace atmosphere {

// One quality level: what set_quality, set_colour and the pass options take.
// Default-constructed, it is the library's defaults (QualitySettings{},
// DrawOptions{}.view_samples, ColourSettings::spectral()).
struct RenderQuality {
  QualitySettings settings;
  // DrawOptions::view_samples and CompositeOptions::view_samples, [1, 1024].
  int view_samples = DrawOptions{}.view_samples;
  ColourSettings colour = ColourSettings::spectral();

  // set_quality(settings), then set_colour(colour); the first error.
  Status apply(SkyRenderer& renderer) const;
  void apply(DrawOptions& options) const { options.view_samples = view_samples; }
  void apply(CompositeOptions& options) const { options.view_samples = view_samples; }
};

// A quality level as text, one `key=value` per knob separated by spaces, in this
// order (the canonical form, which names a configuration in the measured table):
//   colour=rgb | spectralN (N uniform wavelengths) | spectral:W1/W2/... (nm)
//   view=N                                    view-ray intervals of the march
//   sky=march | tableWxH/S                    the sky-view table: size, intervals
//   transmittance=WxH/S                       the transmittance table
//   aerial=march | volumeWxHxD/S[@M]          the aerial-perspective volume: size,
//                                             intervals, last slice M metres
// e.g. "colour=spectral24 view=32 sky=table192x128/32 transmittance=512x256/250
// aerial=volume32x32x32/16". A table's knobs are written only when its method is
// on (they change nothing otherwise).
std::string to_string(const RenderQuality& quality);
// Parses that form; keys may come in any order, and a missing key keeps the
// library's default. Errors name the key, the text and the valid form or range.
Result<RenderQuality> parse_render_quality(const std::string& text);

// The presets, cheapest first: "fast", "default", "high". fast and high lie
// on the measured Pareto front of the shipped table; default is the library's
// defaults, the cheapest that pass the finer tests the bench's suite cannot
// see, and meets the accuracy targets (tests/test_quality_presets.cpp).
std::vector<std::string> quality_preset_names();
// The named preset; an error names the valid ones.
Result<RenderQuality> quality_preset(const std::string& name);

// One row of the measured table (`atmosphere-render bench`): one configuration's
// cost on the GL backend at 1280x720 (the demo scene with sky, aerial perspective
// and fog, every per-frame table rebuilt every frame) and its error against the
// double-precision reference over the bench's suite of views. Each error is the
// worst, over the suite's views (sky and scene), of that view's statistic.
struct QualityMeasurement {
  std::string config;                 // to_string() of the configuration
  std::optional<std::string> preset;  // the preset it is, if any
  bool is_default = false;            // the library's defaults (RenderQuality{})
  double frame_ms = 0.0;              // median frame time
  double empty_pass_ms = 0.0;         // an empty full-screen pass, same run, same target
  double ratio = 0.0;                 // frame_ms / empty_pass_ms: the cost compared
  double tables_ms = 0.0;             // the per-frame table builds, included in frame_ms
  double mean_luminance_error = 0.0;  // relative, fraction (0.01 = 1%)
  double p99_luminance_error = 0.0;
  double mean_ciede2000 = 0.0;
  double p99_ciede2000 = 0.0;
};

// The table as `bench --json` writes it: a JSON array of objects with exactly the
// keys config, quality (the preset's name or null), default, frame_ms,
// empty_pass_ms, ratio, tables_ms, mean_luminance_error, p99_luminance_error,
// mean_ciede2000 and p99_ciede2000.
std::string quality_table_to_json(const std::vector<QualityMeasurement>& table);
// Reads that form; an error names the row and the key that is wrong.
Result<std::vector<QualityMeasurement>> parse_quality_table_json(const std::string& text);
// The shipped table (atmosphere/data/quality_table.json, embedded at build time).
const std::vector<QualityMeasurement>& measured_quality_table();

// Whether `a` is clearly better than `b`: no costlier (ratio) and no larger in any
// error, and better beyond the measurements' noise in one of them (a ratio at
// least 10% lower, or an error at least 5% lower). Timings on a shared machine
// move by a few percent between runs, so two configurations of the same cost
// (e.g. transmittance tables, built once, not per frame) are told apart by
// their errors alone.
bool dominates(const QualityMeasurement& a, const QualityMeasurement& b);
// Per row: no other row dominates it.
std::vector<bool> pareto_front(const std::vector<QualityMeasurement>& table);

// Upper bounds on the measured errors (over the suite, as QualityMeasurement
// defines them); an absent bound is no bound.
struct ErrorBudget {
  std::optional<double> mean_luminance_error;  // fraction: 0.01 is 1%
  std::optional<double> p99_luminance_error;   // fraction
  std::optional<double> mean_ciede2000;
  std::optional<double> p99_ciede2000;
};
// "key=value[,key=value...]" with the keys mean and p99 (relative luminance
// error: a fraction, or a percentage with '%': mean=0.01 and mean=1% are the
// same), mean_de and p99_de (CIEDE2000), each at most once, each value finite
// and > 0; e.g. "mean=1%,p99_de=2".
Result<ErrorBudget> parse_error_budget(const std::string& text);
// The budget in that form, e.g. "mean=1%,p99_de=2".
std::string to_string(const ErrorBudget& budget);
// Whether a measured row meets every bound.
bool meets(const QualityMeasurement& row, const ErrorBudget& budget);

struct QualityChoice {
  RenderQuality quality;
  QualityMeasurement measured;
};
// The cheapest (lowest ratio) row of `table` that meets `budget`, parsed. When
// none does, the error names the budget and the best achievable value of each
// bounded error, and the row that comes closest.
Result<QualityChoice> pick_quality(const ErrorBudget& budget,
                                   const std::vector<QualityMeasurement>& table);
// The same over the shipped table.
Result<QualityChoice> pick_quality(const ErrorBudget& budget);

}  // namespace atmosphere
