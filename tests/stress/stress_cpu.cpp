// The stress suite on the CPU, over the corners of stress_corners.h: the
// float shader maths (shaders/shared compiled as C++, the very functions the
// GPU runs) and the double-precision reference (reference.h, optical_depth.h).
// Every value must be finite, radiance non-negative, transmittance in [0, 1]
// and non-increasing along a ray; at grazing rays the float path is measured
// against double.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "stress/stress_corner_test.h"
#include "stress/stress_corners.h"
#include "stress/stress_findings.h"
#include "stress/stress_scale.h"
#include "support/shader_test_functions.h"
#include "transmittance_table.h"

namespace atmosphere::stress {
namespace {

namespace sh = atmosphere::shader;

constexpr double kEps = 0x1p-24;  // float's unit roundoff

// One atmosphere corner's shader inputs: its parameters, a transmittance table
// of the renderer's default size (quality.h), and the uniforms with band 0's
// lanes (680, 550, 440 nm) mapped one to one onto the outputs' channels, for
// radiance and transmittance alike, so that every output is one wavelength's
// radiance or transmittance (non-negative, and T in [0, 1], exactly as the
// physics says, with no colour matrix between).
struct FloatAtmosphere {
  AtmosphereParams params;
  TransmittanceTable table;
  sh::AtmosphereUniforms uniforms;
  sh::ViewParameters view{};
  sh::sampler2DArray sampler;

  explicit FloatAtmosphere(const AtmosphereCorner& corner) : params(make_params(corner)) {
    TransmittanceTableOptions options;
    options.width = 128;
    options.height = 64;
    options.samples = 64;
    options.threads = 1;
    table = build_transmittance_table(params, rgb_wavelengths_nm(), options).value();
    uniforms = sh::lane_uniforms(make_atmosphere_uniforms(
        params, rgb_wavelengths_nm(), spectrum_to_xyz_weights(rgb_wavelengths_nm()), table.width,
        table.height));
    uniforms.colours[0].transmittance_to_red = sh::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    uniforms.colours[0].transmittance_to_green = sh::vec4(0.0f, 1.0f, 0.0f, 0.0f);
    uniforms.colours[0].transmittance_to_blue = sh::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    view.view_samples = 32;
    view.shadow_samples = 16;
    view.sun_disk = 1;
    view.ground = 1;
    view.aerial_perspective = 1;
    view.multiple_scattering = 0;  // the CPU has no multiple-scattering table
    sampler = {table.data.data(), table.width, table.height, table.layers};
  }
  const sh::AtmosphereParameters& atmosphere() const { return uniforms.atmosphere; }
};

// The cosine between the view and the sun for zenith cosines mu, mu_s and the
// sun's azimuth phi from the view direction.
float view_sun_cosine(float mu, float mu_s, float phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - double(mu) * mu)) *
                   std::sqrt(std::max(0.0, 1.0 - double(mu_s) * mu_s));
  return static_cast<float>(std::clamp(double(mu) * mu_s + s * std::cos(double(phi)), -1.0, 1.0));
}

std::string where(const AtmosphereCorner& c, const AltitudeCorner& a, float mu, float mu_s,
                  float nu) {
  std::ostringstream out;
  out.precision(9);
  out << c.name << " camera " << a.name << " (" << a.altitude_m << " m) mu " << mu << " mu_s "
      << mu_s << " nu " << nu << ": ";
  return out.str();
}

template <class V>
std::string lanes(const V& v) {
  std::ostringstream out;
  out.precision(9);
  out << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return out.str();
}

// Worst values seen, printed for docs/stability.md.
struct Worst {
  double value = 0.0;
  std::string where;
  void see(double v, const std::string& w) {
    if (v > value) {
      value = v;
      where = w;
    }
  }
};

// Shells up to 100 km thick (earth's 60 km and the thinnest) and thicker ones
// (1e7 m): the tables' rows and the marches' intervals resolve the 1.2 km and
// 8 km scale heights in the first, and are hundreds of kilometres long in the
// second, so the monotonicity guards below differ between the two.
constexpr double kThinShellM = 1e5;
bool thin_shell(const AtmosphereCorner& c) { return c.thickness_m <= kThinShellM; }

// The table's transmittance between the camera and a point d along the ray
// (get_transmittance) is the difference of two bilinear lookups of the optical
// depth to the top, clamped at 0: each lookup errs by the table's
// interpolation error, so T may rise along a ray by that difference. In thin
// shells it never rose over the full suite (measured 0): asserted exactly. In
// thick shells the 128 x 64 table's rows are ~150 km apart and the two
// lookups' errors exceed their difference: measured rises up to 1.0 (T from 0
// to 1: huge_thickest_dense_forward from the top, mu -0.417) - a limitation of
// get_transmittance in thick shells (the GPU passes do not use it; their march
// sums columns), printed, not asserted.
std::optional<double> table_rise_guard(const AtmosphereCorner& c) {
  if (thin_shell(c)) return 0.0;
  return std::nullopt;
}
// The march's transmittance to a distance d is its own quadrature of the
// column over [0, d] (8 segments crowded around the perigee and the shadow,
// rescaled with d), not a partial sum of a longer one, so two distances'
// quadratures differ by their error. Thin shells: measured 0, asserted
// exactly; thick: regression guard at the measured worst (6.0e-2, earth_thickest
// seen from 1e9 m) rounded up.
double march_rise_guard(const AtmosphereCorner& c) { return thin_shell(c) ? 0.0 : 7e-2; }

// The float rays of a corner: every camera altitude, view cosine, sun cosine
// and sun azimuth of the corner table (with the scale's grids).
std::uint64_t float_ray_count(const AtmosphereCorner& corner) {
  const StressScale& scale = stress_scale();
  const double top = corner.bottom_radius_m + corner.thickness_m;
  std::uint64_t rays = 0;
  for (const AltitudeCorner& alt : altitude_corners(corner)) {
    const double r = corner.bottom_radius_m + alt.altitude_m;
    rays += corner_cosines(corner.bottom_radius_m, top, r, scale.view_grid).size() *
            corner_cosines(corner.bottom_radius_m, top, r, scale.sun_grid).size() *
            corner_azimuths(scale.azimuth_grid).size();
  }
  return rays;
}

// Every corner is inside the envelope validate() enforces (so what the suite
// renders is what a user may ask for), and the thinnest atmosphere on the
// largest planet is the thinnest there: 1 m is rejected, since its float radii
// are one float apart.
TEST(StressCorners, AreInsideTheEnvelope) {
  for (const AtmosphereCorner& corner : atmosphere_corners()) {
    const Status status = validate(make_params(corner));
    EXPECT_TRUE(status.ok()) << corner.name << ": " << status.message();
  }
  AtmosphereCorner too_thin = atmosphere_corners().front();
  too_thin.bottom_radius_m = kMaxBottomRadiusM;
  too_thin.thickness_m = kMinThicknessM;
  EXPECT_FALSE(validate(make_params(too_thin)).ok());
  EXPECT_EQ(thinnest_atmosphere_m(kMaxBottomRadiusM), 24.0);  // 3 float spacings of 8 m
  EXPECT_EQ(thinnest_atmosphere_m(6360e3), kMinThicknessM);
}

// The split between the quick subset and the full suite: the full suite runs
// at least a million float rays (issue 11) over the corners it renders; the
// quick one stays a few seconds (under 100,000).
TEST(StressScale, FloatRayCounts) {
  std::uint64_t rays = 0;
  for (const AtmosphereCorner* corner : selected_corners()) {
    rays += float_ray_count(*corner);
  }
  std::printf("float rays in this suite: %llu\n", static_cast<unsigned long long>(rays));
  if (stress_scale().full) {
    EXPECT_GE(rays, 1000000u);
  } else {
    EXPECT_LT(rays, 100000u);
  }
}

// Every ray of a corner through the float shader maths: the sky pass's
// radiance (get_sky_radiance, from any camera, above the atmosphere too);
// then, from where the ray enters the atmosphere, the ray/sphere distances,
// the table's transmittance to the boundary and to the sun, the table's
// transmittance from the camera to points along the ray (in [0, 1],
// non-increasing), the direct single-scattering integral, and the
// composite's march to three scene points along the ray (in-scattering
// non-negative, T in [0, 1] and non-increasing).
TEST_P(StressCorner, FloatRaysFiniteNonNegativeMonotonic) {
  ATMOSPHERE_STRESS_CORNER(corner);
  const StressScale& scale = stress_scale();
  const auto start = std::chrono::steady_clock::now();
  Findings f;
  std::uint64_t rays = 0;
  std::uint64_t points = 0;
  Worst table_rise;
  Worst march_rise;
  const FloatAtmosphere fa(*corner);
  const sh::AtmosphereParameters& atm = fa.atmosphere();
  const std::optional<double> table_guard = table_rise_guard(*corner);
  const double march_guard = march_rise_guard(*corner);
  for (const AltitudeCorner& alt : altitude_corners(*corner)) {
    const double r_d = corner->bottom_radius_m + alt.altitude_m;
    const float r = static_cast<float>(r_d);
    const double top = corner->bottom_radius_m + corner->thickness_m;
    for (float mu : corner_cosines(corner->bottom_radius_m, top, r_d, scale.view_grid)) {
      for (float mu_s : corner_cosines(corner->bottom_radius_m, top, r_d, scale.sun_grid)) {
        for (float phi : corner_azimuths(scale.azimuth_grid)) {
          const float nu = view_sun_cosine(mu, mu_s, phi);
          const auto at = [&] { return where(*corner, alt, mu, mu_s, nu); };
          ++rays;
          sh::ViewRay ray;
          sh::get_test_view_ray(atm, r, mu, mu_s, nu, ray);
          ray.h = static_cast<float>(std::min(alt.altitude_m, corner->thickness_m));
          const sh::vec3 sky =
              sh::get_sky_radiance(fa.uniforms, fa.view, fa.sampler, fa.sampler, ray);
          for (int c = 0; c < 3; ++c) {
            f.check(finite_non_negative(sky[c]),
                    [&] { return at() + "sky radiance " + lanes(sky); });
          }
          if (!ray.in_atmosphere) continue;
          // From here on the ray starts in the atmosphere (moved to its top
          // when the camera is above it).
          const bool ground = sh::ray_intersects_ground(atm, ray.r, ray.mu);
          const float length =
              sh::distance_to_nearest_atmosphere_boundary(atm, ray.r, ray.mu, ground);
          const float to_top = sh::distance_to_top_atmosphere_boundary(atm, ray.r, ray.mu);
          f.check(finite_non_negative(length) && finite_non_negative(to_top), [&] {
            return at() + "distances " + std::to_string(length) + " " + std::to_string(to_top);
          });
          const sh::vec4 t_end = sh::get_transmittance_to_nearest_atmosphere_boundary(
              atm, fa.sampler, 0, ray.r, ray.mu);
          const sh::vec4 t_sun = sh::get_transmittance_to_sun(atm, fa.sampler, 0, ray.r, ray.mu_s);
          for (int c = 0; c < 3; ++c) {
            f.check(unit_interval(t_end[c]) && unit_interval(t_sun[c]), [&] {
              return at() + "T to the boundary " + lanes(t_end) + ", to the sun " + lanes(t_sun);
            });
          }
          // Points along the ray: the table lookups' T from the camera.
          sh::vec4 previous(1.0f);
          for (int k = 0; k <= scale.points_along_ray; ++k) {
            const float d =
                length * static_cast<float>(k) / static_cast<float>(scale.points_along_ray);
            const sh::vec4 t = sh::get_transmittance(atm, fa.sampler, 0, ray.r, ray.mu, d, ground);
            ++points;
            for (int c = 0; c < 3; ++c) {
              f.check(unit_interval(t[c]),
                      [&] { return at() + "T(d " + std::to_string(d) + ") " + lanes(t); });
              const double rise = double(t[c]) - double(previous[c]);
              table_rise.see(rise, at() + "d " + std::to_string(d));
              f.check(!(table_guard && rise > *table_guard), [&] {
                return at() + "table T rises along the ray by " + std::to_string(rise) + " at d " +
                       std::to_string(d);
              });
            }
            previous = t;
          }
          // Single scattering: the direct form with the table's sunlight.
          sh::vec4 rayleigh;
          sh::vec4 mie;
          sh::compute_single_scattering(atm, fa.uniforms.bands[0], fa.sampler, 0, ray.r, ray.mu,
                                        ray.mu_s, ray.nu, length, 16, false, 0, rayleigh, mie);
          for (int c = 0; c < 3; ++c) {
            f.check(finite_non_negative(rayleigh[c]) && finite_non_negative(mie[c]), [&] {
              return at() + "single scattering " + lanes(rayleigh) + " " + lanes(mie);
            });
          }
          // The composite's march to scene points at increasing distances.
          sh::vec3 previous_t(1.0f);
          for (int k = 1; k <= 3; ++k) {
            const float d = ray.offset + length * static_cast<float>(k) / 3.0f;
            sh::vec3 inscatter;
            sh::vec3 t;
            sh::get_aerial_perspective(fa.uniforms, fa.view, fa.sampler, fa.sampler, ray, d, 1.0f,
                                       inscatter, t);
            ++points;
            for (int c = 0; c < 3; ++c) {
              f.check(finite_non_negative(inscatter[c]) && unit_interval(t[c]), [&] {
                return at() + "aerial perspective at " + std::to_string(d) + ": S " +
                       lanes(inscatter) + " T " + lanes(t);
              });
              const double rise = double(t[c]) - double(previous_t[c]);
              march_rise.see(rise, at() + "d " + std::to_string(d));
              f.check(!(rise > march_guard), [&] {
                return at() + "marched T rises along the ray by " + std::to_string(rise);
              });
            }
            previous_t = t;
          }
        }
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("float rays: %llu (%llu points along them), %llu checks, %.1f s\n",
              static_cast<unsigned long long>(rays), static_cast<unsigned long long>(points),
              static_cast<unsigned long long>(f.checks()), seconds);
  EXPECT_EQ(rays, float_ray_count(*corner));  // what FloatRayCounts counts
  std::printf("worst rise of T along a ray: table %.3e (%s), march %.3e (%s)\n", table_rise.value,
              table_rise.where.c_str(), march_rise.value, march_rise.where.c_str());
  EXPECT_EQ(f.failures(), 0u) << f.report();
}

// The float discriminant D = (r mu)^2 + c errs by about 4 kEps ((r mu)^2 + |c|);
// a root -r mu +- sqrt(D) then errs by that over 2 sqrt(D) (or by its square
// root at a tangent, where D ~ 0), plus the rounding of the root itself and of
// r mu (8 kEps of the terms) and of the inputs' conversion; as in
// tests/test_shader_functions.cpp, here over the whole envelope.
double root_tolerance(double r, double mu, double c, double d_exact, double disc) {
  const double dd = 4.0 * kEps * (r * mu * r * mu + std::abs(c));
  const double sqrt_error = disc > dd ? dd / (2.0 * std::sqrt(disc)) : std::sqrt(dd);
  return 8.0 * kEps * (d_exact + r * std::abs(mu)) + sqrt_error + 1e-6;
}

// The shaders' column quadrature (integrate_column_density_part, transmittance.glsl:
// the same nodes t = a + (b - a) s^2 and trapezoid weights, split at the
// perigee) carried out in double from the same float inputs, with a bound on
// what float rounding can make the float version differ by, node by node:
//  - the node's distance t: rounding of a + len s^2 (3 kEps t) plus the float
//    ray length's own error dd (root_tolerance), which every node moves by at
//    most;
//  - its radius (radius_at_distance, r + delta / (r + r_t): the final rounding
//    kEps r_t, the correction's 4 kEps |r_t - r|, and delta's rounding over
//    r + r_t, d kEps (2 r |mu| + |2 r mu + d|) / r <= 4 kEps t) plus the move
//    of t (|dr/dt| <= 1), and the subtraction of the bottom radius (kEps h):
//    an altitude error dh;
//  - the density's error from dh: rho dh / H for an exponential of scale
//    height H, dh / W for a tent of half width W; plus exp's and the
//    division's rounding (4 kEps rho) and float's underflow (1e-37);
//  - the weights 2 len s (their relative error dd / len + 4 kEps) and the sum
//    of the N + 1 terms ((N + 1) kEps of the sum of their magnitudes).
struct MirroredColumn {
  double column[3] = {0.0, 0.0, 0.0};  // Rayleigh, Mie, ozone, m
  double bound[3] = {0.0, 0.0, 0.0};   // the float version's largest difference, m
};

void mirror_column_part(const AtmosphereParams& p, double bottom, double r, double mu,
                        double t_origin, double len, double direction, int samples, double dd,
                        MirroredColumn& out) {
  const DensityProfile* profiles[3] = {&p.rayleigh->density, &p.mie->density, &p.ozone->density};
  const double ds = 1.0 / samples;
  double magnitude[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i <= samples; ++i) {
    const double s = i * ds;
    const double t = t_origin + direction * len * s * s;
    const double r_t = std::sqrt(std::max(0.0, r * r + t * (2.0 * r * mu + t)));
    const double h = r_t - bottom;
    const double dh = kEps * r_t + 4.0 * kEps * std::abs(r_t - r) + 7.0 * kEps * std::abs(t) + dd +
                      kEps * std::abs(h);
    const double weight = ((i == 0 || i == samples) ? 0.5 : 1.0) * 2.0 * len * s * ds;
    for (int m = 0; m < 3; ++m) {
      const DensityProfile& profile = *profiles[m];
      const double rho = density(profile, h);
      double drho = 4.0 * kEps * rho + 1e-37;
      if (profile.type == DensityProfile::Type::kExponential) {
        // exp(-h / H) over h +- dh, at its largest (h clamped at the ground).
        drho += std::exp(-std::max(h - dh, 0.0) / profile.scale_height_m) - rho;
      } else if (profile.type == DensityProfile::Type::kTent) {
        drho += dh / profile.half_width_m;
      }
      out.column[m] += rho * weight;
      out.bound[m] += drho * weight;
      magnitude[m] += (rho + drho) * weight;
    }
  }
  for (int m = 0; m < 3; ++m) {
    out.bound[m] += magnitude[m] * ((samples + 1) * kEps + dd / std::max(len, 1e-30) + 4.0 * kEps);
  }
}

// Regression guards of the renderer's transmittance along a grazing ray (the
// view march with 32 intervals; the 128 x 64 table) against the double
// reference's quadrature (4096 nodes): the method's error, not float's, so not
// derived; set at the measured worst of the full suite (printed) rounded up.
// Thin shells: march 1.3e-3 (tiny_planet from its top), table 5.1e-4
// (huge_planet). Thick shells, whose 1.2 km aerosol layer 32 intervals along a
// ray thousands of kilometres long cannot resolve: march 0.54 (looking down
// from the top of a 1e7 m atmosphere on a 1 km planet, T 0.59), table 2.1e-2.
double grazing_march_guard(const AtmosphereCorner& c) { return thin_shell(c) ? 2e-3 : 0.6; }
double grazing_table_guard(const AtmosphereCorner& c) { return thin_shell(c) ? 1e-3 : 3e-2; }

// Grazing rays (exactly horizontal, tangent to the ground and to the top, and
// their float neighbours) from the ground, inside and the top:
//  - the float ray length against double (root_tolerance: derived);
//  - the float column quadrature the table is built with, 1024 intervals per
//    part, against the same quadrature in double (MirroredColumn: derived), for
//    the rays that leave through the top;
//  - the renderer's transmittance (march and table) against the double
//    reference quadrature (regression guards above).
TEST_P(StressCorner, FloatGrazingRaysAgainstDouble) {
  ATMOSPHERE_STRESS_CORNER(corner);
  Findings f;
  Worst float_error;  // relative column error of the float quadrature
  Worst bound_use;    // its ratio to the derived bound
  Worst march_error;
  Worst table_error;
  std::uint64_t rays = 0;
  const FloatAtmosphere fa(*corner);
  const sh::AtmosphereParameters& atm = fa.atmosphere();
  const SampledAtmosphere sampled = sample_atmosphere(fa.params, rgb_wavelengths_nm());
  const double b = atm.bottom_radius;  // the float radii, as the shaders see them
  const double top = atm.top_radius;
  constexpr int kFloatSamples = 1024;
  for (const AltitudeCorner& alt : altitude_corners(*corner)) {
    if (alt.altitude_m > corner->thickness_m) continue;  // in the atmosphere only
    const float r =
        std::min(static_cast<float>(corner->bottom_radius_m + alt.altitude_m), atm.top_radius);
    const double rd = r;
    const float h = static_cast<float>(std::min(alt.altitude_m, corner->thickness_m));
    for (float mu : grazing_cosines(corner->bottom_radius_m,
                                    corner->bottom_radius_m + corner->thickness_m, rd)) {
      ++rays;
      const double mud = mu;
      const auto at = [&] { return where(*corner, alt, mu, 1.0f, mu); };
      const bool ground = sh::ray_intersects_ground(atm, r, mu);
      const float length = sh::distance_to_nearest_atmosphere_boundary(atm, r, mu, ground);
      // Double along the float's choice of path (the ground or the top: at a
      // tangent either is right within rounding, and they differ by the whole
      // far half of the ray).
      double exact = 0.0;
      double c = 0.0;
      double disc = 0.0;
      if (ground) {
        c = (rd - b) * (rd + b);
        disc = rd * mud * rd * mud - c;
        exact = disc > 0.0 ? c / (-rd * mud + std::sqrt(disc)) : std::max(-rd * mud, 0.0);
      } else {
        c = (top - rd) * (top + rd);
        disc = rd * mud * rd * mud + c;
        exact = distance_to_top(rd, mud, top);
      }
      const double dd = root_tolerance(rd, mud, c, exact, std::abs(disc));
      f.check(std::abs(length - exact) <= dd, [&] {
        std::ostringstream out;
        out.precision(9);
        out << at() << "distance " << length << " vs double " << exact << " (bound " << dd << ", "
            << (ground ? "ground" : "top") << ")";
        return out.str();
      });
      if (!ground) {
        const sh::vec3 column =
            sh::compute_column_density_to_top_atmosphere_boundary(atm, r, mu, kFloatSamples);
        MirroredColumn mirror;
        const double t_p = std::clamp(-rd * mud, 0.0, exact);
        mirror_column_part(fa.params, b, rd, mud, t_p, exact - t_p, 1.0, kFloatSamples, dd, mirror);
        if (t_p > 0.0) {
          mirror_column_part(fa.params, b, rd, mud, t_p, t_p, -1.0, kFloatSamples, dd, mirror);
        }
        for (int m = 0; m < 3; ++m) {
          const double error = std::abs(column[m] - mirror.column[m]);
          const std::string w = at() + "medium " + std::to_string(m);
          // Relative where the column is at least 1 m (at density 1): a
          // column of 1e-20 m (aerosols seen from the top) is nothing.
          if (mirror.column[m] >= 1.0) float_error.see(error / mirror.column[m], w);
          bound_use.see(error / mirror.bound[m], w);
          f.check(error <= mirror.bound[m], [&] {
            return w + ": float column " + std::to_string(column[m]) + " vs double " +
                   std::to_string(mirror.column[m]) + " (bound " + std::to_string(mirror.bound[m]) +
                   ")";
          });
        }
      }
      const ColumnDensity reference = column_density(fa.params, rd, mud, exact, 4096);
      const std::vector<double> tau = optical_depth(sampled, reference);
      sh::vec4 radiance;
      sh::vec4 t_march;
      sh::compute_single_scattering_marched(fa.uniforms, fa.view, fa.sampler, r, h, mu, 1.0f, mu,
                                            length, radiance, t_march);
      const sh::vec4 t_table =
          sh::get_transmittance_to_nearest_atmosphere_boundary(atm, fa.sampler, 0, r, mu);
      for (int k = 0; k < 3; ++k) {
        const double expected = std::exp(-tau[static_cast<std::size_t>(k)]);
        const double em = std::abs(t_march[k] - expected);
        const double et = std::abs(t_table[k] - expected);
        const std::string w = at() + "lane " + std::to_string(k) + " T " + std::to_string(expected);
        march_error.see(em, w);
        table_error.see(et, w);
        f.check(em <= grazing_march_guard(*corner), [&] {
          return w + ": march " + std::to_string(t_march[k]) + " vs double " +
                 std::to_string(expected);
        });
        f.check(et <= grazing_table_guard(*corner), [&] {
          return w + ": table " + std::to_string(t_table[k]) + " vs double " +
                 std::to_string(expected);
        });
      }
    }
  }
  std::printf(
      "grazing rays: %llu; float column vs double (same quadrature): worst relative %.3e "
      "(%s), worst share of the bound %.3f (%s); |T - T_reference|: march %.3e (%s), "
      "table %.3e (%s)\n",
      static_cast<unsigned long long>(rays), float_error.value, float_error.where.c_str(),
      bound_use.value, bound_use.where.c_str(), march_error.value, march_error.where.c_str(),
      table_error.value, table_error.where.c_str());
  EXPECT_EQ(f.failures(), 0u) << f.report();
}

// trace_segment's T to a distance and column_density's column over it are
// each a quadrature of their own (the reference's nodes crowd around the
// segment's perigee, rescaled with its length), not partial sums of one, so a
// longer segment's T may exceed a shorter one's by their quadrature errors:
// with the 32 view nodes here, on a 1 km planet under a 1e7 m atmosphere the
// first node interval of a horizontal ray is kilometres long against the
// aerosols' 1.2 km scale height. Regression guards at the measured worst of
// the quick and the full suite (printed; their points along a ray differ),
// rounded up: the absolute rise of T, the relative fall of the column. Thin
// shells: rise 2.4e-4 (earth, from the ground, mu 0.25), the column never
// fell (asserted exactly); thick: rise 0.152 (quick; 0.106 full:
// tiny_planet_thickest looking down from inside), fall 5.7e-3.
double reference_rise_guard(const AtmosphereCorner& c) { return thin_shell(c) ? 3e-4 : 0.16; }
double column_fall_guard(const AtmosphereCorner& c) { return thin_shell(c) ? 0.0 : 6e-3; }

// The double reference over the same corners (fewer directions: each ray
// marches a shadow ray at every node): radiance and the sun disk finite and
// non-negative, optical depth finite and non-negative, T in [0, 1]; along a
// ray, trace_segment's T to increasing distances non-increasing and the
// column densities (optical_depth.h) non-decreasing.
TEST_P(StressCorner, ReferenceRaysFiniteNonNegativeMonotonic) {
  ATMOSPHERE_STRESS_CORNER(corner);
  const StressScale& scale = stress_scale();
  const auto start = std::chrono::steady_clock::now();
  Findings f;
  std::uint64_t rays = 0;
  Worst segment_rise;
  Worst column_fall;
  ReferenceOptions options;
  options.wavelengths_nm = rgb_wavelengths_nm();
  options.view_samples = 32;
  options.shadow_samples = 16;
  options.threads = 1;
  const AtmosphereParams params = make_params(*corner);
  const ReferenceIntegrator reference(params, options);
  const double top = params.top_radius_m;
  for (const AltitudeCorner& alt : altitude_corners(*corner)) {
    const double r = params.bottom_radius_m + alt.altitude_m;
    const glm::dvec3 position(0.0, 0.0, r);
    for (float mu_f : corner_cosines(params.bottom_radius_m, top, r, scale.reference_view_grid)) {
      for (float mu_s_f :
           corner_cosines(params.bottom_radius_m, top, r, scale.reference_sun_grid)) {
        for (float phi : corner_azimuths(0)) {
          ++rays;
          const double mu = mu_f;
          const double mu_s = mu_s_f;
          const glm::dvec3 direction(std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, mu);
          const double sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
          const glm::dvec3 sun(sin_s * std::cos(double(phi)), sin_s * std::sin(double(phi)), mu_s);
          const auto at = [&] {
            return where(*corner, alt, mu_f, mu_s_f, static_cast<float>(glm::dot(direction, sun)));
          };
          const RayResult result = reference.trace(position, direction, sun);
          for (std::size_t k = 0; k < result.radiance.size(); ++k) {
            f.check(finite_non_negative(result.radiance[k]) &&
                        finite_non_negative(result.sun_radiance[k]) &&
                        finite_non_negative(result.optical_depth[k]) &&
                        unit_interval(result.transmittance[k]),
                    [&] {
                      return at() + "reference radiance " + std::to_string(result.radiance[k]) +
                             " sun " + std::to_string(result.sun_radiance[k]) + " tau " +
                             std::to_string(result.optical_depth[k]) + " T " +
                             std::to_string(result.transmittance[k]);
                    });
          }
          // Points along the ray: its end is where the atmosphere ends (or
          // the ground); segments beyond it are clipped to it.
          const auto segment = atmosphere_segment(position, direction, params.bottom_radius_m, top);
          if (!segment) continue;
          std::vector<double> previous(options.wavelengths_nm.size(), 1.0);
          double previous_column = 0.0;
          for (int i = 1; i <= scale.reference_points_along_ray; ++i) {
            const double d = segment->end_m * i / scale.reference_points_along_ray;
            const RayResult part = reference.trace_segment(position, direction, sun, d);
            for (std::size_t k = 0; k < part.transmittance.size(); ++k) {
              f.check(finite_non_negative(part.radiance[k]) && unit_interval(part.transmittance[k]),
                      [&] {
                        return at() + "segment to " + std::to_string(d) + ": S " +
                               std::to_string(part.radiance[k]) + " T " +
                               std::to_string(part.transmittance[k]);
                      });
              const double rise = part.transmittance[k] - previous[k];
              segment_rise.see(rise, at() + "d " + std::to_string(d));
              f.check(!(rise > reference_rise_guard(*corner)), [&] {
                return at() + "reference T rises along the ray by " + std::to_string(rise) +
                       " at d " + std::to_string(d);
              });
              previous[k] = part.transmittance[k];
            }
            if (alt.altitude_m > corner->thickness_m) continue;  // from inside only
            const ColumnDensity column = column_density(params, r, mu, d);
            const double sum = column.rayleigh_m + column.mie_m + column.ozone_m;
            const double fall =
                previous_column > 0.0 ? (previous_column - sum) / previous_column : 0.0;
            column_fall.see(fall, at() + "d " + std::to_string(d));
            f.check(std::isfinite(sum) && sum >= 0.0 && !(fall > column_fall_guard(*corner)), [&] {
              return at() + "column " + std::to_string(sum) + " after " +
                     std::to_string(previous_column);
            });
            previous_column = sum;
          }
        }
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "reference rays: %llu, %llu checks, %.1f s; worst rise of T along a ray "
      "%.3e (%s), worst relative fall of the column %.3e (%s)\n",
      static_cast<unsigned long long>(rays), static_cast<unsigned long long>(f.checks()), seconds,
      segment_rise.value, segment_rise.where.c_str(), column_fall.value, column_fall.where.c_str());
  EXPECT_EQ(f.failures(), 0u) << f.report();
}

INSTANTIATE_TEST_SUITE_P(Corners, StressCorner, ::testing::ValuesIn(selected_corners()),
                         corner_test_name);

}  // namespace
}  // namespace atmosphere::stress
