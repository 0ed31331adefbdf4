#include "atmosphere/quality.h"

#include <cmath>
#include <sstream>

namespace atmosphere {

Status validate(const QualitySettings& q) {
  std::ostringstream error;
  auto check = [&](const char* field, int value, int lo, int hi) {
    if (value < lo || value > hi) {
      error << "quality." << field << " = " << value << " is outside [" << lo << ", " << hi
            << "]\n";
    }
  };
  if (q.sky != SkyMethod::kSkyViewTable && q.sky != SkyMethod::kMarch) {
    error << "quality.sky = " << static_cast<int>(q.sky)
          << " is not a SkyMethod; valid: kSkyViewTable, kMarch\n";
  }
  check("sky_view_width", q.sky_view_width, 2, 4096);
  check("sky_view_height", q.sky_view_height, 2, 4096);
  if (q.sky_view_height % 2 != 0) {
    error << "quality.sky_view_height = " << q.sky_view_height
          << " is odd; valid: an even number (half the rows above the horizon, half below)\n";
  }
  check("sky_view_samples", q.sky_view_samples, 1, 1024);
  check("transmittance_width", q.transmittance_width, 2, 4096);
  check("transmittance_height", q.transmittance_height, 2, 4096);
  check("transmittance_samples", q.transmittance_samples, 1, 4096);
  if (q.aerial != AerialMethod::kVolume && q.aerial != AerialMethod::kMarch) {
    error << "quality.aerial = " << static_cast<int>(q.aerial)
          << " is not an AerialMethod; valid: kVolume, kMarch\n";
  }
  check("aerial_volume_width", q.aerial_volume_width, 2, 512);
  check("aerial_volume_height", q.aerial_volume_height, 2, 512);
  check("aerial_volume_depth", q.aerial_volume_depth, 2, 512);
  check("aerial_volume_samples", q.aerial_volume_samples, 1, 1024);
  if (!(q.aerial_volume_max_distance_m >= 0.0) || !std::isfinite(q.aerial_volume_max_distance_m)) {
    error << "quality.aerial_volume_max_distance_m = " << q.aerial_volume_max_distance_m
          << " must be finite and >= 0 (0: the longest line of sight)\n";
  }
  check("multiple_scattering_width", q.multiple_scattering_width, 2, 256);
  check("multiple_scattering_height", q.multiple_scattering_height, 2, 256);
  check("multiple_scattering_zenith_directions", q.multiple_scattering_zenith_directions, 1, 64);
  check("multiple_scattering_azimuth_directions", q.multiple_scattering_azimuth_directions, 1, 64);
  check("multiple_scattering_samples", q.multiple_scattering_samples, 2, 256);
  check("multiple_scattering_iterations", q.multiple_scattering_iterations, 0, 8);
  std::string text = error.str();
  if (text.empty()) return {};
  text.pop_back();
  return Error{text};
}

}  // namespace atmosphere
