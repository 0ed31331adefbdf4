// The path tracer (path_tracer.h) against the reference integrator (its first
// order), a white furnace, its own statistics (1/sqrt(N) convergence, honest
// standard errors), determinism and its order bookkeeping. Tolerances are k
// standard errors (k from the normal or chi-square quantile named where it is
// used) plus, against the reference, the reference's own quadrature error
// estimated by Richardson from two node counts.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/path_tracer.h"
#include "atmosphere/reference.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

const std::vector<double> kWavelengths = {440.0, 550.0, 680.0};
const glm::dvec3 kUp(0.0, 0.0, 1.0);
const double kBottom = earth_preset().bottom_radius_m;

PathTracerOptions tracer_options(int samples, int max_orders = 0) {
  PathTracerOptions o;
  o.wavelengths_nm = kWavelengths;
  o.samples = samples;
  o.max_orders = max_orders;
  o.threads = 1;
  return o;
}

struct View {
  const char* name;
  glm::dvec3 position;
  glm::dvec3 direction;
  glm::dvec3 sun;
};

glm::dvec3 at_altitude(double altitude_m) { return {0.0, 0.0, kBottom + altitude_m}; }
glm::dvec3 angles(double elevation_deg, double azimuth_deg) {
  return direction_from_angles(radians(elevation_deg), radians(azimuth_deg));
}

// The views the cost figures and the first-order check share.
const View kEarthViews[] = {
    {"zenith at noon", at_altitude(1.0), kUp, angles(75.0, 0.0)},
    {"horizon at sunset", at_altitude(10.0), angles(1.0, 90.0), angles(0.5, 0.0)},
    {"zenith at twilight (sun -4 deg)", at_altitude(1.0), kUp, angles(-4.0, 0.0)},
    {"down from 100 km", at_altitude(100e3), -kUp, angles(45.0, 0.0)},
};

// Orders of the normal distribution's two-sided tail: 4 standard errors are
// exceeded with probability 6e-5 per comparison.
constexpr double kSigmas = 4.0;

// The first order (single scattering and the directly lit ground) is the
// reference's radiance: within 4 standard errors plus both quadratures' error.
// The path tracer holds each node's densities over its interval where the
// reference takes the midpoint rule: both are second order on the same nodes,
// so each is allowed (4/3) |Q_n - Q_2n| (the Richardson estimate of the
// reference's error at n nodes, with the path tracer at 2n), twice that in all.
void expect_first_order_matches(const AtmosphereParams& params, const View& view) {
  constexpr int kNodes = 1024;
  ReferenceOptions ro;
  ro.wavelengths_nm = kWavelengths;
  ro.view_samples = kNodes / 2;
  const RayResult coarse =
      ReferenceIntegrator(params, ro).trace(view.position, view.direction, view.sun);
  ro.view_samples = kNodes;
  const RayResult fine =
      ReferenceIntegrator(params, ro).trace(view.position, view.direction, view.sun);
  PathTracerOptions o = tracer_options(32768, 1);
  o.view_samples = kNodes;
  const PathTracedRay ray = PathTracer(params, o).trace(view.position, view.direction, view.sun);
  EXPECT_EQ(ray.meets_ground, fine.meets_ground) << view.name;
  for (size_t i = 0; i < kWavelengths.size(); ++i) {
    const double quadrature = 2.0 * (4.0 / 3.0) * std::abs(coarse.radiance[i] - fine.radiance[i]);
    const double se = ray.radiance_standard_error[i];
    std::printf(
        "%-32s %3.0f nm: path traced %.6e +- %.2e, reference %.6e (%+.2f se), "
        "quadrature allowance %.1e\n",
        view.name, kWavelengths[i], ray.radiance[i], se, fine.radiance[i],
        (ray.radiance[i] - fine.radiance[i]) / se, quadrature);
    EXPECT_GT(se, 0.0) << view.name;
    EXPECT_LT(se, 0.1 * fine.radiance[i]) << view.name;  // the check has teeth
    EXPECT_NEAR(ray.radiance[i], fine.radiance[i], kSigmas * se + quadrature)
        << view.name << " " << kWavelengths[i];
    EXPECT_EQ(ray.radiance_by_order[0][i], ray.radiance[i]);
    for (size_t k = 1; k < ray.radiance_by_order.size(); ++k) {
      EXPECT_EQ(ray.radiance_by_order[k][i], 0.0);
    }
    EXPECT_NEAR(ray.sun_radiance[i], fine.sun_radiance[i], 1e-9 * fine.sun_radiance[i]);
  }
}

TEST(PathTracer, FirstOrderIsTheReferenceRadiance) {
  for (const View& view : kEarthViews) expect_first_order_matches(earth_preset(), view);
}

TEST(PathTracer, FirstOrderIsTheReferenceRadianceInFog) {
  // A height fog seen from 2 m along the horizon, with a start distance and an
  // opacity cutoff: the view ray's fog window and the fog's ambient light.
  AtmosphereParams p = earth_preset();
  FogParams fog;
  fog.mode = FogMode::kMedium;
  fog.extinction_per_m = SpectrumSpec::constant(0.002);
  fog.albedo = SpectrumSpec::constant(0.9);
  fog.g = 0.6;
  fog.density = DensityProfile::exponential(100.0);
  fog.ambient_radiance = SpectrumSpec::power_law(0.02, 550.0, 4.0);
  fog.start_distance_m = 20.0;
  fog.max_opacity = 0.8;
  p.fog = fog;
  ASSERT_TRUE(validate(p).ok()) << validate(p).message();
  expect_first_order_matches(
      p, {"fog, horizon", at_altitude(2.0), angles(0.5, 60.0), angles(30.0, 0.0)});
  expect_first_order_matches(
      p, {"fog, sun behind", at_altitude(2.0), angles(3.0, 180.0), angles(10.0, 0.0)});
}

// A non-absorbing atmosphere (Rayleigh, Mie of albedo 1, no ozone) over a white
// ground, lit only by a uniform radiance at the top: every radiance inside is
// that radiance (the white furnace).
AtmosphereParams furnace(double ground_albedo) {
  AtmosphereParams p = earth_preset();
  p.ozone.reset();
  p.fog.reset();
  p.mie->extinction_per_m = p.mie->scattering_per_m;
  p.ground_albedo = SpectrumSpec::constant(ground_albedo);
  return p;
}

constexpr double kAmbient = 2.0;  // W m^-2 sr^-1 nm^-1

// Whether every view of `params` sees kAmbient within 4 standard errors.
bool furnace_holds(const AtmosphereParams& params, bool print) {
  PathTracerOptions o = tracer_options(512);
  o.sun = false;
  o.ambient_radiance = SpectrumSpec::constant(kAmbient);
  const PathTracer tracer(params, o);
  const View views[] = {
      {"zenith, ground", at_altitude(1.0), kUp, kUp},
      {"horizon, ground", at_altitude(1.0), angles(0.5, 0.0), kUp},
      {"down from 5 km", at_altitude(5e3), angles(-60.0, 0.0), kUp},
      {"up from 30 km", at_altitude(30e3), angles(10.0, 0.0), kUp},
      {"down from 100 km", at_altitude(100e3), -kUp, kUp},
  };
  bool holds = true;
  for (const View& v : views) {
    const PathTracedRay ray = tracer.trace(v.position, v.direction, v.sun);
    for (size_t i = 0; i < kWavelengths.size(); ++i) {
      const double se = ray.radiance_standard_error[i];
      if (print) {
        std::printf("furnace %-18s %3.0f nm: %.6f +- %.6f (%+.2f se)\n", v.name, kWavelengths[i],
                    ray.radiance[i], se, (ray.radiance[i] - kAmbient) / se);
      }
      EXPECT_GT(se, 0.0) << v.name;  // Russian roulette leaves variance
      if (!(std::abs(ray.radiance[i] - kAmbient) <= kSigmas * se)) holds = false;
    }
  }
  return holds;
}

TEST(PathTracer, WhiteFurnace) {
  EXPECT_TRUE(furnace_holds(furnace(1.0), true));
  // A ground that absorbs half breaks the furnace, and the test sees it.
  EXPECT_FALSE(furnace_holds(furnace(0.5), false));
}

// The chi-square distribution's quantile with k degrees of freedom at the
// standard normal quantile z (Wilson and Hilferty 1931).
double chi_square_quantile(int k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

TEST(PathTracer, ConvergesAsOneOverTheSquareRootOfTheSamples) {
  // K independent runs (seeds) at N and 4N samples, and one run at 64N. The
  // standard error at 4N is half that at N: the mean of the K ratios is 0.5
  // within 4 standard errors of that mean. The standard errors are honest: the
  // errors against the long run, in units of their standard error, have a
  // chi-square sum with K degrees of freedom, inside its 1e-4 quantiles both
  // ways; so the errors shrink by 2 too, their RMS ratio within the interval
  // those quantiles allow.
  constexpr int kRuns = 16;
  constexpr int kN = 256;
  const AtmosphereParams p = earth_preset();
  const View& view = kEarthViews[0];
  PathTracerOptions o = tracer_options(64 * kN);
  o.seed = 1000;
  const PathTracedRay truth = PathTracer(p, o).trace(view.position, view.direction, view.sun);
  const double z = 3.72;  // a 1e-4 tail
  const double chi_low = chi_square_quantile(kRuns, -z), chi_high = chi_square_quantile(kRuns, z);
  for (size_t i = 0; i < kWavelengths.size(); ++i) {
    double ratio_sum = 0.0, ratio_sq = 0.0, chi_n = 0.0, chi_4n = 0.0, sq_n = 0.0, sq_4n = 0.0;
    for (int run = 0; run < kRuns; ++run) {
      o.seed = static_cast<std::uint64_t>(run + 1);
      o.samples = kN;
      const PathTracedRay a = PathTracer(p, o).trace(view.position, view.direction, view.sun);
      o.samples = 4 * kN;
      const PathTracedRay b = PathTracer(p, o).trace(view.position, view.direction, view.sun);
      const double r = b.radiance_standard_error[i] / a.radiance_standard_error[i];
      ratio_sum += r;
      ratio_sq += r * r;
      const double se_truth = truth.radiance_standard_error[i];
      const double ea = a.radiance[i] - truth.radiance[i], eb = b.radiance[i] - truth.radiance[i];
      chi_n += ea * ea /
               (a.radiance_standard_error[i] * a.radiance_standard_error[i] + se_truth * se_truth);
      chi_4n += eb * eb /
                (b.radiance_standard_error[i] * b.radiance_standard_error[i] + se_truth * se_truth);
      sq_n += ea * ea;
      sq_4n += eb * eb;
    }
    const double mean_ratio = ratio_sum / kRuns;
    const double sd_ratio = std::sqrt((ratio_sq - kRuns * mean_ratio * mean_ratio) / (kRuns - 1));
    const double rms_ratio = std::sqrt(sq_4n / sq_n);
    std::printf(
        "%3.0f nm: se(4N)/se(N) = %.4f +- %.4f, chi2 at N %.1f, at 4N %.1f "
        "(allowed %.1f..%.1f), rms error ratio %.3f\n",
        kWavelengths[i], mean_ratio, sd_ratio / std::sqrt(kRuns), chi_n, chi_4n, chi_low, chi_high,
        rms_ratio);
    EXPECT_NEAR(mean_ratio, 0.5, kSigmas * sd_ratio / std::sqrt(kRuns));
    EXPECT_GT(chi_n, chi_low);
    EXPECT_LT(chi_n, chi_high);
    EXPECT_GT(chi_4n, chi_low);
    EXPECT_LT(chi_4n, chi_high);
    EXPECT_GT(rms_ratio, 0.5 * std::sqrt(chi_low / chi_high));
    EXPECT_LT(rms_ratio, 0.5 * std::sqrt(chi_high / chi_low));
  }
}

void expect_same(const PathTracedRay& a, const PathTracedRay& b) {
  EXPECT_EQ(a.radiance, b.radiance);
  EXPECT_EQ(a.radiance_standard_error, b.radiance_standard_error);
  EXPECT_EQ(a.radiance_by_order, b.radiance_by_order);
  EXPECT_EQ(a.standard_error_by_order, b.standard_error_by_order);
  EXPECT_EQ(a.sun_radiance, b.sun_radiance);
  EXPECT_EQ(a.meets_ground, b.meets_ground);
}

TEST(PathTracer, DeterministicWhateverTheThreadCount) {
  const AtmosphereParams p = earth_preset();
  const View& view = kEarthViews[1];
  PathTracerOptions o = tracer_options(100);  // not a multiple of the chunk
  const PathTracedRay one = PathTracer(p, o).trace(view.position, view.direction, view.sun);
  o.threads = 2;
  const PathTracedRay two = PathTracer(p, o).trace(view.position, view.direction, view.sun);
  expect_same(one, two);
  o.seed = 2;
  const PathTracedRay other = PathTracer(p, o).trace(view.position, view.direction, view.sun);
  for (size_t i = 0; i < kWavelengths.size(); ++i) EXPECT_NE(other.radiance[i], one.radiance[i]);

  SkyView sky;
  sky.camera.model = CameraModel::kEquirect;
  sky.camera.width = 4;
  sky.camera.height = 3;
  sky.sun_elevation_rad = radians(10.0);
  o = tracer_options(16);
  const PathTracer tracer1(p, o);
  const PathTracer::Rendered a = tracer1.render(sky);
  o.threads = 2;
  const PathTracer::Rendered b = PathTracer(p, o).render(sky);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.standard_error.pixels, b.standard_error.pixels);
  // A pixel is trace() of its ray with its index.
  const auto dir = view_direction(sky.camera, 1.5, 2.5);
  const PathTracedRay ray =
      tracer1.trace(camera_position(kBottom, sky), *dir, sun_direction(sky), 2 * 4 + 1);
  std::vector<double> total = ray.radiance;
  for (size_t i = 0; i < total.size(); ++i) total[i] += ray.sun_radiance[i];
  const glm::dvec3 rgb =
      xyz_to_linear_srgb(spectrum_to_xyz(spectrum_to_xyz_weights(kWavelengths), total));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(a.image.at(1, 2)[c], rgb[c], 1e-6 * std::abs(rgb[c]));
    EXPECT_GT(a.standard_error.at(1, 2)[c], 0.0f);
  }
}

TEST(PathTracer, OrdersSumToTheRadianceAndTruncationKeepsTheFirstOrders) {
  const AtmosphereParams p = earth_preset();
  for (const View& view : {kEarthViews[0], kEarthViews[3]}) {
    PathTracerOptions o = tracer_options(256);
    o.recorded_orders = 256;  // beyond any path's length here
    const PathTracedRay all = PathTracer(p, o).trace(view.position, view.direction, view.sun);
    for (size_t i = 0; i < kWavelengths.size(); ++i) {
      double sum = 0.0;
      for (const auto& order : all.radiance_by_order) sum += order[i];
      EXPECT_NEAR(sum, all.radiance[i], 1e-12 * all.radiance[i]) << view.name;
      EXPECT_GT(all.radiance_by_order[1][i], 0.0);  // there is multiple scattering
    }
    // The numbers a path draws before its N-th scattering do not depend on N:
    // orders 1..N are bit-identical with and without the cut, the rest zero.
    for (int n : {1, 2, 3}) {
      o.max_orders = n;
      const PathTracedRay cut = PathTracer(p, o).trace(view.position, view.direction, view.sun);
      for (size_t i = 0; i < kWavelengths.size(); ++i) {
        double sum = 0.0;
        for (int k = 0; k < n; ++k) {
          EXPECT_EQ(cut.radiance_by_order[k][i], all.radiance_by_order[k][i]) << n << " " << k;
          EXPECT_EQ(cut.standard_error_by_order[k][i], all.standard_error_by_order[k][i]);
          sum += cut.radiance_by_order[k][i];
        }
        EXPECT_NEAR(cut.radiance[i], sum, 1e-12 * sum);
        for (size_t k = n; k < cut.radiance_by_order.size(); ++k) {
          EXPECT_EQ(cut.radiance_by_order[k][i], 0.0);
        }
      }
    }
  }
}

TEST(PathTracer, OptionsAreValidated) {
  EXPECT_TRUE(validate(PathTracerOptions{}).ok());
  PathTracerOptions o;
  o.samples = 1;
  o.max_orders = -1;
  o.recorded_orders = -2;
  o.shadow_samples = 0;
  o.view_samples = 0;
  o.threads = -1;
  o.wavelengths_nm = {550.0, 900.0, 550.0};
  o.ambient_radiance = SpectrumSpec::constant(-1.0);
  const Status s = validate(o);
  ASSERT_FALSE(s.ok());
  for (const char* field :
       {"samples is 1", "max_orders is -1", "recorded_orders is -2", "shadow_samples is 0",
        "view_samples is 0", "threads is -1", "wavelengths_nm[1] is 900", "wavelengths_nm[2]",
        "ambient_radiance at 550 nm is -1"}) {
    EXPECT_NE(s.message().find(field), std::string::npos) << field << "\n" << s.message();
  }
  EXPECT_FALSE(make_path_tracer(earth_preset(), o).ok());
  AtmosphereParams bad = earth_preset();
  bad.top_radius_m = 0.0;
  EXPECT_FALSE(make_path_tracer(bad, PathTracerOptions{}).ok());
  EXPECT_TRUE(make_path_tracer(earth_preset(), PathTracerOptions{}).ok());
}

TEST(PathTracer, CostAndMultipleScatteringShare) {
  // The figures README quotes: paths per second on one core (3 wavelengths,
  // every order), and the share of orders >= 2 in the radiance, from a run with
  // every order and an independent one with the first order only.
  const AtmosphereParams p = earth_preset();
  for (const View& view : kEarthViews) {
    PathTracerOptions o = tracer_options(1024);
    const auto begin = std::chrono::steady_clock::now();
    const PathTracedRay all = PathTracer(p, o).trace(view.position, view.direction, view.sun);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    o.max_orders = 1;
    o.seed = 7;
    const PathTracedRay first = PathTracer(p, o).trace(view.position, view.direction, view.sun);
    std::printf(
        "%-32s %8.0f paths/s/core;", view.name,
        static_cast<double>(o.samples) * static_cast<double>(kWavelengths.size()) / seconds);
    for (size_t i = 0; i < kWavelengths.size(); ++i) {
      const double l = all.radiance[i], se = all.radiance_standard_error[i];
      const double ms = l - first.radiance[i];
      const double se_ms = std::hypot(se, first.radiance_standard_error[i]);
      const double share = ms / l;
      const double se_share = std::hypot(se_ms / l, ms * se / (l * l));
      std::printf(" %3.0f nm %.1f +- %.1f %%", kWavelengths[i], 100.0 * share, 100.0 * se_share);
      EXPECT_GT(share, -kSigmas * se_share);
      EXPECT_LT(share, 1.0);
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace atmosphere
