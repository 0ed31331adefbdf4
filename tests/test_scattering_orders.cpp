// Successive orders of scattering against the reference integrator (order 1), a
// brute-force double integral over the reference (order 2), grid refinement,
// and the orders' decrease and multiple-scattering shares for earth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/reference.h"
#include "atmosphere/scattering_orders.h"
#include "atmosphere/units.h"
#include "scattering_orders_tables.h"
#include "support/scattering_orders_grid.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;

struct View {
  const char* name;
  double altitude_m;
  double elevation_deg;  // the view's, above the horizon
  double azimuth_deg;    // the view's, from the sun's azimuth (the sun is at azimuth 0)
  double sun_elevation_deg;
};

// The views whose numbers go in the README.
const View kViews[] = {
    {"zenith at noon (sun 60 deg)", 1.0, 90.0, 0.0, 60.0},
    {"horizon at sunset (view 2 deg, 90 deg from the sun at 1 deg)", 10.0, 2.0, 90.0, 1.0},
    {"zenith at twilight (sun -4 deg)", 1.0, 90.0, 0.0, -4.0},
    {"nadir from 100 km (sun 60 deg)", 100e3, -90.0, 0.0, 60.0},
};

glm::dvec3 camera(const View& v) { return {0.0, 0.0, kBottom + v.altitude_m}; }
glm::dvec3 view_dir(const View& v) {
  return direction_from_angles(radians(v.elevation_deg), radians(v.azimuth_deg));
}
glm::dvec3 sun_dir(const View& v) {
  return direction_from_angles(radians(v.sun_elevation_deg), 0.0);
}

ScatteringOrdersOptions with_orders(int orders,
                                    std::vector<double> wavelengths_nm = {440.0, 550.0, 680.0}) {
  ScatteringOrdersOptions o;
  o.max_orders = orders;
  o.wavelengths_nm = std::move(wavelengths_nm);
  return o;
}

ScatteringOrders build(const AtmosphereParams& p, const ScatteringOrdersOptions& o) {
  auto r = ScatteringOrders::create(p, o);
  EXPECT_TRUE(r.ok()) << r.message();
  return std::move(r).value();
}

// The default grid for earth, 6 orders, built once for the tests that share it.
const ScatteringOrders& earth_default() {
  static const ScatteringOrders sos = build(earth_preset(), with_orders(6));
  return sos;
}

TEST(ScatteringOrders, RejectsFogMediaAndBadOptions) {
  AtmosphereParams fog = earth_preset();
  fog.fog = FogParams{};
  fog.fog->mode = FogMode::kMedium;
  const auto with_fog = ScatteringOrders::create(fog, with_orders(1));
  ASSERT_FALSE(with_fog.ok());
  EXPECT_NE(with_fog.message().find("fog medium"), std::string::npos) << with_fog.message();
  ScatteringOrdersOptions bad = with_orders(0);
  bad.sphere_mu_size = 7;
  const auto with_bad = ScatteringOrders::create(earth_preset(), bad);
  ASSERT_FALSE(with_bad.ok());
  EXPECT_NE(with_bad.message().find("max_orders = 0"), std::string::npos) << with_bad.message();
  EXPECT_NE(with_bad.message().find("sphere_mu_size = 7"), std::string::npos) << with_bad.message();
}

TEST(ScatteringOrders, Order1MatchesTheReference) {
  // Order 1 is the reference's single scattering plus the directly lit ground.
  // The view rays' quadratures are the same (256 nodes per shadow-split piece,
  // the same node map); what differs is T_sun: the SOS looks its column up in a
  // bilinear table, the reference marches it (512 nodes here). So each node's
  // term differs by a factor exp(-d) with |d| <= delta, the largest optical-depth
  // error of either along the ray, which is measured here against a 4096-node
  // march at 1024 points along the ray: |L_sos - L_ref| <= (exp(delta) - 1) L.
  // A factor 1.5 covers a larger error between the measured points.
  const AtmosphereParams p = earth_preset();
  const ScatteringOrdersOptions o = with_orders(1);
  const ScatteringOrders sos = build(p, o);
  ReferenceOptions ro;
  ro.wavelengths_nm = o.wavelengths_nm;
  ro.view_samples = o.trace_samples;
  ro.shadow_samples = 512;
  ro.sun_disk = false;
  const ReferenceIntegrator ref(p, ro);
  const SampledAtmosphere a = sample_atmosphere(p, o.wavelengths_nm);
  const double H =
      std::sqrt((p.top_radius_m - p.bottom_radius_m) * (p.top_radius_m + p.bottom_radius_m));
  const sos::ColumnTable table(p, {p.bottom_radius_m, p.top_radius_m, H}, o.transmittance_r_size,
                               o.transmittance_mu_size, o.transmittance_samples, 0);
  for (const View& v : kViews) {
    const glm::dvec3 x = camera(v), w = view_dir(v), s = sun_dir(v);
    const OrdersRadiance got = sos.trace(x, w, s);
    const RayResult want = ref.trace(x, w, s);
    ASSERT_EQ(got.meets_ground, want.meets_ground);
    const auto segment = atmosphere_segment(x, w, p.bottom_radius_m, p.top_radius_m);
    ASSERT_TRUE(segment);
    std::vector<double> delta(o.wavelengths_nm.size(), 0.0);
    for (int j = 0; j <= 1024; ++j) {
      const glm::dvec3 y =
          x + (segment->start_m + (segment->end_m - segment->start_m) * j / 1024.0) * w;
      const double r = std::min(glm::length(y), p.top_radius_m);
      const double mu_s = clamp_cosine(glm::dot(y, s) / glm::length(y));
      if (ray_meets_ground(r, mu_s, p.bottom_radius_m)) continue;
      const double d = distance_to_top(r, mu_s, p.top_radius_m);
      const auto exact = optical_depth(a, column_density(p, r, mu_s, d, 4096));
      const auto tab = optical_depth(a, table.lookup(r, mu_s));
      const auto marched = optical_depth(a, column_density(p, r, mu_s, d, ro.shadow_samples));
      for (size_t i = 0; i < delta.size(); ++i) {
        delta[i] =
            std::max(delta[i], std::abs(tab[i] - exact[i]) + std::abs(marched[i] - exact[i]));
      }
    }
    for (size_t i = 0; i < delta.size(); ++i) {
      const double tolerance = 1.5 * std::expm1(delta[i]) * want.radiance[i];
      std::printf("%s, %.0f nm: SOS %.6e reference %.6e, rel. diff %.2e, bound %.2e (delta %.2e)\n",
                  v.name, o.wavelengths_nm[i], got.orders[0][i], want.radiance[i],
                  got.orders[0][i] / want.radiance[i] - 1.0, tolerance / want.radiance[i],
                  delta[i]);
      EXPECT_GT(got.orders[0][i], 0.0);
      EXPECT_NEAR(got.orders[0][i], want.radiance[i], tolerance) << v.name << " " << i;
      EXPECT_NEAR(got.transmittance[i], want.transmittance[i], 1e-12) << v.name << " " << i;
    }
  }
}

// Order 2 by brute force over the reference, in a constant-density Rayleigh
// shell over a Lambertian ground of albedo rho:
//   L_2(x, w) = integral_0^D exp(-sigma t) sigma S(y) dt
//               + exp(-sigma D) rho / pi E_2(g)          (if the ray meets the ground at g)
//   S(y) = integral_sphere p(w . w') L_1(y, w') dw',  E_2(g) = integral_hemisphere L_1(g, w') mu'
//   dw'
// with y = x + t w and L_1 the reference's single scattering plus its directly
// lit ground (no sun disk). Midpoint rules in t, in mu' on each side of y's
// horizon, and in azimuth, with n nodes.
glm::dvec3 local_direction(const glm::dvec3& z, double mu, double phi) {
  const glm::dvec3 e1 = glm::normalize(
      glm::cross(z, std::abs(z.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 e2 = glm::cross(z, e1);
  const double sine = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  return mu * z + sine * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

// integral over mu' in [lo, hi] and the azimuth of f(mu', w') at y.
template <class F>
double midpoint_directions(const glm::dvec3& z, double lo, double hi, int n_mu, int n_az, F&& f) {
  const double dmu = (hi - lo) / n_mu;
  double sum = 0.0;
  for (int im = 0; im < n_mu; ++im) {
    const double mu = lo + (im + 0.5) * dmu;
    for (int ia = 0; ia < n_az; ++ia) {
      sum += f(mu, local_direction(z, mu, (ia + 0.5) * 2.0 * kPi / n_az)) * dmu * 2.0 * kPi / n_az;
    }
  }
  return sum;
}

double brute_force_order2(const ReferenceIntegrator& ref, const AtmosphereParams& p, double sigma,
                          double albedo, const glm::dvec3& x, const glm::dvec3& w,
                          const glm::dvec3& s, int n) {
  const auto segment = atmosphere_segment(x, w, p.bottom_radius_m, p.top_radius_m);
  const int n_t = n, n_mu = n / 2, n_az = n;
  const double dt = (segment->end_m - segment->start_m) / n_t;
  double sum = 0.0;
  for (int it = 0; it < n_t; ++it) {
    const double t = segment->start_m + (it + 0.5) * dt;
    const glm::dvec3 y = x + t * w;
    const double r = glm::length(y);
    const double b = p.bottom_radius_m / r;
    const double mu_h = -std::sqrt(std::max(0.0, 1.0 - b * b));
    const auto in_scattered = [&](double, const glm::dvec3& wi) {
      return rayleigh_phase(glm::dot(w, wi)) * ref.trace(y, wi, s).radiance[0];
    };
    const double in = midpoint_directions(y / r, -1.0, mu_h, n_mu, n_az, in_scattered) +
                      midpoint_directions(y / r, mu_h, 1.0, n_mu, n_az, in_scattered);
    sum += std::exp(-sigma * (t - segment->start_m)) * sigma * in * dt;
  }
  if (segment->meets_ground) {
    // A centimetre above the ground point, so that the upward rays start
    // clearly in the air.
    const glm::dvec3 z = glm::normalize(x + segment->end_m * w);
    const glm::dvec3 g = (p.bottom_radius_m + 0.01) * z;
    const double e2 = midpoint_directions(
        z, 0.0, 1.0, n_mu, n_az,
        [&](double mu, const glm::dvec3& wi) { return mu * ref.trace(g, wi, s).radiance[0]; });
    sum += std::exp(-sigma * (segment->end_m - segment->start_m)) * albedo / kPi * e2;
  }
  return sum;
}

TEST(ScatteringOrders, Order2MatchesABruteForceDoubleIntegral) {
  // Each estimate's error is bounded by its change from half the resolution (a
  // method converging at order >= 1 at least halves its error when its step is
  // halved, so the finer one's error is at most the difference), so the two may
  // differ by the sum of the two changes.
  constexpr double kSigma = 0.25 / 60e3;  // vertical optical depth 0.25
  AtmosphereParams p;
  p.rayleigh = RayleighMedium{SpectrumSpec::constant(kSigma), DensityProfile::constant()};
  p.solar_irradiance = SpectrumSpec::constant(1.5);
  constexpr double kAlbedo = 0.3;
  p.ground_albedo = SpectrumSpec::constant(kAlbedo);
  const std::vector<double> nm = {550.0};
  const ScatteringOrders fine = build(p, with_orders(2, nm));
  const ScatteringOrders coarse = build(p, testing::halved(with_orders(2, nm)));
  ReferenceOptions ro;
  ro.wavelengths_nm = nm;
  ro.view_samples = 64;
  ro.shadow_samples = 32;  // constant density: the shadow column is exact for any count
  ro.sun_disk = false;
  const ReferenceIntegrator ref(p, ro);
  const View views[] = {
      {"zenith, sun 30 deg", 1.0, 90.0, 0.0, 30.0},
      {"5 deg up, 90 deg from the sun at 10 deg", 1.0, 5.0, 90.0, 10.0},
      {"nadir from 50 km, sun 45 deg", 50e3, -90.0, 0.0, 45.0},
  };
  for (const View& v : views) {
    const glm::dvec3 x = camera(v), w = view_dir(v), s = sun_dir(v);
    const double sos_fine = fine.trace(x, w, s).orders[1][0];
    const double sos_coarse = coarse.trace(x, w, s).orders[1][0];
    const double bf_coarse = brute_force_order2(ref, p, kSigma, kAlbedo, x, w, s, 12);
    const double bf_fine = brute_force_order2(ref, p, kSigma, kAlbedo, x, w, s, 24);
    const double tolerance = std::abs(sos_fine - sos_coarse) + std::abs(bf_fine - bf_coarse);
    std::printf(
        "%s: SOS %.6e (N/2 %.6e), brute force %.6e (n/2 %.6e): rel. diff %.2e, bound %.2e\n",
        v.name, sos_fine, sos_coarse, bf_fine, bf_coarse, sos_fine / bf_fine - 1.0,
        tolerance / bf_fine);
    EXPECT_GT(sos_fine, 0.0);
    EXPECT_NEAR(sos_fine, bf_fine, tolerance) << v.name;
  }
}

TEST(ScatteringOrders, ConvergesWithTheGrid) {
  // Orders 2 and 3 at the default grid (N) against half its nodes in every
  // dimension (N/2). The guards are the largest change over the 3 wavelengths,
  // measured on this toolchain when they were set, times about 1.5: a regression
  // guard, not a derived bound. The change also bounds the default grid's error,
  // as in the brute-force test (the error at N is at most the change from N/2
  // for a method converging at order >= 1).
  //   measured (order 2, order 3):  noon 0.16%, 0.86%   sunset 3.4%, 3.2%
  //                                 twilight 8.3%, 10.5%   nadir 0.62%, 0.34%
  const ScatteringOrders& fine = earth_default();
  const ScatteringOrders coarse = build(earth_preset(), testing::halved(with_orders(3)));
  const double guard[4][2] = {{0.003, 0.015}, {0.05, 0.05}, {0.125, 0.16}, {0.01, 0.006}};
  for (size_t view = 0; view < 4; ++view) {
    const View& v = kViews[view];
    const OrdersRadiance a = fine.trace(camera(v), view_dir(v), sun_dir(v));
    const OrdersRadiance b = coarse.trace(camera(v), view_dir(v), sun_dir(v));
    for (int k = 2; k <= 3; ++k) {
      for (size_t i = 0; i < a.total.size(); ++i) {
        const double fine_k = a.orders[static_cast<size_t>(k - 1)][i];
        const double change = std::abs(b.orders[static_cast<size_t>(k - 1)][i] / fine_k - 1.0);
        std::printf("%s, order %d, %.0f nm: N %.6e, change from N/2 %.2f%%\n", v.name, k,
                    fine.options().wavelengths_nm[i], fine_k, 100.0 * change);
        EXPECT_LT(change, guard[view][k - 2]) << v.name << " order " << k << " " << i;
      }
    }
  }
}

TEST(ScatteringOrders, ColumnTableIsSecondOrder) {
  // The bilinear column table behind T_sun against a 4096-node march, at 2000
  // pseudo-random rays that miss the ground, where T > 1e-4 at 550 nm (the
  // optical depth error is T's relative error): halving the table's nodes in
  // both dimensions must multiply the error by > 3 (bilinear interpolation is
  // second order: 4x), and the default table's largest error is printed for the
  // header's documentation.
  const AtmosphereParams p = earth_preset();
  const SampledAtmosphere a = sample_atmosphere(p, {550.0});
  const ScatteringOrdersOptions o;
  const double H =
      std::sqrt((p.top_radius_m - p.bottom_radius_m) * (p.top_radius_m + p.bottom_radius_m));
  const sos::Shell shell{p.bottom_radius_m, p.top_radius_m, H};
  const sos::ColumnTable fine(p, shell, o.transmittance_r_size, o.transmittance_mu_size,
                              o.transmittance_samples, 0);
  const sos::ColumnTable coarse(p, shell, o.transmittance_r_size / 2, o.transmittance_mu_size / 2,
                                o.transmittance_samples, 0);
  double error_fine = 0.0, error_coarse = 0.0, mean_fine = 0.0;
  int count = 0;
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  while (count < 2000) {
    const double altitude = (p.top_radius_m - p.bottom_radius_m) * uniform() * uniform();
    const double r = p.bottom_radius_m + altitude;
    const double mu = -0.3 + 1.3 * uniform();
    if (ray_meets_ground(r, mu, p.bottom_radius_m)) continue;
    const double exact =
        optical_depth(a, column_density(p, r, mu, distance_to_top(r, mu, p.top_radius_m), 4096))[0];
    if (exact > -std::log(1e-4)) continue;
    ++count;
    const double e_fine = std::abs(optical_depth(a, fine.lookup(r, mu))[0] - exact);
    error_fine = std::max(error_fine, e_fine);
    mean_fine += e_fine / 2000.0;
    error_coarse =
        std::max(error_coarse, std::abs(optical_depth(a, coarse.lookup(r, mu))[0] - exact));
  }
  std::printf(
      "column table, 550 nm, T > 1e-4: %d x %d max |d tau| %.2e (mean %.2e), %d x %d %.2e\n",
      o.transmittance_r_size, o.transmittance_mu_size, error_fine, mean_fine,
      o.transmittance_r_size / 2, o.transmittance_mu_size / 2, error_coarse);
  EXPECT_GT(error_coarse / error_fine, 3.0);
  EXPECT_LT(error_fine, 1e-3);  // a guard: 6.5e-4 measured
}

TEST(ScatteringOrders, DeterministicWhateverTheThreadCount) {
  ScatteringOrdersOptions o = testing::halved(testing::halved(with_orders(3)));
  o.threads = 1;
  const ScatteringOrders one = build(earth_preset(), o);
  o.threads = 2;
  const ScatteringOrders two = build(earth_preset(), o);
  for (const View& v : kViews) {
    const OrdersRadiance a = one.trace(camera(v), view_dir(v), sun_dir(v));
    const OrdersRadiance b = two.trace(camera(v), view_dir(v), sun_dir(v));
    for (size_t k = 0; k < a.orders.size(); ++k) EXPECT_EQ(a.orders[k], b.orders[k]) << v.name;
  }
}

TEST(ScatteringOrders, OrdersDecreaseAndMultipleScatteringSharesForEarth) {
  // The numbers the README quotes (and the path tracer is compared with): each
  // order's share of the sky's radiance and the multiple-scattering share
  // (orders >= 2 over all orders, here up to 6). At noon each order must be
  // smaller than the one before at every wavelength (the single-scattering
  // albedo times the escaping fraction is < 1), with the ratio of successive
  // orders >= 2 below 1.
  const ScatteringOrders& sos = earth_default();
  const ScatteringOrdersCost& cost = sos.cost();
  std::printf("precompute (%zu wavelengths): columns %.2f s, orders",
              sos.options().wavelengths_nm.size(), cost.transmittance_seconds);
  for (double t : cost.order_seconds) std::printf(" %.2f", t);
  std::printf(" s, total %.2f s; tables %.1f MB\n", cost.total_seconds,
              static_cast<double>(cost.table_bytes) / 1e6);
  for (const View& v : kViews) {
    const OrdersRadiance r = sos.trace(camera(v), view_dir(v), sun_dir(v));
    std::printf("%s\n", v.name);
    for (size_t i = 0; i < r.total.size(); ++i) {
      std::printf("  %3.0f nm: total %.4e, multiple %.4f; order shares",
                  sos.options().wavelengths_nm[i], r.total[i], r.multiple_share(i));
      for (int k = 1; k <= 6; ++k) std::printf(" %d: %.4f", k, r.order_share(k, i));
      std::printf("\n");
      EXPECT_GT(r.multiple_share(i), 0.0) << v.name;
      EXPECT_LT(r.multiple_share(i), 1.0) << v.name;
    }
  }
  const View& noon = kViews[0];
  const OrdersRadiance r = sos.trace(camera(noon), view_dir(noon), sun_dir(noon));
  for (size_t i = 0; i < r.total.size(); ++i) {
    for (size_t k = 1; k < r.orders.size(); ++k) {
      const double ratio = r.orders[k][i] / r.orders[k - 1][i];
      std::printf("noon, %.0f nm: L%zu / L%zu = %.3f\n", sos.options().wavelengths_nm[i], k + 1, k,
                  ratio);
      EXPECT_GT(ratio, 0.0);
      EXPECT_LT(ratio, 1.0);
    }
  }
}

}  // namespace
}  // namespace atmosphere
