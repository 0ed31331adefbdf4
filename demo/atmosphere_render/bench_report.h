// What `atmosphere-render bench` writes: the rows as CSV (the JSON's keys as
// columns), a markdown page (the presets and the Pareto front, the issue's
// targets checked on the default, every row), the per-view errors as CSV, and
// the Pareto plot (PNG, through gnuplot).
#pragma once

#include <string>
#include <vector>

#include "atmosphere/result.h"
#include "bench.h"

namespace atmosphere_render {

std::string bench_csv(const BenchResult& result);
std::string bench_views_csv(const BenchResult& result);
// `frame_size` and `suite` describe the run (e.g. "1280x720", "full").
std::string bench_markdown(const BenchResult& result, const std::string& frame_size,
                           const std::string& suite);

// The gnuplot executable on PATH, or empty.
std::string find_gnuplot();
// Time against error on log axes (p99 CIEDE2000 and mean relative luminance
// error against the cost ratio), the Pareto front and the presets marked, into
// `path` (written to a temporary name in its directory, then renamed).
atmosphere::Status write_pareto_plot(const std::string& path, const BenchResult& result,
                                     const std::string& title);

}  // namespace atmosphere_render
