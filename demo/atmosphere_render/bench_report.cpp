#include "bench_report.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <sstream>

#include "atmosphere/image_io.h"
#include "atmosphere/quality_presets.h"

extern char** environ;

namespace atmosphere_render {

using atmosphere::Error;
using atmosphere::QualityMeasurement;
using atmosphere::Status;

namespace {

std::string format(const char* spec, double value) {
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::vector<QualityMeasurement> measurements(const BenchResult& result) {
  std::vector<QualityMeasurement> rows;
  for (const BenchRow& row : result.rows) rows.push_back(row.measured);
  return rows;
}

// Row indices by increasing cost.
std::vector<size_t> by_cost(const BenchResult& result) {
  std::vector<size_t> order(result.rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return result.rows[a].measured.ratio < result.rows[b].measured.ratio;
  });
  return order;
}

std::string percent(double fraction) { return format("%.3f%%", 100.0 * fraction); }

// The worst of each statistic over the sky views or the scene views of a row.
struct Split {
  double mean_l = 0, p99_l = 0, p99_de = 0;
  int views = 0;
};
Split split(const BenchRow& row, bool scene) {
  Split s;
  for (const ViewError& v : row.views) {
    if (v.scene != scene) continue;
    ++s.views;
    s.mean_l = std::max(s.mean_l, v.difference.mean_relative_luminance_error);
    s.p99_l = std::max(s.p99_l, v.difference.p99_relative_luminance_error);
    s.p99_de = std::max(s.p99_de, v.difference.p99_delta_e2000);
  }
  return s;
}

std::string table_header() {
  return "| config | preset | ratio | frame ms | tables ms | mean dL | p99 dL | mean dE00 | p99 "
         "dE00 | front |\n|---|---|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
}

std::string table_row(const QualityMeasurement& m, bool front) {
  std::string preset = m.preset ? "**" + *m.preset + "**" : "";
  if (m.is_default) preset += preset.empty() ? "(library default)" : " (library default)";
  return "| `" + m.config + "` | " + preset + " | " + format("%.1f", m.ratio) + " | " +
         format("%.2f", m.frame_ms) + " | " + format("%.2f", m.tables_ms) + " | " +
         percent(m.mean_luminance_error) + " | " + percent(m.p99_luminance_error) + " | " +
         format("%.3f", m.mean_ciede2000) + " | " + format("%.3f", m.p99_ciede2000) + " | " +
         (front ? "yes" : "") + " |\n";
}

}  // namespace

std::string bench_csv(const BenchResult& result) {
  std::string text =
      "config,quality,default,frame_ms,empty_pass_ms,ratio,tables_ms,mean_luminance_error,"
      "p99_luminance_error,mean_ciede2000,p99_ciede2000\n";
  for (const BenchRow& row : result.rows) {
    const QualityMeasurement& m = row.measured;
    text += csv_field(m.config) + "," + csv_field(m.preset.value_or("")) + "," +
            (m.is_default ? "true" : "false");
    for (double v : {m.frame_ms, m.empty_pass_ms, m.ratio, m.tables_ms, m.mean_luminance_error,
                     m.p99_luminance_error, m.mean_ciede2000, m.p99_ciede2000}) {
      text += "," + format("%.6g", v);
    }
    text += "\n";
  }
  return text;
}

std::string bench_views_csv(const BenchResult& result) {
  std::string text =
      "config,view,kind,pixels,mean_luminance_error,p99_luminance_error,max_luminance_error,"
      "mean_ciede2000,p99_ciede2000,max_ciede2000\n";
  for (const BenchRow& row : result.rows) {
    for (const ViewError& v : row.views) {
      const atmosphere::ImageDifference& d = v.difference;
      text += csv_field(row.measured.config) + "," + v.view + "," + (v.scene ? "scene" : "sky") +
              "," + std::to_string(d.pixels);
      for (double x : {d.mean_relative_luminance_error, d.p99_relative_luminance_error,
                       d.max_relative_luminance_error, d.mean_delta_e2000, d.p99_delta_e2000,
                       d.max_delta_e2000}) {
        text += "," + format("%.6g", x);
      }
      text += "\n";
    }
  }
  return text;
}

std::string bench_markdown(const BenchResult& result, const std::string& frame_size,
                           const std::string& suite) {
  const std::vector<QualityMeasurement> rows = measurements(result);
  const std::vector<bool> front = atmosphere::pareto_front(rows);
  int sky_views = 0;
  int scene_views = 0;
  if (!result.rows.empty()) {
    for (const ViewError& v : result.rows.front().views) (v.scene ? scene_views : sky_views)++;
  }
  std::ostringstream md;
  md << "Measured by `atmosphere-render bench` (" << suite << " suite) on " << result.gl_description
     << ". Cost: the demo scene (sky, aerial perspective and OpenGL exp2 fog) at " << frame_size
     << ", every per-frame table rebuilt every frame, median frame time (glFinish) as a ratio "
        "to an empty full-screen pass timed just before it (`ratio`); `tables ms` is the "
        "per-frame table builds inside it. Single scattering, frames and errors alike. Error: "
        "against the double-precision reference (48 wavelengths), the worst over "
     << sky_views << " sky views and " << scene_views
     << " demo-scene views of each view's mean and p99 relative luminance error (dL) and "
        "CIEDE2000 (dE00). `front`: no other configuration is clearly better "
        "(quality_presets.h, `dominates`).\n\n";

  md << "### Presets, the library default and the Pareto front\n\n" << table_header();
  for (size_t i : by_cost(result)) {
    const QualityMeasurement& m = rows[i];
    if (front[i] || m.preset || m.is_default) md << table_row(m, front[i]);
  }

  // The targets, checked on the library default.
  for (const BenchRow& row : result.rows) {
    if (!row.measured.is_default) continue;
    const Split sky = split(row, false);
    const Split scene = split(row, true);
    auto verdict = [](bool ok) { return ok ? "met" : "**missed**"; };
    md << "\n### Targets, on the library default\n\n"
       << "| target | measured | |\n|---|---:|---|\n"
       << "| frame <= 4x an empty pass | " << format("%.1fx", row.measured.ratio) << " | "
       << verdict(row.measured.ratio <= 4.0) << " |\n";
    for (const auto& [name, s] : {std::pair<const char*, Split>{"sky", sky}, {"scene", scene}}) {
      if (s.views == 0) continue;
      md << "| " << name << ": mean dL <= 1% | " << percent(s.mean_l) << " | "
         << verdict(s.mean_l <= 0.01) << " |\n"
         << "| " << name << ": p99 dL <= 3% | " << percent(s.p99_l) << " | "
         << verdict(s.p99_l <= 0.03) << " |\n"
         << "| " << name << ": p99 dE00 <= 2 | " << format("%.3f", s.p99_de) << " | "
         << verdict(s.p99_de <= 2.0) << " |\n";
    }
  }

  md << "\n### Every configuration, cheapest first\n\n" << table_header();
  for (size_t i : by_cost(result)) md << table_row(rows[i], front[i]);
  md << "\n"
     << result.rows.size() << " configurations in " << format("%.0f", result.total_seconds)
     << " s (the reference images " << format("%.0f", result.reference_seconds) << " s).\n";
  return md.str();
}

std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

namespace {

// The points of the two-dimensional front of (ratio, metric), by cost.
std::vector<size_t> front_2d(const std::vector<QualityMeasurement>& rows,
                             double QualityMeasurement::*metric) {
  std::vector<size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return rows[a].ratio != rows[b].ratio ? rows[a].ratio < rows[b].ratio
                                          : rows[a].*metric < rows[b].*metric;
  });
  std::vector<size_t> out;
  double best = 1e300;
  for (size_t i : order) {
    if (rows[i].*metric < best) {
      best = rows[i].*metric;
      out.push_back(i);
    }
  }
  return out;
}

// `text` as a single-quoted gnuplot string ('' is a quote inside one).
std::string gp_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

// Runs `program` with `args`, waits; true on exit status 0.
bool run_program(const std::string& program, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

Status write_pareto_plot(const std::string& path, const BenchResult& result,
                         const std::string& title) {
  namespace fs = std::filesystem;
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    return Error{"cannot write the plot '" + path +
                 "': gnuplot is not installed (Debian: apt-get install gnuplot-nox; "
                 "scripts/setup.sh installs it), or pass --no-plot"};
  }
  const std::vector<QualityMeasurement> rows = measurements(result);
  const std::vector<bool> front = atmosphere::pareto_front(rows);

  char pattern[] = "/tmp/atmosphere-bench-plot-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) return Error{"cannot make a temporary directory for gnuplot"};
  const fs::path dir(pattern);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{dir};

  // Index 0: every row (ratio, mean dL %, p99 dE00, on the front, label);
  // indices 1 and 2: the 2-D fronts of p99 dE00 and of mean dL.
  std::ofstream data(dir / "data.tsv");
  auto floor_of = [](double v) { return std::max(v, 1e-6); };
  for (size_t i = 0; i < rows.size(); ++i) {
    const QualityMeasurement& m = rows[i];
    std::string label = m.preset.value_or("");
    if (m.is_default && !m.preset) label = "library default";
    data << m.ratio << "\t" << floor_of(100.0 * m.mean_luminance_error) << "\t"
         << floor_of(m.p99_ciede2000) << "\t" << (front[i] ? 1 : 0) << "\t\""
         << (label.empty() ? "" : label) << "\"\n";
  }
  for (double QualityMeasurement::*metric :
       {&QualityMeasurement::p99_ciede2000, &QualityMeasurement::mean_luminance_error}) {
    data << "\n\n";
    for (size_t i : front_2d(rows, metric)) {
      const double v = metric == &QualityMeasurement::p99_ciede2000
                           ? rows[i].p99_ciede2000
                           : 100.0 * rows[i].mean_luminance_error;
      data << rows[i].ratio << "\t" << floor_of(v) << "\n";
    }
  }
  data.close();

  // gnuplot writes into the private directory; the file then goes where it
  // belongs through the one atomic writer (links, read-only files: image_io.h).
  const std::string temp = (dir / "plot.png").string();
  std::ofstream script(dir / "plot.gp");
  script << "set terminal pngcairo size 1400,560 font 'sans,10'\n"
         << "set output " << gp_quote(temp) << "\n"
         << "set datafile separator '\\t'\n"
         << "set logscale xy\nset grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
         << "set key top right box opaque\n"
         << "set xlabel 'frame time / empty full-screen pass (log)'\n"
         << "set multiplot layout 1,2 title " << gp_quote(title) << "\n"
         << "set ylabel 'p99 CIEDE2000, worst view (log)'\n"
         << "plot " << gp_quote((dir / "data.tsv").string())
         << " index 0 using 1:($4==0?$3:1/0) with points pt 6 ps 1.2 lc rgb '#999999' "
            "title 'dominated', \\\n"
         << "  '' index 0 using 1:($4==1?$3:1/0) with points pt 7 ps 1.2 lc rgb '#1f77b4' "
            "title 'Pareto front', \\\n"
         << "  '' index 1 using 1:2 with steps lw 1.5 lc rgb '#1f77b4' notitle, \\\n"
         << "  '' index 0 using 1:3:5 with labels offset 0.8,0.8 left tc rgb '#d62728' "
            "notitle, \\\n"
         << "  2 with lines dt 2 lc rgb '#2ca02c' title 'target p99 dE00 = 2'\n"
         << "set ylabel 'mean relative luminance error %, worst view (log)'\n"
         << "plot " << gp_quote((dir / "data.tsv").string())
         << " index 0 using 1:($4==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#999999' "
            "title 'dominated', \\\n"
         << "  '' index 0 using 1:($4==1?$2:1/0) with points pt 7 ps 1.2 lc rgb '#1f77b4' "
            "title 'Pareto front', \\\n"
         << "  '' index 2 using 1:2 with steps lw 1.5 lc rgb '#1f77b4' notitle, \\\n"
         << "  '' index 0 using 1:2:5 with labels offset 0.8,0.8 left tc rgb '#d62728' "
            "notitle, \\\n"
         << "  1 with lines dt 2 lc rgb '#2ca02c' title 'target mean 1%'\n"
         << "unset multiplot\n";
  script.close();
  if (!data || !script) return Error{"cannot write gnuplot's input in " + dir.string()};

  const bool ok = run_program(gnuplot, {(dir / "plot.gp").string()});
  std::error_code ec;
  if (!ok || !fs::exists(temp, ec)) {
    fs::remove(temp, ec);
    return Error{"cannot write the plot '" + path + "': gnuplot failed (its messages are above)"};
  }
  std::ifstream png(temp, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(png)),
                                        std::istreambuf_iterator<char>());
  if (png.bad()) return Error{"cannot write the plot '" + path + "': cannot read gnuplot's output"};
  return atmosphere::write_file_atomically(path, bytes);
}

}  // namespace atmosphere_render
