#include "demo_settings.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "atmosphere/units.h"
#include "cli_common.h"

// presets/fog/*.json, embedded by demo/CMakeLists.txt (cmake/EmbedFiles.cmake).
namespace atmosphere::embedded {
struct EmbeddedFile {
  const char* name;
  const char* text;
};
extern const EmbeddedFile kFogPresets[];
extern const int kFogPresetsCount;
}  // namespace atmosphere::embedded

namespace atmosphere_demo {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;
using atmosphere_render::check_range;
using atmosphere_render::join;

namespace {

constexpr const char* kJsonSuffix = ".json";

// The embedded fog preset of that name (without ".json"), or null.
const char* fog_preset_text(const std::string& name) {
  for (int i = 0; i < atmosphere::embedded::kFogPresetsCount; ++i) {
    if (atmosphere::embedded::kFogPresets[i].name == name + kJsonSuffix) {
      return atmosphere::embedded::kFogPresets[i].text;
    }
  }
  return nullptr;
}

atmosphere::FogParams scaled(atmosphere::FogParams fog, double scale) {
  fog.density_per_m *= scale;
  fog.extinction_per_m = fog.extinction_per_m.scaled(scale);
  if (fog.mode == atmosphere::FogMode::kLinear) {
    fog.start_m /= scale;
    fog.end_m /= scale;
  }
  return fog;
}

}  // namespace

std::vector<std::string> fog_choice_names() {
  std::vector<std::string> names{kNoFog, kAtmosphereFog};
  std::vector<std::string> presets;
  for (int i = 0; i < atmosphere::embedded::kFogPresetsCount; ++i) {
    std::string name = atmosphere::embedded::kFogPresets[i].name;
    presets.push_back(name.substr(0, name.size() - std::string(kJsonSuffix).size()));
  }
  std::sort(presets.begin(), presets.end());
  names.insert(names.end(), presets.begin(), presets.end());
  return names;
}

double wrap_degrees(double deg) {
  const double wrapped = std::fmod(deg, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}

void clamp_settings(DemoSettings& s, int atmosphere_count) {
  s.sun_elevation_deg = std::clamp(s.sun_elevation_deg, -90.0, 90.0);
  s.sun_azimuth_deg = wrap_degrees(s.sun_azimuth_deg);
  s.yaw_deg = wrap_degrees(s.yaw_deg);
  s.pitch_deg = std::clamp(s.pitch_deg, -kMaxPitchDeg, kMaxPitchDeg);
  s.fov_deg = std::clamp(s.fov_deg, kMinFovDeg, kMaxFovDeg);
  s.altitude_m = std::clamp(s.altitude_m, kMinAltitudeM, kMaxAltitudeM);
  s.fog_density_scale = std::clamp(s.fog_density_scale, kMinFogDensityScale, kMaxFogDensityScale);
  s.exposure = std::clamp(s.exposure, kMinExposure, kMaxExposure);
  s.atmosphere = std::clamp(s.atmosphere, 0, std::max(0, atmosphere_count - 1));
}

Status check_settings(const DemoSettings& s) {
  Status status = check_range("--sun-elevation", s.sun_elevation_deg, -90.0, 90.0, "degrees");
  if (status) status = check_range("--sun-azimuth", s.sun_azimuth_deg, -1e6, 1e6, "degrees");
  if (status) status = check_range("--yaw", s.yaw_deg, -1e6, 1e6, "degrees");
  if (status) status = check_range("--pitch", s.pitch_deg, -kMaxPitchDeg, kMaxPitchDeg, "degrees");
  if (status) status = check_range("--fov", s.fov_deg, kMinFovDeg, kMaxFovDeg, "degrees");
  if (status) status = check_range("--altitude", s.altitude_m, kMinAltitudeM, kMaxAltitudeM, "m");
  if (status) {
    status = check_range("--fog-density", s.fog_density_scale, kMinFogDensityScale,
                         kMaxFogDensityScale, "factor");
  }
  if (status) {
    status = check_range("--exposure", s.exposure, kMinExposure, kMaxExposure, "cd^-1 m^2");
  }
  if (!status) return status;
  const std::vector<std::string> fogs = fog_choice_names();
  if (std::find(fogs.begin(), fogs.end(), s.fog) == fogs.end()) {
    return Error{"--fog: '" + s.fog + "' is not a fog; valid: " + join(fogs)};
  }
  const std::vector<std::string> qualities = atmosphere::quality_preset_names();
  if (std::find(qualities.begin(), qualities.end(), s.quality) == qualities.end()) {
    return Error{"--quality: '" + s.quality +
                 "' is not a quality preset; valid: " + join(qualities)};
  }
  return Status::ok_status();
}

Result<std::optional<atmosphere::FogParams>> fog_for(
    const std::string& choice, double density_scale,
    const std::optional<atmosphere::FogParams>& atmosphere_fog) {
  using Fog = std::optional<atmosphere::FogParams>;
  if (choice == kNoFog) return Fog{};
  if (choice == kAtmosphereFog) {
    return atmosphere_fog ? Fog{scaled(*atmosphere_fog, density_scale)} : Fog{};
  }
  const char* text = fog_preset_text(choice);
  if (text == nullptr) {
    return Error{"no fog named '" + choice + "'; valid: " + join(fog_choice_names())};
  }
  Result<atmosphere::FogParams> fog =
      atmosphere::fog_from_json(text, "presets/fog/" + choice + kJsonSuffix);
  if (!fog) return Error{fog.message()};
  return Fog{scaled(*fog, density_scale)};
}

Result<atmosphere::AtmosphereParams> atmosphere_for(const DemoSettings& settings,
                                                    const AtmosphereEntry& entry) {
  Result<std::optional<atmosphere::FogParams>> fog =
      fog_for(settings.fog, settings.fog_density_scale, entry.params.fog);
  if (!fog) return Error{fog.message()};
  atmosphere::AtmosphereParams params = entry.params;
  params.fog = *fog;
  if (Status s = atmosphere::validate(params); !s) {
    return Error{"the fog '" + settings.fog + "' at density x" +
                 atmosphere_render::format_number(settings.fog_density_scale) +
                 " is not valid: " + s.message()};
  }
  return params;
}

Result<atmosphere::RenderQuality> quality_for(const DemoSettings& settings) {
  return atmosphere::quality_preset(settings.quality);
}

atmosphere::SkyView sky_view_for(const DemoSettings& s, int width, int height) {
  return atmosphere_render::sky_view_in_degrees(s, atmosphere::CameraModel::kPerspective, width,
                                                height);
}

}  // namespace atmosphere_demo
