// Quality levels as text, the presets, the measured table (embedded from
// atmosphere/data/quality_table.json) and the error-budget picker.
#include "atmosphere/quality_presets.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "atmosphere/spectrum.h"
#include "atmosphere/text_input.h"

namespace atmosphere {
namespace embedded {
extern const char kQualityTableJson[];
}  // namespace embedded

namespace {

// --- Small strict parsers --------------------------------------------------------

// A decimal integer with nothing else (no sign, no spaces).
std::optional<int> parse_int(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  }
  return std::stoi(text);
}

// A finite decimal number with nothing else.
std::optional<double> parse_double(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// "AxB...": exactly `count` integers separated by 'x'.
std::optional<std::vector<int>> parse_dims(const std::string& text, size_t count) {
  const std::vector<std::string> parts = split(text, 'x');
  if (parts.size() != count) return std::nullopt;
  std::vector<int> dims;
  for (const std::string& p : parts) {
    const std::optional<int> v = parse_int(p);
    if (!v) return std::nullopt;
    dims.push_back(*v);
  }
  return dims;
}

// "DIMS/S": the dimensions and the sample count.
std::optional<std::pair<std::vector<int>, int>> parse_table(const std::string& text, size_t count) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::optional<std::vector<int>> dims = parse_dims(text.substr(0, slash), count);
  const std::optional<int> samples = parse_int(text.substr(slash + 1));
  if (!dims || !samples) return std::nullopt;
  return std::make_pair(*dims, *samples);
}

std::string format_double(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

// --- The knobs ---------------------------------------------------------------------

// One key of the text form: how it is written and read. Adding a knob is one
// entry here (and a sweep axis in atmosphere-render's bench).
struct Knob {
  const char* key;
  const char* form;  // the valid form, for messages
  std::function<std::string(const RenderQuality&)> write;
  // Sets the knob from its value; false: not of the form.
  std::function<bool(RenderQuality&, const std::string&)> read;
};

std::string colour_text(const ColourSettings& colour) {
  if (colour.mode == ColourMode::kRgb) return "rgb";
  const int n = static_cast<int>(colour.wavelengths_nm.size());
  if (n > 0 && colour.wavelengths_nm == uniform_wavelengths(n)) {
    return "spectral" + std::to_string(n);
  }
  std::string text = "spectral:";
  for (size_t i = 0; i < colour.wavelengths_nm.size(); ++i) {
    text += (i ? "/" : "") + format_double(colour.wavelengths_nm[i]);
  }
  return text;
}

bool read_colour(RenderQuality& q, const std::string& value) {
  if (value == "rgb") {
    q.colour = ColourSettings::rgb();
    return true;
  }
  const std::string prefix = "spectral";
  if (value.rfind(prefix, 0) != 0) return false;
  const std::string rest = value.substr(prefix.size());
  if (!rest.empty() && rest[0] == ':') {
    ColourSettings colour;
    colour.mode = ColourMode::kSpectral;
    for (const std::string& w : split(rest.substr(1), '/')) {
      const std::optional<double> nm = parse_double(w);
      if (!nm) return false;
      colour.wavelengths_nm.push_back(*nm);
    }
    if (colour.wavelengths_nm.empty()) return false;
    q.colour = colour;
    return true;
  }
  const std::optional<int> n = parse_int(rest);
  if (!n || *n < 1 || *n > ColourSettings::kMaxWavelengths) return false;
  q.colour = ColourSettings::spectral(*n);
  return true;
}

const std::vector<Knob>& knobs() {
  static const std::vector<Knob> list = {
      {"colour", "rgb, spectralN (N in 1..64) or spectral:W1/W2/... (nm)",
       [](const RenderQuality& q) { return colour_text(q.colour); }, read_colour},
      {"view", "an integer in [1, 1024]",
       [](const RenderQuality& q) { return std::to_string(q.view_samples); },
       [](RenderQuality& q, const std::string& v) {
         const std::optional<int> n = parse_int(v);
         if (!n || *n < 1 || *n > 1024) return false;
         q.view_samples = *n;
         return true;
       }},
      {"sky", "march or tableWxH/S",
       [](const RenderQuality& q) -> std::string {
         const QualitySettings& s = q.settings;
         if (s.sky == SkyMethod::kMarch) return "march";
         return "table" + std::to_string(s.sky_view_width) + "x" +
                std::to_string(s.sky_view_height) + "/" + std::to_string(s.sky_view_samples);
       },
       [](RenderQuality& q, const std::string& v) {
         if (v == "march") {
           q.settings.sky = SkyMethod::kMarch;
           return true;
         }
         if (v.rfind("table", 0) != 0) return false;
         const auto t = parse_table(v.substr(5), 2);
         if (!t) return false;
         q.settings.sky = SkyMethod::kSkyViewTable;
         q.settings.sky_view_width = t->first[0];
         q.settings.sky_view_height = t->first[1];
         q.settings.sky_view_samples = t->second;
         return true;
       }},
      {"transmittance", "WxH/S",
       [](const RenderQuality& q) {
         const QualitySettings& s = q.settings;
         return std::to_string(s.transmittance_width) + "x" +
                std::to_string(s.transmittance_height) + "/" +
                std::to_string(s.transmittance_samples);
       },
       [](RenderQuality& q, const std::string& v) {
         const auto t = parse_table(v, 2);
         if (!t) return false;
         q.settings.transmittance_width = t->first[0];
         q.settings.transmittance_height = t->first[1];
         q.settings.transmittance_samples = t->second;
         return true;
       }},
      {"aerial", "march or volumeWxHxD/S, optionally @M (the last slice, m)",
       [](const RenderQuality& q) -> std::string {
         const QualitySettings& s = q.settings;
         if (s.aerial == AerialMethod::kMarch) return "march";
         std::string text = "volume" + std::to_string(s.aerial_volume_width) + "x" +
                            std::to_string(s.aerial_volume_height) + "x" +
                            std::to_string(s.aerial_volume_depth) + "/" +
                            std::to_string(s.aerial_volume_samples);
         if (s.aerial_volume_max_distance_m > 0.0) {
           text += "@" + format_double(s.aerial_volume_max_distance_m);
         }
         return text;
       },
       [](RenderQuality& q, const std::string& v) {
         if (v == "march") {
           q.settings.aerial = AerialMethod::kMarch;
           return true;
         }
         if (v.rfind("volume", 0) != 0) return false;
         std::string table = v.substr(6);
         double max_distance = 0.0;
         if (const size_t at = table.find('@'); at != std::string::npos) {
           const std::optional<double> m = parse_double(table.substr(at + 1));
           if (!m || *m <= 0.0) return false;
           max_distance = *m;
           table = table.substr(0, at);
         }
         const auto t = parse_table(table, 3);
         if (!t) return false;
         QualitySettings& s = q.settings;
         s.aerial = AerialMethod::kVolume;
         s.aerial_volume_width = t->first[0];
         s.aerial_volume_height = t->first[1];
         s.aerial_volume_depth = t->first[2];
         s.aerial_volume_samples = t->second;
         s.aerial_volume_max_distance_m = max_distance;
         return true;
       }},
  };
  return list;
}

std::string knob_keys() {
  std::string keys;
  for (const Knob& k : knobs()) keys += (keys.empty() ? "" : ", ") + std::string(k.key);
  return keys;
}

// --- Presets ----------------------------------------------------------------------

// The presets as text, chosen from the measured table (atmosphere-render bench):
// fast and high on its Pareto front. "default" is the library's defaults.
struct Preset {
  const char* name;
  const char* config;  // nullptr: RenderQuality{}
};
constexpr Preset kPresets[] = {
    {"fast",
     "colour=rgb view=16 sky=table96x64/16 transmittance=128x64/64 "
     "aerial=volume16x16x16/8"},
    {"default", nullptr},
    {"high",
     "colour=spectral48 view=64 sky=table256x192/64 transmittance=512x256/250 "
     "aerial=volume48x48x64/32"},
};

// --- The table's JSON ---------------------------------------------------------------

using Json = nlohmann::ordered_json;

constexpr const char* kNumberKeys[] = {
    "frame_ms",       "empty_pass_ms",        "ratio",
    "tables_ms",      "mean_luminance_error", "p99_luminance_error",
    "mean_ciede2000", "p99_ciede2000"};

double* number_field(QualityMeasurement& m, const std::string& key) {
  if (key == "frame_ms") return &m.frame_ms;
  if (key == "empty_pass_ms") return &m.empty_pass_ms;
  if (key == "ratio") return &m.ratio;
  if (key == "tables_ms") return &m.tables_ms;
  if (key == "mean_luminance_error") return &m.mean_luminance_error;
  if (key == "p99_luminance_error") return &m.p99_luminance_error;
  if (key == "mean_ciede2000") return &m.mean_ciede2000;
  if (key == "p99_ciede2000") return &m.p99_ciede2000;
  return nullptr;
}

// `value` rounded to 4 significant digits (the measurements carry no more), so
// that the file reads and diffs well.
double rounded(double value) {
  if (value == 0.0 || !std::isfinite(value)) return value;
  const double scale = std::pow(10.0, 3 - std::floor(std::log10(std::abs(value))));
  return std::round(value * scale) / scale;
}

// --- The budget ---------------------------------------------------------------------

struct BudgetKey {
  const char* key;
  const char* what;
  bool fraction;  // a luminance error: a fraction, or a percentage with '%'
  std::optional<double> ErrorBudget::*bound;
  double QualityMeasurement::*measured;
};
constexpr BudgetKey kBudgetKeys[] = {
    {"mean", "mean relative luminance error", true, &ErrorBudget::mean_luminance_error,
     &QualityMeasurement::mean_luminance_error},
    {"p99", "p99 relative luminance error", true, &ErrorBudget::p99_luminance_error,
     &QualityMeasurement::p99_luminance_error},
    {"mean_de", "mean CIEDE2000", false, &ErrorBudget::mean_ciede2000,
     &QualityMeasurement::mean_ciede2000},
    {"p99_de", "p99 CIEDE2000", false, &ErrorBudget::p99_ciede2000,
     &QualityMeasurement::p99_ciede2000},
};

std::string budget_value_text(const BudgetKey& k, double value) {
  std::ostringstream s;
  s.precision(4);
  if (k.fraction) {
    s << 100.0 * value << "%";
  } else {
    s << value;
  }
  return s.str();
}

}  // namespace

// --- RenderQuality -------------------------------------------------------------------

Status RenderQuality::apply(SkyRenderer& renderer) const {
  if (Status s = renderer.set_quality(settings); !s) return s;
  return renderer.set_colour(colour);
}

std::string to_string(const RenderQuality& quality) {
  std::string text;
  for (const Knob& k : knobs()) {
    text += (text.empty() ? "" : " ") + std::string(k.key) + "=" + k.write(quality);
  }
  return text;
}

Result<RenderQuality> parse_render_quality(const std::string& text) {
  RenderQuality quality;
  std::vector<std::string> seen;
  std::istringstream in(text);
  std::string item;
  bool any = false;
  while (in >> item) {
    any = true;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) {
      return Error{"quality '" + excerpt(text) + "': '" + item +
                   "' is not key=value; keys: " + knob_keys()};
    }
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    const Knob* knob = nullptr;
    for (const Knob& k : knobs()) {
      if (key == k.key) knob = &k;
    }
    if (knob == nullptr) {
      return Error{"quality '" + excerpt(text) + "': unknown key '" + excerpt(key) +
                   "'; keys: " + knob_keys()};
    }
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      return Error{"quality '" + excerpt(text) + "': '" + key + "' is given twice"};
    }
    seen.push_back(key);
    if (!knob->read(quality, value)) {
      return Error{"quality '" + excerpt(text) + "': " + key + "=" + value +
                   " is not valid; valid: " + key + "=" + knob->form};
    }
  }
  if (!any) return Error{"quality: empty text; keys: " + knob_keys()};
  if (Status s = validate(quality.settings); !s) {
    return Error{"quality '" + excerpt(text) + "': " + s.message()};
  }
  for (double nm : quality.colour.wavelengths_nm) {
    if (!(nm >= kMinWavelengthNm && nm <= kMaxWavelengthNm)) {
      return Error{"quality '" + excerpt(text) + "': wavelength " + format_double(nm) +
                   " nm is outside [360, 830]"};
    }
  }
  if (quality.colour.wavelengths_nm.size() > static_cast<size_t>(ColourSettings::kMaxWavelengths)) {
    return Error{"quality '" + excerpt(text) + "': more than " +
                 std::to_string(ColourSettings::kMaxWavelengths) + " wavelengths"};
  }
  return quality;
}

// --- Presets ------------------------------------------------------------------------

std::vector<std::string> quality_preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.emplace_back(p.name);
  return names;
}

Result<RenderQuality> quality_preset(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name != p.name) continue;
    if (p.config == nullptr) return RenderQuality{};
    return parse_render_quality(p.config);
  }
  std::string names;
  for (const Preset& p : kPresets) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return Error{"unknown quality preset '" + excerpt(name) + "'; valid: " + names};
}

// --- The measured table ----------------------------------------------------------------

std::string quality_table_to_json(const std::vector<QualityMeasurement>& table) {
  std::string text = "[\n";
  for (size_t i = 0; i < table.size(); ++i) {
    const QualityMeasurement& m = table[i];
    Json row;
    row["config"] = m.config;
    row["quality"] = m.preset ? Json(*m.preset) : Json(nullptr);
    row["default"] = m.is_default;
    QualityMeasurement copy = m;
    for (const char* key : kNumberKeys) row[key] = rounded(*number_field(copy, key));
    // replace: a config that is not valid UTF-8 must not make dump() throw.
    text += "  " + row.dump(-1, ' ', false, Json::error_handler_t::replace) +
            (i + 1 < table.size() ? ",\n" : "\n");
  }
  return text + "]\n";
}

Result<std::vector<QualityMeasurement>> parse_quality_table_json(const std::string& text) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded()) return Error{"quality table: not valid JSON"};
  if (!json.is_array()) return Error{"quality table: the top level must be an array of rows"};
  std::vector<QualityMeasurement> table;
  for (size_t i = 0; i < json.size(); ++i) {
    const Json& row = json[i];
    const std::string where = "quality table: row " + std::to_string(i);
    if (!row.is_object()) return Error{where + " is not an object"};
    QualityMeasurement m;
    size_t known = 0;
    for (const auto& [key, value] : row.items()) {
      ++known;
      if (key == "config") {
        if (!value.is_string()) return Error{where + ": config must be a string"};
        m.config = value.get<std::string>();
      } else if (key == "quality") {
        if (value.is_string()) {
          m.preset = value.get<std::string>();
        } else if (!value.is_null()) {
          return Error{where + ": quality must be a preset's name or null"};
        }
      } else if (key == "default") {
        if (!value.is_boolean()) return Error{where + ": default must be true or false"};
        m.is_default = value.get<bool>();
      } else if (double* field = number_field(m, key)) {
        if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
          return Error{where + ": " + key + " must be a finite number >= 0"};
        }
        *field = value.get<double>();
      } else {
        return Error{where + ": unknown key '" + excerpt(key) + "'"};
      }
    }
    if (known != 3 + std::size(kNumberKeys)) {
      return Error{where + ": has " + std::to_string(known) + " of the " +
                   std::to_string(3 + std::size(kNumberKeys)) + " keys"};
    }
    if (Result<RenderQuality> q = parse_render_quality(m.config); !q) {
      return Error{where + ": " + q.message()};
    }
    table.push_back(std::move(m));
  }
  return table;
}

const std::vector<QualityMeasurement>& measured_quality_table() {
  static const std::vector<QualityMeasurement> table = [] {
    Result<std::vector<QualityMeasurement>> parsed =
        parse_quality_table_json(embedded::kQualityTableJson);
    // The file is the library's own data, checked by its tests; an unreadable
    // one is an empty table (pick_quality then names the problem).
    return parsed ? std::move(parsed).value() : std::vector<QualityMeasurement>{};
  }();
  return table;
}

// --- The front --------------------------------------------------------------------------

bool dominates(const QualityMeasurement& a, const QualityMeasurement& b) {
  constexpr double kCostNoise = 0.10;
  constexpr double kErrorNoise = 0.05;
  const double a_errors[] = {a.mean_luminance_error, a.p99_luminance_error, a.mean_ciede2000,
                             a.p99_ciede2000};
  const double b_errors[] = {b.mean_luminance_error, b.p99_luminance_error, b.mean_ciede2000,
                             b.p99_ciede2000};
  if (a.ratio > b.ratio) return false;
  bool clearly_better = a.ratio <= (1.0 - kCostNoise) * b.ratio;
  for (int i = 0; i < 4; ++i) {
    if (a_errors[i] > b_errors[i]) return false;
    clearly_better = clearly_better || a_errors[i] <= (1.0 - kErrorNoise) * b_errors[i];
  }
  return clearly_better;
}

std::vector<bool> pareto_front(const std::vector<QualityMeasurement>& table) {
  std::vector<bool> front(table.size(), true);
  for (size_t i = 0; i < table.size(); ++i) {
    for (size_t j = 0; j < table.size() && front[i]; ++j) {
      if (i != j && dominates(table[j], table[i])) front[i] = false;
    }
  }
  return front;
}

// --- The budget and the picker ------------------------------------------------------------

Result<ErrorBudget> parse_error_budget(const std::string& text) {
  std::string keys;
  for (const BudgetKey& k : kBudgetKeys) keys += (keys.empty() ? "" : ", ") + std::string(k.key);
  const std::string form = "key=value[,key=value...] with the keys " + keys +
                           " (e.g. mean=1%,p99_de=2; mean and p99 are fractions, or "
                           "percentages with '%')";
  if (text.empty()) return Error{"error budget: empty; valid: " + form};
  ErrorBudget budget;
  for (const std::string& item : split(text, ',')) {
    const size_t eq = item.find('=');
    if (item.empty() || eq == std::string::npos) {
      return Error{"error budget '" + excerpt(text) + "': '" + item +
                   "' is not key=value; valid: " + form};
    }
    const std::string key = item.substr(0, eq);
    std::string value = item.substr(eq + 1);
    const BudgetKey* k = nullptr;
    for (const BudgetKey& candidate : kBudgetKeys) {
      if (key == candidate.key) k = &candidate;
    }
    if (k == nullptr) {
      return Error{"error budget '" + excerpt(text) + "': unknown key '" + excerpt(key) +
                   "'; valid keys: " + keys +
                   " (mean, p99: relative luminance error; mean_de, p99_de: CIEDE2000)"};
    }
    if (budget.*(k->bound)) {
      return Error{"error budget '" + excerpt(text) + "': '" + key + "' is given twice"};
    }
    double scale = 1.0;
    if (!value.empty() && value.back() == '%') {
      if (!k->fraction) {
        return Error{"error budget '" + excerpt(text) + "': " + key +
                     " is a CIEDE2000 difference, not a percentage; e.g. " + key + "=2"};
      }
      value.pop_back();
      scale = 0.01;
    }
    const std::optional<double> number = parse_double(value);
    if (!number || !(*number > 0.0)) {
      return Error{"error budget '" + excerpt(text) + "': " + key + "=" +
                   excerpt(item.substr(eq + 1)) + " must be a finite number > 0 (" + k->what + ")"};
    }
    budget.*(k->bound) = *number * scale;
  }
  return budget;
}

std::string to_string(const ErrorBudget& budget) {
  std::string text;
  for (const BudgetKey& k : kBudgetKeys) {
    if (!(budget.*(k.bound))) continue;
    text += (text.empty() ? "" : ",") + std::string(k.key) + "=" +
            budget_value_text(k, *(budget.*(k.bound)));
  }
  return text;
}

bool meets(const QualityMeasurement& row, const ErrorBudget& budget) {
  for (const BudgetKey& k : kBudgetKeys) {
    if (budget.*(k.bound) && row.*(k.measured) > *(budget.*(k.bound))) return false;
  }
  return true;
}

Result<QualityChoice> pick_quality(const ErrorBudget& budget,
                                   const std::vector<QualityMeasurement>& table) {
  if (table.empty()) return Error{"pick_quality: the measured quality table is empty"};
  const QualityMeasurement* best = nullptr;
  for (const QualityMeasurement& row : table) {
    if (!meets(row, budget)) continue;
    if (best == nullptr || row.ratio < best->ratio) best = &row;
  }
  if (best != nullptr) {
    Result<RenderQuality> quality = parse_render_quality(best->config);
    if (!quality) return Error{"pick_quality: " + quality.message()};
    return QualityChoice{std::move(quality).value(), *best};
  }
  // None meets it: the best value of each bounded error, and the row whose worst
  // excess over the budget is smallest.
  std::ostringstream message;
  message << "no measured configuration meets the error budget " << to_string(budget)
          << "; the best achievable:";
  bool first = true;
  for (const BudgetKey& k : kBudgetKeys) {
    if (!(budget.*(k.bound))) continue;
    const auto lowest = std::min_element(
        table.begin(), table.end(), [&](const QualityMeasurement& a, const QualityMeasurement& b) {
          return a.*(k.measured) < b.*(k.measured);
        });
    message << (first ? " " : "; ") << k.what << " " << budget_value_text(k, *lowest.*(k.measured))
            << " (" << lowest->config << ")";
    first = false;
  }
  const QualityMeasurement* closest = nullptr;
  double closest_excess = std::numeric_limits<double>::infinity();
  for (const QualityMeasurement& row : table) {
    double excess = 0.0;
    for (const BudgetKey& k : kBudgetKeys) {
      if (budget.*(k.bound)) excess = std::max(excess, row.*(k.measured) / *(budget.*(k.bound)));
    }
    if (excess < closest_excess) {
      closest_excess = excess;
      closest = &row;
    }
  }
  message << "; the closest: " << closest->config << " (";
  first = true;
  for (const BudgetKey& k : kBudgetKeys) {
    if (!(budget.*(k.bound))) continue;
    message << (first ? "" : ", ") << k.key << "=" << budget_value_text(k, closest->*(k.measured));
    first = false;
  }
  message << ")";
  return Error{message.str()};
}

Result<QualityChoice> pick_quality(const ErrorBudget& budget) {
  if (measured_quality_table().empty()) {
    Result<std::vector<QualityMeasurement>> parsed =
        parse_quality_table_json(embedded::kQualityTableJson);
    if (!parsed) return Error{"pick_quality: the shipped table is unreadable: " + parsed.message()};
  }
  return pick_quality(budget, measured_quality_table());
}

}  // namespace atmosphere
