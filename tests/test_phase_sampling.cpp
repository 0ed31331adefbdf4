// The path tracer's phase-function samplers (src/phase_sampling.h) against the
// phase functions of phase.h: a chi-square test of the histogram of sampled
// cosines against each density 2 pi p(mu), with the threshold from the
// chi-square distribution's quantile, and a sampler of the wrong function must
// fail the same test.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "phase_sampling.h"
#include "random.h"

namespace atmosphere {
namespace {

constexpr int kBins = 40;
constexpr int kSamples = 200000;

// The upper quantile of the chi-square distribution with k degrees of freedom at
// the standard normal quantile z (Wilson and Hilferty 1931; relative error below
// 1% for k >= 10 at these tails).
double chi_square_quantile(int k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}
// z for an upper tail of 1e-5: the tests below run 5 samplers, so a correct
// sampler fails one of them with probability 5e-5 (and never, with the fixed
// seeds here: the draws are deterministic).
constexpr double kZ = 4.265;

// Each bin's probability, by Simpson's rule on 256 subintervals of the density
// 2 pi p(mu): its error falls as h^4, and at 64 subintervals it was 5e-7 for
// the sharpest peak here (HG g = 0.85 next to mu = 1), so below 1e-8 at 256:
// 0.002 of a count at 200000 samples.
std::vector<double> bin_probabilities(const std::function<double(double)>& phase) {
  std::vector<double> p(kBins);
  const double width = 2.0 / kBins;
  for (int b = 0; b < kBins; ++b) {
    const double lo = -1.0 + b * width;
    const int n = 256;
    const double h = width / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += w * 2.0 * kPi * phase(lo + i * h);
    }
    p[b] = sum * h / 3.0;
  }
  return p;
}

double chi_square(const std::function<double(detail::CounterRng&)>& sampler,
                  const std::function<double(double)>& phase, std::uint64_t seed) {
  std::vector<double> counts(kBins, 0.0);
  detail::CounterRng rng(detail::hash_key({seed}));
  for (int i = 0; i < kSamples; ++i) {
    const double mu = sampler(rng);
    EXPECT_GE(mu, -1.0);
    EXPECT_LE(mu, 1.0);
    counts[std::min(kBins - 1, static_cast<int>((mu + 1.0) / 2.0 * kBins))] += 1.0;
  }
  const std::vector<double> p = bin_probabilities(phase);
  double total = 0.0, chi2 = 0.0;
  for (int b = 0; b < kBins; ++b) {
    total += p[b];
    const double expected = kSamples * p[b];
    chi2 += (counts[b] - expected) * (counts[b] - expected) / expected;
  }
  EXPECT_NEAR(total, 1.0, 1e-8);  // the phase function is normalised
  return chi2;
}

const double kThreshold = chi_square_quantile(kBins - 1, kZ);

TEST(PhaseSampling, RayleighMatchesItsPhaseFunction) {
  const auto sampler = [](detail::CounterRng& rng) {
    return detail::sample_rayleigh_cosine(rng.uniform());
  };
  EXPECT_LT(chi_square(sampler, rayleigh_phase, 1), kThreshold);
  // The isotropic phase is 3/4..3/2 of Rayleigh's: the test tells them apart.
  EXPECT_GT(chi_square(
                sampler, [](double) { return isotropic_phase(); }, 1),
            kThreshold);
  // The inverse is exact at the ends and in the middle.
  EXPECT_NEAR(detail::sample_rayleigh_cosine(0.0), -1.0, 1e-15);
  EXPECT_NEAR(detail::sample_rayleigh_cosine(0.5), 0.0, 1e-15);
  EXPECT_NEAR(detail::sample_rayleigh_cosine(1.0), 1.0, 1e-15);
  for (double u : {0.01, 0.2, 0.7, 0.93}) {
    const double mu = detail::sample_rayleigh_cosine(u);
    EXPECT_NEAR((mu * mu * mu + 3.0 * mu + 4.0) / 8.0, u, 1e-15);
  }
}

TEST(PhaseSampling, HenyeyGreensteinMatchesItsPhaseFunction) {
  for (double g : {0.8, -0.3, 0.0}) {
    const auto sampler = [g](detail::CounterRng& rng) {
      return detail::sample_henyey_greenstein_cosine(g, rng.uniform());
    };
    const auto phase = [g](double mu) { return henyey_greenstein_phase(g, mu); };
    EXPECT_LT(chi_square(sampler, phase, 2), kThreshold) << g;
    // A sampler off by 0.05 in g fails.
    const auto wrong = [g](double mu) { return henyey_greenstein_phase(g + 0.05, mu); };
    EXPECT_GT(chi_square(sampler, wrong, 2), kThreshold) << g;
  }
}

TEST(PhaseSampling, CornetteShanksMatchesItsPhaseFunction) {
  for (double g : {0.8, -0.3}) {
    const auto sampler = [g](detail::CounterRng& rng) {
      return detail::sample_cornette_shanks_cosine(g, rng);
    };
    const auto phase = [g](double mu) { return cornette_shanks_phase(g, mu); };
    EXPECT_LT(chi_square(sampler, phase, 3), kThreshold) << g;
    // Henyey-Greenstein with the same g (the proposal) is not it.
    const auto proposal = [g](double mu) { return henyey_greenstein_phase(g, mu); };
    EXPECT_GT(chi_square(sampler, proposal, 3), kThreshold) << g;
  }
}

TEST(PhaseSampling, DirectionsHaveTheSampledCosineAndUniformAzimuth) {
  detail::CounterRng rng(detail::hash_key({4}));
  for (const glm::dvec3 axis :
       {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(1, -2, 0.3))}) {
    glm::dvec3 mean(0.0);
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double mu = 2.0 * rng.uniform() - 1.0;
      const glm::dvec3 w = detail::direction_around(axis, mu, rng.uniform());
      EXPECT_NEAR(glm::length(w), 1.0, 1e-14);
      EXPECT_NEAR(glm::dot(w, axis), mu, 1e-14);
      mean += w;
    }
    // Uniform mu and azimuth: the directions are uniform on the sphere, mean 0
    // with a standard deviation of 1 / sqrt(3 n) per component; 5 of them.
    mean /= n;
    EXPECT_LT(glm::length(mean), 5.0 * std::sqrt(3.0 / (3.0 * n)));
  }
}

}  // namespace
}  // namespace atmosphere
