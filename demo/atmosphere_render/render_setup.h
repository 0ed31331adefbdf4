// The per-render setup that `render` and `sweep` share: a view and the
// backend's options from the settings a user gives (the camera, its size and
// direction, where the camera and the sun are, the exposure, the scene, the
// wavelengths, the quality level and the scattering orders), checked in one
// place. Messages name each setting as the caller spells it: render's flags
// (--sun-elevation) or a sweep spec's fields (sun_elevation_deg).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/result.h"
#include "backend.h"
#include "cli_common.h"

namespace atmosphere_render {

// The settings, each as a user gives it (unchecked).
struct RenderSettings {
  std::string camera;        // a camera_names() name; empty: fisheye, perspective with kDemo
  std::optional<Size> size;  // nothing: the camera's default
  double fov_deg = 90.0;     // perspective: horizontal field of view, (0, 180)
  double yaw_deg = 0.0;      // perspective, equirect: azimuth of the view's centre, [-360, 360]
  double pitch_deg = 0.0;    // perspective: elevation of the view's centre, [-90, 90]
  double altitude_m = 1.0;   // camera altitude above the ground, [0, 1e9]
  double sun_elevation_deg = 10.0;                 // [-90, 90]
  double sun_azimuth_deg = 0.0;                    // [-360, 360]
  double exposure = atmosphere::kDefaultExposure;  // cd^-1 m^2, > 0
  bool sun_disk = true;                            // false: the sky without the sun's disk
  // The scene in front of the sky: kNone, kDistance (distance_m and colour
  // checked by the caller) or kDemo (built here, for the view's sun).
  RenderScene scene;
  // [1, the backend's max_wavelengths()]; as given (a sweep's JSON integer may
  // not fit an int), so that prepare_render states the one valid range.
  std::optional<long long> wavelengths;
  // A quality preset's name or a configuration as `bench` names it (key=value ...).
  std::optional<std::string> quality;
  std::optional<std::string> scattering_orders;  // "1", "N", "all": the backend checks it
};

// How messages name the settings.
enum class SettingNames {
  kFlags,   // render's flags: --camera, --size, --sun-elevation, ...
  kFields,  // a sweep spec's keys: camera, size, sun_elevation_deg, ...
};

// A setup ready for Backend::check_options and Backend::render.
struct PreparedRender {
  atmosphere::SkyView view;
  RenderOptions options;     // no progress callback yet
  std::string camera_name;   // the camera's name as camera_names() lists it
  std::string quality_note;  // e.g. "quality fast"; empty without a quality level
};

// Checks every setting (the first problem is the error, a usage error) and
// builds the view and the options; the demo scene is built for the view's sun
// unless `build_scene` is false (a check only: options.scene.demo stays empty).
// The wavelength count is checked against `backend`'s max_wavelengths().
atmosphere::Result<PreparedRender> prepare_render(const RenderSettings& settings,
                                                  SettingNames names, const Backend& backend,
                                                  bool build_scene = true);

// The cameras, e.g. "fisheye, perspective, equirect".
std::string camera_names();
// The camera's default size; false for an unknown camera.
bool camera_default_size(const std::string& camera, Size* size);

}  // namespace atmosphere_render
