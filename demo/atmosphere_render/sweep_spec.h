// A parameter sweep's spec (docs/sweeps.md): the base render, the axes and how
// they combine, the output formats, the check's settings and the contact
// sheet's layout, read strictly from JSON, expanded into points, each point's
// atmosphere and view checked before anything renders, and the points put in
// the order that rebuilds the renderer's tables least.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/result.h"
#include "backend.h"
#include "render_setup.h"

namespace atmosphere_render {

// How an axis's field affects the renderer's work, slowest-changing first: the
// render order sorts the points by these classes (an atmosphere change
// rebuilds every table, a quality change most of them, the sun or the altitude
// the sky-view table and aerial volume, the camera direction or exposure none).
enum class AxisClass {
  kAtmosphere = 0,   // a field of the atmosphere (its JSON path)
  kQuality = 1,      // quality, wavelengths, scattering_orders
  kSunAltitude = 2,  // sun_elevation_deg, sun_azimuth_deg, altitude_m
  kCamera = 3,       // yaw_deg, pitch_deg, fov_deg, exposure
};

struct SweepAxis {
  std::string field;  // a view setting's key or an atmosphere field's JSON path
  std::string label;  // in point names and contact-sheet labels
  AxisClass axis_class = AxisClass::kCamera;
  // kAtmosphere: where the field is in the atmosphere's JSON.
  nlohmann::json::json_pointer pointer;
  std::vector<nlohmann::json> values;
};

struct SweepPoint {
  std::size_t index = 0;                 // in the spec's point order
  std::string name;                      // file stem: the zero-padded index and a short summary
  std::vector<std::size_t> value_index;  // per axis
  // {field: value} in the axes' order.
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  std::size_t atmosphere = 0;  // index into SweepSpec::atmospheres
  RenderSettings settings;
};

struct SweepSpec {
  std::string path;  // the spec file as given
  // A hash (16 hex digits) of everything that decides the images: the spec
  // without its outputs, check, contact_sheet and description sections, and the
  // base atmosphere as loaded (so a changed parameter or fog file counts).
  std::string hash;
  std::string backend;
  std::vector<std::string> formats;  // file extensions without the dot, "png" first
  std::vector<SweepAxis> axes;
  bool zip = false;
  std::vector<atmosphere::AtmosphereParams> atmospheres;  // the distinct ones, in point order
  std::vector<SweepPoint> points;                         // in the spec's order
  std::vector<std::size_t> render_order;                  // indices into points
  // The check section: its thresholds as given (null: the snapshot module's
  // defaults; a string as --thresholds takes it, or an object; the sweep
  // command parses them with snapshot_check.h) and the goldens' format.
  nlohmann::json check_thresholds;
  std::string golden_format = "pfm";
  // The contact sheet: columns (0: the last axis's value count with "product",
  // else the square root) and the thumbnails' longer side, pixels.
  int sheet_columns = 0;
  int thumbnail_size = 128;
};

// Looks up a backend by name (nullptr: none), for the per-point check_options.
using FindBackend = std::function<Backend*(const std::string& name)>;

// Reads, expands and checks the spec at `path`. Every problem found is listed,
// one per line (each naming the key, or the axis by index and field, and what
// is valid); all are usage errors.
atmosphere::Result<SweepSpec> load_sweep_spec(const std::string& path,
                                              const FindBackend& find_backend,
                                              const std::vector<std::string>& backend_names);

// The view settings an axis may sweep, e.g. "sun_elevation_deg, ...".
std::string sweepable_view_fields();

// A value as names and labels show it: numbers as %g, strings as they are.
std::string value_text(const nlohmann::json& value);

}  // namespace atmosphere_render
