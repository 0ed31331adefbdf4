// A sweep's records (docs/sweeps.md): one JSON record per finished point
// (DIR/points/NAME.json, written after its images: a point is done when its
// record and every file it lists exist), and the manifests made of them
// (manifest.json and manifest.csv, or a shard's manifest-shard-K-of-N.json and
// .csv), read back by `sweep --merge`.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atmosphere/result.h"
#include "backend.h"
#include "sweep_measure.h"
#include "sweep_spec.h"

namespace atmosphere_render {

struct PointRecord {
  std::size_t index = 0;
  std::string name;
  std::string spec_hash;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  // Format ("png", "pfm", ...) -> the file, relative to the manifest's directory.
  std::map<std::string, std::string> files;
  ImageMeasures measures;
  double render_s = 0.0;             // the backend's render, wall time
  std::optional<Rebuilds> rebuilds;  // nothing: a backend without tables
};

// The rebuilds of kind `k` summed over records (e.g. how many transmittance
// tables the sweep built).
struct RebuildTotals {
  int transmittance = 0;
  int multiple_scattering = 0;
  int colour_fit = 0;
  int sky_view = 0;
  int aerial_volume = 0;
  int programs = 0;
};
RebuildTotals total_rebuilds(const std::vector<PointRecord>& records);

nlohmann::ordered_json record_to_json(const PointRecord& record);
atmosphere::Result<PointRecord> record_from_json(const nlohmann::ordered_json& json);

// Where a point's record lives in a sweep's directory.
std::string record_path(const std::string& dir, const std::string& name);
// The record of `name` in `dir` if the point is done: the record is there, of
// `spec_hash`, it lists a file of every format in `formats`, and every file it
// lists exists.
std::optional<PointRecord> done_record(const std::string& dir, const std::string& name,
                                       const std::string& spec_hash,
                                       const std::vector<std::string>& formats);

struct ShardChoice {
  int index = 1;  // 1-based
  int count = 1;
};

// A manifest of `records` (sorted by index). `missing`: the spec's points in
// scope without a record (listed in the JSON).
std::string manifest_json(const SweepSpec& spec, const std::vector<PointRecord>& records,
                          const std::optional<ShardChoice>& shard,
                          const std::vector<std::size_t>& missing);
std::string manifest_csv(const SweepSpec& spec, const std::vector<PointRecord>& records);
// The JSON document of a file a sweep wrote and reads back (a manifest, a
// point's record, the directory's state), read with a size limit of
// `max_bytes` and checked as the parameter files are (check_json_syntax:
// well-formed, no key twice, nested at most kMaxJsonNestingDepth deep); `what`
// names the file in messages ("sweep manifest").
atmosphere::Result<nlohmann::ordered_json> read_sweep_json(const std::string& path,
                                                           std::string_view what,
                                                           std::size_t max_bytes);

// The records of a manifest file, with the spec hash it was written for.
atmosphere::Result<std::vector<PointRecord>> read_manifest(const std::string& path,
                                                           std::string* spec_hash);

}  // namespace atmosphere_render
