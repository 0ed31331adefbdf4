#include "sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "atmosphere/text_input.h"

namespace atmosphere_render {
namespace {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;
using Json = nlohmann::json;

constexpr std::size_t kMaxPoints = 1000000;
// The spec file: a million points listed as explicit values take about 6 bytes
// a value per axis, so 64 MiB holds any valid spec of a few axes (ranges need
// far less); beyond it the read stops (atmosphere/text_input.h).
constexpr std::size_t kMaxSpecBytes = std::size_t{64} << 20;
constexpr std::size_t kMaxListedProblems = 30;
constexpr std::size_t kMaxSummaryChars = 96;

// The spec's keys, and which of them an axis may sweep.
const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> keys = {"description",
                                                "preset",
                                                "params",
                                                "fog",
                                                "camera",
                                                "size",
                                                "scene",
                                                "backend",
                                                "fov_deg",
                                                "yaw_deg",
                                                "pitch_deg",
                                                "altitude_m",
                                                "sun_elevation_deg",
                                                "sun_azimuth_deg",
                                                "exposure",
                                                "quality",
                                                "wavelengths",
                                                "scattering_orders",
                                                "outputs",
                                                "axes",
                                                "combine",
                                                "check",
                                                "contact_sheet",
                                                "sun_disk"};
  return keys;
}

struct ViewField {
  const char* key;
  AxisClass axis_class;
  enum class Type { kNumber, kInteger, kString, kOrders } type;
};
constexpr ViewField kViewFields[] = {
    {"sun_elevation_deg", AxisClass::kSunAltitude, ViewField::Type::kNumber},
    {"sun_azimuth_deg", AxisClass::kSunAltitude, ViewField::Type::kNumber},
    {"altitude_m", AxisClass::kSunAltitude, ViewField::Type::kNumber},
    {"yaw_deg", AxisClass::kCamera, ViewField::Type::kNumber},
    {"pitch_deg", AxisClass::kCamera, ViewField::Type::kNumber},
    {"fov_deg", AxisClass::kCamera, ViewField::Type::kNumber},
    {"exposure", AxisClass::kCamera, ViewField::Type::kNumber},
    {"quality", AxisClass::kQuality, ViewField::Type::kString},
    {"wavelengths", AxisClass::kQuality, ViewField::Type::kInteger},
    {"scattering_orders", AxisClass::kQuality, ViewField::Type::kOrders},
};
// Keys set once for the whole sweep.
constexpr const char* kFixedKeys[] = {"description", "preset", "params",        "fog",     "camera",
                                      "size",        "scene",  "backend",       "outputs", "axes",
                                      "combine",     "check",  "contact_sheet", "sun_disk"};

const ViewField* find_view_field(const std::string& key) {
  for (const ViewField& f : kViewFields) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

// A key or value from the spec, quoted: an excerpt of it (text_input.h).
std::string in_quotes(const std::string& text) { return "'" + atmosphere::excerpt(text) + "'"; }

std::string json_type(const Json& j) {
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  return "null";
}

// A value for a message: a string's text or another value's JSON, as an excerpt
// that never serializes more of the value than it shows.
std::string short_json(const Json& j) {
  return j.is_string() ? atmosphere::excerpt(j.get_ref<const std::string&>())
                       : atmosphere::json_excerpt(j);
}

// Parses strictly: the parameter files' syntax check (malformed text names its
// line and column, a key given twice in one object is an error), then nlohmann.
Status parse_strict(const std::string& text, const std::string& source, Json* out) {
  if (Status s = atmosphere::check_json_syntax(text, source); !s) return s;
  try {
    *out = Json::parse(text);
  } catch (const Json::exception& e) {  // not expected after the check
    return Error{source + ": malformed JSON: " + e.what()};
  }
  return Status::ok_status();
}

// A fields' JSON path, "mie.extinction_per_m.value" or "ozone.absorption_per_m.value[3]",
// as tokens (an index is a token of digits).
bool split_path(const std::string& path, std::vector<std::string>* tokens) {
  std::string current;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (current.empty()) return false;
      tokens->push_back(current);
      current.clear();
    } else if (c == '[') {
      if (!current.empty()) tokens->push_back(current);
      current.clear();
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return false;
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
        return false;
      }
      tokens->push_back("[" + digits);
      i = close;
      if (i + 1 < path.size() && path[i + 1] != '.' && path[i + 1] != '[') return false;
      if (i + 1 < path.size() && path[i + 1] == '.') ++i;
    } else {
      current += c;
    }
  }
  if (!current.empty()) tokens->push_back(current);
  return !tokens->empty() && !path.empty() && path.back() != '.';
}

std::string keys_of(const Json& object) {
  std::vector<std::string> keys;
  for (auto it = object.begin(); it != object.end(); ++it) keys.push_back(it.key());
  return join(keys);
}

// Where `path` is in the atmosphere's JSON; the message says which part is not
// there and what is. A ".value" after a constant spectrum (a number) is that
// number: `mie.extinction_per_m.value` works whether the file writes the
// coefficient as a number or as a power law.
Result<Json::json_pointer> resolve_path(const Json& atmosphere, const std::string& path) {
  std::vector<std::string> tokens;
  if (!split_path(path, &tokens)) {
    return Error{"unknown field path " + in_quotes(path) +
                 ": not a JSON path (keys separated by '.', array elements as [N], e.g. "
                 "mie.extinction_per_m.value)"};
  }
  Json::json_pointer pointer;
  const Json* node = &atmosphere;
  std::string walked;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& token = tokens[i];
    const bool last = i + 1 == tokens.size();
    if (token[0] == '[') {
      const std::size_t index = std::stoul(token.substr(1));
      if (!node->is_array() || index >= node->size()) {
        return Error{"unknown field path " + in_quotes(path) + ": " +
                     in_quotes(walked.empty() ? "(root)" : walked) +
                     (node->is_array() ? " has " + std::to_string(node->size()) + " elements"
                                       : " is not an array")};
      }
      pointer /= index;
      node = &(*node)[index];
      walked += "[" + std::to_string(index) + "]";
      continue;
    }
    if (last && token == "value" && node->is_number()) return pointer;
    if (!node->is_object() || !node->contains(token)) {
      std::string message = "unknown field path " + in_quotes(path) + ": ";
      if (walked.empty()) {
        message += in_quotes(token) + " is neither a view setting (" + sweepable_view_fields() +
                   ") nor a field of the base atmosphere (" + keys_of(*node) + ")";
      } else if (node->is_object()) {
        message += "the base atmosphere's " + in_quotes(walked) + " has no " + in_quotes(token) +
                   " (its fields: " + keys_of(*node) + ")";
      } else {
        message += "the base atmosphere's " + in_quotes(walked) + " is " + json_type(*node) +
                   ", not an object";
      }
      return Error{message};
    }
    pointer /= token;
    node = &(*node)[token];
    walked += (walked.empty() ? "" : ".") + token;
  }
  return pointer;
}

// Sets a view setting from a JSON value, type-checked.
Status apply_view_field(const ViewField& field, const Json& value, RenderSettings* s) {
  const std::string key = field.key;
  switch (field.type) {
    case ViewField::Type::kNumber: {
      if (!value.is_number()) return Error{"expected a number, got " + json_type(value)};
      const double v = value.get<double>();
      if (key == "sun_elevation_deg") s->sun_elevation_deg = v;
      if (key == "sun_azimuth_deg") s->sun_azimuth_deg = v;
      if (key == "altitude_m") s->altitude_m = v;
      if (key == "yaw_deg") s->yaw_deg = v;
      if (key == "pitch_deg") s->pitch_deg = v;
      if (key == "fov_deg") s->fov_deg = v;
      if (key == "exposure") s->exposure = v;
      return Status::ok_status();
    }
    case ViewField::Type::kInteger:
      if (!value.is_number_integer()) {
        return Error{"expected an integer, got " + json_type(value) + " " + short_json(value)};
      }
      // The range is the backend's: prepare_render checks it.
      s->wavelengths = value.get<long long>();
      return Status::ok_status();
    case ViewField::Type::kString:
      if (!value.is_string()) return Error{"expected a string, got " + json_type(value)};
      s->quality = value.get<std::string>();
      return Status::ok_status();
    case ViewField::Type::kOrders:
      if (value.is_number_integer() && value.get<long long>() >= 1) {
        s->scattering_orders = std::to_string(value.get<long long>());
      } else if (value.is_string()) {
        s->scattering_orders = value.get<std::string>();
      } else {
        return Error{"expected an integer >= 1 or \"all\", got " + short_json(value)};
      }
      return Status::ok_status();
  }
  return Status::ok_status();
}

std::string sanitise(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' ||
                      c == '+' || c == '=';
    out += keep ? c : '_';
  }
  return out;
}

// FNV-1a, 64 bits: a stable hash for "has the spec changed", not a secure one.
std::string hash_text(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// The problems found, each a line.
class Problems {
 public:
  void add(const std::string& message) {
    if (seen_.insert(message).second) lines_.push_back(message);
  }
  bool any() const { return !lines_.empty(); }
  Error error(const std::string& source) const {
    std::string message;
    for (std::size_t i = 0; i < lines_.size() && i < kMaxListedProblems; ++i) {
      message += (i ? "\n" : "") + source + ": " + lines_[i];
    }
    if (lines_.size() > kMaxListedProblems) {
      message += "\n" + source + ": ... and " + std::to_string(lines_.size() - kMaxListedProblems) +
                 " more problems";
    }
    return Error{message};
  }

 private:
  std::vector<std::string> lines_;
  std::set<std::string> seen_;
};

std::string axis_name(std::size_t i, const std::string& field) {
  return "axes[" + std::to_string(i) + "] (" + atmosphere::excerpt(field) + ")";
}

// Every line of `message` prefixed by `prefix`.
void add_lines(Problems& problems, const std::string& prefix, const std::string& message) {
  std::istringstream in(message);
  std::string line;
  while (std::getline(in, line)) problems.add(prefix + line);
}

// `relative` against the spec's directory (absolute paths stay).
std::string beside_spec(const std::string& spec_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(spec_path).parent_path() / p).lexically_normal().string();
}

// The values of a range.
std::vector<Json> range_values(double start, double stop, long long count, bool log) {
  std::vector<Json> values;
  for (long long i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
    double v = log ? std::exp(std::log(start) + t * (std::log(stop) - std::log(start)))
                   : start + t * (stop - start);
    if (i == 0) v = start;  // the ends exactly as given
    if (i == count - 1 && count > 1) v = stop;
    values.emplace_back(v);
  }
  return values;
}

}  // namespace

std::string sweepable_view_fields() {
  std::vector<std::string> names;
  for (const ViewField& f : kViewFields) names.emplace_back(f.key);
  return join(names);
}

std::string value_text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value.get<double>());
    return text;
  }
  return value.dump();
}

Result<SweepSpec> load_sweep_spec(const std::string& path, const FindBackend& find_backend,
                                  const std::vector<std::string>& backend_names) {
  const Result<std::string> text = atmosphere::read_text_file(path, "sweep spec", kMaxSpecBytes);
  if (!text) return Error{text.message()};
  Json spec;
  if (Status s = parse_strict(*text, path, &spec); !s) return Error{s.message()};
  Problems problems;
  if (!spec.is_object()) {
    problems.add("the spec must be a JSON object, got " + json_type(spec));
    return problems.error(path);
  }
  for (auto it = spec.begin(); it != spec.end(); ++it) {
    const auto& keys = top_level_keys();
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      problems.add("unknown key " + in_quotes(it.key()) + "; valid: " + join(keys));
    }
  }
  const auto string_at = [&](const std::string& key, std::string* out) {
    if (!spec.contains(key)) return false;
    if (!spec[key].is_string()) {
      problems.add(key + ": expected a string, got " + json_type(spec[key]));
      return false;
    }
    *out = spec[key].get<std::string>();
    return true;
  };

  SweepSpec out;
  out.path = path;

  // The base atmosphere: a preset or a parameter file, and a fog.
  AtmosphereChoice choice;
  std::string params_file;
  if (string_at("params", &params_file)) choice.params_file = beside_spec(path, params_file);
  if (spec.contains("preset") && spec.contains("params")) {
    problems.add("preset and params are mutually exclusive (the atmosphere is one or the other)");
  }
  string_at("preset", &choice.preset);
  std::optional<atmosphere::AtmosphereParams> base;
  {
    auto loaded = load_atmosphere(choice);
    if (!loaded) {
      add_lines(problems, spec.contains("params") ? "params: " : "preset: ", loaded.message());
    } else {
      base = *loaded;
    }
  }
  if (base && spec.contains("fog")) {
    const Json& fog = spec["fog"];
    Result<atmosphere::FogParams> parsed = Error{""};
    if (fog.is_string()) {
      parsed = atmosphere::load_fog_file(beside_spec(path, fog.get<std::string>()));
      if (!parsed) parsed = Error{"fog: " + parsed.message()};
    } else if (fog.is_object()) {
      parsed = atmosphere::fog_from_json(fog.dump(), "fog");  // its lines start "fog: "
    } else {
      parsed = Error{"fog: expected a fog file's path (a string) or a fog object, got " +
                     json_type(fog)};
    }
    if (!parsed) {
      add_lines(problems, "", parsed.message());
      base.reset();  // the axes' atmosphere fields are not looked for in it
    } else {
      base->fog = *parsed;
      if (Status s = atmosphere::validate(*base); !s) {
        add_lines(problems, "fog: does not suit the atmosphere: ", s.message());
        base.reset();
      }
    }
  }

  // The base view.
  RenderSettings settings;
  string_at("camera", &settings.camera);
  std::string size_text;
  if (string_at("size", &size_text)) {
    auto size = parse_size(size_text, "size");
    if (!size) {
      problems.add(size.message());
    } else {
      settings.size = *size;
    }
  }
  std::string scene = "none";
  if (string_at("scene", &scene) && scene != "none" && scene != "demo") {
    problems.add("scene: unknown scene " + in_quotes(scene) + "; valid: none, demo");
  }
  if (scene == "demo") settings.scene.kind = RenderScene::Kind::kDemo;
  out.backend = default_backend_name();
  string_at("backend", &out.backend);
  Backend* backend = find_backend(out.backend);
  if (backend == nullptr) {
    problems.add("backend: unknown backend " + in_quotes(out.backend) +
                 "; valid: " + join(backend_names));
  }
  if (spec.contains("sun_disk")) {
    if (!spec["sun_disk"].is_boolean()) {
      problems.add("sun_disk: expected true or false, got " + json_type(spec["sun_disk"]));
    } else {
      settings.sun_disk = spec["sun_disk"].get<bool>();
    }
  }
  for (const ViewField& field : kViewFields) {
    if (!spec.contains(field.key)) continue;
    if (Status s = apply_view_field(field, spec[field.key], &settings); !s) {
      problems.add(std::string(field.key) + ": " + s.message());
    }
  }

  // Outputs.
  out.formats = {"png"};
  std::vector<std::string> known;
  for (const std::string& ext : atmosphere::image_file_extensions()) known.push_back(ext.substr(1));
  if (spec.contains("outputs")) {
    const Json& outputs = spec["outputs"];
    if (!outputs.is_array()) {
      problems.add("outputs: expected an array of formats (e.g. [\"png\", \"pfm\"]), got " +
                   json_type(outputs));
    } else {
      for (std::size_t i = 0; i < outputs.size(); ++i) {
        const Json& f = outputs[i];
        const std::string at = "outputs[" + std::to_string(i) + "]: ";
        if (!f.is_string()) {
          problems.add(at + "expected a format name, got " + json_type(f));
        } else if (std::find(known.begin(), known.end(), f.get<std::string>()) == known.end()) {
          problems.add(at + "unknown output format " + in_quotes(f.get<std::string>()) +
                       "; valid: " + join(known));
        } else if (std::find(out.formats.begin(), out.formats.end(), f.get<std::string>()) ==
                   out.formats.end()) {
          out.formats.push_back(f.get<std::string>());
        } else if (f.get<std::string>() != "png") {
          problems.add(at + in_quotes(f.get<std::string>()) + " is listed twice");
        }
      }
    }
  }

  // combine.
  std::string combine = "product";
  if (string_at("combine", &combine) && combine != "product" && combine != "zip") {
    problems.add("combine: unknown " + in_quotes(combine) +
                 "; valid: product (every combination of the axes' values) or zip (the "
                 "axes' i-th values together)");
  }
  out.zip = combine == "zip";

  // check.
  if (spec.contains("check")) {
    const Json& check = spec["check"];
    if (!check.is_object()) {
      problems.add("check: expected an object, got " + json_type(check));
    } else {
      for (auto it = check.begin(); it != check.end(); ++it) {
        if (it.key() == "thresholds") {
          if (!it->is_string() && !it->is_object()) {
            problems.add(
                "check.thresholds: expected a string (as --thresholds takes it) or an "
                "object, got " +
                json_type(*it));
          } else {
            out.check_thresholds = *it;
          }
        } else if (it.key() == "golden_format") {
          if (!it->is_string() ||
              std::find(known.begin(), known.end(), it->get<std::string>()) == known.end()) {
            problems.add("check.golden_format: " + short_json(*it) +
                         " is not valid; valid: " + join(known));
          } else {
            out.golden_format = it->get<std::string>();
          }
        } else {
          problems.add("check: unknown key " + in_quotes(it.key()) +
                       "; valid: thresholds, golden_format");
        }
      }
    }
  }

  // contact_sheet.
  if (spec.contains("contact_sheet")) {
    const Json& sheet = spec["contact_sheet"];
    if (!sheet.is_object()) {
      problems.add("contact_sheet: expected an object, got " + json_type(sheet));
    } else {
      for (auto it = sheet.begin(); it != sheet.end(); ++it) {
        const bool columns = it.key() == "columns";
        if (!columns && it.key() != "thumbnail_size") {
          problems.add("contact_sheet: unknown key " + in_quotes(it.key()) +
                       "; valid: columns, thumbnail_size");
          continue;
        }
        const long long lo = columns ? 1 : 16, hi = columns ? 1000 : 1024;
        if (!it->is_number_integer() || it->get<long long>() < lo || it->get<long long>() > hi) {
          problems.add("contact_sheet." + it.key() + ": " + short_json(*it) +
                       " is not valid; valid: an integer in " + std::to_string(lo) + ".." +
                       std::to_string(hi));
        } else {
          (columns ? out.sheet_columns : out.thumbnail_size) =
              static_cast<int>(it->get<long long>());
        }
      }
    }
  }

  // The base atmosphere's JSON, where axes find their fields.
  Json base_json;
  if (base) base_json = Json::parse(atmosphere::params_to_json(*base));

  // Axes.
  if (spec.contains("axes") && !spec["axes"].is_array()) {
    problems.add("axes: expected an array of axes, got " + json_type(spec["axes"]));
  } else if (spec.contains("axes")) {
    const Json& axes = spec["axes"];
    std::set<std::string> fields;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const Json& a = axes[i];
      std::string name = "axes[" + std::to_string(i) + "]";
      if (!a.is_object()) {
        problems.add(name +
                     ": expected an object {\"field\": ..., \"values\": [...]} or "
                     "{\"field\": ..., \"range\": {...}}, got " +
                     json_type(a));
        continue;
      }
      for (auto it = a.begin(); it != a.end(); ++it) {
        if (it.key() != "field" && it.key() != "values" && it.key() != "range" &&
            it.key() != "label") {
          problems.add(name + ": unknown key " + in_quotes(it.key()) +
                       "; valid: field, values, range, label");
        }
      }
      if (!a.contains("field") || !a["field"].is_string()) {
        problems.add(name + ": field: " +
                     (a.contains("field") ? "expected a string, got " + json_type(a["field"])
                                          : std::string("missing (the setting or atmosphere "
                                                        "JSON path this axis sweeps)")));
        continue;
      }
      SweepAxis axis;
      axis.field = a["field"].get<std::string>();
      name = axis_name(i, axis.field);
      if (!fields.insert(axis.field).second) {
        problems.add(name + ": the field is swept by an earlier axis too (one axis per field)");
        continue;
      }
      const ViewField* view = find_view_field(axis.field);
      bool numeric = false;
      if (view != nullptr) {
        axis.axis_class = view->axis_class;
        axis.label = axis.field;
        numeric = view->type == ViewField::Type::kNumber;
      } else if (std::find(std::begin(kFixedKeys), std::end(kFixedKeys), axis.field) !=
                 std::end(kFixedKeys)) {
        problems.add(name + ": " + in_quotes(axis.field) +
                     " cannot be swept (it is set once, at the top level); sweepable: " +
                     sweepable_view_fields() + ", or an atmosphere field by its JSON path");
        continue;
      } else {
        if (!base) continue;  // its problem is listed already
        auto pointer = resolve_path(base_json, axis.field);
        if (!pointer) {
          problems.add(name + ": " + pointer.message());
          continue;
        }
        axis.axis_class = AxisClass::kAtmosphere;
        axis.pointer = *pointer;
        numeric = base_json.at(axis.pointer).is_number();
        axis.label = axis.field;
        const std::string suffix = ".value";
        if (axis.label.size() > suffix.size() &&
            axis.label.compare(axis.label.size() - suffix.size(), suffix.size(), suffix) == 0) {
          axis.label.resize(axis.label.size() - suffix.size());
        }
      }
      if (a.contains("label")) {
        if (!a["label"].is_string() || sanitise(a["label"].get<std::string>()).empty()) {
          problems.add(name + ": label: expected a non-empty string");
        } else {
          axis.label = sanitise(a["label"].get<std::string>());
        }
      }
      const bool has_values = a.contains("values"), has_range = a.contains("range");
      if (has_values == has_range) {
        problems.add(name +
                     ": give exactly one of values (a list) and range ({\"start\", "
                     "\"stop\", \"count\", \"scale\"})");
        continue;
      }
      if (has_values) {
        const Json& values = a["values"];
        if (!values.is_array()) {
          problems.add(name + ": values: expected an array, got " + json_type(values));
          continue;
        }
        if (values.empty()) {
          problems.add(name + ": values: the list is empty (an axis needs at least one value)");
          continue;
        }
        for (const Json& v : values) axis.values.push_back(v);
      } else {
        const Json& r = a["range"];
        const std::string at = name + ": range";
        if (!r.is_object()) {
          problems.add(at +
                       ": expected an object {\"start\", \"stop\", \"count\", \"scale\"}, "
                       "got " +
                       json_type(r));
          continue;
        }
        if (!numeric) {
          problems.add(at + ": the field is not a real number; list its values with \"values\"");
          continue;
        }
        bool ok = true;
        for (auto it = r.begin(); it != r.end(); ++it) {
          if (it.key() != "start" && it.key() != "stop" && it.key() != "count" &&
              it.key() != "scale") {
            problems.add(at + ": unknown key " + in_quotes(it.key()) +
                         "; valid: start, stop, count, scale");
            ok = false;
          }
        }
        for (const char* key : {"start", "stop"}) {
          if (!r.contains(key) || !r[key].is_number()) {
            problems.add(at + "." + key + ": " +
                         (r.contains(key) ? "expected a number, got " + json_type(r[key])
                                          : std::string("missing")));
            ok = false;
          }
        }
        if (!r.contains("count") || !r["count"].is_number_integer() ||
            r["count"].get<long long>() < 1) {
          problems.add(at + ".count: " +
                       (r.contains("count") ? short_json(r["count"]) + " is not valid"
                                            : std::string("missing")) +
                       "; valid: an integer >= 1 (the number of values, ends included)");
          ok = false;
        }
        std::string scale = "linear";
        if (r.contains("scale")) {
          if (!r["scale"].is_string() || (r["scale"] != "linear" && r["scale"] != "log")) {
            problems.add(at + ".scale: " + short_json(r["scale"]) +
                         " is not valid; valid: linear, log");
            ok = false;
          } else {
            scale = r["scale"].get<std::string>();
          }
        }
        if (!ok) continue;
        const double start = r["start"].get<double>(), stop = r["stop"].get<double>();
        const long long count = r["count"].get<long long>();
        if (count > static_cast<long long>(kMaxPoints)) {
          problems.add(at + ".count: " + std::to_string(count) + " is more than " +
                       std::to_string(kMaxPoints) + " values");
          continue;
        }
        if (scale == "log" && !(start > 0.0 && stop > 0.0)) {
          problems.add(at + ": a log range needs start and stop > 0 (got " + format_number(start) +
                       " and " + format_number(stop) + ")");
          continue;
        }
        axis.values = range_values(start, stop, count, scale == "log");
      }
      // Types.
      bool typed = true;
      for (std::size_t j = 0; j < axis.values.size(); ++j) {
        const Json& v = axis.values[j];
        const std::string at = name + ": values[" + std::to_string(j) + "] = " + short_json(v);
        if (view != nullptr) {
          RenderSettings probe = settings;
          if (Status s = apply_view_field(*view, v, &probe); !s) {
            problems.add(at + ": " + s.message());
            typed = false;
          }
        } else if (numeric && !v.is_number()) {
          problems.add(at + ": expected a number (as the atmosphere's " + axis.field +
                       " is), got " + json_type(v));
          typed = false;
        } else if (base_json.at(axis.pointer).is_string() && !v.is_string()) {
          problems.add(at + ": expected a string (as the atmosphere's " + axis.field +
                       " is), got " + json_type(v));
          typed = false;
        }
      }
      if (typed) out.axes.push_back(std::move(axis));
    }
  }
  if (problems.any()) return problems.error(path);

  // The number of points.
  std::size_t count = 1;
  if (out.zip && !out.axes.empty()) {
    count = out.axes.front().values.size();
    for (std::size_t i = 0; i < out.axes.size(); ++i) {
      if (out.axes[i].values.size() != count) {
        problems.add(axis_name(i, out.axes[i].field) + ": has " +
                     std::to_string(out.axes[i].values.size()) + " values, " +
                     axis_name(0, out.axes[0].field) + " " + std::to_string(count) +
                     "; \"combine\": \"zip\" needs the same number of values on every axis");
      }
    }
  } else {
    for (std::size_t i = 0; i < out.axes.size(); ++i) {
      count *= out.axes[i].values.size();
      if (count > kMaxPoints) {
        problems.add("the axes make more than " + std::to_string(kMaxPoints) + " points (at " +
                     axis_name(i, out.axes[i].field) + ")");
        break;
      }
    }
  }
  if (problems.any()) return problems.error(path);

  // The settings that are not swept (every swept view field at its default):
  // a problem there is the spec's, not an axis's.
  {
    RenderSettings probe = settings;
    const RenderSettings defaults;
    for (const SweepAxis& axis : out.axes) {
      const std::string& f = axis.field;
      if (f == "sun_elevation_deg") probe.sun_elevation_deg = defaults.sun_elevation_deg;
      if (f == "sun_azimuth_deg") probe.sun_azimuth_deg = defaults.sun_azimuth_deg;
      if (f == "altitude_m") probe.altitude_m = defaults.altitude_m;
      if (f == "yaw_deg") probe.yaw_deg = defaults.yaw_deg;
      if (f == "pitch_deg") probe.pitch_deg = defaults.pitch_deg;
      if (f == "fov_deg") probe.fov_deg = defaults.fov_deg;
      if (f == "exposure") probe.exposure = defaults.exposure;
      if (f == "quality") probe.quality = defaults.quality;
      if (f == "wavelengths") probe.wavelengths = defaults.wavelengths;
      if (f == "scattering_orders") probe.scattering_orders = defaults.scattering_orders;
    }
    auto prepared = prepare_render(probe, SettingNames::kFields, *backend, false);
    if (!prepared) {
      add_lines(problems, "", prepared.message());
    } else if (Status s = backend->check_options(prepared->options); !s) {
      add_lines(problems, "backend " + out.backend + ": ", s.message());
    }
    if (problems.any()) return problems.error(path);
  }

  // Each axis value on its own against the base: the message names the axis.
  for (std::size_t i = 0; i < out.axes.size(); ++i) {
    const SweepAxis& axis = out.axes[i];
    for (std::size_t j = 0; j < axis.values.size(); ++j) {
      const std::string at = axis_name(i, axis.field) + ": values[" + std::to_string(j) +
                             "] = " + short_json(axis.values[j]) + ": ";
      if (axis.axis_class == AxisClass::kAtmosphere) {
        Json j_atmosphere = base_json;
        j_atmosphere[axis.pointer] = axis.values[j];
        auto params = atmosphere::params_from_json(j_atmosphere.dump(), "the atmosphere");
        if (!params) add_lines(problems, at, params.message());
      } else {
        RenderSettings probe = settings;
        (void)apply_view_field(*find_view_field(axis.field), axis.values[j], &probe);
        auto prepared = prepare_render(probe, SettingNames::kFields, *backend, false);
        if (!prepared) {
          add_lines(problems, at, prepared.message());
        } else if (Status s = backend->check_options(prepared->options); !s) {
          add_lines(problems, at + "backend " + out.backend + ": ", s.message());
        }
      }
    }
  }
  if (problems.any()) return problems.error(path);

  // The points, in the spec's order: with "product" the first axis varies
  // slowest (as nested loops in the listed order); with "zip" point i takes
  // every axis's i-th value.
  const int digits = std::max(4, static_cast<int>(std::to_string(count - 1).size()));
  std::map<std::vector<std::size_t>, std::size_t> atmosphere_of;  // atmosphere values -> index
  for (std::size_t p = 0; p < count; ++p) {
    SweepPoint point;
    point.index = p;
    point.settings = settings;
    std::size_t rest = p;
    point.value_index.assign(out.axes.size(), 0);
    for (std::size_t i = out.axes.size(); i-- > 0;) {
      const std::size_t n = out.axes[i].values.size();
      point.value_index[i] = out.zip ? p : rest % n;
      if (!out.zip) rest /= n;
    }
    std::string summary;
    std::vector<std::size_t> atmosphere_key;
    std::string atmosphere_axes;
    Json j_atmosphere = base_json;
    std::string view_axes;
    for (std::size_t i = 0; i < out.axes.size(); ++i) {
      const SweepAxis& axis = out.axes[i];
      const Json& v = axis.values[point.value_index[i]];
      point.parameters[axis.field] = v;
      const std::string shown =
          v.is_structured() ? "v" + std::to_string(point.value_index[i]) : value_text(v);
      summary += (summary.empty() ? "" : "_") + axis.label + "=" + shown;
      const std::string named = axis_name(i, axis.field) + " = " + short_json(v);
      if (axis.axis_class == AxisClass::kAtmosphere) {
        atmosphere_key.push_back(point.value_index[i]);
        j_atmosphere[axis.pointer] = v;
        atmosphere_axes += (atmosphere_axes.empty() ? "" : ", ") + named;
      } else {
        (void)apply_view_field(*find_view_field(axis.field), v, &point.settings);
        view_axes += (view_axes.empty() ? "" : ", ") + named;
      }
    }
    summary = sanitise(summary);
    if (summary.size() > kMaxSummaryChars) summary.resize(kMaxSummaryChars);
    std::string index = std::to_string(p);
    index.insert(
        0,
        static_cast<std::size_t>(digits) - std::min(index.size(), static_cast<std::size_t>(digits)),
        '0');
    point.name = summary.empty() ? index : index + "_" + summary;

    // The point's atmosphere: the base with its atmosphere axes' values, parsed
    // and validated once per combination.
    auto known_atmosphere = atmosphere_of.find(atmosphere_key);
    if (known_atmosphere == atmosphere_of.end()) {
      auto params = atmosphere::params_from_json(j_atmosphere.dump(), "the atmosphere");
      if (!params) {
        add_lines(problems,
                  "point " + std::to_string(p) + " (" + atmosphere_axes + "): ", params.message());
        continue;
      }
      known_atmosphere = atmosphere_of.emplace(atmosphere_key, out.atmospheres.size()).first;
      out.atmospheres.push_back(*params);
    }
    point.atmosphere = known_atmosphere->second;
    // The combination of view settings (each value passed on its own above).
    auto prepared = prepare_render(point.settings, SettingNames::kFields, *backend, false);
    if (!prepared) {
      add_lines(problems,
                "point " + std::to_string(p) + " (" + view_axes + "): ", prepared.message());
    } else if (Status s = backend->check_options(prepared->options); !s) {
      add_lines(
          problems,
          "point " + std::to_string(p) + " (" + view_axes + "): backend " + out.backend + ": ",
          s.message());
    }
    out.points.push_back(std::move(point));
  }
  if (problems.any()) return problems.error(path);

  // The render order: the atmosphere's axes vary slowest, then the quality's,
  // then the sun's and the altitude's, then the camera's; within a class the
  // spec's order. Tables are then rebuilt only when a field they depend on
  // changes. (With "zip" every axis moves at every point: the spec's order.)
  std::vector<std::vector<std::size_t>> keys(out.points.size());
  for (std::size_t p = 0; p < out.points.size(); ++p) {
    for (int c = 0; c <= static_cast<int>(AxisClass::kCamera); ++c) {
      for (std::size_t i = 0; i < out.axes.size(); ++i) {
        if (static_cast<int>(out.axes[i].axis_class) == c) {
          keys[p].push_back(out.points[p].value_index[i]);
        }
      }
    }
    keys[p].push_back(p);
  }
  out.render_order.resize(out.points.size());
  for (std::size_t p = 0; p < out.points.size(); ++p) out.render_order[p] = p;
  std::sort(out.render_order.begin(), out.render_order.end(),
            [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });

  // The hash of what decides the images.
  Json decisive = spec;
  for (const char* key : {"outputs", "check", "contact_sheet", "description"}) decisive.erase(key);
  out.hash = hash_text(decisive.dump() + "\n" + (base ? base_json.dump() : ""));
  return out;
}

}  // namespace atmosphere_render
