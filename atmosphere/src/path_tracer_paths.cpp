#include "path_tracer_paths.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <optional>

#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/profile.h"
#include "atmosphere/units.h"
#include "fog_window.h"
#include "path_quadrature.h"
#include "phase_sampling.h"
#include "random.h"

namespace atmosphere::detail {

PathContext make_context(const AtmosphereParams& params, const PathTracerOptions& options,
                         const SampledAtmosphere& a, const std::vector<double>& top_ambient,
                         const glm::dvec3& sun) {
  PathContext context;
  context.params = &params;
  context.options = &options;
  context.sun = sun;
  for (size_t i = 0; i < a.wavelengths_nm.size(); ++i) {
    Coefficients c;
    c.rayleigh_scattering = a.rayleigh_scattering_per_m[i];
    c.mie_scattering = a.mie_scattering_per_m[i];
    c.mie_extinction = a.mie_extinction_per_m[i];
    c.ozone_absorption = a.ozone_absorption_per_m[i];
    c.fog_scattering = a.fog_scattering_per_m[i];
    c.fog_extinction = a.fog_extinction_per_m[i];
    c.ground_albedo = a.ground_albedo[i];
    c.solar_irradiance = options.sun ? a.solar_irradiance[i] : 0.0;
    c.fog_ambient = a.fog_ambient_radiance[i];
    c.top_ambient = top_ambient[i];
    context.media.push_back(c);
  }
  return context;
}

Primary build_primary(const PathContext& context, const glm::dvec3& position,
                      const glm::dvec3& dir) {
  const AtmosphereParams& params = *context.params;
  const PathTracerOptions& options = *context.options;
  Primary primary;
  primary.position = position;
  primary.direction = dir;
  const auto segment =
      atmosphere_segment(position, dir, params.bottom_radius_m, params.top_radius_m);
  if (!segment) return primary;
  primary.exists = true;
  primary.meets_ground = segment->meets_ground;
  primary.end_m = segment->end_m;
  std::uint64_t view_nodes = 0;
  const FogWindow window =
      fog_window(params, position, dir, *segment, segment->end_m, options.view_samples, view_nodes);
  const auto shadow = intersect_planet_shadow(position, dir, context.sun, params.bottom_radius_m);
  // The reference's pieces of the view ray.
  const ViewPieces pieces = view_pieces(segment->start_m, segment->end_m, window, shadow);
  thread_local std::vector<PathNode> nodes;
  for (size_t p = 0; p < pieces.count; ++p) {
    const ViewPiece& piece = pieces.pieces[p];
    path_nodes(piece.start_m, piece.end_m, -glm::dot(position, dir), options.view_samples, nodes);
    double interval_start = piece.start_m;
    for (const auto& node : nodes) {
      const glm::dvec3 x = position + node.t_m * dir;
      ColumnDensity d = densities_at(params, glm::length(x) - params.bottom_radius_m);
      if (!piece.fog) d.fog_m = 0.0;
      primary.intervals.push_back({interval_start, node.weight_m, d});
      interval_start += node.weight_m;
    }
  }
  const size_t n = context.media.size();
  primary.optical_depth.assign(n, std::vector<double>(primary.intervals.size() + 1, 0.0));
  for (size_t i = 0; i < n; ++i) {
    std::vector<double>& tau = primary.optical_depth[i];
    for (size_t k = 0; k < primary.intervals.size(); ++k) {
      const PrimaryInterval& interval = primary.intervals[k];
      tau[k + 1] = tau[k] + context.media[i].extinction(interval.density) * interval.length_m;
    }
  }
  return primary;
}

namespace {

// Column density from planet-centred x toward the sun, or nothing when the
// planet blocks the (point) sun; as the reference's sun_column.
std::optional<ColumnDensity> sun_column(const PathContext& context, const glm::dvec3& x) {
  const AtmosphereParams& params = *context.params;
  const double r = glm::length(x);
  const double mu_s = clamp_cosine(glm::dot(x, context.sun) / r);
  if (ray_meets_ground(r, mu_s, params.bottom_radius_m)) return std::nullopt;
  return column_density(params, r, mu_s,
                        std::max(0.0, distance_to_top(r, mu_s, params.top_radius_m)),
                        context.options->shadow_samples);
}

// The largest relative density of `profile` between altitudes lo and hi: an
// exponential falls with altitude, a tent peaks at its centre, a constant is 1.
double max_density(const DensityProfile& profile, double lo, double hi) {
  double m = std::max(density(profile, lo), density(profile, hi));
  if (profile.type == DensityProfile::Type::kTent && profile.center_m > lo &&
      profile.center_m < hi) {
    m = 1.0;
  }
  return m;
}

// Where a segment's free flight ends.
enum class Event { kCollision, kGround, kEscape };

struct Vertex {
  Event event = Event::kEscape;
  glm::dvec3 x{0.0};
  glm::dvec3 dir{0.0, 0.0, 1.0};  // the path's direction of travel into the vertex
  ColumnDensity density;          // at a collision
};

class Walker {
 public:
  Walker(const PathContext& context, size_t wavelength, CounterRng& rng, double* out,
         size_t recorded)
      : context_(context),
        params_(*context.params),
        c_(context.media[wavelength]),
        rng_(rng),
        out_(out),
        recorded_(recorded),
        max_orders_(context.options->max_orders),
        min_order_(context.options->min_order) {}

  void add(int order, double value) {
    if (order >= min_order_) out_[0] += value;
    if (static_cast<size_t>(order) <= recorded_) out_[order] += value;
  }

  // Follows the path from its `order`-th vertex `v` (a collision or the
  // ground) with throughput `beta` until it ends.
  void walk(Vertex v, double beta, int order) {
    beta_first_ = beta;
    for (;;) {
      glm::dvec3 next;
      if (v.event == Event::kGround) {
        const glm::dvec3 normal = glm::normalize(v.x);
        v.x = normal * params_.bottom_radius_m;
        const double mu_s = glm::dot(normal, context_.sun);
        if (c_.solar_irradiance > 0.0 && mu_s > 0.0) {
          if (const auto col = sun_column(context_, v.x)) {
            add(order, beta * c_.ground_albedo / kPi * c_.solar_irradiance * mu_s *
                           std::exp(-c_.extinction(*col)));
          }
        }
        if (order == max_orders_) return;
        beta *= c_.ground_albedo;
        if (!(beta > 0.0) || !roulette(order, beta)) return;
        // Cosine-weighted: cos theta = sqrt(u) has density 2 cos theta on [0, 1].
        next = direction_around(normal, std::sqrt(rng_.uniform()), rng_.uniform());
      } else {
        const ColumnDensity& d = v.density;
        const double sigma_t = c_.extinction(d);
        if (!(sigma_t > 0.0)) return;
        const double rayleigh = d.rayleigh_m * c_.rayleigh_scattering;
        const double mie = d.mie_m * c_.mie_scattering;
        const double fog = d.fog_m * c_.fog_scattering;
        const double scattering = rayleigh + mie + fog;
        if (c_.solar_irradiance > 0.0) {
          if (const auto col = sun_column(context_, v.x)) {
            const double nu = glm::dot(v.dir, context_.sun);
            const double phase_weighted =
                rayleigh * rayleigh_phase(nu) + mie * mie_phase(nu) + fog * fog_phase(nu);
            add(order, beta / sigma_t * phase_weighted * c_.solar_irradiance *
                           std::exp(-c_.extinction(*col)));
          }
        }
        // The fog's isotropic ambient light: its phase integrates to 1.
        if (fog > 0.0 && c_.fog_ambient > 0.0) add(order, beta * fog / sigma_t * c_.fog_ambient);
        if (order == max_orders_) return;
        beta *= scattering / sigma_t;
        if (!(beta > 0.0) || !roulette(order, beta)) return;
        const double pick = rng_.uniform() * scattering;
        double mu = 0.0;
        if (pick < rayleigh) {
          mu = sample_rayleigh_cosine(rng_.uniform());
        } else if (pick < rayleigh + mie) {
          mu = params_.mie->phase_model == MiePhaseModel::kCornetteShanks
                   ? sample_cornette_shanks_cosine(params_.mie->g, rng_)
                   : sample_henyey_greenstein_cosine(params_.mie->g, rng_.uniform());
        } else {
          mu = sample_henyey_greenstein_cosine(params_.fog->g, rng_.uniform());
        }
        next = direction_around(v.dir, mu, rng_.uniform());
      }
      ++order;
      v = free_flight(v.x, next);
      if (v.event == Event::kEscape) {
        add(order, beta * c_.top_ambient);
        return;
      }
    }
  }

 private:
  double mie_phase(double nu) const {
    if (!params_.mie) return 0.0;
    return params_.mie->phase_model == MiePhaseModel::kCornetteShanks
               ? cornette_shanks_phase(params_.mie->g, nu)
               : henyey_greenstein_phase(params_.mie->g, nu);
  }
  double fog_phase(double nu) const {
    return params_.fog ? henyey_greenstein_phase(params_.fog->g, nu) : 0.0;
  }

  // Russian roulette before the path goes on to its (order + 1)-th vertex, from
  // the third vertex on: survival with probability q, then beta /= q (unbiased).
  // q = min(0.95, beta / beta_1), beta_1 the branch's weight at its first vertex
  // (T or 1 - T): the path's own losses (albedos) since then end it early, and a
  // fixed 5% per vertex ends long paths in a conservative medium (a white
  // ground, thick fog). A q of beta itself would survive a forced collision of
  // weight 1 - T = 0.9997 (a horizon at 440 nm) with that probability and
  // inflate it to 1: unbiased, but its rare kills leave a few hundred samples'
  // standard error far too small.
  bool roulette(int order, double& beta) {
    if (order < 2) return true;
    const double q = std::min(kMaxSurvival, beta / beta_first_);
    if (!(rng_.uniform() < q)) return false;
    beta /= q;
    return true;
  }
  static constexpr double kMaxSurvival = 0.95;

  // Delta tracking from x along unit w to the ground or the top, under the
  // majorant of the extinction over the segment's altitude range (the fog at its
  // plain density).
  Vertex free_flight(glm::dvec3 x, const glm::dvec3& w) {
    const double bottom = params_.bottom_radius_m;
    const double top = params_.top_radius_m;
    // Keep x in the shell against rounding (a collision a few ulps below the
    // ground, a ground point).
    double r = glm::length(x);
    if (r < bottom || r > top) {
      x *= std::clamp(r, bottom, top) / r;
      r = std::clamp(r, bottom, top);
    }
    const double mu = clamp_cosine(glm::dot(x, w) / r);
    const bool ground = ray_meets_ground(r, mu, bottom);
    const double length =
        std::max(0.0, ground ? distance_to_ground(r, mu, bottom) : distance_to_top(r, mu, top));
    const double r_low = radius_at(r, mu, std::clamp(-r * mu, 0.0, length));
    const double r_high = std::max(r, radius_at(r, mu, length));
    // A metre's margin covers the rounding of the radii.
    const double lo = r_low - bottom - 1.0, hi = r_high - bottom + 1.0;
    ColumnDensity bound;
    if (params_.rayleigh) bound.rayleigh_m = max_density(params_.rayleigh->density, lo, hi);
    if (params_.mie) bound.mie_m = max_density(params_.mie->density, lo, hi);
    if (params_.ozone) bound.ozone_m = max_density(params_.ozone->density, lo, hi);
    if (params_.fog && params_.fog->mode == FogMode::kMedium) {
      bound.fog_m = max_density(params_.fog->density, lo, hi);
    }
    const double majorant = c_.extinction(bound);
    Vertex v;
    v.dir = w;
    if (majorant > 0.0) {
      double t = 0.0;
      for (;;) {
        t -= std::log1p(-rng_.uniform()) / majorant;
        if (!(t < length)) break;
        const glm::dvec3 xt = x + t * w;
        const ColumnDensity d = densities_at(params_, glm::length(xt) - bottom);
        if (rng_.uniform() * majorant < c_.extinction(d)) {
          v.event = Event::kCollision;
          v.x = xt;
          v.density = d;
          return v;
        }
      }
    }
    v.event = ground ? Event::kGround : Event::kEscape;
    v.x = x + length * w;
    return v;
  }

  const PathContext& context_;
  const AtmosphereParams& params_;
  const Coefficients& c_;
  CounterRng& rng_;
  double* out_;
  size_t recorded_;
  int max_orders_;
  int min_order_;
  double beta_first_ = 1.0;
};

}  // namespace

void trace_sample(const PathContext& context, const Primary& primary, size_t wavelength,
                  std::uint64_t ray_index, std::uint64_t sample, double* out, size_t recorded) {
  const Coefficients& c = context.media[wavelength];
  const auto key = [&](std::uint64_t branch) {
    return hash_key(
        {context.options->seed, ray_index, static_cast<std::uint64_t>(wavelength), sample, branch});
  };
  if (!primary.exists) {  // the ray misses the atmosphere: the ambient light, unscattered
    if (context.options->min_order <= 1) out[0] += c.top_ambient;
    if (recorded >= 1) out[1] += c.top_ambient;
    return;
  }
  const double tau = primary.total_optical_depth(wavelength);
  const double transmittance = std::exp(-tau);
  // Branch 0: through the whole segment, weight T, to the ground or the top.
  {
    CounterRng rng(key(0));
    Walker walker(context, wavelength, rng, out, recorded);
    if (primary.meets_ground) {
      Vertex ground;
      ground.event = Event::kGround;
      ground.x = primary.position + primary.end_m * primary.direction;
      ground.dir = primary.direction;
      if (transmittance > 0.0) walker.walk(ground, transmittance, 1);
    } else {
      walker.add(1, transmittance * c.top_ambient);
    }
  }
  // Branch 1: the forced collision, weight 1 - T, its optical depth from the
  // camera drawn from the exponential distribution truncated to [0, tau] and
  // located exactly in the piecewise-constant extinction of the intervals.
  if (tau > 0.0) {
    CounterRng rng(key(1));
    Walker walker(context, wavelength, rng, out, recorded);
    const double collided = -std::expm1(-tau);
    const double target = std::min(-std::log1p(-rng.uniform() * collided), tau);
    const std::vector<double>& depth = primary.optical_depth[wavelength];
    // depth[k] <= target < depth[k + 1]: interval k, whose extinction is > 0.
    size_t k =
        static_cast<size_t>(std::upper_bound(depth.begin(), depth.end(), target) - depth.begin());
    k = std::clamp<size_t>(k, 1, primary.intervals.size()) - 1;
    while (k > 0 && !(depth[k + 1] > depth[k])) --k;  // target == tau at the very end
    const PrimaryInterval& interval = primary.intervals[k];
    const double sigma_t = c.extinction(interval.density);
    const double t =
        interval.start_m +
        std::clamp(sigma_t > 0.0 ? (target - depth[k]) / sigma_t : 0.0, 0.0, interval.length_m);
    Vertex v;
    v.event = Event::kCollision;
    v.x = primary.position + t * primary.direction;
    v.dir = primary.direction;
    v.density = interval.density;
    walker.walk(v, collided, 1);
  }
}

}  // namespace atmosphere::detail
