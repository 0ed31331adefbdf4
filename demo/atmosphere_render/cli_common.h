// Helpers shared by the atmosphere-render subcommands: exit codes, the
// --preset/--params pair, strict parsing of sizes and wavelength lists, and range
// checks whose messages name the flag, its value and what is valid.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/params.h"
#include "atmosphere/result.h"
#include "atmosphere/units.h"

namespace CLI {
class App;
}

namespace atmosphere_render {

// Exit codes.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;       // a failure at run time (e.g. the output cannot be written)
constexpr int kExitUsage = 2;         // a bad flag, value, parameter file, preset, ...
constexpr int kExitImagesDiffer = 3;  // a snapshot check or compare: the images differ

// A subcommand: its CLI11 app and what runs it once the command line is parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// --preset NAME | --params FILE (mutually exclusive; default: the earth preset).
struct AtmosphereChoice {
  std::string preset = "earth";
  std::string params_file;
};
void add_atmosphere_options(CLI::App& app, AtmosphereChoice& choice);
// The preset or the parsed and validated file; every error is a usage error.
atmosphere::Result<atmosphere::AtmosphereParams> load_atmosphere(const AtmosphereChoice& choice);

// "WxH" with positive decimal integers (no signs, spaces or other characters),
// each at most kMaxImageSide.
constexpr int kMaxImageSide = 16384;
struct Size {
  int width = 0;
  int height = 0;
};
atmosphere::Result<Size> parse_size(const std::string& text, const std::string& flag);

// A comma-separated list of wavelengths in nm, each in [360, 830], strictly
// increasing, at least one.
atmosphere::Result<std::vector<double>> parse_wavelength_list(const std::string& text,
                                                              const std::string& flag);

// The path tracer's flags, shared by probe and render: --scattering-orders
// N|all (1: the single-scattering reference integrator; N > 1 or all: the path
// tracer, orders 1..N or every order), --samples N (paths per wavelength per
// view ray) and --seed S. Each is parsed strictly (decimal digits only).
struct ScatteringChoice {
  int max_orders = 1;  // 0: every order
  int samples = 256;
  std::uint64_t seed = 1;
  bool path_traced() const { return max_orders != 1; }
};
constexpr int kMaxPathSamples = 1 << 24;
// The flags as given (nullptr: not given); the message names the flag and what
// is valid, and --samples or --seed with --scattering-orders 1 is an error.
atmosphere::Result<ScatteringChoice> parse_scattering_choice(const std::string* orders,
                                                             const std::string* samples,
                                                             const std::string* seed);

// "R,G,B": exactly three comma-separated finite numbers, each >= 0 (a linear sRGB
// colour in cd m^-2).
atmosphere::Result<glm::dvec3> parse_linear_srgb(const std::string& text, const std::string& flag);

// `value` must be finite and in [lo, hi]; the message names the flag and unit.
atmosphere::Status check_range(const std::string& flag, double value, double lo, double hi,
                               const std::string& unit);
// `value` must be finite and > 0.
atmosphere::Status check_positive(const std::string& flag, double value, const std::string& unit);
atmosphere::Status check_int_range(const std::string& flag, long long value, long long lo,
                                   long long hi);

// The view of the tools' settings `s`, which name their angles in degrees as the
// flags do (fov_deg, yaw_deg, pitch_deg, sun_elevation_deg, sun_azimuth_deg) and
// the camera's altitude in m (altitude_m).
template <class Settings>
atmosphere::SkyView sky_view_in_degrees(const Settings& s, atmosphere::CameraModel model, int width,
                                        int height) {
  atmosphere::SkyView view;
  view.camera.model = model;
  view.camera.width = width;
  view.camera.height = height;
  view.camera.fov_rad = atmosphere::radians(s.fov_deg);
  view.camera.yaw_rad = atmosphere::radians(s.yaw_deg);
  view.camera.pitch_rad = atmosphere::radians(s.pitch_deg);
  view.altitude_m = s.altitude_m;
  view.sun_elevation_rad = atmosphere::radians(s.sun_elevation_deg);
  view.sun_azimuth_rad = atmosphere::radians(s.sun_azimuth_deg);
  return view;
}

// A number as "%g" would print it, e.g. 180 or 0.0001.
std::string format_number(double value);

// Comma-separated list, e.g. "a, b, c".
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

// Prints "atmosphere-render <command>: error: <message>" to stderr and returns the
// exit code (usage errors also get a pointer to --help).
int usage_error(const std::string& command, const std::string& message);
int runtime_error(const std::string& command, const std::string& message);

}  // namespace atmosphere_render
