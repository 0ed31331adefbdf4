// The shared fog maths (shaders/shared/fog.glsl, and the fog in march.glsl)
// compiled as C++, in float, against exact values: the GL fog factor's
// definition, erfcx in double, the height fog's column integrated numerically on
// the exact spherical geometry, the fitted trapezoid weights' integrals, and the
// march through homogeneous fog against the closed form L = T C + (1 - T) q.
// kEps = 2^-24 is float's unit roundoff; each bound says what it covers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/shader_test_functions.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;

constexpr double kEps = 0x1p-24;
constexpr double kBottom = 6360e3;  // m

sh::FogParameters gl_fog(int mode, float start, float end, float density, int distance) {
  sh::FogParameters f{};
  f.mode = mode;
  f.start = start;
  f.end = end;
  f.density = density;
  f.distance = distance;
  return f;
}

// OpenGL 2.1, section 3.10: LINEAR (end - c) / (end - start), EXP exp(-d c),
// EXP2 exp(-(d c)^2), clamped to [0, 1]. The linear factor is exact at its ends
// and within one rounding midway; exp is within 2 kEps.
TEST(ShaderFog, GlFogFactorIsTheSpecificationsFormula) {
  const sh::FogParameters linear = gl_fog(sh::kFogLinear, 100.0f, 300.0f, 0.0f, sh::kFogRadial);
  EXPECT_EQ(sh::get_gl_fog_factor(linear, 100.0f), 1.0f);
  EXPECT_EQ(sh::get_gl_fog_factor(linear, 300.0f), 0.0f);
  EXPECT_NEAR(sh::get_gl_fog_factor(linear, 200.0f), 0.5f, kEps);
  EXPECT_EQ(sh::get_gl_fog_factor(linear, 50.0f), 1.0f);    // clamped: before start
  EXPECT_EQ(sh::get_gl_fog_factor(linear, 1000.0f), 0.0f);  // clamped: beyond end
  // An inverted range (GL allows end < start): fog grows toward the camera.
  const sh::FogParameters inverted = gl_fog(sh::kFogLinear, 300.0f, 100.0f, 0.0f, sh::kFogRadial);
  EXPECT_NEAR(sh::get_gl_fog_factor(inverted, 250.0f), 0.75f, kEps);
  const float density = 2e-3f;
  const sh::FogParameters exp_fog = gl_fog(sh::kFogExp, 0.0f, 1.0f, density, sh::kFogRadial);
  EXPECT_NEAR(sh::get_gl_fog_factor(exp_fog, 1.0f / density), std::exp(-1.0), 2 * kEps);
  EXPECT_NEAR(sh::get_gl_fog_factor(exp_fog, 3.0f / density), std::exp(-3.0), 2 * kEps);
  EXPECT_EQ(sh::get_gl_fog_factor(exp_fog, 0.0f), 1.0f);
  EXPECT_EQ(sh::get_gl_fog_factor(exp_fog, -10.0f), 1.0f);  // clamped
  const sh::FogParameters exp2_fog = gl_fog(sh::kFogExp2, 0.0f, 1.0f, density, sh::kFogRadial);
  EXPECT_NEAR(sh::get_gl_fog_factor(exp2_fog, 1.0f / density), std::exp(-1.0), 2 * kEps);
  EXPECT_NEAR(sh::get_gl_fog_factor(exp2_fog, 2.0f / density), std::exp(-4.0), 2 * kEps);
  // No fog and the medium: f = 1.
  EXPECT_EQ(sh::get_gl_fog_factor(gl_fog(sh::kFogNone, 0, 1, 1, 0), 1e4f), 1.0f);
  EXPECT_EQ(sh::get_gl_fog_factor(gl_fog(sh::kFogMedium, 0, 1, 1, 0), 1e4f), 1.0f);
}

// The eye-plane depth is the distance along the view ray times its cosine to the
// camera's forward axis; the radial distance the distance itself.
TEST(ShaderFog, EyePlaneAndRadialDistance) {
  const sh::FogParameters eye = gl_fog(sh::kFogExp, 0.0f, 1.0f, 1e-3f, sh::kFogEyePlane);
  const sh::FogParameters radial = gl_fog(sh::kFogExp, 0.0f, 1.0f, 1e-3f, sh::kFogRadial);
  EXPECT_EQ(sh::get_gl_fog_distance(eye, 1000.0f, 0.5f), 500.0f);
  EXPECT_EQ(sh::get_gl_fog_distance(radial, 1000.0f, 0.5f), 1000.0f);
  EXPECT_EQ(sh::get_gl_fog_distance(eye, 1000.0f, 1.0f),
            sh::get_gl_fog_distance(radial, 1000.0f, 1.0f));
}

// erfcx(z) = exp(z^2) erfc(z) in double (erfc is exact to ~1 ulp there; beyond
// z = 25, where erfc underflows, its asymptotic series, whose truncation after
// the z^-8 term errs by < 105 / (16 z^10) < 1e-14).
double erfcx_exact(double z) {
  if (z < 25.0) return std::exp(z * z) * std::erfc(z);
  const double w = 1.0 / (z * z);
  return 1.0 / (z * std::sqrt(kPi)) *
         (1.0 - 0.5 * w + 0.75 * w * w - 1.875 * w * w * w + 6.5625 * w * w * w * w);
}

// The Chebyshev fit errs by < 1.2e-7 (Numerical Recipes); evaluated in float, t
// and the polynomial's nine multiply-adds round to a few kEps each and the exp's
// argument (|P| < 1.3) adds 1.3 kEps: bound 1.2e-7 + 16 kEps.
TEST(ShaderFog, ErfcxIsAccurateEverywhere) {
  double worst = 0.0;
  for (double z = 0.0; z < 1e4; z = z < 1.0 ? z + 0.01 : z * 1.05) {
    const double approx = sh::erfcx_nonnegative(static_cast<float>(z));
    const double exact = erfcx_exact(static_cast<float>(z));
    worst = std::max(worst, std::abs(approx - exact) / exact);
    // And G(z) = sqrt(pi) z erfcx(z) from 1 / z, for z >= 1.
    if (z >= 1.0) {
      const double g = sh::erfcx_times_z_of_reciprocal(static_cast<float>(1.0 / z));
      const double zf = 1.0 / static_cast<float>(1.0 / z);
      worst = std::max(worst, std::abs(g - std::sqrt(kPi) * zf * erfcx_exact(zf)) /
                                  (std::sqrt(kPi) * zf * erfcx_exact(zf)));
    }
  }
  std::printf("erfcx: worst relative error %.2e (bound %.2e)\n", worst, 1.2e-7 + 16 * kEps);
  EXPECT_LT(worst, 1.2e-7 + 16 * kEps);
  EXPECT_EQ(sh::erfcx_times_z_of_reciprocal(0.0f), sh::erfcx_times_z_of_reciprocal(0.0f));
  EXPECT_NEAR(sh::erfcx_times_z_of_reciprocal(0.0f), 1.0, 2e-7);  // G(inf) = 1
}

// The column of exp(-h / H) over [0, length] along the ray from altitude h0
// (radius kBottom + h0), zenith cosine mu, in double: `exact` uses the sphere's
// altitude sqrt(r^2 + 2 r mu t + t^2) - R, `parabolic` the closed form's model
// h0 + mu_0 s + (1 - mu_0^2) s^2 / (2 r_0) about the ray's lowest point (the same
// split at the perigee). Simpson's rule on 20000 intervals per part with nodes
// crowded quadratically toward the lowest point: converged to ~1e-12.
double column_numerically(double h0, double mu, double length, double scale_height,
                          bool parabolic) {
  const double r = kBottom + h0;
  const double t_p = std::clamp(-r * mu, 0.0, length);
  auto altitude = [&](double t) {
    if (!parabolic) {
      return std::sqrt(r * r + 2.0 * r * mu * t + t * t) - kBottom;
    }
    // About the part's lower end (the perigee, or the start / end).
    double t0 = t_p;
    if (mu >= 0.0) t0 = 0.0;
    if (-r * mu >= length) t0 = length;
    const double r0 = std::sqrt(r * r + 2.0 * r * mu * t0 + t0 * t0);
    const double mu0 = std::abs((r * mu + t0) / r0);
    const double s = std::abs(t - t0);
    return r0 - kBottom + mu0 * s + (1.0 - mu0 * mu0) * s * s / (2.0 * r0);
  };
  auto part = [&](double a, double b) {  // from a (lower end) toward b
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const double t = a + (b - a) * u * u;
      const double dt = 2.0 * (b - a) * u / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w * std::exp(-std::max(altitude(t), 0.0) / scale_height) * dt;
    }
    return std::abs(sum / 3.0);
  };
  if (mu >= 0.0) return part(0.0, length);
  if (t_p >= length) return part(length, 0.0);
  return part(t_p, 0.0) + part(t_p, length);
}

// The closed form against the exact geometry: horizontal, oblique, steep and
// vertical rays, up and down, at several altitudes and scale heights, short and
// long. The bound is the parabolic model's own error (computed above, in double:
// what the closed form leaves out by design) plus the float evaluation: the
// exp's argument h0 / H rounds to (h0 / H) kEps relative, erfcx and the rest to
// ~40 kEps, and the difference of the two erfcx terms loses up to 1.3 bits (x2.5);
// densities below float's smallest normal number (2^-126, h0 > 87 H) keep only
// its absolute precision, 64 2^-126 per metre of the ray.
TEST(ShaderFog, HeightFogColumnMatchesTheExactGeometry) {
  double worst_ratio = 0.0;
  double worst_model = 0.0;
  int cases = 0;
  for (double scale_height : {30.0, 100.0, 500.0, 2000.0}) {
    for (double h0 : {0.0, 2.0, 50.0, 400.0, 3000.0}) {
      for (double mu : {-1.0, -0.5, -0.05, -2e-3, -1e-4, 0.0, 1e-4, 2e-3, 0.05, 0.3, 0.9, 1.0}) {
        for (double length : {10.0, 500.0, 20e3, 400e3}) {
          const double r = kBottom + h0;
          // Rays that would meet the ground are clipped to it, as the passes do.
          double l = length;
          const double c = h0 * (r + kBottom);
          if (mu < 0.0 && r * mu * r * mu >= c) {
            l = std::min(l, c / (-r * mu + std::sqrt(r * mu * r * mu - c)));
          }
          sh::DensityProfile profile{};
          profile.type = sh::kDensityExponential;
          profile.scale_height = static_cast<float>(scale_height);
          const double closed =
              sh::get_fog_column(profile, static_cast<float>(r), static_cast<float>(h0),
                                 static_cast<float>(mu), static_cast<float>(l));
          const double exact = column_numerically(h0, mu, l, scale_height, false);
          const double model = std::abs(column_numerically(h0, mu, l, scale_height, true) - exact);
          const double bound =
              model + 2.5 * (h0 / scale_height + 40.0) * kEps * exact + 64.0 * 0x1p-126 * l;
          const double error = std::abs(closed - exact);
          EXPECT_LE(error, bound) << "H " << scale_height << " h0 " << h0 << " mu " << mu << " l "
                                  << l << ": closed " << closed << " exact " << exact;
          worst_ratio = std::max(worst_ratio, error / bound);
          if (exact > 0.0) worst_model = std::max(worst_model, model / exact);
          ++cases;
        }
      }
    }
  }
  std::printf("height fog column: %d rays, worst error / bound %.3f, worst model error %.2e\n",
              cases, worst_ratio, worst_model);
}

// A constant profile's column is the length.
TEST(ShaderFog, HomogeneousFogColumnIsTheLength) {
  sh::DensityProfile profile{};
  profile.type = sh::kDensityConstant;
  EXPECT_EQ(sh::get_fog_column(profile, 6361e3f, 1000.0f, -0.3f, 1234.5f), 1234.5f);
  EXPECT_EQ(sh::get_fog_column(profile, 6361e3f, 1000.0f, -0.3f, 0.0f), 0.0f);
}

// A(x) = integral_0^1 (1 - s) e^-xs ds and B(x) = integral_0^1 s e^-xs ds in
// double (closed forms, with series below x = 1e-3): the float series and closed
// forms agree to their stated 2e-6 (the closed forms' cancellation at x = 1/2).
TEST(ShaderFog, FittedTrapezoidWeightsAreTheirIntegrals) {
  auto b_exact = [](double x) {
    return x < 1e-3 ? 0.5 - x / 3.0 + x * x / 8.0 : (1.0 - (1.0 + x) * std::exp(-x)) / (x * x);
  };
  auto a_exact = [&](double x) {
    const double e1 = x < 1e-3 ? 1.0 - x / 2.0 + x * x / 6.0 : (1.0 - std::exp(-x)) / x;
    return e1 - b_exact(x);
  };
  double worst = 0.0;
  for (double x = 0.0; x < 1e4; x = x < 1e-3 ? x + 1e-4 : x * 1.1) {
    const float xf = static_cast<float>(x);
    const sh::vec4 a = sh::get_fitted_weight_of_start(sh::vec4(xf));
    const sh::vec4 b = sh::get_fitted_weight_of_end(sh::vec4(xf));
    worst = std::max({worst, std::abs(a.x - a_exact(xf)) / a_exact(xf),
                      std::abs(b.x - b_exact(xf)) / b_exact(xf)});
  }
  std::printf("fitted weights: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 2e-6);
  EXPECT_EQ(sh::get_fitted_weight_of_start(sh::vec4(0.0f)).x, 0.5f);  // the trapezoid rule
  EXPECT_EQ(sh::get_fitted_weight_of_end(sh::vec4(0.0f)).x, 0.5f);
}

// The march through homogeneous fog in an atmosphere without media, lit by the
// ambient radiance only (sun below the horizon): the fitted trapezoid rule is
// exact for a constant source, so the march gives the closed form L = (1 - T) q,
// q = albedo L_ambient, T = exp(-k d), to float rounding (~32 nodes' sums,
// 64 kEps), whatever the fog's optical depth per interval; with start distance s
// and max opacity, (1 - T) runs over [s, s + cutoff] only.
TEST(ShaderFog, MarchThroughHomogeneousFogIsTheClosedForm) {
  AtmosphereParams params;  // no media
  params.bottom_radius_m = kBottom;
  params.top_radius_m = kBottom + 60e3;
  FogParams fog;
  fog.mode = FogMode::kMedium;
  fog.albedo = SpectrumSpec::constant(0.8);
  fog.density = DensityProfile::constant();
  fog.ambient_radiance = SpectrumSpec::constant(0.05);
  const std::vector<double> nm = rgb_wavelengths_nm();
  for (double k : {1e-5, 1e-3, 5e-2}) {
    for (double start : {0.0, 300.0}) {
      for (double max_opacity : {1.0, 0.9}) {
        fog.extinction_per_m = SpectrumSpec::constant(k);
        fog.start_distance_m = start;
        fog.max_opacity = max_opacity;
        params.fog = fog;
        const TransmittanceTable table = build_transmittance_table(params, nm).value();
        const sh::AtmosphereUniforms u = sh::lane_uniforms(make_atmosphere_uniforms(
            params, nm, spectrum_to_xyz_weights(nm), table.width, table.height));
        sh::ViewParameters v{};
        v.view_samples = 32;
        v.shadow_samples = 8;
        const sh::sampler2DArray sampler{table.data.data(), table.width, table.height,
                                         table.layers};
        const double distance = 5000.0;
        sh::vec4 radiance, transmittance;
        // Looking horizontally 2 m above the ground, the sun 30 degrees below it.
        sh::compute_single_scattering_marched(u, v, sampler, static_cast<float>(kBottom + 2.0),
                                              2.0f, 0.0f, -0.5f, 0.0f, static_cast<float>(distance),
                                              radiance, transmittance);
        const double cutoff = fog_cutoff_column_m(fog);
        const double column = std::min(std::max(distance - start, 0.0), cutoff);
        const double t = std::exp(-k * column);
        const double expected = (1.0 - t) * 0.8 * 0.05;
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(transmittance[c], t, 64 * kEps) << k << " " << start << " " << max_opacity;
          EXPECT_NEAR(radiance[c], expected, 64 * kEps * 0.05)
              << k << " " << start << " " << max_opacity;
        }
      }
    }
  }
}

}  // namespace
}  // namespace atmosphere
