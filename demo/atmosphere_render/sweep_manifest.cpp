#include "sweep_manifest.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "atmosphere/params.h"
#include "atmosphere/text_input.h"

namespace atmosphere_render {
namespace {

using atmosphere::Error;
using atmosphere::Result;
using Json = nlohmann::ordered_json;

Json colour_json(const std::optional<glm::dvec3>& c) {
  if (!c) return nullptr;
  return Json::array({c->r, c->g, c->b});
}

std::optional<glm::dvec3> colour_from(const Json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  return glm::dvec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// The rebuild kinds, in the manifests' order, with their members.
struct RebuildKind {
  const char* key;
  bool Rebuilds::*member;
  int RebuildTotals::*total;
};
constexpr RebuildKind kKinds[] = {
    {"transmittance", &Rebuilds::transmittance, &RebuildTotals::transmittance},
    {"multiple_scattering", &Rebuilds::multiple_scattering, &RebuildTotals::multiple_scattering},
    {"colour_fit", &Rebuilds::colour_fit, &RebuildTotals::colour_fit},
    {"sky_view", &Rebuilds::sky_view, &RebuildTotals::sky_view},
    {"aerial_volume", &Rebuilds::aerial_volume, &RebuildTotals::aerial_volume},
    {"programs", &Rebuilds::programs, &RebuildTotals::programs},
};

// The size limits of the files a sweep reads back (atmosphere/text_input.h). A
// point's record is about 600 bytes plus its parameters' values, a spectral
// table at most (tens of KB): 1 MiB. A manifest lists its points' records:
// 256 MiB is about 400,000 points; a larger one is skipped by --merge with a
// warning, which then takes its points from their own records.
constexpr std::size_t kMaxPointRecordBytes = std::size_t{1} << 20;
constexpr std::size_t kMaxManifestBytes = std::size_t{256} << 20;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

}  // namespace

Result<Json> read_sweep_json(const std::string& path, std::string_view what,
                             std::size_t max_bytes) {
  const Result<std::string> text = atmosphere::read_text_file(path, what, max_bytes);
  if (!text) return Error{text.message()};
  if (atmosphere::Status s = atmosphere::check_json_syntax(*text, path); !s) {
    return Error{s.message()};
  }
  return Json::parse(*text, nullptr, false);
}

RebuildTotals total_rebuilds(const std::vector<PointRecord>& records) {
  RebuildTotals totals;
  for (const PointRecord& r : records) {
    if (!r.rebuilds) continue;
    for (const RebuildKind& k : kKinds) totals.*k.total += (*r.rebuilds).*k.member ? 1 : 0;
  }
  return totals;
}

Json record_to_json(const PointRecord& r) {
  Json j = Json::object();
  j["index"] = r.index;
  j["name"] = r.name;
  j["spec_hash"] = r.spec_hash;
  j["parameters"] = r.parameters;
  j["files"] = Json::object();
  for (const auto& [format, file] : r.files) j["files"][format] = file;
  j["mean_luminance_cd_m2"] = r.measures.mean_luminance_cd_m2;
  j["zenith_linear_srgb"] = colour_json(r.measures.zenith_linear_srgb);
  j["zenith_pixels"] = r.measures.zenith_pixels;
  j["horizon_linear_srgb"] = colour_json(r.measures.horizon_linear_srgb);
  j["horizon_pixels"] = r.measures.horizon_pixels;
  j["render_s"] = r.render_s;
  if (r.rebuilds) {
    j["rebuilds"] = Json::object();
    for (const RebuildKind& k : kKinds) j["rebuilds"][k.key] = (*r.rebuilds).*k.member;
  } else {
    j["rebuilds"] = nullptr;
  }
  return j;
}

Result<PointRecord> record_from_json(const Json& j) {
  try {
    PointRecord r;
    r.index = j.at("index").get<std::size_t>();
    r.name = j.at("name").get<std::string>();
    r.spec_hash = j.at("spec_hash").get<std::string>();
    r.parameters = j.at("parameters");
    for (auto it = j.at("files").begin(); it != j.at("files").end(); ++it) {
      r.files[it.key()] = it->get<std::string>();
    }
    r.measures.mean_luminance_cd_m2 = j.at("mean_luminance_cd_m2").get<double>();
    r.measures.zenith_linear_srgb = colour_from(j.at("zenith_linear_srgb"));
    r.measures.zenith_pixels = j.at("zenith_pixels").get<int>();
    r.measures.horizon_linear_srgb = colour_from(j.at("horizon_linear_srgb"));
    r.measures.horizon_pixels = j.at("horizon_pixels").get<int>();
    r.render_s = j.at("render_s").get<double>();
    if (!j.at("rebuilds").is_null()) {
      Rebuilds b;
      for (const RebuildKind& k : kKinds) b.*k.member = j.at("rebuilds").at(k.key).get<bool>();
      r.rebuilds = b;
    }
    return r;
  } catch (const std::exception& e) {
    return Error{std::string("not a point record: ") + e.what()};
  }
}

std::string record_path(const std::string& dir, const std::string& name) {
  return dir + "/points/" + name + ".json";
}

std::optional<PointRecord> done_record(const std::string& dir, const std::string& name,
                                       const std::string& spec_hash,
                                       const std::vector<std::string>& formats) {
  const std::string path = record_path(dir, name);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const Result<Json> j = read_sweep_json(path, "point record", kMaxPointRecordBytes);
  if (!j) return std::nullopt;
  Result<PointRecord> record = record_from_json(*j);
  if (!record || record->spec_hash != spec_hash || record->name != name) return std::nullopt;
  for (const std::string& format : formats) {
    if (record->files.count(format) == 0) return std::nullopt;  // a format added since
  }
  for (const auto& [format, file] : record->files) {
    if (!std::filesystem::exists(dir + "/" + file, ec)) return std::nullopt;
  }
  return *record;
}

std::string manifest_json(const SweepSpec& spec, const std::vector<PointRecord>& records,
                          const std::optional<ShardChoice>& shard,
                          const std::vector<std::size_t>& missing) {
  Json j = Json::object();
  j["spec"] = spec.path;
  j["spec_hash"] = spec.hash;
  j["backend"] = spec.backend;
  j["points_total"] = spec.points.size();
  if (shard) {
    j["shard"] = {{"index", shard->index}, {"count", shard->count}};
  } else {
    j["shard"] = nullptr;
  }
  j["points_listed"] = records.size();
  j["missing"] = missing;
  Json axes = Json::array();
  for (const SweepAxis& a : spec.axes) {
    Json values = Json::array();
    for (const nlohmann::json& v : a.values) values.push_back(Json::parse(v.dump()));
    axes.push_back({{"field", a.field}, {"label", a.label}, {"values", values}});
  }
  j["axes"] = axes;
  j["combine"] = spec.zip ? "zip" : "product";
  const RebuildTotals totals = total_rebuilds(records);
  j["rebuilds"] = Json::object();
  for (const RebuildKind& k : kKinds) j["rebuilds"][k.key] = totals.*k.total;
  double seconds = 0.0;
  for (const PointRecord& r : records) seconds += r.render_s;
  j["render_s"] = seconds;
  Json points = Json::array();
  for (const PointRecord& r : records) points.push_back(record_to_json(r));
  j["points"] = points;
  return j.dump(2) + "\n";
}

std::string manifest_csv(const SweepSpec& spec, const std::vector<PointRecord>& records) {
  std::string out = "index,name";
  for (const SweepAxis& a : spec.axes) out += "," + csv_field(a.field);
  for (const std::string& f : spec.formats) out += "," + f;
  out +=
      ",mean_luminance_cd_m2,zenith_r,zenith_g,zenith_b,horizon_r,horizon_g,horizon_b,render_s,"
      "rebuilt\n";
  for (const PointRecord& r : records) {
    out += std::to_string(r.index) + "," + csv_field(r.name);
    for (const SweepAxis& a : spec.axes) {
      const auto it = r.parameters.find(a.field);
      std::string text;
      if (it != r.parameters.end()) {
        text = it->is_string()         ? it->get<std::string>()
               : it->is_number_float() ? number(it->get<double>())
                                       : it->dump();
      }
      out += "," + csv_field(text);
    }
    for (const std::string& f : spec.formats) {
      const auto it = r.files.find(f);
      out += "," + csv_field(it == r.files.end() ? "" : it->second);
    }
    out += "," + number(r.measures.mean_luminance_cd_m2);
    for (const auto& colour : {r.measures.zenith_linear_srgb, r.measures.horizon_linear_srgb}) {
      for (int c = 0; c < 3; ++c) out += "," + (colour ? number((*colour)[c]) : std::string());
    }
    out += "," + number(r.render_s) + ",";
    std::string rebuilt;
    if (r.rebuilds) {
      for (const RebuildKind& k : kKinds) {
        if ((*r.rebuilds).*k.member) rebuilt += (rebuilt.empty() ? "" : ";") + std::string(k.key);
      }
    }
    out += rebuilt + "\n";
  }
  return out;
}

Result<std::vector<PointRecord>> read_manifest(const std::string& path, std::string* spec_hash) {
  const Result<Json> read = read_sweep_json(path, "sweep manifest", kMaxManifestBytes);
  if (!read) return Error{read.message()};
  const Json& j = *read;
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array() ||
      !j.contains("spec_hash") || !j["spec_hash"].is_string()) {
    return Error{"'" + path + "' is not a sweep manifest"};
  }
  *spec_hash = j["spec_hash"].get<std::string>();
  std::vector<PointRecord> records;
  for (const Json& p : j["points"]) {
    Result<PointRecord> r = record_from_json(p);
    if (!r) return Error{"'" + path + "': " + r.message()};
    records.push_back(*r);
  }
  return records;
}

}  // namespace atmosphere_render
