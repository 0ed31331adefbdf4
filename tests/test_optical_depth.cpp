// Optical depth by quadrature against closed forms, with tolerances from the
// midpoint rule's error bound in the quadratic node map of path_quadrature.h.
#include <gtest/gtest.h>

#include <cmath>

#include "atmosphere/geometry.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/units.h"
#include "support/quadrature_bounds.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;
constexpr double kTop = 6420e3;

AtmosphereParams one_medium(const DensityProfile& profile) {
  AtmosphereParams p;
  p.bottom_radius_m = kBottom;
  p.top_radius_m = kTop;
  p.rayleigh = RayleighMedium{SpectrumSpec::constant(1e-5), profile};
  return p;
}

// For a ray that rises from its start (mu >= 0, so its perigee is the start),
// the quadrature is the midpoint rule in u for g(u) = rho(t = L u^2) 2 L u; its
// error bound follows from g''.
double rising_ray_bound(const AtmosphereParams& p, double r, double mu, double length, int n) {
  const auto g = [&](double u) {
    const double t = length * u * u;
    return density(p.rayleigh->density, radius_at(r, mu, t) - kBottom) * 2.0 * length * u;
  };
  return testing::midpoint_error_bound(g, 0.0, 1.0, n);
}

TEST(OpticalDepth, ConstantDensityIsCoefficientTimesLength) {
  const AtmosphereParams p = one_medium(DensityProfile::constant());
  for (double mu : {1.0, 0.5, 0.01, 0.0, -0.05, -0.3}) {
    for (double r : {kBottom, kBottom + 1.0, kBottom + 20e3}) {
      const double length = ray_meets_ground(r, mu, kBottom) ? distance_to_ground(r, mu, kBottom)
                                                             : distance_to_top(r, mu, kTop);
      const ColumnDensity c = column_density_to_boundary(p, r, mu);
      EXPECT_NEAR(c.rayleigh_m, length, 1e-12 * length) << "r " << r << " mu " << mu;
    }
  }
}

TEST(OpticalDepth, ExponentialAtZenithMatchesClosedForm) {
  for (double h : {8000.0, 1200.0}) {
    const AtmosphereParams p = one_medium(DensityProfile::exponential(h));
    const double expected = h * (1.0 - std::exp(-(kTop - kBottom) / h));
    for (int n : {64, 256, kDefaultPathSamples}) {
      const double column = column_density(p, kBottom, 1.0, kTop - kBottom, n).rayleigh_m;
      const double bound = rising_ray_bound(p, kBottom, 1.0, kTop - kBottom, n);
      EXPECT_NEAR(column, expected, bound) << "H " << h << " n " << n;
    }
  }
}

TEST(OpticalDepth, ConvergesAtSecondOrder) {
  const AtmosphereParams p = one_medium(DensityProfile::exponential(1200.0));
  const double expected = 1200.0 * (1.0 - std::exp(-(kTop - kBottom) / 1200.0));
  double previous = 0.0;
  for (int n : {16, 32, 64, 128}) {
    const double error =
        std::abs(column_density(p, kBottom, 1.0, kTop - kBottom, n).rayleigh_m - expected);
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      EXPECT_GT(order, 1.8) << "n " << n;
      EXPECT_LT(order, 2.2) << "n " << n;
    }
    previous = error;
  }
}

// K_1(x) e^x by its asymptotic series, accurate to the size of the first omitted
// term, 4725/(32768 x^4) ~ 2e-16 relative at x = 5300.
double k1_scaled(double x) {
  const double mu = 4.0;
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 3; ++k) {
    term *= (mu - (2 * k - 1) * (2 * k - 1)) / (k * 8.0 * x);
    sum += term;
  }
  return std::sqrt(kPi / (2.0 * x)) * sum;
}

TEST(OpticalDepth, GrazingRayThroughExponentialProfileMatchesBesselForm) {
  // The horizontal column of exp(-(r - R)/H) from the ground is, with x = R/H,
  // int_0^inf exp(-x (sqrt(1 + s^2) - 1)) R ds = R e^x K_1(x) (s = sinh u).
  // The top of the atmosphere cuts it at 60 km, where exp(-60/1.2) ~ 2e-22: the
  // truncation is far below the quadrature error.
  const double h = 1200.0;
  const AtmosphereParams p = one_medium(DensityProfile::exponential(h));
  const double expected = kBottom * k1_scaled(kBottom / h);
  const double length = distance_to_top(kBottom, 0.0, kTop);
  const double column = column_density_to_boundary(p, kBottom, 0.0).rayleigh_m;
  const double bound = rising_ray_bound(p, kBottom, 0.0, length, kDefaultPathSamples);
  EXPECT_NEAR(column, expected, bound);
  // The default node count keeps the grazing column to better than 1e-4.
  EXPECT_LT(bound / expected, 1e-4);
}

TEST(OpticalDepth, TransmittanceIsMultiplicative) {
  // T(a, c) = T(a, b) T(b, c): the column over [a, c] is the sum over [a, b] and
  // [b, c]. Each side has a quadrature error; Richardson's estimate (Q_n - Q_2n)/3
  // bounds that of Q_2n for a second-order rule, and a factor 2 covers its own
  // uncertainty.
  const AtmosphereParams p = one_medium(DensityProfile::exponential(8000.0));
  const double r = kBottom + 500.0, mu = -0.02;
  const double length = distance_to_top(r, mu, kTop);
  const double split = 0.37 * length;
  const double r_b = radius_at(r, mu, split), mu_b = mu_at(r, mu, split);
  const auto column = [&](double rr, double mm, double len, int n) {
    return column_density(p, rr, mm, len, n).rayleigh_m;
  };
  const int n = 1024;
  const double ac = column(r, mu, length, 2 * n);
  const double ab = column(r, mu, split, 2 * n);
  const double bc = column(r_b, mu_b, length - split, 2 * n);
  const double err =
      (std::abs(column(r, mu, length, n) - ac) + std::abs(column(r, mu, split, n) - ab) +
       std::abs(column(r_b, mu_b, length - split, n) - bc)) *
      2.0 / 3.0;
  EXPECT_NEAR(ac, ab + bc, err + 1e-9 * ac);
}

TEST(OpticalDepth, CombinesMediaPerWavelength) {
  AtmosphereParams p = one_medium(DensityProfile::constant());
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-5, 550.0, 4.0);
  p.mie = MieMedium{SpectrumSpec::constant(1e-6), SpectrumSpec::constant(2e-6),
                    DensityProfile::constant(), MiePhaseModel::kHenyeyGreenstein, 0.8};
  p.ozone = OzoneMedium{SpectrumSpec::constant(3e-6), DensityProfile::constant()};
  const SampledAtmosphere a = sample_atmosphere(p, {440.0, 550.0});
  const std::vector<double> tau = optical_depth(a, ColumnDensity{1000.0, 2000.0, 3000.0});
  EXPECT_NEAR(tau[1], 1e-5 * 1000.0 + 2e-6 * 2000.0 + 3e-6 * 3000.0, 1e-15);
  EXPECT_NEAR(tau[0], 1e-5 * std::pow(440.0 / 550.0, -4.0) * 1000.0 + 0.004 + 0.009, 1e-15);
}

TEST(OpticalDepth, AbsentMediaContributeNothing) {
  AtmosphereParams p;
  const SampledAtmosphere a = sample_atmosphere(p, {500.0});
  EXPECT_EQ(optical_depth(a, column_density_to_boundary(p, kBottom, 0.0))[0], 0.0);
}

}  // namespace
}  // namespace atmosphere
