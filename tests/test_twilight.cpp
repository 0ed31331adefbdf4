// Twilight (issue 7): single scattering along view rays that enter or leave the
// planet's shadow, where the sunlight steps between zero and the grazing shadow
// ray's transmittance. Three paths are measured against the reference
// integrator with 4x its default nodes (1024 view, 512 shadow) as the truth:
//  - the fast path, the passes' march (march_view_ray through get_sky_radiance,
//    shaders/shared compiled as C++) with the transmittance table, at the
//    default 32 view intervals;
//  - the same march with marched shadow rays (shadow_march, the comparison
//    mode, DrawOptions' default 32 shadow intervals);
//  - the reference integrator at its default nodes (256 view, 128 shadow): its
//    own convergence.
// At the three wavelengths of the RGB mode (680, 550, 440 nm, one lane each),
// the in-scattered radiance only (no ground, no sun disk). The error is relative
// per wavelength, |L - L_truth| / max(L_truth, kRadianceFloor); the floor keeps
// the deep shadow, where nearly nothing is left to scatter, from dominating, as
// image_compare.h's luminance floor does for images. The tolerance, 2%, is the
// issue's target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/shader_test_functions.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;

constexpr double kTolerance = 0.02;  // the issue's target, per wavelength
// W m^-2 sr^-1 nm^-1: a flat spectrum at this radiance has a luminance of 0.007
// cd m^-2, below image_compare.h's floor of 0.01 cd m^-2.
constexpr double kRadianceFloor = 1e-7;
constexpr int kViewSamples = 32;    // DrawOptions::view_samples
constexpr int kShadowSamples = 32;  // DrawOptions::shadow_samples

// The radiance of one view ray by each path, at the three wavelengths.
struct Paths {
  glm::dvec3 table{0.0};         // the march with the transmittance table
  glm::dvec3 shadow_march{0.0};  // the march with marched shadow rays
  glm::dvec3 reference{0.0};     // the reference at its default nodes
  glm::dvec3 truth{0.0};         // the reference at 4x its default nodes
};

ReferenceOptions reference_options(int factor) {
  ReferenceOptions o;
  o.wavelengths_nm = rgb_wavelengths_nm();
  o.view_samples *= factor;
  o.shadow_samples *= factor;
  o.sun_disk = false;
  o.ground = false;
  o.threads = 1;
  return o;
}

struct TwilightSetup {
  AtmosphereParams params = earth_preset();
  TransmittanceTable table = build_transmittance_table(params, rgb_wavelengths_nm()).value();
  // One band whose lanes (680, 550, 440 nm) go to the red, green and blue sums
  // unweighted: the march's colour is then the three radiances.
  sh::AtmosphereUniforms uniforms = sh::lane_uniforms(make_atmosphere_uniforms(
      params, rgb_wavelengths_nm(), spectrum_to_xyz_weights(rgb_wavelengths_nm()), table.width,
      table.height));
  sh::sampler2DArray sampler{table.data.data(), table.width, table.height, table.layers};
  ReferenceIntegrator reference{params, reference_options(1)};
  ReferenceIntegrator truth{params, reference_options(4)};
};

const TwilightSetup& setup() {
  static const TwilightSetup s;
  return s;
}

// The camera at `altitude_m`, the view at `elevation_rad` above the horizontal
// and `azimuth_rad` from the sun's azimuth, the sun at `sun_elevation_rad`.
struct Ray {
  double altitude_m;
  double elevation_rad;
  double azimuth_rad;
  double sun_elevation_rad;
  glm::dvec3 position() const { return {0.0, 0.0, setup().params.bottom_radius_m + altitude_m}; }
  glm::dvec3 direction() const { return direction_from_angles(elevation_rad, azimuth_rad); }
  glm::dvec3 sun() const { return direction_from_angles(sun_elevation_rad, 0.0); }
  std::string describe() const {
    char text[128];
    std::snprintf(text, sizeof text, "camera %.0f m, view %+.2f deg at azimuth %.0f, sun %+.1f deg",
                  altitude_m, elevation_rad * 180.0 / kPi, azimuth_rad * 180.0 / kPi,
                  sun_elevation_rad * 180.0 / kPi);
    return text;
  }
};

// The march's view block for this ray: the default quadrature, no ground, no
// sun disk.
sh::ViewParameters march_view(const Ray& ray, bool shadow_march) {
  sh::ViewParameters v{};
  v.view_samples = kViewSamples;
  v.shadow_samples = kShadowSamples;
  v.shadow_march = shadow_march ? 1 : 0;
  const glm::dvec3 position = ray.position();
  v.camera = sh::vec4(sh::vec3(position), static_cast<float>(ray.altitude_m));
  v.sun_direction = sh::vec4(sh::vec3(ray.sun()), 0.0f);
  return v;
}

Paths trace(const Ray& ray) {
  const TwilightSetup& s = setup();
  Paths p;
  const RayResult truth = s.truth.trace(ray.position(), ray.direction(), ray.sun());
  const RayResult reference = s.reference.trace(ray.position(), ray.direction(), ray.sun());
  for (int c = 0; c < 3; ++c) {
    p.truth[c] = truth.radiance[static_cast<size_t>(c)];
    p.reference[c] = reference.radiance[static_cast<size_t>(c)];
  }
  for (bool shadow_march : {false, true}) {
    const sh::ViewParameters v = march_view(ray, shadow_march);
    sh::ViewRay view_ray;
    sh::get_camera_view_ray(s.uniforms, v, sh::vec3(ray.direction()), view_ray);
    const glm::dvec3 l(
        sh::get_sky_radiance(s.uniforms, v, s.sampler, sh::sampler2DArray{}, view_ray));
    (shadow_march ? p.shadow_march : p.table) = l;
  }
  return p;
}

double error(double value, double truth) {
  return std::abs(value - truth) / std::max(truth, kRadianceFloor);
}
double worst_error(const glm::dvec3& value, const glm::dvec3& truth) {
  return std::max({error(value.x, truth.x), error(value.y, truth.y), error(value.z, truth.z)});
}

// The view elevation (rad) of the ray from `altitude_m` whose lowest point is
// `tangent_m` above the ground.
double tangent_elevation(double altitude_m, double tangent_m) {
  const double b = setup().params.bottom_radius_m;
  return -std::acos((b + tangent_m) / (b + altitude_m));
}
// The elevation (rad) of the ground's horizon seen from `altitude_m`.
double horizon_elevation(double altitude_m) { return tangent_elevation(altitude_m, 0.0); }

void print_errors(const char* name, const Ray& ray, const Paths& p) {
  std::printf("%s (%s):\n", name, ray.describe().c_str());
  const auto row = [&](const char* path, const glm::dvec3& l) {
    std::printf("  %-13s %+7.2f%% %+7.2f%% %+7.2f%%  (680, 550, 440 nm)\n", path,
                100.0 * (l.x / p.truth.x - 1.0), 100.0 * (l.y / p.truth.y - 1.0),
                100.0 * (l.z / p.truth.z - 1.0));
  };
  row("table", p.table);
  row("shadow march", p.shadow_march);
  row("reference", p.reference);
  std::printf("  truth         %.3e %.3e %.3e W m^-2 sr^-1 nm^-1\n", p.truth.x, p.truth.y,
              p.truth.z);
}

// The issue's three views, looking away from a sun 3 degrees below the horizon.
// Errors of the march before this change (the sunlight's visible fraction over
// the sun's disk at each node, 8 x 4 intervals crowded around the perigee only,
// Simpson's rule only where the sun stood 11 disk radii above the node's
// horizon), against the 4x reference before its own split, in % at 680, 550,
// 440 nm: the limb +13.1, +18.5, -23.8; the 30 km tangent -5.1, +10.2, +3.8;
// from 9 km +49.2, +31.5, +1.6 (the table) and -11.4, -9.7, -5.9 (the shadow
// march). With 2048 intervals the table's error at 9 km stayed +48%: there the
// view ray runs along the edge of the shadow inside the penumbra that the
// visible fraction spread over the sun's disk; the march now takes the sun as a
// point, as the reference does.
TEST(Twilight, TheIssuesThreeViews) {
  const double sun = radians(-3.0);
  const double away = radians(180.0);
  const struct {
    const char* name;
    Ray ray;
  } cases[] = {
      // The limb from 100 km: the ray grazes the ground's horizon (its lowest
      // point 1 km up) through the shadow, sunlit before and after it.
      {"the limb from 100 km", {100e3, tangent_elevation(100e3, 1e3), away, sun}},
      {"a 30 km tangent height from 100 km", {100e3, tangent_elevation(100e3, 30e3), away, sun}},
      // From 9 km the sun's centre is 0.05 deg above the camera's horizon; 2
      // degrees up the view runs just inside the shadow's edge for hundreds of
      // kilometres before it leaves the shadow.
      {"inside the planet's shadow from 9 km", {9e3, radians(2.0), away, sun}},
  };
  for (const auto& c : cases) {
    const Paths p = trace(c.ray);
    print_errors(c.name, c.ray, p);
    EXPECT_LT(worst_error(p.table, p.truth), kTolerance) << c.name;
    EXPECT_LT(worst_error(p.shadow_march, p.truth), kTolerance) << c.name;
    EXPECT_LT(worst_error(p.reference, p.truth), kTolerance) << c.name;
  }
}

// Sun elevations from -8 to 2 degrees; cameras on the ground, at 1 km, 9 km
// and 100 km (above the atmosphere); views from 2 degrees below the ground's
// horizon to 8 above it, toward the sun, across and away from it: 1980 rays.
// Measured worst: 1.20% (the table), 1.14% (the shadow march), 0.94% (the
// reference at its default nodes); before the march was split where the ray
// meets the shadow, 339 rays were beyond 2% (the table).
TEST(Twilight, SunFromMinus8To2DegreesAndViewsAroundTheHorizon) {
  struct Worst {
    double error = 0.0;
    std::string ray;
  };
  Worst worst[3];
  const char* names[3] = {"table", "shadow march", "reference"};
  std::printf("%-9s | worst error, %%: %-24s | %-24s | %-24s\n", "sun (deg)", names[0], names[1],
              names[2]);
  for (int s = -8; s <= 2; ++s) {
    double row[3] = {};
    for (double altitude : {0.0, 1e3, 9e3, 100e3}) {
      for (double above : {-2.0, -0.5, -0.1, 0.1, 0.5, 1.0, 2.0, 4.0, 8.0}) {
        for (double azimuth : {0.0, 45.0, 90.0, 135.0, 180.0}) {
          const Ray ray{altitude, horizon_elevation(altitude) + radians(above), radians(azimuth),
                        radians(static_cast<double>(s))};
          const Paths p = trace(ray);
          const double e[3] = {worst_error(p.table, p.truth), worst_error(p.shadow_march, p.truth),
                               worst_error(p.reference, p.truth)};
          for (int k = 0; k < 3; ++k) {
            row[k] = std::max(row[k], e[k]);
            if (e[k] > worst[k].error) worst[k] = {e[k], ray.describe()};
            EXPECT_LT(e[k], kTolerance) << names[k] << ": " << ray.describe();
          }
        }
      }
    }
    std::printf("%-9d | %40.2f | %24.2f | %24.2f\n", s, 100 * row[0], 100 * row[1], 100 * row[2]);
  }
  for (int k = 0; k < 3; ++k) {
    std::printf("worst, %s: %.2f%% (%s)\n", names[k], 100 * worst[k].error, worst[k].ray.c_str());
  }
}

// The march's shadow interval (float, from the ray's (r, mu, mu_s, nu)) against
// the double-precision geometry's (intersect_planet_shadow, from the camera's
// position and directions): the edges agree to the rounding of the float
// quadratic, a few metres over rays of up to 2000 km.
TEST(Twilight, MarchShadowEdgesMatchTheDoublePrecisionGeometry) {
  const TwilightSetup& s = setup();
  double worst = 0.0;
  int shadowed = 0;
  for (double altitude : {0.0, 1e3, 9e3, 100e3}) {
    for (int sun = -8; sun <= 2; ++sun) {
      for (double above = -2.0; above <= 8.0; above += 0.25) {
        for (double azimuth = 0.0; azimuth <= 180.0; azimuth += 15.0) {
          const Ray ray{altitude, horizon_elevation(altitude) + radians(above), radians(azimuth),
                        radians(static_cast<double>(sun))};
          const sh::ViewParameters v = march_view(ray, false);
          sh::ViewRay view_ray;
          sh::get_camera_view_ray(s.uniforms, v, sh::vec3(ray.direction()), view_ray);
          if (!view_ray.in_atmosphere) continue;
          const sh::AtmosphereParameters& a = s.uniforms.atmosphere;
          const bool ground = sh::ray_intersects_ground(a, view_ray.r, view_ray.mu);
          const float length =
              sh::distance_to_nearest_atmosphere_boundary(a, view_ray.r, view_ray.mu, ground);
          const sh::vec2 shadow = sh::get_view_march_shadow(a, view_ray.r, view_ray.h, view_ray.mu,
                                                            view_ray.mu_s, view_ray.nu, length);
          // The same interval in double, from the march's start, clamped to the
          // march.
          const auto exact = intersect_planet_shadow(
              ray.position() + static_cast<double>(view_ray.offset) * ray.direction(),
              ray.direction(), ray.sun(), s.params.bottom_radius_m);
          double enter = 0.0, leave = 0.0;
          if (exact) {
            enter = std::clamp(exact->near_m, 0.0, static_cast<double>(length));
            leave = std::clamp(exact->far_m, 0.0, static_cast<double>(length));
          }
          const bool expected = leave > enter;
          // Within a few metres of touching it, the ray may or may not enter it.
          if (expected != (shadow.x < shadow.y) && leave - enter > 10.0) {
            ADD_FAILURE() << ray.describe() << ": shadow " << shadow.x << " " << shadow.y
                          << ", expected " << enter << " " << leave;
          }
          if (!expected || !(shadow.x < shadow.y)) continue;
          ++shadowed;
          const double e = std::max(std::abs(shadow.x - enter), std::abs(shadow.y - leave));
          worst = std::max(worst, e);
          EXPECT_LT(e, 20.0) << ray.describe() << ": shadow " << shadow.x << " " << shadow.y
                             << ", expected " << enter << " " << leave;
        }
      }
    }
  }
  EXPECT_GT(shadowed, 1000);
  std::printf("%d shadowed rays: worst edge error %.2f m\n", shadowed, worst);
}

}  // namespace
}  // namespace atmosphere
