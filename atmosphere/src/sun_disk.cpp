#include "sun_disk.h"

#include <algorithm>
#include <cmath>

#include "shader_functions.h"

namespace atmosphere {
namespace {

// The quadrature intervals per part of the ray (as the transmittance table's
// texels are integrated).
constexpr int kSamples = 250;

// The disk's linear sRGB radiance (cd m^-2) along the view ray of zenith cosine
// mu from radius r, altitude h: zero where the ray meets the ground.
glm::vec3 disk_radiance(const shader::AtmosphereUniforms& u, float r, float h, float mu) {
  const shader::AtmosphereParameters& a = u.atmosphere;
  if (shader::ray_intersects_ground(a, r, mu)) return glm::vec3(0.0f);
  const shader::vec3 column =
      shader::compute_column_density_to_top_atmosphere_boundary(a, r, mu, kSamples);
  float fog_column = 0.0f;
  if (u.fog.mode == shader::kFogMedium) {
    fog_column = shader::get_view_ray_fog_column(
        u.fog, r, h, mu, 0.0f, shader::distance_to_top_atmosphere_boundary(a, r, mu));
  }
  glm::vec3 rgb(0.0f);
  for (int k = 0; k < a.band_count; ++k) {
    const shader::vec4 t = glm::exp(
        -(shader::get_extinction(u.bands[k], column) + u.bands[k].fog_extinction * fog_column));
    rgb += shader::get_band_radiance_rgb(u.colours[k],
                                         shader::get_sun_disk_radiance(a, u.bands[k], t));
  }
  return rgb;
}

}  // namespace

SunDiskFit fit_sun_disk(const shader::AtmosphereUniforms& u, float r, float h, float mu_s) {
  const shader::AtmosphereParameters& a = u.atmosphere;
  SunDiskFit fit;
  float mu_low = 0.0f;
  float mu_high = 0.0f;
  shader::get_sun_disk_range(mu_s, a.sun_angular_radius, mu_low, mu_high);
  fit.frame = glm::vec4(shader::get_horizon_zenith_angle(a, r), mu_low, mu_high, 0.0f);
  auto mu_of = [&](float x) { return mu_low + 0.5f * (x + 1.0f) * (mu_high - mu_low); };
  // The visible part: from the horizon (or the lower edge) up.
  const float mu_horizon = -shader::get_horizon_distance(a, r) / r;
  const float x_horizon = 2.0f * (mu_horizon - mu_low) / std::max(mu_high - mu_low, 1e-30f) - 1.0f;
  const float x_start = std::clamp(x_horizon + 1e-3f, -1.0f, 1.0f);
  const float xs[3] = {x_start, 0.5f * (x_start + 1.0f), 1.0f};
  glm::vec3 y[3];
  for (int i = 0; i < 3; ++i) {
    // ln of the radiance, floored so that an invisible point stays finite.
    y[i] = glm::log(glm::max(disk_radiance(u, r, h, mu_of(xs[i])), glm::vec3(1e-30f)));
  }
  if (!(xs[2] - xs[0] > 1e-6f)) {  // the disk is wholly below the horizon
    fit.c0 = glm::vec4(y[2], 0.0f);
    return fit;
  }
  // The quadratic through the three points, as coefficients of x.
  const float x0 = xs[0], x1 = xs[1], x2 = xs[2];
  const glm::vec3 d01 = (y[1] - y[0]) / (x1 - x0);
  const glm::vec3 d12 = (y[2] - y[1]) / (x2 - x1);
  const glm::vec3 c2 = (d12 - d01) / (x2 - x0);
  const glm::vec3 c1 = d01 - c2 * (x0 + x1);
  const glm::vec3 c0 = y[0] - x0 * (c1 + c2 * x0);
  fit.c0 = glm::vec4(c0, 0.0f);
  fit.c1 = glm::vec4(c1, 0.0f);
  fit.c2 = glm::vec4(c2, 0.0f);
  return fit;
}

}  // namespace atmosphere
