// Robust ray/sphere geometry, planet-centred, in double precision. A point is
// described by its radius r (m, from the planet's centre) and a direction by mu,
// the cosine of its angle to the local zenith. Nothing here subtracts two large
// squared radii: the discriminant is formed as a product of a difference and a sum
// of radii, so a grazing ray at 6360 km keeps its millimetres.
#pragma once

#include <glm/vec3.hpp>
#include <optional>

namespace atmosphere {

// The signed distances along a ray to where it enters and leaves a sphere.
struct Interval {
  double near_m;
  double far_m;
};

// The distances t (near <= far, either may be negative) at which origin + t dir
// meets the sphere of `radius_m` around the origin of coordinates; nothing if the
// ray's line misses it. `dir` must be unit length.
std::optional<Interval> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& dir,
                                         double radius_m);

// The same in (r, mu): from radius r looking along zenith cosine mu.
std::optional<Interval> intersect_sphere(double r, double mu, double radius_m);

// Distance from radius r <= top along mu to the top sphere (its far root, >= 0).
double distance_to_top(double r, double mu, double top_radius_m) noexcept;
// Whether the ray from r >= bottom along mu meets the ground sphere ahead.
bool ray_meets_ground(double r, double mu, double bottom_radius_m) noexcept;
// Distance to the ground (near root) for a ray that meets it.
double distance_to_ground(double r, double mu, double bottom_radius_m) noexcept;

// Radius and zenith cosine at distance t along the ray from (r, mu).
double radius_at(double r, double mu, double t) noexcept;
double mu_at(double r, double mu, double t) noexcept;

// The part of a view ray inside the atmosphere: from start to end (m along the
// ray, start >= 0), and whether it ends on the ground. Nothing if the ray misses
// the atmosphere or it lies wholly behind the origin.
struct AtmosphereSegment {
  double start_m;
  double end_m;
  bool meets_ground;
};
std::optional<AtmosphereSegment> atmosphere_segment(const glm::dvec3& origin, const glm::dvec3& dir,
                                                    double bottom_radius_m, double top_radius_m);

// The part of the line origin + t dir (unit dir) inside the planet's shadow for a
// point sun in the unit direction `sun`: the points whose ray toward the sun
// meets the ground, i.e. the cylinder of radius `bottom_radius_m` around the
// axis through the planet's centre along the sun, behind the terminator plane
// (x . sun < 0). Distances near <= far, either may be negative or infinite (a
// line parallel to the axis); nothing if the line stays in sunlight. The part
// inside the planet itself is included: a view ray ends at the ground before it.
std::optional<Interval> intersect_planet_shadow(const glm::dvec3& origin, const glm::dvec3& dir,
                                                const glm::dvec3& sun, double bottom_radius_m);

// sqrt(max(x, 0)): a root whose argument rounding made slightly negative.
double safe_sqrt(double x) noexcept;
// mu clamped to [-1, 1].
double clamp_cosine(double mu) noexcept;

}  // namespace atmosphere
