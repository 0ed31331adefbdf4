// What the person at atmosphere-demo controls (the sun, the camera, the fog, the
// exposure, the quality and the atmosphere) and how it becomes the library's
// inputs: the atmosphere's parameters (a preset or a file, with the chosen fog),
// the quality level and the view of one frame. The flags set it at start, the
// keys and the panel change it while the window is open.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/result.h"

namespace atmosphere_demo {

// The ranges the flags, keys and sliders keep to.
constexpr double kMinAltitudeM = 1.0;  // a camera standing on the ground
constexpr double kMaxAltitudeM = 1e6;  // far outside the atmosphere (space)
constexpr double kMinFovDeg = 5.0;
constexpr double kMaxFovDeg = 150.0;
constexpr double kMaxPitchDeg = 89.0;  // the view's up vector is the zenith's
constexpr double kMinExposure = 1e-7;  // cd^-1 m^2: a sun's disk just saturates
constexpr double kMaxExposure = 1.0;   // night skies
constexpr double kMinFogDensityScale = 1e-3;
constexpr double kMaxFogDensityScale = 1e3;

// The atmospheres on offer: the library's presets, then a --params file if any.
struct AtmosphereEntry {
  std::string name;  // a preset's name, or the file's path
  atmosphere::AtmosphereParams params;
};

// The fog choices: "none", "atmosphere" (the atmosphere's own fog section: none
// for the presets) and the fog presets of presets/fog/ by file name without
// ".json" (embedded at build time): exp, exp2, height-fog, homogeneous-fog,
// linear.
std::vector<std::string> fog_choice_names();
constexpr const char* kNoFog = "none";
constexpr const char* kAtmosphereFog = "atmosphere";

struct DemoSettings {
  double sun_elevation_deg = 30.0;  // [-90, 90]
  double sun_azimuth_deg = 0.0;     // from +x toward +y (camera.h); any, wrapped to [0, 360)
  double yaw_deg = 0.0;             // the view's azimuth; any, wrapped to [0, 360)
  double pitch_deg = 10.0;          // the view's elevation, [-kMaxPitchDeg, kMaxPitchDeg]
  double fov_deg = 90.0;            // horizontal, [kMinFovDeg, kMaxFovDeg]
  double altitude_m = 1.7;          // [kMinAltitudeM, kMaxAltitudeM]: eye height
  std::string fog = kNoFog;         // one of fog_choice_names()
  // Multiplies the fog's density: the GL modes' density_per_m (exp, exp2), a
  // medium's extinction; a linear fog's start and end distances are divided by
  // it (a denser linear fog ends nearer). [kMinFogDensityScale, kMaxFogDensityScale].
  double fog_density_scale = 1.0;
  double exposure = atmosphere::kDefaultExposure;  // cd^-1 m^2
  std::string quality = "default";                 // one of quality_preset_names()
  bool multiple_scattering = true;
  int atmosphere = 0;  // index into the AtmosphereEntry list
  bool ui = true;      // the panel, the overlay and the help line are shown
};

// Wraps an angle in degrees to [0, 360).
double wrap_degrees(double deg);
// Keeps every field inside its range (wrapping the azimuths), e.g. after a key.
void clamp_settings(DemoSettings& settings, int atmosphere_count);
// The first field outside its range, named as its flag (e.g. "--altitude: 0 is
// out of range; valid: ..."), or ok.
atmosphere::Status check_settings(const DemoSettings& settings);

// The named fog with its density scaled (nothing for "none"; the atmosphere's
// own for "atmosphere"); an error names the choice and the valid ones.
atmosphere::Result<std::optional<atmosphere::FogParams>> fog_for(
    const std::string& choice, double density_scale,
    const std::optional<atmosphere::FogParams>& atmosphere_fog);
// The atmosphere's parameters with the chosen fog, validated.
atmosphere::Result<atmosphere::AtmosphereParams> atmosphere_for(const DemoSettings& settings,
                                                                const AtmosphereEntry& entry);
// The quality preset's level.
atmosphere::Result<atmosphere::RenderQuality> quality_for(const DemoSettings& settings);
// The perspective view of a width x height frame.
atmosphere::SkyView sky_view_for(const DemoSettings& settings, int width, int height);

}  // namespace atmosphere_demo
