#include "atmosphere/lighting.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "atmosphere/colour.h"
#include "multiple_scattering_table.h"
#include "scattering_orders_tables.h"
#include "shader_functions.h"
#include "shader_uniforms.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

constexpr double kPiD = 3.14159265358979323846;

Status check_wavelengths(const std::vector<double>& wavelengths_nm, const char* field) {
  const int max_count = 4 * shader::kMaxBands;
  if (wavelengths_nm.empty() || static_cast<int>(wavelengths_nm.size()) > max_count) {
    return Error{std::string(field) + ": " + std::to_string(wavelengths_nm.size()) +
                 " wavelengths; valid: 1 to " + std::to_string(max_count)};
  }
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    const double w = wavelengths_nm[i];
    if (!(w >= kMinWavelengthNm && w <= kMaxWavelengthNm)) {
      return Error{std::string(field) + "[" + std::to_string(i) + "] = " + std::to_string(w) +
                   " nm; valid: [360, 830] nm"};
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (wavelengths_nm[j] == w) {
        return Error{std::string(field) + ": " + std::to_string(w) +
                     " nm appears twice; the wavelengths must be distinct"};
      }
    }
  }
  return Status::ok_status();
}

Status check_point(const AtmosphereParams& params, double altitude_m,
                   const glm::dvec3& sun_direction) {
  const double thickness = params.top_radius_m - params.bottom_radius_m;
  if (!(altitude_m >= 0.0 && altitude_m <= thickness)) {
    return Error{"altitude_m = " + std::to_string(altitude_m) + "; valid: [0, " +
                 std::to_string(thickness) + "] m (ground to the top of the atmosphere)"};
  }
  const double length =
      std::sqrt(sun_direction.x * sun_direction.x + sun_direction.y * sun_direction.y +
                sun_direction.z * sun_direction.z);
  if (!std::isfinite(length) || !(length > 0.0)) {
    return Error{"sun_direction must be finite and non-zero (toward the sun, +z up)"};
  }
  return Status::ok_status();
}

glm::dvec3 unit(const glm::dvec3& v) {
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return v / length;
}

// One band's transmittance from radius r (altitude h) toward zenith cosine
// mu_s, for a ray that leaves through the top: air and ozone by the shared
// quadrature, a fog medium in closed form (as a shadow ray sees it).
shader::vec4 sun_transmittance(const shader::AtmosphereUniforms& u, int band,
                               const shader::vec3& column, float fog_column) {
  return glm::exp(
      -(shader::get_extinction(u.bands[band], column) + u.bands[band].fog_extinction * fog_column));
}

}  // namespace

Result<SunLight> sun_light(const AtmosphereParams& params, double altitude_m,
                           const glm::dvec3& sun_direction, const SunLightOptions& options) {
  if (Status s = validate(params); !s.ok()) return Error{s.message()};
  if (Status s = check_wavelengths(options.wavelengths_nm, "SunLightOptions::wavelengths_nm");
      !s.ok()) {
    return Error{s.message()};
  }
  if (!(options.samples >= 1 && options.samples <= 100000)) {
    return Error{"SunLightOptions::samples = " + std::to_string(options.samples) +
                 "; valid: [1, 100000]"};
  }
  if (Status s = check_point(params, altitude_m, sun_direction); !s.ok()) return Error{s.message()};

  const std::vector<glm::dvec3> xyz = spectrum_to_xyz_weights(options.wavelengths_nm);
  // No table is read: its size only fills the block's fields.
  const shader::AtmosphereUniforms u =
      make_atmosphere_uniforms(params, options.wavelengths_nm, xyz, 2, 2);
  const shader::AtmosphereParameters& a = u.atmosphere;
  const glm::dvec3 s = unit(sun_direction);
  const auto h = static_cast<float>(altitude_m);
  const float r = shader::clamp_radius(a, static_cast<float>(params.bottom_radius_m + altitude_m));
  const auto mu_s = static_cast<float>(std::clamp(s.z, -1.0, 1.0));

  SunLight light;
  light.visible_fraction = shader::get_sun_visible_fraction(a, r, mu_s);
  if (light.visible_fraction <= 0.0) return light;
  // The disk's centre may be just below the horizon while its upper part is
  // seen: its transmittance is then the horizon ray's (as the table lookup
  // clamps there), not that of a ray through the planet.
  const float mu_horizon = -shader::get_horizon_distance(a, r) / r;
  const float mu = std::max(mu_s, mu_horizon);
  const shader::vec3 column =
      shader::compute_column_density_to_top_atmosphere_boundary(a, r, mu, options.samples);
  float fog_column = 0.0f;
  if (u.fog.mode == shader::kFogMedium) {
    fog_column = shader::get_fog_column(u.fog.profile, r, h, mu,
                                        shader::distance_to_top_atmosphere_boundary(a, r, mu));
  }
  glm::dvec3 rgb(0.0);
  for (int k = 0; k < a.band_count; ++k) {
    const shader::vec4 irradiance =
        u.bands[k].solar_irradiance * sun_transmittance(u, k, column, fog_column);
    rgb += glm::dvec3(shader::get_band_radiance_rgb(u.colours[k], irradiance));
  }
  light.illuminance_lux = glm::max(rgb * light.visible_fraction, glm::dvec3(0.0));
  light.horizontal_illuminance_lux = light.illuminance_lux * std::max(s.z, 0.0);
  const double half = 0.5 * params.sun_angular_radius_rad;
  light.disk_radiance = light.illuminance_lux / (4.0 * kPiD * std::sin(half) * std::sin(half));
  return light;
}

struct SkyLight::State {
  AtmosphereParams params;
  SkyLightOptions options;
  shader::AtmosphereUniforms uniforms{};
  TransmittanceTable transmittance;
  MultipleScatteringTable multiple_scattering;
  double build_seconds = 0.0;
  // Gauss-Legendre nodes and weights on [0, 1] and the azimuth's midpoints.
  std::vector<double> unit_nodes;
  std::vector<double> unit_weights;
};

SkyLight::SkyLight(std::shared_ptr<const State> state) : state_(std::move(state)) {}

const AtmosphereParams& SkyLight::params() const { return state_->params; }
const SkyLightOptions& SkyLight::options() const { return state_->options; }
double SkyLight::build_seconds() const { return state_->build_seconds; }

Result<SkyLight> SkyLight::create(const AtmosphereParams& params, const SkyLightOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  if (Status s = validate(params); !s.ok()) return Error{s.message()};
  if (Status s = validate(options.quality); !s.ok()) return Error{s.message()};
  if (Status s = check_wavelengths(options.wavelengths_nm, "SkyLightOptions::wavelengths_nm");
      !s.ok()) {
    return Error{s.message()};
  }
  const auto in_range = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!in_range(options.zenith_nodes, 2, 256) || !in_range(options.azimuth_nodes, 2, 256)) {
    return Error{"SkyLightOptions::zenith_nodes = " + std::to_string(options.zenith_nodes) +
                 ", azimuth_nodes = " + std::to_string(options.azimuth_nodes) +
                 "; valid: each in [2, 256]"};
  }
  if (!in_range(options.view_samples, 4, 4096)) {
    return Error{"SkyLightOptions::view_samples = " + std::to_string(options.view_samples) +
                 "; valid: [4, 4096]"};
  }
  auto state = std::make_shared<State>();
  state->params = params;
  state->options = options;
  TransmittanceTableOptions table_options;
  table_options.width = options.quality.transmittance_width;
  table_options.height = options.quality.transmittance_height;
  table_options.samples = options.quality.transmittance_samples;
  table_options.threads = options.threads;
  Result<TransmittanceTable> table =
      build_transmittance_table(params, options.wavelengths_nm, table_options);
  if (!table.ok()) return Error{table.message()};
  state->transmittance = std::move(table).value();
  state->uniforms = make_atmosphere_uniforms(
      params, options.wavelengths_nm, spectrum_to_xyz_weights(options.wavelengths_nm),
      state->transmittance.width, state->transmittance.height);
  if (options.multiple_scattering) {
    const shader::sampler2DArray t{state->transmittance.data.data(), state->transmittance.width,
                                   state->transmittance.height, state->transmittance.layers};
    state->multiple_scattering =
        build_multiple_scattering_table(state->uniforms, t, options.quality, options.threads);
  }
  sos::gauss_legendre(options.zenith_nodes, 0.0, 1.0, state->unit_nodes, state->unit_weights);
  state->build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return SkyLight(std::move(state));
}

Result<SkyIrradiance> SkyLight::irradiance(double altitude_m,
                                           const glm::dvec3& sun_direction) const {
  const State& st = *state_;
  if (Status s = check_point(st.params, altitude_m, sun_direction); !s.ok()) {
    return Error{s.message()};
  }
  const glm::dvec3 sun = unit(sun_direction);
  // The sky is symmetric about the plane of the zenith and the sun: march in
  // the frame with the sun at azimuth 0, project in the caller's frame.
  const double sun_azimuth = std::atan2(sun.y, sun.x);
  const double sun_sin = std::sqrt(std::max(0.0, 1.0 - sun.z * sun.z));
  const glm::dvec3 march_sun(sun_sin, 0.0, sun.z);

  shader::ViewParameters view{};
  view.view_samples = st.options.view_samples;
  view.shadow_samples = 1;
  view.ground = 1;
  view.sun_disk = 0;  // the sun's beam is sun_light()'s
  view.multiple_scattering = st.options.multiple_scattering ? 1 : 0;
  const double r = st.params.bottom_radius_m + altitude_m;
  view.camera = shader::vec4(0.0f, 0.0f, static_cast<float>(r), static_cast<float>(altitude_m));
  view.sun_direction = shader::vec4(shader::vec3(march_sun), 0.0f);
  const shader::sampler2DArray transmittance{st.transmittance.data.data(), st.transmittance.width,
                                             st.transmittance.height, st.transmittance.layers};
  const shader::sampler2DArray multiple =
      st.options.multiple_scattering ? st.multiple_scattering.sampler() : shader::sampler2DArray{};

  // The zenith cosine's intervals: below the planet's horizon, between it and
  // the horizontal (empty on the ground), above.
  const double mu_horizon = -std::sqrt(
      std::max(0.0, 1.0 - (st.params.bottom_radius_m / r) * (st.params.bottom_radius_m / r)));
  const double intervals[3][2] = {{-1.0, mu_horizon}, {mu_horizon, 0.0}, {0.0, 1.0}};
  const int azimuths = st.options.azimuth_nodes;
  SkyIrradiance out;
  ShProjection projection;
  for (int interval = 0; interval < 3; ++interval) {
    const double lo = intervals[interval][0];
    const double width = intervals[interval][1] - lo;
    if (!(width > 0.0)) continue;
    for (std::size_t i = 0; i < st.unit_nodes.size(); ++i) {
      const double mu = lo + width * st.unit_nodes[i];
      const double sin_mu = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      // Each azimuth node over [0, pi] and its mirror image over [pi, 2 pi].
      const double weight_sr = width * st.unit_weights[i] * (kPiD / azimuths);
      for (int j = 0; j < azimuths; ++j) {
        const double phi = (j + 0.5) * kPiD / azimuths;
        const glm::dvec3 d(sin_mu * std::cos(phi), sin_mu * std::sin(phi), mu);
        shader::ViewRay ray;
        shader::get_camera_view_ray(st.uniforms, view, shader::vec3(d), ray);
        const glm::dvec3 radiance = glm::max(
            glm::dvec3(shader::get_sky_radiance(st.uniforms, view, transmittance, multiple, ray)),
            glm::dvec3(0.0));
        if (interval == 2) out.horizontal_lux += radiance * (2.0 * mu * weight_sr);
        for (double side : {1.0, -1.0}) {
          const double azimuth = sun_azimuth + side * phi;
          projection.add(glm::dvec3(sin_mu * std::cos(azimuth), sin_mu * std::sin(azimuth), mu),
                         weight_sr, radiance);
        }
      }
    }
  }
  out.radiance_sh = projection.coefficients();
  out.irradiance_sh = sh_irradiance_from_radiance(out.radiance_sh);
  return out;
}

}  // namespace atmosphere
