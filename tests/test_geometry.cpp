// Ray/sphere geometry: edge cases where the naive quadratic loses precision.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/geometry.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;
constexpr double kTop = 6420e3;

TEST(Geometry, ZenithAndNadirDistances) {
  EXPECT_NEAR(distance_to_top(kBottom, 1.0, kTop), kTop - kBottom, 1e-9);
  EXPECT_NEAR(distance_to_top(kBottom + 1000.0, 1.0, kTop), kTop - kBottom - 1000.0, 1e-9);
  EXPECT_TRUE(ray_meets_ground(kBottom + 1000.0, -1.0, kBottom));
  EXPECT_NEAR(distance_to_ground(kBottom + 1000.0, -1.0, kBottom), 1000.0, 1e-9);
}

TEST(Geometry, HorizontalRayFromTheGroundMatchesPythagoras) {
  // sqrt(top^2 - bottom^2) evaluated as sqrt((top - bottom)(top + bottom)).
  const double expected = std::sqrt((kTop - kBottom) * (kTop + kBottom));
  EXPECT_NEAR(distance_to_top(kBottom, 0.0, kTop), expected, 1e-9 * expected);
  EXPECT_FALSE(ray_meets_ground(kBottom, 0.0, kBottom));
}

TEST(Geometry, OneMillimetreAboveTheGround) {
  const double r = kBottom + 1e-3;
  // Straight down: the ground is 1 mm away, to far better than a millimetre.
  EXPECT_TRUE(ray_meets_ground(r, -1.0, kBottom));
  EXPECT_NEAR(distance_to_ground(r, -1.0, kBottom), 1e-3, 1e-9);
  // Horizontal: the ray clears the ground (its perigee is the start point).
  EXPECT_FALSE(ray_meets_ground(r, 0.0, kBottom));
  // Slightly down: compare with the naive quadratic in long double (64-bit
  // mantissa: r^2 ~ 4e13 keeps ~1e-6 m), an independent evaluation.
  const double mu = -1e-4;
  ASSERT_TRUE(ray_meets_ground(r, mu, kBottom));
  const long double lr = r, lmu = mu, lR = kBottom;
  const long double naive = -lr * lmu - std::sqrt(lr * lr * lmu * lmu - (lr * lr - lR * lR));
  EXPECT_NEAR(distance_to_ground(r, mu, kBottom), static_cast<double>(naive), 1e-6);
}

TEST(Geometry, TangentRayGrazesTheGround) {
  // From altitude h, the ray tangent to the ground has mu = -sqrt(1 - (R/r)^2).
  const double r = kBottom + 10e3;
  const double mu_tangent = -std::sqrt((r - kBottom) * (r + kBottom)) / r;
  EXPECT_TRUE(ray_meets_ground(r, mu_tangent - 1e-6, kBottom));
  EXPECT_FALSE(ray_meets_ground(r, mu_tangent + 1e-6, kBottom));
  // Just past the tangent the near root moves fast (as the square root of the
  // excess); compare with the naive quadratic in long double.
  const double mu = mu_tangent - 1e-9;
  const auto hit = intersect_sphere(r, mu, kBottom);
  ASSERT_TRUE(hit.has_value());
  const long double lr = r, lmu = mu, lR = kBottom;
  const long double naive = -lr * lmu - std::sqrt(lr * lr * lmu * lmu - (lr * lr - lR * lR));
  EXPECT_NEAR(hit->near_m, static_cast<double>(naive), 1e-3);
}

TEST(Geometry, CameraInsideAboveAndFarOutside) {
  // Inside the atmosphere, looking up: the segment starts at the camera.
  const glm::dvec3 up(0, 0, 1);
  auto inside = atmosphere_segment({0, 0, kBottom + 1000.0}, up, kBottom, kTop);
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(inside->start_m, 0.0);
  EXPECT_NEAR(inside->end_m, kTop - kBottom - 1000.0, 1e-9);
  EXPECT_FALSE(inside->meets_ground);
  // 100 km up looking down: enters at the top and ends on the ground.
  auto above = atmosphere_segment({0, 0, kBottom + 100e3}, -up, kBottom, kTop);
  ASSERT_TRUE(above.has_value());
  EXPECT_NEAR(above->start_m, 100e3 - (kTop - kBottom), 1e-6);
  EXPECT_NEAR(above->end_m, 100e3, 1e-6);
  EXPECT_TRUE(above->meets_ground);
  // 1e8 m away looking at the planet: the entry point to millimetres.
  auto far_away = atmosphere_segment({0, 0, 1e8}, -up, kBottom, kTop);
  ASSERT_TRUE(far_away.has_value());
  EXPECT_NEAR(far_away->start_m, 1e8 - kTop, 1e-3);
  EXPECT_NEAR(far_away->end_m, 1e8 - kBottom, 1e-3);
  // ... and looking away from it, or past it: no segment.
  EXPECT_FALSE(atmosphere_segment({0, 0, 1e8}, up, kBottom, kTop).has_value());
  EXPECT_FALSE(atmosphere_segment({0, 0, 1e8}, {1, 0, 0}, kBottom, kTop).has_value());
}

TEST(Geometry, GrazingRayThroughTheAtmosphereFromSpace) {
  // A ray from far away whose closest approach is 1 m above the ground.
  const double p = kBottom + 1.0;
  const glm::dvec3 origin(-1e7, 0.0, p);
  const auto segment = atmosphere_segment(origin, {1, 0, 0}, kBottom, kTop);
  ASSERT_TRUE(segment.has_value());
  EXPECT_FALSE(segment->meets_ground);
  const double half_chord = std::sqrt((kTop - p) * (kTop + p));
  EXPECT_NEAR(segment->start_m, 1e7 - half_chord, 1e-6);
  EXPECT_NEAR(segment->end_m, 1e7 + half_chord, 1e-6);
}

TEST(Geometry, RadiusAndMuAlongARay) {
  const double r = kBottom, mu = 0.3, t = 12345.0;
  const glm::dvec3 x = glm::dvec3(0, 0, r) + t * glm::dvec3(std::sqrt(1 - mu * mu), 0, mu);
  EXPECT_NEAR(radius_at(r, mu, t), glm::length(x), 1e-6);
  EXPECT_NEAR(mu_at(r, mu, t),
              glm::dot(glm::normalize(x), glm::dvec3(std::sqrt(1 - mu * mu), 0, mu)), 1e-12);
}

// The planet's shadow along a line against its definition at every point: a
// point is in it where its ray toward the sun meets the ground. Lines through
// the atmosphere in many directions, from inside and from above it, suns from
// 10 degrees above to 20 below the horizon; points 500 m apart over 4000 km,
// those within 1 m of a boundary left out (either answer is right there).
TEST(Geometry, PlanetShadowMatchesTheShadowRayTest) {
  int compared = 0, shadowed = 0;
  for (double altitude : {0.0, 9e3, 100e3}) {
    const glm::dvec3 origin(0, 0, kBottom + altitude);
    for (double sun_elevation : {10.0, -3.0, -20.0}) {
      const double se = sun_elevation * 3.14159265358979 / 180.0;
      const glm::dvec3 sun(std::cos(se), 0.0, std::sin(se));
      for (double elevation : {-40.0, -5.0, 0.0, 2.0, 30.0, 89.0}) {
        for (double azimuth : {0.0, 1.0, 2.5, 3.14159265358979}) {
          const double e = elevation * 3.14159265358979 / 180.0;
          const glm::dvec3 dir(std::cos(e) * std::cos(azimuth), std::cos(e) * std::sin(azimuth),
                               std::sin(e));
          const auto shadow = intersect_planet_shadow(origin, dir, sun, kBottom);
          for (double t = 0.0; t < 4000e3; t += 500.0) {
            const glm::dvec3 x = origin + t * dir;
            const double r = glm::length(x);
            if (r < kBottom) break;  // a view ray ends at the ground
            const bool expected = ray_meets_ground(r, glm::dot(x, sun) / r, kBottom);
            if (shadow && (std::abs(t - shadow->near_m) < 1.0 || std::abs(t - shadow->far_m) < 1.0))
              continue;
            const bool inside = shadow && t > shadow->near_m && t < shadow->far_m;
            ASSERT_EQ(inside, expected) << altitude << " " << sun_elevation << " " << elevation
                                        << " " << azimuth << " t " << t;
            ++compared;
            shadowed += inside ? 1 : 0;
          }
        }
      }
    }
  }
  EXPECT_GT(shadowed, 1000);
  EXPECT_GT(compared - shadowed, 1000);
  // Along the axis (the anti-solar direction from the night side): the whole
  // line is inside the cylinder, and behind the terminator from t = 0 on.
  const auto axis =
      intersect_planet_shadow({0, 0, -(kBottom + 1e3)}, {0, 0, -1}, {0, 0, 1}, kBottom);
  ASSERT_TRUE(axis.has_value());
  EXPECT_NEAR(axis->near_m, -(kBottom + 1e3), 1e-6);
  EXPECT_TRUE(std::isinf(axis->far_m));
  // Up toward the sun from the day side: only the line's far side behind the
  // planet (t < 0) is in its shadow.
  const auto day = intersect_planet_shadow({0, 0, kBottom + 1e3}, {0, 0, 1}, {0, 0, 1}, kBottom);
  ASSERT_TRUE(day.has_value());
  EXPECT_NEAR(day->far_m, -(kBottom + 1e3), 1e-6);
}

TEST(Geometry, SafeHelpers) {
  EXPECT_EQ(safe_sqrt(-1e-30), 0.0);
  EXPECT_EQ(clamp_cosine(1.0000001), 1.0);
  EXPECT_EQ(clamp_cosine(-3.0), -1.0);
}

}  // namespace
}  // namespace atmosphere
