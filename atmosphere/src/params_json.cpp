// The JSON file format of AtmosphereParams (docs/parameters.md describes it).
//
// Reading is strict and reports every problem it finds, one per line, each
// prefixed by the source's name: malformed text (with line and column), duplicate
// keys, unknown keys (with the valid keys and a suggestion for a typo), values of
// the wrong JSON type and missing required keys. Only a structurally correct file
// is converted to AtmosphereParams and then checked by validate(). nlohmann's
// exceptions are caught here and never leave the library.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/text_input.h"
#include "params_internal.h"

namespace atmosphere {
namespace {

using Json = nlohmann::ordered_json;

// --- Reading -------------------------------------------------------------------

// A key's path below `parent`, for messages: a key longer than any valid one is
// quoted as an excerpt (text_input.h), so a message never echoes a huge key.
std::string child_path(const std::string& parent, std::string_view key) {
  const std::string shown = excerpt(key);
  return parent.empty() ? shown : parent + "." + shown;
}

std::string display_path(const std::string& path) { return path.empty() ? "the top level" : path; }

// "a string (\"8000\")": the JSON type of a value and a short excerpt of it.
std::string describe_found(const Json& j) {
  std::string article;
  switch (j.type()) {
    case Json::value_t::object:
      article = "an object";
      break;
    case Json::value_t::array:
      article = "an array";
      break;
    case Json::value_t::string:
      article = "a string";
      break;
    case Json::value_t::boolean:
      article = "a boolean";
      break;
    case Json::value_t::null:
      return "null";
    default:
      article = "a number";
      break;
  }
  return article + " (" + json_excerpt(j) + ")";
}

// Edit distance, for "did you mean" suggestions.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out;
}

class Reader {
 public:
  void error(const std::string& path, const std::string& what) {
    errors_.push_back(display_path(path) + ": " + what);
  }
  const std::vector<std::string>& errors() const { return errors_; }
  bool failed() const { return !errors_.empty(); }

  bool expect_object(const Json& j, const std::string& path) {
    if (j.is_object()) return true;
    error(path, "expected an object, found " + describe_found(j));
    return false;
  }

  // Reports every key of `object` that is not in `valid`; `what` names the kind
  // of object in the message (e.g. "an exponential profile").
  void check_keys(const Json& object, const std::string& path,
                  const std::vector<std::string>& valid, const std::string& what) {
    for (const auto& item : object.items()) {
      const std::string& key = item.key();
      if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
      std::string suggestion;
      // Suggest the closest valid key within 2 edits, or a quarter of the length
      // for long keys (a missing "_rad" suffix). The distance is at least the
      // difference of the lengths: keys far longer than any valid key are not
      // compared (the comparison's cost is the product of the lengths).
      size_t best = std::max<size_t>(2, key.size() / 4) + 1;
      for (const auto& v : valid) {
        const size_t length_difference =
            key.size() > v.size() ? key.size() - v.size() : v.size() - key.size();
        if (length_difference >= best) continue;
        const size_t d = edit_distance(key, v);
        if (d < best) {
          best = d;
          suggestion = v;
        }
      }
      std::string message = "unknown key \"" + excerpt(key) + "\"";
      if (!suggestion.empty()) message += " (did you mean \"" + suggestion + "\"?)";
      message += "; valid keys in " + display_path(path) + (what.empty() ? "" : " (" + what + ")") +
                 ": " + quoted_list(valid);
      error(child_path(path, key), message);
    }
  }

  // The value of `key` in `object`, or null (and an error if it is required).
  const Json* find(const Json& object, const std::string& path, const std::string& key,
                   bool required, const std::string& what = {}) {
    const auto it = object.find(key);
    if (it != object.end()) return &*it;
    if (required) {
      error(child_path(path, key),
            "missing required key" + (what.empty() ? std::string() : " (" + what + " needs it)"));
    }
    return nullptr;
  }

  bool number(const Json& j, const std::string& path, double* out) {
    if (!j.is_number()) {
      error(path, "expected a number, found " + describe_found(j));
      return false;
    }
    *out = j.get<double>();
    return true;
  }

  bool number_key(const Json& object, const std::string& path, const std::string& key,
                  bool required, double* out, const std::string& what = {}) {
    const Json* j = find(object, path, key, required, what);
    return j != nullptr && number(*j, child_path(path, key), out);
  }

  bool string_key(const Json& object, const std::string& path, const std::string& key,
                  bool required, std::string* out, const std::string& what = {}) {
    const Json* j = find(object, path, key, required, what);
    if (j == nullptr) return false;
    if (!j->is_string()) {
      error(child_path(path, key), "expected a string, found " + describe_found(*j));
      return false;
    }
    *out = j->get<std::string>();
    return true;
  }

  bool number_array(const Json& j, const std::string& path, std::vector<double>* out) {
    if (!j.is_array()) {
      error(path, "expected an array of numbers, found " + describe_found(j));
      return false;
    }
    bool ok = true;
    out->clear();
    for (size_t i = 0; i < j.size(); ++i) {
      double v = 0.0;
      ok = number(j[i], path + "[" + std::to_string(i) + "]", &v) && ok;
      out->push_back(v);
    }
    return ok;
  }

  // The value of the enumeration named `name` (the value at `path`); otherwise an
  // error naming the `thing` ("profile type") and the valid names (`plural`).
  template <class E, size_t N>
  bool named(const std::string& path, const std::string& name, const detail::Named<E> (&names)[N],
             const std::string& thing, const std::string& plural, E* out) {
    if (detail::value_of(names, name, out)) return true;
    error(path, "unknown " + thing + " \"" + excerpt(name) + "\"; valid " + plural + ": " +
                    detail::name_list(names, true));
    return false;
  }

  // COLOUR: [r, g, b], exactly three numbers.
  void colour(const Json& j, const std::string& path, glm::dvec3* out) {
    if (!j.is_array() || j.size() != 3) {
      const std::string found =
          j.is_array() ? "an array of " + std::to_string(j.size()) + " (" + json_excerpt(j) + ")"
                       : describe_found(j);
      error(path, "expected an array of 3 numbers [r, g, b], found " + found);
      return;
    }
    for (size_t i = 0; i < 3; ++i) {
      number(j[i], path + "[" + std::to_string(i) + "]", &(*out)[static_cast<glm::length_t>(i)]);
    }
  }

  // SPEC: a number, {"at_nm", "value", "angstrom_exponent"} or {"nm", "value"}.
  // Empty or mismatched tables are left to validate(), which names them the same.
  bool spectrum(const Json& j, const std::string& path, SpectrumSpec* out) {
    if (j.is_number()) {
      *out = SpectrumSpec::constant(j.get<double>());
      return true;
    }
    if (!j.is_object()) {
      error(path,
            "expected a spectrum: a number, {\"at_nm\", \"value\", \"angstrom_exponent\"} or "
            "{\"nm\", \"value\"}; found " +
                describe_found(j));
      return false;
    }
    const size_t errors_before = errors_.size();
    if (j.contains("nm")) {
      check_keys(j, path, {"nm", "value"}, "a table spectrum");
      std::vector<double> nm, values;
      const Json* nm_json = find(j, path, "nm", true, "a table spectrum");
      const Json* value_json = find(j, path, "value", true, "a table spectrum");
      if (nm_json != nullptr) number_array(*nm_json, child_path(path, "nm"), &nm);
      if (value_json != nullptr) number_array(*value_json, child_path(path, "value"), &values);
      *out = SpectrumSpec::table(std::move(nm), std::move(values));
    } else {
      check_keys(j, path, {"at_nm", "value", "angstrom_exponent", "nm"},
                 "a power law {\"at_nm\", \"value\", \"angstrom_exponent\"} or a table "
                 "{\"nm\", \"value\"}");
      double at_nm = 0.0, value = 0.0, exponent = 0.0;
      const std::string what = "a power-law spectrum";
      number_key(j, path, "at_nm", true, &at_nm, what);
      number_key(j, path, "value", true, &value, what);
      number_key(j, path, "angstrom_exponent", true, &exponent, what);
      *out = SpectrumSpec::power_law(value, at_nm, exponent);
    }
    return errors_.size() == errors_before;
  }

  // PROFILE: {"type": "exponential", "scale_height_m"}, {"type": "tent",
  // "center_m", "half_width_m"} or {"type": "constant"}.
  bool profile(const Json& j, const std::string& path, DensityProfile* out) {
    if (!expect_object(j, path)) return false;
    const size_t errors_before = errors_.size();
    std::string type_name;
    if (!string_key(j, path, "type", true, &type_name, "a density profile")) {
      check_keys(j, path, {"type", "scale_height_m", "center_m", "half_width_m"},
                 "a density profile");
      return false;
    }
    DensityProfile::Type type = DensityProfile::Type::kConstant;
    if (!named(child_path(path, "type"), type_name, detail::kProfileTypeNames, "profile type",
               "types", &type)) {
      return false;
    }
    switch (type) {
      case DensityProfile::Type::kExponential: {
        check_keys(j, path, {"type", "scale_height_m"}, "an exponential profile");
        double h = 0.0;
        number_key(j, path, "scale_height_m", true, &h, "an exponential profile");
        *out = DensityProfile::exponential(h);
        break;
      }
      case DensityProfile::Type::kTent: {
        check_keys(j, path, {"type", "center_m", "half_width_m"}, "a tent profile");
        double center = 0.0, half_width = 0.0;
        number_key(j, path, "center_m", true, &center, "a tent profile");
        number_key(j, path, "half_width_m", true, &half_width, "a tent profile");
        *out = DensityProfile::tent(center, half_width);
        break;
      }
      case DensityProfile::Type::kConstant:
        check_keys(j, path, {"type"}, "a constant profile");
        *out = DensityProfile::constant();
        break;
    }
    return errors_.size() == errors_before;
  }

  void rayleigh(const Json& j, const std::string& path, AtmosphereParams* params) {
    if (!expect_object(j, path)) return;
    check_keys(j, path, {"scattering_per_m", "density"}, "the Rayleigh medium");
    RayleighMedium medium;
    if (const Json* s = find(j, path, "scattering_per_m", true)) {
      spectrum(*s, child_path(path, "scattering_per_m"), &medium.scattering_per_m);
    }
    if (const Json* d = find(j, path, "density", true)) {
      profile(*d, child_path(path, "density"), &medium.density);
    }
    params->rayleigh = std::move(medium);
  }

  void mie(const Json& j, const std::string& path, AtmosphereParams* params) {
    if (!expect_object(j, path)) return;
    check_keys(j, path, {"scattering_per_m", "extinction_per_m", "density", "phase"},
               "the Mie medium");
    MieMedium medium;
    if (const Json* s = find(j, path, "scattering_per_m", true)) {
      spectrum(*s, child_path(path, "scattering_per_m"), &medium.scattering_per_m);
    }
    if (const Json* e = find(j, path, "extinction_per_m", true)) {
      spectrum(*e, child_path(path, "extinction_per_m"), &medium.extinction_per_m);
    }
    if (const Json* d = find(j, path, "density", true)) {
      profile(*d, child_path(path, "density"), &medium.density);
    }
    if (const Json* phase = find(j, path, "phase", true)) {
      const std::string phase_path = child_path(path, "phase");
      if (expect_object(*phase, phase_path)) {
        check_keys(*phase, phase_path, {"model", "g"}, "the Mie phase function");
        std::string model;
        if (string_key(*phase, phase_path, "model", false, &model)) {
          named(child_path(phase_path, "model"), model, detail::kMiePhaseModelNames, "phase model",
                "models", &medium.phase_model);
        }
        number_key(*phase, phase_path, "g", true, &medium.g, "the Mie phase function");
      }
    }
    params->mie = std::move(medium);
  }

  void ozone(const Json& j, const std::string& path, AtmosphereParams* params) {
    if (!expect_object(j, path)) return;
    check_keys(j, path, {"absorption_per_m", "density"}, "the ozone medium");
    OzoneMedium medium;
    if (const Json* a = find(j, path, "absorption_per_m", true)) {
      spectrum(*a, child_path(path, "absorption_per_m"), &medium.absorption_per_m);
    }
    if (const Json* d = find(j, path, "density", true)) {
      profile(*d, child_path(path, "density"), &medium.density);
    }
    params->ozone = std::move(medium);
  }

  // The fog medium's phase function: {"model": "henyey-greenstein", "g"}, the
  // model optional (the only one a fog has), g required as in the Mie medium.
  void fog_phase(const Json& j, const std::string& path, double* g) {
    if (!expect_object(j, path)) return;
    check_keys(j, path, {"model", "g"}, "the fog phase function");
    std::string model;
    if (string_key(j, path, "model", false, &model) && model != detail::kFogPhaseModelName) {
      error(child_path(path, "model"), "unsupported phase model \"" + excerpt(model) +
                                           "\" for fog; valid models: \"" +
                                           std::string(detail::kFogPhaseModelName) + "\"");
    }
    number_key(j, path, "g", true, g, "the fog phase function");
  }

  // FOG (fog.h): {"mode": "linear", "start_m", "end_m", "colour", "distance"},
  // {"mode": "exp" | "exp2", "density_per_m", "colour", "distance"} or
  // {"mode": "medium", "extinction_per_m", "albedo", "phase", "density",
  // "ambient_radiance", "start_distance_m", "max_opacity"}. Each mode allows only
  // its own keys; the fields of the other modes keep FogParams' defaults.
  void fog_section(const Json& j, const std::string& path, FogParams* out) {
    if (!expect_object(j, path)) return;
    static const std::vector<std::string> kLinearKeys = {"mode", "start_m", "end_m", "colour",
                                                         "distance"};
    static const std::vector<std::string> kExpKeys = {"mode", "density_per_m", "colour",
                                                      "distance"};
    static const std::vector<std::string> kMediumKeys = {
        "mode",    "extinction_per_m", "albedo",           "phase",
        "density", "ambient_radiance", "start_distance_m", "max_opacity"};
    std::string mode_name;
    if (!string_key(j, path, "mode", true, &mode_name, "a fog")) {
      std::vector<std::string> every_key;
      for (const auto* keys : {&kLinearKeys, &kExpKeys, &kMediumKeys}) {
        for (const auto& key : *keys) {
          if (std::find(every_key.begin(), every_key.end(), key) == every_key.end()) {
            every_key.push_back(key);
          }
        }
      }
      check_keys(j, path, every_key, "a fog");
      return;
    }
    FogParams fog;
    if (!named(child_path(path, "mode"), mode_name, detail::kFogModeNames, "fog mode", "modes",
               &fog.mode)) {
      return;
    }
    const std::string what = "mode \"" + mode_name + "\"";

    if (fog.mode == FogMode::kMedium) {
      check_keys(j, path, kMediumKeys, what);
      if (const Json* e = find(j, path, "extinction_per_m", true, what)) {
        spectrum(*e, child_path(path, "extinction_per_m"), &fog.extinction_per_m);
      }
      if (const Json* a = find(j, path, "albedo", false)) {
        spectrum(*a, child_path(path, "albedo"), &fog.albedo);
      }
      if (const Json* phase = find(j, path, "phase", false)) {
        fog_phase(*phase, child_path(path, "phase"), &fog.g);
      }
      if (const Json* d = find(j, path, "density", true, what)) {
        profile(*d, child_path(path, "density"), &fog.density);
      }
      if (const Json* a = find(j, path, "ambient_radiance", false)) {
        spectrum(*a, child_path(path, "ambient_radiance"), &fog.ambient_radiance);
      }
      number_key(j, path, "start_distance_m", false, &fog.start_distance_m);
      number_key(j, path, "max_opacity", false, &fog.max_opacity);
    } else {
      if (fog.mode == FogMode::kLinear) {
        check_keys(j, path, kLinearKeys, what);
        number_key(j, path, "start_m", true, &fog.start_m, what);
        number_key(j, path, "end_m", true, &fog.end_m, what);
      } else {
        check_keys(j, path, kExpKeys, what);
        number_key(j, path, "density_per_m", true, &fog.density_per_m, what);
      }
      if (const Json* c = find(j, path, "colour", true, what)) {
        colour(*c, child_path(path, "colour"), &fog.colour);
      }
      std::string distance;
      if (string_key(j, path, "distance", false, &distance)) {
        named(child_path(path, "distance"), distance, detail::kFogDistanceNames, "fog distance",
              "distances", &fog.distance);
      }
    }
    *out = std::move(fog);
  }

  // The whole document. Required: bottom_radius_m, top_radius_m. Optional:
  // rayleigh, mie, ozone (absent: no such medium), ground_albedo (0),
  // solar_irradiance (ASTM G-173), sun_angular_radius_rad (0.004675 rad), fog
  // (absent: no fog).
  void document(const Json& j, AtmosphereParams* params) {
    if (!expect_object(j, "")) return;
    check_keys(j, "",
               {"bottom_radius_m", "top_radius_m", "rayleigh", "mie", "ozone", "ground_albedo",
                "solar_irradiance", "sun_angular_radius_rad", "fog"},
               "the atmosphere parameters");
    number_key(j, "", "bottom_radius_m", true, &params->bottom_radius_m);
    number_key(j, "", "top_radius_m", true, &params->top_radius_m);
    if (const Json* r = find(j, "", "rayleigh", false)) rayleigh(*r, "rayleigh", params);
    if (const Json* m = find(j, "", "mie", false)) mie(*m, "mie", params);
    if (const Json* o = find(j, "", "ozone", false)) ozone(*o, "ozone", params);
    if (const Json* a = find(j, "", "ground_albedo", false)) {
      spectrum(*a, "ground_albedo", &params->ground_albedo);
    }
    if (const Json* s = find(j, "", "solar_irradiance", false)) {
      spectrum(*s, "solar_irradiance", &params->solar_irradiance);
    }
    number_key(j, "", "sun_angular_radius_rad", false, &params->sun_angular_radius_rad);
    if (const Json* f = find(j, "", "fog", false)) {
      FogParams fog;
      fog_section(*f, "fog", &fog);
      params->fog = std::move(fog);
    }
  }

 private:
  std::vector<std::string> errors_;
};

// Thrown from the parser's callback when arrays and objects nest deeper than
// kMaxJsonNestingDepth: it stops the parse before the document is any deeper.
struct NestedTooDeeply {};

// Finds duplicate keys while nlohmann parses (it would keep the last silently),
// tracking the path of the container being parsed, and stops a document nested
// too deeply (the work on a document, copies and messages, recurses).
class DuplicateKeyFinder {
 public:
  // `root`: the path of the document itself ("" for a parameter file, "fog" for a
  // fog file).
  explicit DuplicateKeyFinder(std::string root) : root_(std::move(root)) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (stack_.size() >= static_cast<size_t>(kMaxJsonNestingDepth)) throw NestedTooDeeply{};
        stack_.push_back({event == Json::parse_event_t::object_start, {}, {}, 0});
        break;
      case Json::parse_event_t::key: {
        Frame& top = stack_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          duplicates_.push_back(child_path(container_path(), top.key) +
                                ": duplicate key (each key may appear once per object)");
        }
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        stack_.pop_back();
        element_done();
        break;
      case Json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  }
  const std::vector<std::string>& duplicates() const { return duplicates_; }

 private:
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string key;   // objects: the key being parsed
    size_t index = 0;  // arrays: the element being parsed
  };

  void element_done() {
    if (!stack_.empty() && !stack_.back().is_object) ++stack_.back().index;
  }

  // The path of the innermost container (the top frame).
  std::string container_path() const {
    std::string path = root_;
    for (size_t i = 0; i + 1 < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      path = f.is_object ? child_path(path, f.key) : path + "[" + std::to_string(f.index) + "]";
    }
    return path;
  }

  std::string root_;
  std::vector<Frame> stack_;
  std::vector<std::string> duplicates_;
};

// 1-based line and column of the character at byte `offset` (columns count UTF-8
// code points, so a non-ASCII character counts once).
std::pair<size_t, size_t> line_and_column(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  size_t line = 1, column = 1;
  for (size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column;
    }
  }
  return {line, column};
}

std::string location(std::string_view text, size_t offset) {
  const auto [line, column] = line_and_column(text, offset);
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The byte offset of the first array or object opened deeper than `limit`
// (text.size() if none): a linear scan that skips strings. Used on a prefix the
// parser has read without error, where its depth is the parser's.
size_t too_deep_at(std::string_view text, int limit) {
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size();
}

// nlohmann's message without its "[json.exception...] parse error at ...: "
// prefix, the text it quotes ("last read: '...'", the literal of a number too
// large) cut to an excerpt: it may be a whole megabyte-long token.
std::string parse_error_reason(const std::string& what) {
  std::string reason = what;
  const size_t at = what.find("column ");
  const size_t colon = at == std::string::npos ? at : what.find(": ", at);
  if (colon != std::string::npos) {
    reason = what.substr(colon + 2);
  } else {
    const size_t bracket = what.find("] ");
    if (bracket != std::string::npos) reason = what.substr(bracket + 2);
  }
  // The quoted text runs from the first quote to the last.
  const size_t open = reason.find('\'');
  const size_t close = reason.rfind('\'');
  if (open != std::string::npos && close > open) {
    reason = reason.substr(0, open + 1) + excerpt(reason.substr(open + 1, close - open - 1)) +
             reason.substr(close);
  }
  return reason;
}

Error prefixed(std::string_view source, const std::string& lines) {
  std::string message;
  std::istringstream in(lines);
  std::string line;
  while (std::getline(in, line)) {
    if (!message.empty()) message += '\n';
    message += std::string(source) + ": " + line;
  }
  return Error{message};
}

Error prefixed(std::string_view source, const std::vector<std::string>& lines) {
  std::string joined;
  for (const auto& line : lines) joined += line + "\n";
  return prefixed(source, joined);
}

// --- Writing -------------------------------------------------------------------

Json spectrum_json(const SpectrumSpec& spec) {
  switch (spec.kind) {
    case SpectrumSpec::Kind::kConstant:
      return spec.value;
    case SpectrumSpec::Kind::kPowerLaw: {
      Json j = Json::object();
      j["at_nm"] = spec.at_nm;
      j["value"] = spec.value;
      j["angstrom_exponent"] = spec.exponent;
      return j;
    }
    case SpectrumSpec::Kind::kTable: {
      Json j = Json::object();
      j["nm"] = spec.nm;
      j["value"] = spec.values;
      return j;
    }
  }
  return nullptr;
}

Json profile_json(const DensityProfile& profile) {
  Json j = Json::object();
  j["type"] = detail::name_of(detail::kProfileTypeNames, profile.type);
  switch (profile.type) {
    case DensityProfile::Type::kExponential:
      j["scale_height_m"] = profile.scale_height_m;
      break;
    case DensityProfile::Type::kTent:
      j["center_m"] = profile.center_m;
      j["half_width_m"] = profile.half_width_m;
      break;
    case DensityProfile::Type::kConstant:
      break;
  }
  return j;
}

// Writes every key of the fog's mode, defaults included, in the order the reader
// documents them.
Json fog_json(const FogParams& fog) {
  Json j = Json::object();
  j["mode"] = detail::name_of(detail::kFogModeNames, fog.mode);
  if (fog.mode == FogMode::kMedium) {
    j["extinction_per_m"] = spectrum_json(fog.extinction_per_m);
    j["albedo"] = spectrum_json(fog.albedo);
    Json phase = Json::object();
    phase["model"] = detail::kFogPhaseModelName;
    phase["g"] = fog.g;
    j["phase"] = phase;
    j["density"] = profile_json(fog.density);
    j["ambient_radiance"] = spectrum_json(fog.ambient_radiance);
    j["start_distance_m"] = fog.start_distance_m;
    j["max_opacity"] = fog.max_opacity;
    return j;
  }
  if (fog.mode == FogMode::kLinear) {
    j["start_m"] = fog.start_m;
    j["end_m"] = fog.end_m;
  } else {
    j["density_per_m"] = fog.density_per_m;
  }
  j["colour"] = Json::array({fog.colour.r, fog.colour.g, fog.colour.b});
  j["distance"] = detail::name_of(detail::kFogDistanceNames, fog.distance);
  return j;
}

// Pretty-prints with two-space indentation, keeping arrays of numbers compact
// (wrapped at 100 columns) so that a spectral table stays readable.
void write(const Json& j, size_t indent, std::string& out) {
  const std::string pad(indent, ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& item : j.items()) {
      if (!first) out += ",\n";
      first = false;
      out += pad + "  " + Json(item.key()).dump() + ": ";
      write(item.value(), indent + 2, out);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array()) {
    std::vector<std::string> items;
    size_t length = 0;
    bool scalars = true;
    for (const auto& e : j) {
      scalars = scalars && !e.is_structured();
      items.push_back(e.dump());
      length += items.back().size() + 2;
    }
    if (items.empty()) {
      out += "[]";
    } else if (scalars && indent + length < 80) {
      out += "[";
      for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
      out += "]";
    } else if (scalars) {
      out += "[\n" + pad + "  ";
      size_t column = indent + 2;
      for (size_t i = 0; i < items.size(); ++i) {
        const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
        if (i > 0) {
          if (column + 1 + piece.size() > 100) {
            out += "\n" + pad + "  ";
            column = indent + 2;
          } else {
            out += " ";
            ++column;
          }
        }
        out += piece;
        column += piece.size();
      }
      out += "\n" + pad + "]";
    } else {
      out += "[\n";
      for (size_t i = 0; i < j.size(); ++i) {
        out += pad + "  ";
        write(j[i], indent + 2, out);
        out += (i + 1 < j.size() ? ",\n" : "\n");
      }
      out += pad + "]";
    }
  } else {
    out += j.dump();
  }
}

// Parses `text` strictly (duplicate keys are errors; their paths start at
// `root`, the document's own path). On failure the message has one line per
// problem, each prefixed by `source`.
Status parse_document(std::string_view text, std::string_view source, const std::string& root,
                      Json* document) {
  DuplicateKeyFinder duplicates(root);
  try {
    *document = Json::parse(text.begin(), text.end(), std::ref(duplicates));
  } catch (const NestedTooDeeply&) {
    return Error{std::string(source) + ": arrays and objects nested too deeply (limit " +
                 std::to_string(kMaxJsonNestingDepth) + ") at " +
                 location(text, too_deep_at(text, kMaxJsonNestingDepth))};
  } catch (const Json::parse_error& e) {
    // e.byte is the 1-based offset of the character that could not be read.
    const size_t offset = e.byte > 0 ? static_cast<size_t>(e.byte - 1) : 0;
    return Error{std::string(source) + ": malformed JSON at " + location(text, offset) + ": " +
                 parse_error_reason(e.what())};
  } catch (const Json::exception& e) {
    // Numbers too large for a double ("number overflow parsing '1e400'") come as
    // out_of_range without a position; the quoted literal locates them.
    std::string message = std::string(source) + ": malformed JSON";
    const std::string what = e.what();
    const size_t open = what.find('\'');
    const size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    if (close != std::string::npos) {
      // The literal's first occurrence locates it (a linear search: the literal
      // is a number, so its first character starts no other long match).
      const size_t at = text.find(std::string_view(what).substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) message += " at " + location(text, at);
    }
    return Error{message + ": " + parse_error_reason(what)};
  }
  if (!duplicates.duplicates().empty()) return prefixed(source, duplicates.duplicates());
  return Status::ok_status();
}

}  // namespace

Status check_json_syntax(std::string_view text, std::string_view source) {
  Json document;
  return parse_document(text, source, "", &document);
}

namespace {

// The steps every document of the format goes through: parse (root: the
// document's own path), read the structure into a T with `read`, then check its
// values with `check`. Only a structurally correct document is checked.
template <class T, class Read, class Check>
Result<T> from_json(std::string_view text, std::string_view source, const std::string& root,
                    Read read, Check check) {
  Json document;
  const Status parsed = parse_document(text, source, root, &document);
  if (!parsed.ok()) return Error{parsed.message()};

  T value;
  Reader reader;
  try {
    read(reader, document, &value);
  } catch (const std::exception& e) {  // not expected: every access is type-checked
    return Error{std::string(source) + ": " + e.what()};
  }
  if (reader.failed()) return prefixed(source, reader.errors());

  const Status status = check(value);
  if (!status.ok()) return prefixed(source, status.message());
  return value;
}

// The whole of the file at `path` (at most kMaxParameterFileBytes), or why it
// cannot be read.
Status read_file(const std::string& path, std::string* text) {
  Result<std::string> contents = read_text_file(path, "parameter file", kMaxParameterFileBytes);
  if (!contents) return contents.status();
  *text = std::move(*contents);
  return Status::ok_status();
}

}  // namespace

Result<AtmosphereParams> params_from_json(std::string_view text, std::string_view source) {
  return from_json<AtmosphereParams>(
      text, source, "",
      [](Reader& reader, const Json& j, AtmosphereParams* params) { reader.document(j, params); },
      [](const AtmosphereParams& params) { return validate(params); });
}

Result<FogParams> fog_from_json(std::string_view text, std::string_view source) {
  return from_json<FogParams>(
      text, source, "fog",
      [](Reader& reader, const Json& j, FogParams* fog) { reader.fog_section(j, "fog", fog); },
      detail::validate_fog);
}

Result<AtmosphereParams> load_params_file(const std::string& path) {
  std::string text;
  const Status status = read_file(path, &text);
  if (!status.ok()) return Error{status.message()};
  return params_from_json(text, path);
}

Result<FogParams> load_fog_file(const std::string& path) {
  std::string text;
  const Status status = read_file(path, &text);
  if (!status.ok()) return Error{status.message()};
  return fog_from_json(text, path);
}

std::string params_to_json(const AtmosphereParams& params) {
  Json j = Json::object();
  j["bottom_radius_m"] = params.bottom_radius_m;
  j["top_radius_m"] = params.top_radius_m;
  if (params.rayleigh) {
    Json r = Json::object();
    r["scattering_per_m"] = spectrum_json(params.rayleigh->scattering_per_m);
    r["density"] = profile_json(params.rayleigh->density);
    j["rayleigh"] = r;
  }
  if (params.mie) {
    Json m = Json::object();
    m["scattering_per_m"] = spectrum_json(params.mie->scattering_per_m);
    m["extinction_per_m"] = spectrum_json(params.mie->extinction_per_m);
    m["density"] = profile_json(params.mie->density);
    Json phase = Json::object();
    phase["model"] = detail::name_of(detail::kMiePhaseModelNames, params.mie->phase_model);
    phase["g"] = params.mie->g;
    m["phase"] = phase;
    j["mie"] = m;
  }
  if (params.ozone) {
    Json o = Json::object();
    o["absorption_per_m"] = spectrum_json(params.ozone->absorption_per_m);
    o["density"] = profile_json(params.ozone->density);
    j["ozone"] = o;
  }
  j["ground_albedo"] = spectrum_json(params.ground_albedo);
  j["solar_irradiance"] = spectrum_json(params.solar_irradiance);
  j["sun_angular_radius_rad"] = params.sun_angular_radius_rad;
  if (params.fog) j["fog"] = fog_json(*params.fog);
  std::string out;
  write(j, 0, out);
  out += "\n";
  return out;
}

}  // namespace atmosphere
