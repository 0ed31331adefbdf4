#include "atmosphere/reference.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>

#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "path_quadrature.h"

namespace atmosphere {

double ReferenceCost::samples_per_second() const {
  return seconds > 0.0 ? static_cast<double>(view_samples + shadow_samples) / seconds : 0.0;
}

ReferenceIntegrator::ReferenceIntegrator(const AtmosphereParams& params, ReferenceOptions options)
    : params_(params),
      options_(std::move(options)),
      sampled_(sample_atmosphere(params_, options_.wavelengths_nm)),
      xyz_weights_(spectrum_to_xyz_weights(options_.wavelengths_nm)) {}

namespace {

double mie_phase(const MieMedium& mie, double nu) {
  return mie.phase_model == MiePhaseModel::kCornetteShanks ? cornette_shanks_phase(mie.g, nu)
                                                           : henyey_greenstein_phase(mie.g, nu);
}

struct Counters {
  std::uint64_t view = 0;
  std::uint64_t shadow = 0;
};

// Column density from planet-centred point x toward the sun, or nothing when the
// planet blocks the (point) sun.
std::optional<ColumnDensity> sun_column(const AtmosphereParams& params, const glm::dvec3& x,
                                        const glm::dvec3& sun, int samples, Counters& counters) {
  const double r = glm::length(x);
  const double mu_s = clamp_cosine(glm::dot(x, sun) / r);
  if (ray_meets_ground(r, mu_s, params.bottom_radius_m)) return std::nullopt;
  counters.shadow += static_cast<std::uint64_t>(samples);
  return column_density(params, r, mu_s, distance_to_top(r, mu_s, params.top_radius_m), samples);
}

RayResult trace_ray(const AtmosphereParams& params, const ReferenceOptions& options,
                    const SampledAtmosphere& a, const glm::dvec3& position, const glm::dvec3& dir,
                    const glm::dvec3& sun, Counters& counters) {
  const size_t n = a.wavelengths_nm.size();
  RayResult result;
  result.radiance.assign(n, 0.0);
  result.sun_radiance.assign(n, 0.0);
  result.optical_depth.assign(n, 0.0);
  result.transmittance.assign(n, 1.0);
  const auto segment =
      atmosphere_segment(position, dir, params.bottom_radius_m, params.top_radius_m);
  const double nu = glm::dot(dir, sun);
  if (segment) {
    result.meets_ground = segment->meets_ground;
    thread_local std::vector<detail::PathNode> nodes;
    detail::path_nodes(segment->start_m, segment->end_m, -glm::dot(position, dir),
                       options.view_samples, nodes);
    counters.view += nodes.size();
    const double rayleigh_phase_value = rayleigh_phase(nu);
    const double mie_phase_value = params.mie ? mie_phase(*params.mie, nu) : 0.0;
    ColumnDensity to_camera;                   // column density from the camera to the current node
    double interval_start = segment->start_m;  // where the node's own interval begins
    for (const auto& node : nodes) {
      const glm::dvec3 x = position + node.t_m * dir;
      const ColumnDensity d = densities_at(params, glm::length(x) - params.bottom_radius_m);
      // The nodes' intervals tile the segment in order; the column up to the node
      // itself adds the part of its own interval before it (exact for constant
      // density, second order otherwise).
      const double before_node = node.t_m - interval_start;
      const ColumnDensity at_node{to_camera.rayleigh_m + d.rayleigh_m * before_node,
                                  to_camera.mie_m + d.mie_m * before_node,
                                  to_camera.ozone_m + d.ozone_m * before_node};
      interval_start += node.weight_m;
      to_camera.rayleigh_m += d.rayleigh_m * node.weight_m;
      to_camera.mie_m += d.mie_m * node.weight_m;
      to_camera.ozone_m += d.ozone_m * node.weight_m;
      const auto sun_col = sun_column(params, x, sun, options.shadow_samples, counters);
      if (!sun_col) continue;
      const ColumnDensity total{at_node.rayleigh_m + sun_col->rayleigh_m,
                                at_node.mie_m + sun_col->mie_m, at_node.ozone_m + sun_col->ozone_m};
      const std::vector<double> tau = optical_depth(a, total);
      for (size_t i = 0; i < n; ++i) {
        const double scattering =
            d.rayleigh_m * a.rayleigh_scattering_per_m[i] * rayleigh_phase_value +
            d.mie_m * a.mie_scattering_per_m[i] * mie_phase_value;
        result.radiance[i] +=
            node.weight_m * scattering * a.solar_irradiance[i] * std::exp(-tau[i]);
      }
    }
    result.optical_depth = optical_depth(a, to_camera);
    for (size_t i = 0; i < n; ++i) result.transmittance[i] = std::exp(-result.optical_depth[i]);

    if (segment->meets_ground && options.ground) {
      // Lambertian ground lit by the transmitted (point) sun.
      const glm::dvec3 g = position + segment->end_m * dir;
      const glm::dvec3 normal = glm::normalize(g);
      const double mu_s = glm::dot(normal, sun);
      const auto sun_col = mu_s > 0.0 ? sun_column(params, normal * params.bottom_radius_m, sun,
                                                   options.shadow_samples, counters)
                                      : std::nullopt;
      if (sun_col) {
        const std::vector<double> tau_sun = optical_depth(a, *sun_col);
        for (size_t i = 0; i < n; ++i) {
          result.radiance[i] += a.ground_albedo[i] / kPi * a.solar_irradiance[i] *
                                std::exp(-tau_sun[i]) * mu_s * result.transmittance[i];
        }
      }
    }
  }
  // The sun disk: a uniform disk of solid angle 2 pi (1 - cos alpha) whose
  // radiance integrates to the solar irradiance, seen through the atmosphere.
  const double cos_alpha = std::cos(params.sun_angular_radius_rad);
  if (options.sun_disk && !result.meets_ground && nu >= cos_alpha) {
    const double solid_angle = 2.0 * kPi * (1.0 - cos_alpha);
    for (size_t i = 0; i < n; ++i)
      result.sun_radiance[i] = a.solar_irradiance[i] / solid_angle * result.transmittance[i];
  }
  return result;
}

}  // namespace

RayResult ReferenceIntegrator::trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                                     const glm::dvec3& sun) const {
  Counters counters;
  return trace_ray(params_, options_, sampled_, position_m, direction, sun, counters);
}

Image ReferenceIntegrator::render(const SkyView& view, ReferenceCost* cost,
                                  const std::function<void(double)>& progress) const {
  const auto begin = std::chrono::steady_clock::now();
  Image image(view.camera.width, view.camera.height);
  const glm::dvec3 position = camera_position(params_.bottom_radius_m, view);
  const glm::dvec3 sun = sun_direction(view);
  const int height = view.camera.height;
  std::atomic<int> next_row{0};
  std::atomic<int> rows_done{0};
  std::atomic<std::uint64_t> view_samples{0}, shadow_samples{0};
  // Rows are handed out one at a time; each pixel depends only on its own ray, so
  // the image is the same whatever the thread count or scheduling.
  auto work = [&] {
    Counters counters;
    for (int y = next_row++; y < height; y = next_row++) {
      for (int x = 0; x < view.camera.width; ++x) {
        const auto dir = view_direction(view.camera, x + 0.5, y + 0.5);
        if (!dir) {
          image.at(x, y) = glm::vec4(0.0f);
          continue;
        }
        const RayResult ray = trace_ray(params_, options_, sampled_, position, *dir, sun, counters);
        std::vector<double> total = ray.radiance;
        for (size_t i = 0; i < total.size(); ++i) total[i] += ray.sun_radiance[i];
        const glm::dvec3 rgb = xyz_to_linear_srgb(spectrum_to_xyz(xyz_weights_, total));
        image.at(x, y) = glm::vec4(glm::vec3(rgb), 1.0f);
      }
      ++rows_done;
    }
    view_samples += counters.view;
    shadow_samples += counters.shadow;
  };
  int threads = options_.threads > 0 ? options_.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, height));
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(work);
  if (progress) {
    while (rows_done.load() < height) {
      progress(static_cast<double>(rows_done.load()) / height);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    progress(1.0);
  }
  for (auto& t : pool) t.join();
  if (cost) {
    cost->view_samples = view_samples.load();
    cost->shadow_samples = shadow_samples.load();
    cost->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  return image;
}

}  // namespace atmosphere
