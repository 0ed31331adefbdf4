#include "snapshot_check.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <system_error>

#include "atmosphere/text_input.h"

namespace atmosphere_render {
namespace {

namespace fs = std::filesystem;
using atmosphere::Error;
using atmosphere::Image;
using atmosphere::Result;
using atmosphere::Status;

// --- Thresholds ----------------------------------------------------------------------

enum class ThresholdKind {
  kFraction,  // a relative luminance error: a fraction, or a percentage with '%'
  kDeltaE,    // a CIEDE2000 difference
  kCount,     // a number of pixels
};

struct ThresholdKey {
  const char* key;
  const char* what;
  ThresholdKind kind;
  double SnapshotThresholds::*value;  // kFraction, kDeltaE
  int SnapshotThresholds::*count;     // kCount
};

constexpr ThresholdKey kThresholdKeys[] = {
    {"mean", "mean relative luminance error", ThresholdKind::kFraction, &SnapshotThresholds::mean,
     nullptr},
    {"p99", "p99 relative luminance error", ThresholdKind::kFraction, &SnapshotThresholds::p99,
     nullptr},
    {"mean_de", "mean CIEDE2000", ThresholdKind::kDeltaE, &SnapshotThresholds::mean_de, nullptr},
    {"p99_de", "p99 CIEDE2000", ThresholdKind::kDeltaE, &SnapshotThresholds::p99_de, nullptr},
    {"alpha_mismatches", "pixels with a view ray in one image only", ThresholdKind::kCount, nullptr,
     &SnapshotThresholds::alpha_mismatches},
};

std::string key_list() {
  std::string keys;
  for (const ThresholdKey& k : kThresholdKeys) {
    keys += (keys.empty() ? "" : ", ") + std::string(k.key);
  }
  return keys;
}

const char* kKeyMeanings =
    "mean, p99: relative luminance error, a fraction or a percentage (1%); mean_de, p99_de: "
    "CIEDE2000; alpha_mismatches: a number of pixels";

const ThresholdKey* find_key(const std::string& key) {
  for (const ThresholdKey& k : kThresholdKeys) {
    if (key == k.key) return &k;
  }
  return nullptr;
}

// A whole decimal number (strtod's syntax, nothing after it).
std::optional<double> parse_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

// Sets `k` in `t` from a threshold's text value ("1%", "0.05", "2", "0"), or says
// what is wrong (without the context, which the caller adds).
Status set_threshold(const ThresholdKey& k, std::string value, SnapshotThresholds& t) {
  const std::string given = atmosphere::excerpt(value);
  if (k.kind == ThresholdKind::kCount) {
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) != 0;
    });
    const std::optional<double> n = digits ? parse_number(value) : std::nullopt;
    if (!n || *n > std::numeric_limits<int>::max()) {
      return Error{std::string(k.key) + "=" + given + " must be a whole number >= 0 (" + k.what +
                   ")"};
    }
    t.*(k.count) = static_cast<int>(*n);
    return {};
  }
  double scale = 1.0;
  if (!value.empty() && value.back() == '%') {
    if (k.kind != ThresholdKind::kFraction) {
      return Error{std::string(k.key) + "=" + given +
                   ": a CIEDE2000 difference, not a percentage; e.g. " + k.key + "=1"};
    }
    value.pop_back();
    scale = 0.01;
  }
  const std::optional<double> number = parse_number(value);
  if (!number || !std::isfinite(*number) || *number < 0.0) {
    return Error{
        std::string(k.key) + "=" + given + " must be a finite number >= 0 (" + k.what +
        (k.kind == ThresholdKind::kFraction ? ", a fraction or a percentage such as 1%" : "") +
        ")"};
  }
  t.*(k.value) = *number * scale;
  return {};
}

std::string format_percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << "%";
  return s.str();
}

std::string format_value(double value) {
  std::ostringstream s;
  s.precision(3);
  s << value;
  return s.str();
}

std::string threshold_text(const ThresholdKey& k, const SnapshotThresholds& t) {
  switch (k.kind) {
    case ThresholdKind::kFraction:
      return format_percent(t.*(k.value));
    case ThresholdKind::kDeltaE:
      return format_value(t.*(k.value));
    case ThresholdKind::kCount:
      return std::to_string(t.*(k.count));
  }
  return "";
}

// --- Files ---------------------------------------------------------------------------

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Removes `path` if it exists (a stale failure image); errors are ignored, as a
// stale file is only a leftover.
void remove_stale(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

// A name for a temporary file, unique in this process and among processes.
std::string temporary_path(const std::string& extension) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  return (dir / ("atmosphere-snapshot-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++) + extension))
      .string();
}

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// The failures of a compared pair against the thresholds.
std::vector<std::string> judge(const atmosphere::ImageDifference& d, const SnapshotThresholds& t) {
  std::vector<std::string> failures;
  const auto fraction = [&](const char* what, double value, double limit) {
    if (!(value <= limit)) {
      failures.push_back(std::string(what) + " " + format_percent(value) + " > " +
                         format_percent(limit));
    }
  };
  const auto delta_e = [&](const char* what, double value, double limit) {
    if (!(value <= limit)) {
      failures.push_back(std::string(what) + " " + format_value(value) + " > " +
                         format_value(limit));
    }
  };
  fraction("mean relative luminance error", d.mean_relative_luminance_error, t.mean);
  fraction("p99 relative luminance error", d.p99_relative_luminance_error, t.p99);
  delta_e("mean CIEDE2000", d.mean_delta_e2000, t.mean_de);
  delta_e("p99 CIEDE2000", d.p99_delta_e2000, t.p99_de);
  if (d.alpha_mismatches > t.alpha_mismatches) {
    failures.push_back("alpha mismatches " + std::to_string(d.alpha_mismatches) + " > " +
                       std::to_string(t.alpha_mismatches) +
                       " (pixels with a view ray in one image only)");
  }
  return failures;
}

}  // namespace

// --- Thresholds ----------------------------------------------------------------------

Result<SnapshotThresholds> parse_snapshot_thresholds(const std::string& text,
                                                     SnapshotThresholds base) {
  const std::string form = "key=value[,key=value...] with the keys " + key_list() +
                           " (e.g. mean=1%,p99=5%,mean_de=1,p99_de=2)";
  if (text.empty()) return Error{"thresholds: empty; valid: " + form};
  const std::string shown = "thresholds '" + atmosphere::excerpt(text) + "'";
  std::vector<std::string> seen;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) {
      return Error{shown + ": '" + atmosphere::excerpt(item) +
                   "' is not key=value; valid: " + form};
    }
    const std::string key = item.substr(0, eq);
    const ThresholdKey* k = find_key(key);
    if (k == nullptr) {
      return Error{shown + ": unknown key '" + atmosphere::excerpt(key) +
                   "'; valid keys: " + key_list() + " (" + kKeyMeanings + ")"};
    }
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      return Error{shown + ": '" + key + "' is given twice"};
    }
    seen.push_back(key);
    if (Status s = set_threshold(*k, item.substr(eq + 1), base); !s) {
      return Error{shown + ": " + s.message()};
    }
  }
  return base;
}

Result<SnapshotThresholds> parse_snapshot_thresholds_json(const nlohmann::json& object,
                                                          const std::string& where,
                                                          SnapshotThresholds base) {
  if (!object.is_object()) {
    return Error{where + ": must be an object with the keys " + key_list() + " (" + kKeyMeanings +
                 "), e.g. {\"mean\": \"1%\", \"p99_de\": 2}"};
  }
  for (const auto& [key, value] : object.items()) {
    const ThresholdKey* k = find_key(key);
    if (k == nullptr) {
      return Error{where + ": unknown key '" + atmosphere::excerpt(key) +
                   "'; valid keys: " + key_list() + " (" + kKeyMeanings + ")"};
    }
    const std::string at = where + "." + key;
    std::string text;
    if (k->kind == ThresholdKind::kCount) {
      if (!value.is_number_integer() || value.get<long long>() < 0) {
        return Error{at + ": must be a whole number >= 0 (" + k->what + "), not " +
                     atmosphere::json_excerpt(value)};
      }
      text = std::to_string(value.get<long long>());
    } else if (value.is_number()) {
      const double number = value.get<double>();
      if (!std::isfinite(number) || number < 0.0) {
        return Error{at + ": must be a finite number >= 0 (" + k->what + "), not " +
                     atmosphere::json_excerpt(value)};
      }
      base.*(k->value) = number;
      continue;
    } else if (k->kind == ThresholdKind::kFraction && value.is_string() &&
               !value.get<std::string>().empty() && value.get<std::string>().back() == '%') {
      text = value.get<std::string>();
    } else {
      return Error{at + ": must be " +
                   (k->kind == ThresholdKind::kFraction
                        ? std::string("a number (a fraction) or a percentage string such as \"1%\"")
                        : std::string("a number (CIEDE2000)")) +
                   ", not " + atmosphere::json_excerpt(value)};
    }
    if (Status s = set_threshold(*k, text, base); !s) return Error{at + ": " + s.message()};
  }
  return base;
}

std::string to_string(const SnapshotThresholds& t) {
  std::string text;
  for (const ThresholdKey& k : kThresholdKeys) {
    text += (text.empty() ? "" : ",") + std::string(k.key) + "=" + threshold_text(k, t);
  }
  return text;
}

// --- Comparing -----------------------------------------------------------------------

bool holds_display_values(const std::string& path) { return lower_extension(path) == ".png"; }

std::string snapshot_actual_path(const std::string& golden_path) {
  fs::path p(golden_path);
  return (p.parent_path() / (p.stem().string() + ".actual" + p.extension().string())).string();
}

std::string snapshot_diff_path(const std::string& golden_path) {
  fs::path p(golden_path);
  const std::string ext = p.extension().string();
  return (p.parent_path() /
          (p.stem().string() + "." + (ext.empty() ? "" : ext.substr(1)) + ".diff.png"))
      .string();
}

Result<Image> as_stored(const Image& image, const std::string& extension, double png_exposure) {
  const std::string path = temporary_path(extension);
  if (Status s = atmosphere::write_image(path, image, png_exposure); !s) {
    return Error{"cannot prepare the image as a " + extension +
                 " file would hold it: " + s.message()};
  }
  Result<Image> stored = atmosphere::read_image(path);
  remove_stale(path);
  return stored;
}

SnapshotOutcome compare_snapshot_images(const std::string& name, const Image& test,
                                        const Image& reference, bool display_values,
                                        const SnapshotThresholds& t) {
  SnapshotOutcome out;
  out.name = name;
  out.display_values = display_values;
  out.width = test.width;
  out.height = test.height;
  out.golden_width = reference.width;
  out.golden_height = reference.height;
  if (test.width != reference.width || test.height != reference.height) {
    out.size_mismatch = true;
    out.failures.push_back("size " + size_text(test.width, test.height) +
                           " differs from the golden's " +
                           size_text(reference.width, reference.height));
    return out;
  }
  atmosphere::CompareOptions options;
  options.display_values = display_values;
  out.difference = atmosphere::compare_images(test, reference, options);
  out.failures = judge(out.difference, t);
  return out;
}

atmosphere::Srgb8Image snapshot_diff_image(const Image& test, const Image& reference,
                                           double scale) {
  const double floor = atmosphere::CompareOptions{}.luminance_floor;
  atmosphere::Srgb8Image diff(reference.width, reference.height, 3);
  const auto code = [](double v) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x) {
      const glm::vec4& r = reference.at(x, y);
      const glm::vec4& a = test.at(x, y);
      std::uint8_t* p = diff.at(x, y);
      const bool ray_r = r.w > 0.0f;
      const bool ray_a = a.w > 0.0f;
      if (ray_r != ray_a) {
        p[0] = 255, p[1] = 0, p[2] = 255;
        continue;
      }
      if (!ray_r) {
        p[0] = 0, p[1] = 0, p[2] = 96;
        continue;
      }
      const double e = atmosphere::relative_luminance_error(glm::dvec3(a), glm::dvec3(r), floor);
      const double v = scale > 0.0 ? e / scale : (e > 0.0 ? 2.0 : 0.0);
      // 0..1: black to yellow; 1..2: yellow to red; beyond: red.
      p[0] = code(v);
      p[1] = v <= 1.0 ? code(v) : code(2.0 - v);
      p[2] = 0;
    }
  }
  return diff;
}

SnapshotOutcome check_snapshot(const std::string& name, const Image& actual,
                               const std::string& golden_path, const SnapshotThresholds& t,
                               bool write_failure_images, double png_exposure) {
  const std::string actual_path = snapshot_actual_path(golden_path);
  const std::string diff_path = snapshot_diff_path(golden_path);
  SnapshotOutcome out;
  out.name = name;
  out.golden_path = golden_path;
  out.display_values = holds_display_values(golden_path);
  out.width = actual.width;
  out.height = actual.height;

  std::error_code ec;
  std::optional<Image> golden;
  std::optional<Image> stored;
  if (!fs::exists(golden_path, ec)) {
    out.golden_missing = true;
    out.failures.push_back("no golden image '" + golden_path +
                           "' (run with --update to create it)");
  } else if (Result<Image> read = atmosphere::read_image(golden_path); !read) {
    out.failures.push_back("the golden cannot be read: " + read.message());
  } else if (Result<Image> as_file = as_stored(actual, lower_extension(golden_path), png_exposure);
             !as_file) {
    out.error = as_file.message();
    return out;
  } else {
    golden = std::move(read).value();
    stored = std::move(as_file).value();
    SnapshotOutcome compared =
        compare_snapshot_images(name, *stored, *golden, out.display_values, t);
    compared.golden_path = golden_path;
    out = std::move(compared);
  }
  if (!write_failure_images) return out;
  if (out.failures.empty()) {
    remove_stale(actual_path);
    remove_stale(diff_path);
    return out;
  }

  // A missing golden's directory may be a mistyped one: nothing is created there.
  const fs::path dir = fs::path(golden_path).parent_path();
  if (!out.golden_missing || fs::is_directory(dir.empty() ? fs::path(".") : dir, ec)) {
    const Status written = atmosphere::write_image(actual_path, actual, png_exposure);
    if (written.ok()) {
      out.actual_path = actual_path;
    } else {
      out.error = written.message();
    }
  }
  if (golden && stored && !out.size_mismatch) {
    const Status written =
        atmosphere::write_png(diff_path, snapshot_diff_image(*stored, *golden, t.p99));
    if (written.ok()) {
      out.diff_path = diff_path;
    } else if (out.error.empty()) {
      out.error = written.message();
    }
  } else {
    remove_stale(diff_path);
  }
  return out;
}

Status update_snapshot(const Image& actual, const std::string& golden_path, double png_exposure) {
  const fs::path dir = fs::path(golden_path).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) {
    return Error{"cannot create the golden directory '" + dir.string() + "': " + ec.message()};
  }
  if (Status s = atmosphere::write_image(golden_path, actual, png_exposure); !s) return s;
  remove_stale(snapshot_actual_path(golden_path));
  remove_stale(snapshot_diff_path(golden_path));
  return {};
}

// --- Reports -------------------------------------------------------------------------

std::string snapshot_report_text(const std::vector<SnapshotOutcome>& outcomes,
                                 const SnapshotThresholds& t) {
  const auto held = std::count_if(outcomes.begin(), outcomes.end(),
                                  [](const SnapshotOutcome& o) { return o.passed(); });
  std::ostringstream s;
  s << held << " of " << outcomes.size() << " images hold the thresholds (" << to_string(t)
    << ")\n";
  size_t width = 0;
  for (const SnapshotOutcome& o : outcomes) width = std::max(width, o.name.size());
  for (const SnapshotOutcome& o : outcomes) {
    s << (o.passed() ? "  pass  " : "  FAIL  ") << o.name
      << std::string(width - o.name.size(), ' ');
    const atmosphere::ImageDifference& d = o.difference;
    if (!o.golden_missing && !o.size_mismatch && o.error.empty() && d.pixels > 0) {
      s << "  mean " << format_percent(d.mean_relative_luminance_error) << "  p99 "
        << format_percent(d.p99_relative_luminance_error) << "  max "
        << format_percent(d.max_relative_luminance_error) << "  mean_de "
        << format_value(d.mean_delta_e2000) << "  p99_de " << format_value(d.p99_delta_e2000)
        << "  max_de " << format_value(d.max_delta_e2000);
      if (d.alpha_mismatches > 0) s << "  alpha_mismatches " << d.alpha_mismatches;
    }
    s << "  (" << o.golden_path << (o.display_values ? ", display values" : ", radiance") << ")\n";
    for (const std::string& f : o.failures) s << "        " << f << "\n";
    if (!o.error.empty()) s << "        error: " << o.error << "\n";
    if (!o.actual_path.empty() || !o.diff_path.empty()) {
      s << "        wrote";
      if (!o.actual_path.empty()) s << " " << o.actual_path;
      if (!o.diff_path.empty()) s << (o.actual_path.empty() ? " " : " and ") << o.diff_path;
      s << "\n";
    }
  }
  return s.str();
}

std::string snapshot_report_json(const std::vector<SnapshotOutcome>& outcomes,
                                 const SnapshotThresholds& t) {
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::object();
  for (const ThresholdKey& k : kThresholdKeys) {
    if (k.kind == ThresholdKind::kCount) {
      thresholds[k.key] = t.*(k.count);
    } else {
      thresholds[k.key] = t.*(k.value);
    }
  }
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  int failed = 0;
  for (const SnapshotOutcome& o : outcomes) {
    if (!o.passed()) ++failed;
    const atmosphere::ImageDifference& d = o.difference;
    const auto path_or_null = [](const std::string& p) {
      return p.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(p);
    };
    list.push_back({
        {"name", o.name},
        {"passed", o.passed()},
        {"golden", o.golden_path},
        {"actual", path_or_null(o.actual_path)},
        {"diff", path_or_null(o.diff_path)},
        {"compared", o.display_values ? "display" : "radiance"},
        {"golden_missing", o.golden_missing},
        {"size_mismatch", o.size_mismatch},
        {"size", {o.width, o.height}},
        {"golden_size", {o.golden_width, o.golden_height}},
        {"pixels", d.pixels},
        {"mean_relative_luminance_error", d.mean_relative_luminance_error},
        {"p99_relative_luminance_error", d.p99_relative_luminance_error},
        {"max_relative_luminance_error", d.max_relative_luminance_error},
        {"mean_delta_e2000", d.mean_delta_e2000},
        {"p99_delta_e2000", d.p99_delta_e2000},
        {"max_delta_e2000", d.max_delta_e2000},
        {"alpha_mismatches", d.alpha_mismatches},
        {"exposure", d.exposure},
        {"golden_mean_luminance", d.mean_luminance},
        {"failures", o.failures},
        {"error", path_or_null(o.error)},
    });
  }
  const nlohmann::ordered_json report = {
      {"passed", failed == 0}, {"snapshots", static_cast<int>(outcomes.size())},
      {"failed", failed},      {"thresholds", thresholds},
      {"results", list},
  };
  return report.dump(2) + "\n";
}

int snapshot_exit_code(const std::vector<SnapshotOutcome>& outcomes) {
  bool differ = false;
  for (const SnapshotOutcome& o : outcomes) {
    if (!o.error.empty()) return kExitFailure;
    differ = differ || !o.failures.empty();
  }
  return differ ? kExitImagesDiffer : kExitOk;
}

}  // namespace atmosphere_render
