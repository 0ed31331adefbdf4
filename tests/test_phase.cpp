// Phase functions: normalisation over the sphere and HG's mean cosine, checked
// with the midpoint rule in cos(theta) and its derived error bound.
#include <gtest/gtest.h>

#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "support/quadrature_bounds.h"

namespace atmosphere {
namespace {

using testing::midpoint_error_bound;
using testing::midpoint_rule;

constexpr int kNodes = 20000;

// Integral over the sphere of an axially symmetric f(cos theta): 2 pi int f dmu.
void expect_sphere_integral(const std::function<double(double)>& f, double expected) {
  const double integral = 2.0 * kPi * midpoint_rule(f, -1.0, 1.0, kNodes);
  const double bound = 2.0 * kPi * midpoint_error_bound(f, -1.0, 1.0, kNodes);
  EXPECT_NEAR(integral, expected, bound + 1e-12) << "bound " << bound;
}

TEST(Phase, IsotropicIntegratesToOne) {
  expect_sphere_integral([](double) { return isotropic_phase(); }, 1.0);
}

TEST(Phase, RayleighIntegratesToOne) { expect_sphere_integral(rayleigh_phase, 1.0); }

TEST(Phase, RayleighIsSymmetricForwardBackward) {
  EXPECT_DOUBLE_EQ(rayleigh_phase(0.7), rayleigh_phase(-0.7));
  EXPECT_DOUBLE_EQ(rayleigh_phase(1.0), 2.0 * rayleigh_phase(0.0));
}

class HgTest : public ::testing::TestWithParam<double> {};

TEST_P(HgTest, IntegratesToOne) {
  const double g = GetParam();
  expect_sphere_integral([g](double mu) { return henyey_greenstein_phase(g, mu); }, 1.0);
}

TEST_P(HgTest, MeanCosineIsG) {
  const double g = GetParam();
  expect_sphere_integral([g](double mu) { return mu * henyey_greenstein_phase(g, mu); }, g);
}

TEST_P(HgTest, CornetteShanksIntegratesToOne) {
  const double g = GetParam();
  expect_sphere_integral([g](double mu) { return cornette_shanks_phase(g, mu); }, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Asymmetries, HgTest, ::testing::Values(-0.5, 0.0, 0.3, 0.76, 0.8, 0.9));

TEST(Phase, HgWithZeroGIsIsotropic) {
  EXPECT_DOUBLE_EQ(henyey_greenstein_phase(0.0, 0.3), isotropic_phase());
}

TEST(Phase, CornetteShanksWithZeroGIsRayleigh) {
  for (double mu : {-1.0, -0.2, 0.0, 0.5, 1.0})
    EXPECT_NEAR(cornette_shanks_phase(0.0, mu), rayleigh_phase(mu), 1e-15);
}

}  // namespace
}  // namespace atmosphere
