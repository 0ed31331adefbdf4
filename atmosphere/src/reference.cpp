#include "atmosphere/reference.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <thread>

#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "fog_window.h"
#include "parallel_rows.h"
#include "path_quadrature.h"

namespace atmosphere {

double ReferenceCost::samples_per_second() const {
  return seconds > 0.0 ? static_cast<double>(view_samples + shadow_samples) / seconds : 0.0;
}

ReferenceIntegrator::ReferenceIntegrator(const AtmosphereParams& params, ReferenceOptions options)
    : params_(params),
      options_(std::move(options)),
      sampled_(sample_atmosphere(params_, options_.wavelengths_nm)),
      xyz_weights_(spectrum_to_xyz_weights(options_.wavelengths_nm)),
      srgb_transmittance_weights_(transmittance_to_linear_srgb_weights(xyz_weights_)) {}

namespace {

double mie_phase(const MieMedium& mie, double nu) {
  return mie.phase_model == MiePhaseModel::kCornetteShanks ? cornette_shanks_phase(mie.g, nu)
                                                           : henyey_greenstein_phase(mie.g, nu);
}

// The GL fog factor (OpenGL 2.1, section 3.10) in double precision, clamped to
// [0, 1]; 1 for anything but a GL mode. `c` is the caller's distance, m.
double gl_fog_factor(const FogParams& fog, double c) {
  double f = 1.0;
  switch (fog.mode) {
    case FogMode::kLinear:
      f = (fog.end_m - c) / (fog.end_m - fog.start_m);
      break;
    case FogMode::kExp:
      f = std::exp(-fog.density_per_m * c);
      break;
    case FogMode::kExp2: {
      const double x = fog.density_per_m * c;
      f = std::exp(-x * x);
      break;
    }
    case FogMode::kMedium:
      break;
  }
  return std::clamp(f, 0.0, 1.0);
}

struct Counters {
  std::uint64_t view = 0;
  std::uint64_t shadow = 0;
};

// Column density from planet-centred point x toward the sun, or nothing when the
// planet blocks the (point) sun. It includes the fog at its plain density.
std::optional<ColumnDensity> sun_column(const AtmosphereParams& params, const glm::dvec3& x,
                                        const glm::dvec3& sun, int samples, Counters& counters) {
  const double r = glm::length(x);
  const double mu_s = clamp_cosine(glm::dot(x, sun) / r);
  if (ray_meets_ground(r, mu_s, params.bottom_radius_m)) return std::nullopt;
  counters.shadow += static_cast<std::uint64_t>(samples);
  return column_density(params, r, mu_s, distance_to_top(r, mu_s, params.top_radius_m), samples);
}

// The whole ray (to the boundary or the ground, with the ground and the sun disk)
// or, given `scene_distance_m`, the segment to a scene point that far along it.
RayResult trace_ray(const ReferenceIntegrator& ref, const glm::dvec3& position,
                    const glm::dvec3& dir, const glm::dvec3& sun,
                    std::optional<double> scene_distance_m, Counters& counters) {
  const AtmosphereParams& params = ref.params();
  const ReferenceOptions& options = ref.options();
  const SampledAtmosphere& a = ref.sampled();
  const bool scene_segment = scene_distance_m.has_value();
  // Anything not > 0 (NaN included) is an empty segment.
  const double max_distance_m = !scene_segment
                                    ? std::numeric_limits<double>::infinity()
                                    : (*scene_distance_m > 0.0 ? *scene_distance_m : 0.0);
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
    const double end = std::min(segment->end_m, max_distance_m);
    result.meets_ground = segment->meets_ground && !(max_distance_m < segment->end_m);
    const detail::FogWindow window = detail::fog_window(params, position, dir, *segment, end,
                                                        options.view_samples, counters.view);
    // The sunlight switches off where the ray enters the planet's shadow and on
    // where it leaves it: a step in the integrand (by the grazing shadow ray's
    // transmittance, e^-3 of the sun's at 680 nm) that the nodes must not
    // straddle. A piece straddling it erred by up to 4% at the default 256 nodes
    // (from 9 km, sun -3 deg, looking away from it along the horizon, against 4x
    // the nodes); split there, the pieces converge at second order again.
    const auto shadow = intersect_planet_shadow(position, dir, sun, params.bottom_radius_m);
    const detail::ViewPieces pieces = detail::view_pieces(segment->start_m, end, window, shadow);

    thread_local std::vector<detail::PathNode> nodes;
    const double rayleigh_phase_value = rayleigh_phase(nu);
    const double mie_phase_value = params.mie ? mie_phase(*params.mie, nu) : 0.0;
    const FogParams* fog = detail::fog_medium(params);
    const double fog_phase_value = fog ? henyey_greenstein_phase(fog->g, nu) : 0.0;
    ColumnDensity to_camera;  // column density from the camera to the current node
    for (size_t p = 0; p < pieces.count; ++p) {
      const detail::ViewPiece& piece = pieces.pieces[p];
      // Each piece gets the full node count: a fog a few hundred metres deep on a
      // ray hundreds of kilometres long still gets its nodes, and so does the
      // sunlit piece beside the shadow, where the sunlight rises steeply from
      // the grazing shadow ray's transmittance (the shadowed pieces cost no
      // shadow rays).
      detail::path_nodes(piece.start_m, piece.end_m, -glm::dot(position, dir), options.view_samples,
                         nodes);
      counters.view += nodes.size();
      double interval_start = piece.start_m;  // where the node's own interval begins
      for (const auto& node : nodes) {
        const glm::dvec3 x = position + node.t_m * dir;
        ColumnDensity d = densities_at(params, glm::length(x) - params.bottom_radius_m);
        if (!piece.fog) d.fog_m = 0.0;  // outside the view ray's fog window
        // The nodes' intervals tile the piece in order; the column up to the node
        // itself adds the part of its own interval before it (exact for constant
        // density, second order otherwise).
        const ColumnDensity at_node = to_camera + d * (node.t_m - interval_start);
        interval_start += node.weight_m;
        to_camera += d * node.weight_m;
        if (d.fog_m > 0.0) {
          // The fog's isotropic ambient light needs no shadow ray (phase 1 / (4 pi)
          // integrated over the sphere of incident directions is 1).
          const std::vector<double> tau_view = optical_depth(a, at_node);
          for (size_t i = 0; i < n; ++i) {
            result.radiance[i] += node.weight_m * d.fog_m * a.fog_scattering_per_m[i] *
                                  a.fog_ambient_radiance[i] * std::exp(-tau_view[i]);
          }
        }
        const auto sun_col = sun_column(params, x, sun, options.shadow_samples, counters);
        if (!sun_col) continue;
        const std::vector<double> tau = optical_depth(a, at_node + *sun_col);
        for (size_t i = 0; i < n; ++i) {
          const double scattering =
              d.rayleigh_m * a.rayleigh_scattering_per_m[i] * rayleigh_phase_value +
              d.mie_m * a.mie_scattering_per_m[i] * mie_phase_value +
              d.fog_m * a.fog_scattering_per_m[i] * fog_phase_value;
          result.radiance[i] +=
              node.weight_m * scattering * a.solar_irradiance[i] * std::exp(-tau[i]);
        }
      }
    }
    result.optical_depth = optical_depth(a, to_camera);
    for (size_t i = 0; i < n; ++i) result.transmittance[i] = std::exp(-result.optical_depth[i]);

    if (segment->meets_ground && options.ground && !scene_segment) {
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
  if (options.sun_disk && !scene_segment && !result.meets_ground && nu >= cos_alpha) {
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
  return trace_ray(*this, position_m, direction, sun, std::nullopt, counters);
}

RayResult ReferenceIntegrator::trace_segment(const glm::dvec3& position_m,
                                             const glm::dvec3& direction, const glm::dvec3& sun,
                                             double distance_m) const {
  Counters counters;
  return trace_ray(*this, position_m, direction, sun, distance_m, counters);
}

CompositedPoint ReferenceIntegrator::composite(const RayResult& segment,
                                               const glm::dvec3& scene_colour,
                                               double fog_distance_m) const {
  CompositedPoint point;
  point.transmittance_srgb =
      transmittance_to_linear_srgb(srgb_transmittance_weights_, segment.transmittance);
  point.inscatter_srgb = xyz_to_linear_srgb(spectrum_to_xyz(xyz_weights_, segment.radiance));
  point.fog_factor = params_.fog ? gl_fog_factor(*params_.fog, fog_distance_m) : 1.0;
  point.srgb = point.transmittance_srgb * scene_colour + point.inscatter_srgb;
  if (point.fog_factor < 1.0) {
    point.srgb = point.fog_factor * point.srgb + (1.0 - point.fog_factor) * params_.fog->colour;
  }
  return point;
}

Image ReferenceIntegrator::render(const SkyView& view, ReferenceCost* cost,
                                  const std::function<void(double)>& progress,
                                  const Scene& scene) const {
  const auto begin = std::chrono::steady_clock::now();
  Image image(view.camera.width, view.camera.height);
  const glm::dvec3 position = camera_position(params_.bottom_radius_m, view);
  const glm::dvec3 sun = sun_direction(view);
  const glm::dvec3 forward = camera_forward(view.camera);
  const bool eye_plane = params_.fog && params_.fog->distance == FogDistance::kEyePlane;
  const int height = view.camera.height;
  std::atomic<std::uint64_t> view_samples{0}, shadow_samples{0};
  // Rows are handed out one at a time; each pixel depends only on its own ray, so
  // the image is the same whatever the thread count or scheduling.
  const auto rows = [&](const std::function<int()>& next) {
    Counters counters;
    for (int y = next(); y < height; y = next()) {
      for (int x = 0; x < view.camera.width; ++x) {
        const auto dir = view_direction(view.camera, x + 0.5, y + 0.5);
        if (!dir) {
          image.at(x, y) = glm::vec4(0.0f);
          continue;
        }
        if (const auto point = scene ? scene(position, *dir) : std::nullopt) {
          const RayResult segment =
              trace_ray(*this, position, *dir, sun, point->distance_m, counters);
          const double c =
              eye_plane ? point->distance_m * glm::dot(*dir, forward) : point->distance_m;
          const glm::dvec3 rgb = composite(segment, point->colour, c).srgb;
          image.at(x, y) = glm::vec4(glm::vec3(rgb), 1.0f);
          continue;
        }
        const RayResult ray = trace_ray(*this, position, *dir, sun, std::nullopt, counters);
        std::vector<double> total = ray.radiance;
        for (size_t i = 0; i < total.size(); ++i) total[i] += ray.sun_radiance[i];
        const glm::dvec3 rgb = xyz_to_linear_srgb(spectrum_to_xyz(xyz_weights_, total));
        image.at(x, y) = glm::vec4(glm::vec3(rgb), 1.0f);
      }
    }
    view_samples += counters.view;
    shadow_samples += counters.shadow;
  };
  detail::parallel_rows(height,
                        options_.threads > 0
                            ? options_.threads
                            : static_cast<int>(std::thread::hardware_concurrency()),
                        rows, progress);
  if (cost) {
    cost->view_samples = view_samples.load();
    cost->shadow_samples = shadow_samples.load();
    cost->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  return image;
}

}  // namespace atmosphere
