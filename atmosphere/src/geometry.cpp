#include "atmosphere/geometry.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace atmosphere {

double safe_sqrt(double x) noexcept { return std::sqrt(std::max(x, 0.0)); }
double clamp_cosine(double mu) noexcept { return std::clamp(mu, -1.0, 1.0); }

namespace {

// Roots of t^2 + 2 b t + c = 0 for a ray whose closest approach to the centre is
// p, where c = (r - R)(r + R). The discriminant R^2 - p^2 is formed as
// (R - p)(R + p), and the root that would suffer cancellation is taken from
// Vieta's product c = t_near * t_far instead.
std::optional<Interval> roots(double b, double p, double r, double radius) {
  const double discriminant = (radius - p) * (radius + p);
  if (discriminant < 0.0) return std::nullopt;
  const double s = std::sqrt(discriminant);
  const double c = (r - radius) * (r + radius);
  if (b > 0.0) {
    const double t_near = -b - s;
    return Interval{t_near, c / t_near};
  }
  const double t_far = -b + s;
  if (t_far == 0.0) return Interval{0.0, 0.0};
  return Interval{c / t_far, t_far};
}

}  // namespace

std::optional<Interval> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& dir,
                                         double radius_m) {
  const double r = glm::length(origin);
  const double b = glm::dot(origin, dir);
  // Distance of closest approach from the cross product, not sqrt(r^2 - b^2).
  const double p = glm::length(glm::cross(origin, dir));
  return roots(b, p, r, radius_m);
}

std::optional<Interval> intersect_sphere(double r, double mu, double radius_m) {
  mu = clamp_cosine(mu);
  return roots(r * mu, r * safe_sqrt((1.0 - mu) * (1.0 + mu)), r, radius_m);
}

double distance_to_top(double r, double mu, double top_radius_m) noexcept {
  const auto hit = intersect_sphere(std::min(r, top_radius_m), mu, top_radius_m);
  return hit ? std::max(hit->far_m, 0.0) : 0.0;
}

bool ray_meets_ground(double r, double mu, double bottom_radius_m) noexcept {
  if (mu >= 0.0) return false;
  const auto hit = intersect_sphere(r, mu, bottom_radius_m);
  return hit.has_value() && hit->far_m > 0.0 && hit->near_m >= 0.0 && hit->far_m > hit->near_m;
}

double distance_to_ground(double r, double mu, double bottom_radius_m) noexcept {
  const auto hit = intersect_sphere(std::max(r, bottom_radius_m), mu, bottom_radius_m);
  return hit ? std::max(hit->near_m, 0.0) : 0.0;
}

double radius_at(double r, double mu, double t) noexcept {
  return safe_sqrt(t * t + 2.0 * r * mu * t + r * r);
}

double mu_at(double r, double mu, double t) noexcept {
  const double rt = radius_at(r, mu, t);
  return rt > 0.0 ? clamp_cosine((r * mu + t) / rt) : 1.0;
}

std::optional<Interval> intersect_planet_shadow(const glm::dvec3& origin, const glm::dvec3& dir,
                                                const glm::dvec3& sun, double bottom_radius_m) {
  // Seen along the sun, the cylinder is the planet's disk: the line's projection
  // onto the plane normal to the sun, o_perp + t d_perp, meets the circle of
  // radius R where |o_perp + t d_perp| = R, the 2D form of intersect_sphere's
  // roots in the projected length tau = t |d_perp|.
  const glm::dvec3 o_perp = origin - glm::dot(origin, sun) * sun;
  const glm::dvec3 d_perp = dir - glm::dot(dir, sun) * sun;
  const double speed = glm::length(d_perp);  // dtau/dt = sin(angle between dir and sun)
  const double inf = std::numeric_limits<double>::infinity();
  Interval inside{-inf, inf};  // a line parallel to the axis stays at its distance from it
  if (speed > 0.0) {
    const glm::dvec3 e = d_perp / speed;
    const auto hit = roots(glm::dot(o_perp, e), glm::length(glm::cross(o_perp, e)),
                           glm::length(o_perp), bottom_radius_m);
    if (!hit) return std::nullopt;
    inside = {hit->near_m / speed, hit->far_m / speed};
  } else if (glm::length(o_perp) >= bottom_radius_m) {
    return std::nullopt;
  }
  // Behind the terminator plane: x . sun = origin . sun + t nu < 0.
  const double nu = glm::dot(dir, sun);
  const double o_s = glm::dot(origin, sun);
  if (nu > 0.0) {
    inside.far_m = std::min(inside.far_m, -o_s / nu);
  } else if (nu < 0.0) {
    inside.near_m = std::max(inside.near_m, -o_s / nu);
  } else if (o_s >= 0.0) {
    return std::nullopt;
  }
  if (!(inside.far_m > inside.near_m)) return std::nullopt;
  return inside;
}

std::optional<AtmosphereSegment> atmosphere_segment(const glm::dvec3& origin, const glm::dvec3& dir,
                                                    double bottom_radius_m, double top_radius_m) {
  const auto top = intersect_sphere(origin, dir, top_radius_m);
  if (!top || top->far_m <= 0.0) return std::nullopt;
  AtmosphereSegment segment{std::max(top->near_m, 0.0), top->far_m, false};
  const auto ground = intersect_sphere(origin, dir, bottom_radius_m);
  // A tangent ray (near == far) only grazes the ground and goes on.
  if (ground && ground->far_m > ground->near_m && ground->far_m > segment.start_m) {
    segment.end_m = std::max(ground->near_m, segment.start_m);
    segment.meets_ground = true;
  }
  return segment;
}

}  // namespace atmosphere
