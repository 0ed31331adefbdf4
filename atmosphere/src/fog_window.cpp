#include "fog_window.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/fog.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/profile.h"

namespace atmosphere::detail {
namespace {

// The fog's column density (m) along the view ray from distance t0 to t (m),
// by the physics layer's brute-force quadrature with `samples` nodes.
double fog_column(const AtmosphereParams& params, const glm::dvec3& position, const glm::dvec3& dir,
                  double t0, double t, int samples, std::uint64_t& view_nodes) {
  if (!(t > t0)) return 0.0;
  const glm::dvec3 x0 = position + t0 * dir;
  const double r0 = glm::length(x0);
  view_nodes += static_cast<std::uint64_t>(samples);
  return column_density(params, r0, clamp_cosine(glm::dot(x0, dir) / r0), t - t0, samples).fog_m;
}

}  // namespace

const FogParams* fog_medium(const AtmosphereParams& params) {
  return params.fog && params.fog->mode == FogMode::kMedium ? &*params.fog : nullptr;
}

FogWindow fog_window(const AtmosphereParams& params, const glm::dvec3& position,
                     const glm::dvec3& dir, const AtmosphereSegment& segment, double needed_m,
                     int samples, std::uint64_t& view_nodes) {
  const FogParams* fog = fog_medium(params);
  if (!fog) return {};
  const double cutoff_column_m = fog_cutoff_column_m(*fog);
  if (!(cutoff_column_m > 0.0)) return {};
  const double begin = std::max(fog->start_distance_m, segment.start_m);
  if (!(std::min(segment.end_m, needed_m) > begin)) return {};
  if (std::isinf(cutoff_column_m)) return {begin, segment.end_m};
  const auto column = [&](double t) {
    return fog_column(params, position, dir, begin, t, samples, view_nodes);
  };
  const double whole = column(segment.end_m);
  if (whole <= cutoff_column_m) return {begin, segment.end_m};
  // Root of column(t) = cutoff in (begin, end): column is increasing with the
  // fog's density as its derivative, so Newton's method converges fast where the
  // density is smooth; a step that leaves the bracket or fails to halve the one
  // before it falls back to bisection, which bounds the iterations whatever the
  // profile (Numerical Recipes' rtsafe). It stops once the column matches the
  // cutoff to the rounding of its n-term sum, or the bracket is a few ulps wide.
  const double column_tolerance = samples * DBL_EPSILON * cutoff_column_m;
  double lo = begin, hi = segment.end_m;
  double t = begin + (hi - begin) * (cutoff_column_m / whole);
  double step = hi - lo;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double c = column(t);
    if (std::abs(c - cutoff_column_m) <= column_tolerance) break;
    (c < cutoff_column_m ? lo : hi) = t;
    if (hi - lo <= 4.0 * DBL_EPSILON * hi) break;
    const double rho =
        density(fog->density, glm::length(position + t * dir) - params.bottom_radius_m);
    const double newton = rho > 0.0 ? (cutoff_column_m - c) / rho : 0.0;
    const double previous_step = step;
    if (rho > 0.0 && t + newton > lo && t + newton < hi &&
        std::abs(newton) < 0.5 * std::abs(previous_step)) {
      step = newton;
      t += newton;
    } else {
      step = 0.5 * (hi - lo);
      t = lo + step;
    }
  }
  return {begin, t};
}

ViewPieces view_pieces(double start_m, double end_m, const FogWindow& window,
                       const std::optional<Interval>& shadow) {
  ViewPieces out;
  const auto add = [&](double from, double to, bool fog) {
    if (shadow) {
      for (const double cut : {shadow->near_m, shadow->far_m}) {
        if (cut > from && cut < to) {
          out.pieces[out.count++] = {from, cut, fog};
          from = cut;
        }
      }
    }
    if (to > from) out.pieces[out.count++] = {from, to, fog};
  };
  if (window.end_m > window.begin_m) {
    add(start_m, std::min(window.begin_m, end_m), false);
    add(window.begin_m, std::min(window.end_m, end_m), true);
    add(window.end_m, end_m, false);
  } else {
    add(start_m, end_m, false);
  }
  return out;
}

}  // namespace atmosphere::detail
