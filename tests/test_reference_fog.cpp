// The reference integrator's fog medium, finite segments (aerial perspective),
// composition with the GL fog modes and scenes in render(), against closed forms.
// Each tolerance comes from the method: the midpoint rule's error bound in the
// quadratic node map of path_quadrature.h (support/quadrature_bounds.h), a
// bracket on what the closed form holds constant, or the rounding of a sum of n
// positive terms.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/colour.h"
#include "atmosphere/phase.h"
#include "atmosphere/reference.h"
#include "atmosphere/units.h"
#include "support/quadrature_bounds.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;
constexpr double kSun = 1.5;  // W m^-2 nm^-1 at every wavelength
constexpr int kViewSamples = 256;
// A sum of n positive terms carries a relative rounding error of at most
// n DBL_EPSILON (with n = kViewSamples nodes, 5.7e-14); constant-density columns
// and their transmittances are exact up to that.
constexpr double kRounding = kViewSamples * DBL_EPSILON;

const glm::dvec3 kUp(0.0, 0.0, 1.0);
const glm::dvec3 kHorizontal(1.0, 0.0, 0.0);
// Below every point of the shell's planet side: no sunlight reaches the fog.
const glm::dvec3 kSunAtNadir(0.0, 0.0, -1.0);

// A fog medium with constant spectra.
FogParams fog_medium(double extinction_per_m, double albedo, double g, double ambient) {
  FogParams fog;
  fog.mode = FogMode::kMedium;
  fog.extinction_per_m = SpectrumSpec::constant(extinction_per_m);
  fog.albedo = SpectrumSpec::constant(albedo);
  fog.g = g;
  fog.ambient_radiance = SpectrumSpec::constant(ambient);
  return fog;
}

// An atmosphere with no media of its own: the fog is the only medium.
AtmosphereParams fog_only(const FogParams& fog, double top_radius_m = 6420e3) {
  AtmosphereParams p;
  p.bottom_radius_m = kBottom;
  p.top_radius_m = top_radius_m;
  p.solar_irradiance = SpectrumSpec::constant(kSun);
  p.fog = fog;
  return p;
}

ReferenceOptions options(int view_samples = kViewSamples, int shadow_samples = 16) {
  ReferenceOptions o;
  o.wavelengths_nm = {440.0, 550.0, 680.0};
  o.view_samples = view_samples;
  o.shadow_samples = shadow_samples;
  o.threads = 1;
  return o;
}

// The midpoint-rule error bound for integral_a^{a+L} s(t) dt on a piece whose
// nodes follow t = a + L u^2 (a ray piece that rises from its start, so its
// perigee is clamped to the start): the rule integrates g(u) = s(a + L u^2) 2 L u.
double rising_piece_bound(const std::function<double(double)>& s, double a, double length, int n) {
  return testing::midpoint_error_bound(
      [&](double u) { return s(a + length * u * u) * 2.0 * length * u; }, 0.0, 1.0, n);
}

// The largest change of linear sRGB that a change of at most `bound` in every
// radiance sample can make: S_c = sum_i (M w_i)_c L_i.
double srgb_bound(const ReferenceIntegrator& ref, double bound) {
  double m = 0.0;
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (const glm::dvec3& w : ref.xyz_weights()) sum += std::abs(xyz_to_linear_srgb(w)[c]);
    m = std::max(m, sum);
  }
  return m * bound;
}

glm::dvec3 srgb_of_flat_spectrum(const ReferenceIntegrator& ref, double radiance) {
  return xyz_to_linear_srgb(spectrum_to_xyz(
      ref.xyz_weights(), std::vector<double>(ref.options().wavelengths_nm.size(), radiance)));
}

void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                 const char* what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(actual[c], expected[c], tolerance) << what << "[" << c << "]";
}

TEST(ReferenceFog, UnlitHomogeneousFogIsTheEmissionAbsorptionClosedForm) {
  // Ambient light only (the sun is below every point): a scene point at d seen
  // through homogeneous fog is L = T C + (1 - T) q with T = exp(-k d) and
  // q = albedo L_ambient. The view column is exact (constant density); the
  // in-scattering integral k q exp(-k t) is the quadrature's only error.
  const double k = 1e-3, albedo = 0.8, ambient = 2.0, d = 2000.0;
  const ReferenceIntegrator ref(fog_only(fog_medium(k, albedo, 0.3, ambient)), options());
  const glm::dvec3 camera(0.0, 0.0, kBottom + 1.0);
  const RayResult segment = ref.trace_segment(camera, kHorizontal, kSunAtNadir, d);

  const double t = std::exp(-k * d);
  const double q = albedo * ambient;
  const double bound =
      rising_piece_bound([&](double s) { return k * q * std::exp(-k * s); }, 0.0, d, kViewSamples);
  EXPECT_LT(bound, 1e-5 * (1.0 - t) * q);  // the check is tight
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(segment.transmittance[i], t, kRounding * k * d * t);
    EXPECT_NEAR(segment.radiance[i], (1.0 - t) * q, bound + kRounding * q);
    EXPECT_EQ(segment.sun_radiance[i], 0.0);
  }
  EXPECT_FALSE(segment.meets_ground);

  // Composited over a scene colour: a grey T acts on sRGB as T itself.
  const glm::dvec3 colour(100.0, 50.0, 20.0);
  const CompositedPoint point = ref.composite(segment, colour, d);
  EXPECT_EQ(point.fog_factor, 1.0);
  const glm::dvec3 s = srgb_of_flat_spectrum(ref, (1.0 - t) * q);
  const double s_bound = srgb_bound(ref, bound + kRounding * q);
  expect_near(point.transmittance_srgb, glm::dvec3(t), 2.0 * kRounding * t, "T");
  expect_near(point.inscatter_srgb, s, s_bound, "S");
  expect_near(point.srgb, t * colour + s, s_bound + 2.0 * kRounding * 100.0, "T C + S");
}

TEST(ReferenceFog, SunlitHomogeneousFogIsBracketedByTheClosedForm) {
  // An atmosphere with no media of its own, 1 km thick, full of constant fog;
  // the sun at the zenith, the camera 1 m up looking horizontally over 500 m.
  // q = albedo (L_ambient + p(nu = 0) E T_sun) with T_sun = exp(-k l), l the
  // distance to the top along the sun. l shrinks along the ray as the ground
  // curves away, from 999 m to sqrt(R_top^2 - d^2) - r0 (by d^2 / (2 R_top) =
  // 2 cm), so T_sun grows monotonically: the closed forms with T_sun at the
  // start and at the end bracket the radiance, widened by the quadrature bound.
  const double k = 2e-3, albedo = 0.9, g = 0.6, ambient = 0.5, d = 500.0;
  const double top = kBottom + 1000.0, r0 = kBottom + 1.0;
  const ReferenceIntegrator ref(fog_only(fog_medium(k, albedo, g, ambient), top), options());
  const RayResult segment = ref.trace_segment({0.0, 0.0, r0}, kHorizontal, kUp, d);

  const double p = henyey_greenstein_phase(g, 0.0);
  const auto t_sun = [&](double s) { return std::exp(-k * (std::sqrt(top * top - s * s) - r0)); };
  const auto q = [&](double s) { return albedo * (ambient + p * kSun * t_sun(s)); };
  const double t = std::exp(-k * d);
  const double bound = rising_piece_bound([&](double s) { return k * q(s) * std::exp(-k * s); },
                                          0.0, d, kViewSamples);
  const double low = (1.0 - t) * q(0.0) - bound, high = (1.0 - t) * q(d) + bound;
  // T_sun's change along the ray is k d^2 / (2 R_top) ~ 4e-5 relative: the
  // closed form's constant T_sun holds to that.
  EXPECT_LT((high - low) / ((1.0 - t) * q(0.0)), 1e-4);
  const glm::dvec3 colour(30.0, 60.0, 90.0);
  const CompositedPoint point = ref.composite(segment, colour, d);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(segment.transmittance[i], t, kRounding * k * d * t);
    EXPECT_GE(segment.radiance[i], low);
    EXPECT_LE(segment.radiance[i], high);
  }
  // The composite of the bracketed spectrum, as linear sRGB.
  const glm::dvec3 s_mid = srgb_of_flat_spectrum(ref, 0.5 * (low + high));
  const double s_bound = srgb_bound(ref, 0.5 * (high - low));
  expect_near(point.inscatter_srgb, s_mid, s_bound, "S");
  expect_near(point.srgb, t * colour + s_mid, s_bound + 2.0 * kRounding * 90.0, "T C + S");
}

TEST(ReferenceFog, StartDistanceAndMaxOpacityBoundTheFog) {
  // Homogeneous fog from start_distance_m s, whose extinction falls with
  // wavelength (largest at 360 nm), ended where its optical depth at 360 nm
  // reaches -ln(1 - max_opacity): the view ray sees fog on [s, s + K] with
  // K = fog_cutoff_column_m, and nothing else. Unlit (ambient only), so the
  // radiance of a segment to d is q (1 - exp(-k (min(d, s + K) - s))).
  FogParams fog = fog_medium(1.0, 0.7, 0.0, 1.0);
  fog.extinction_per_m = SpectrumSpec::power_law(1e-3, 550.0, 1.0);
  fog.start_distance_m = 300.0;
  fog.max_opacity = 0.9;
  const double cutoff = fog_cutoff_column_m(fog);
  ReferenceOptions o = options();
  o.wavelengths_nm = {360.0, 550.0, 700.0};
  const ReferenceIntegrator ref(fog_only(fog), o);
  const std::vector<double> k = ref.sampled().fog_extinction_per_m;
  ASSERT_EQ(k[0], fog_max_extinction_per_m(fog));
  const glm::dvec3 camera(0.0, 0.0, kBottom + 1.0);
  const double q = 0.7 * 1.0;

  // Before the fog starts: nothing at all, exactly.
  const RayResult before = ref.trace_segment(camera, kHorizontal, kSunAtNadir, 250.0);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(before.radiance[i], 0.0);
    EXPECT_EQ(before.transmittance[i], 1.0);
  }
  // Inside the fog, in front of its cutoff, and the whole ray past it.
  const RayResult whole = ref.trace(camera, kHorizontal, kSunAtNadir);
  for (double d : {300.0 + 0.5 * cutoff, 300.0 + 2.0 * cutoff, 0.0}) {
    const RayResult ray = d > 0.0 ? ref.trace_segment(camera, kHorizontal, kSunAtNadir, d) : whole;
    const double depth = (d > 0.0 ? std::min(d, 300.0 + cutoff) : 300.0 + cutoff) - 300.0;
    for (size_t i = 0; i < 3; ++i) {
      const double t = std::exp(-k[i] * depth);
      const double bound = rising_piece_bound(
          [&](double s) { return k[i] * q * std::exp(-k[i] * s); }, 0.0, depth, kViewSamples);
      // The fog column is the root-find's K to its tolerance (n eps K) plus the
      // view sum's rounding (n eps): T is good to T tau 2 n eps.
      EXPECT_NEAR(ray.transmittance[i], t, 2.0 * kRounding * k[i] * depth * t) << "d " << d;
      EXPECT_NEAR(ray.radiance[i], q * (1.0 - t), bound + kRounding * q) << "d " << d;
    }
  }
  // The fog's opacity at its largest extinction is max_opacity (to the same
  // T tau 2 n eps, with tau = -ln(1 - max_opacity)).
  const double t_max = 1.0 - fog.max_opacity;
  EXPECT_NEAR(1.0 - whole.transmittance[0], fog.max_opacity,
              2.0 * kRounding * -std::log(t_max) * t_max);
}

TEST(ReferenceFog, HeightFogTransmittanceOfAVerticalSegment) {
  // Exponential fog exp(-h / H): the column from h0 to h1 straight up is
  // H (exp(-h0/H) - exp(-h1/H)). The view column is the midpoint rule of
  // rho(h0 + L u^2) 2 L u, so its error is bounded by that rule's bound B, and
  // T's by T k B (to first order; exp(k B) covers the rest).
  const double k = 2e-3, h_scale = 100.0, h0 = 10.0, h1 = 500.0;
  FogParams fog = fog_medium(k, 0.9, 0.0, 0.0);
  fog.density = DensityProfile::exponential(h_scale);
  for (int n : {64, kViewSamples}) {
    const ReferenceIntegrator ref(fog_only(fog), options(n));
    const RayResult segment =
        ref.trace_segment({0.0, 0.0, kBottom + h0}, kUp, kSunAtNadir, h1 - h0);
    const double expected =
        std::exp(-k * h_scale * (std::exp(-h0 / h_scale) - std::exp(-h1 / h_scale)));
    const double column_bound = rising_piece_bound(
        [&](double s) { return std::exp(-(h0 + s) / h_scale); }, 0.0, h1 - h0, n);
    const double bound = expected * k * column_bound * std::exp(k * column_bound);
    for (double t : segment.transmittance) EXPECT_NEAR(t, expected, bound + kRounding) << n;
  }
}

TEST(ReferenceFog, HeightFogCutoffByRootFinding) {
  // Exponential fog whose column from the camera to the top exceeds the cutoff:
  // the root-find places the fog's end where its column reaches K, and the view
  // ray's own column over [0, t_c] then differs from K by at most the two
  // quadratures' error bounds (the root-find's integral and the view ray's,
  // each within the midpoint bound B of the exact column).
  const double k = 1e-2, h_scale = 100.0, h0 = 10.0;
  FogParams fog = fog_medium(k, 0.9, 0.0, 0.0);
  fog.density = DensityProfile::exponential(h_scale);
  fog.max_opacity = 0.5;
  const double cutoff = fog_cutoff_column_m(fog);
  // The fog's end from the closed-form column: exp(-h_c/H) = exp(-h0/H) - K/H.
  const double h_c = -h_scale * std::log(std::exp(-h0 / h_scale) - cutoff / h_scale);
  ASSERT_LT(h_c, 1000.0);
  const ReferenceIntegrator ref(fog_only(fog), options());
  const RayResult ray = ref.trace({0.0, 0.0, kBottom + h0}, kUp, kSunAtNadir);
  const double column_bound = rising_piece_bound(
      [&](double s) { return std::exp(-(h0 + s) / h_scale); }, 0.0, h_c - h0, kViewSamples);
  const double bound = 0.5 * k * 2.0 * column_bound * std::exp(2.0 * k * column_bound);
  EXPECT_NEAR(ray.transmittance[0], 1.0 - fog.max_opacity, bound + kRounding);
}

// Earth's air with a height fog that starts 50 m out and is cut off at 0.8.
AtmosphereParams earth_with_height_fog() {
  AtmosphereParams p = earth_preset();
  FogParams fog = fog_medium(2e-3, 0.9, 0.7, 0.02);
  fog.density = DensityProfile::exponential(300.0);
  fog.start_distance_m = 50.0;
  fog.max_opacity = 0.8;
  p.fog = fog;
  return p;
}

TEST(ReferenceFog, SegmentToTheBoundaryIsTheWholeRay) {
  // A segment at least as long as the ray is the ray: the same pieces, nodes and
  // sums, so the same numbers exactly (the ground and the sun disk aside).
  ReferenceOptions o = options(64, 32);
  o.ground = false;
  const ReferenceIntegrator ref(earth_with_height_fog(), o);
  const glm::dvec3 camera(0.0, 0.0, kBottom + 20.0);
  const glm::dvec3 sun = direction_from_angles(radians(15.0), 0.0);
  for (double elevation : {2.0, 30.0, -3.0}) {
    const glm::dvec3 dir = direction_from_angles(radians(elevation), 0.7);
    const RayResult ray = ref.trace(camera, dir, sun);
    const RayResult segment = ref.trace_segment(camera, dir, sun, 1e9);
    EXPECT_EQ(segment.meets_ground, ray.meets_ground) << elevation;
    EXPECT_EQ(ray.meets_ground, elevation < 0.0);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(segment.radiance[i], ray.radiance[i]) << elevation;
      EXPECT_EQ(segment.transmittance[i], ray.transmittance[i]) << elevation;
      EXPECT_EQ(segment.optical_depth[i], ray.optical_depth[i]) << elevation;
      EXPECT_EQ(segment.sun_radiance[i], 0.0);
      EXPECT_GT(ray.radiance[i], 0.0);
    }
  }
  // A shorter segment toward the ground ends in the air.
  const glm::dvec3 down = direction_from_angles(radians(-3.0), 0.7);
  EXPECT_FALSE(ref.trace_segment(camera, down, sun, 100.0).meets_ground);
}

TEST(ReferenceFog, FoggySegmentConvergesAtSecondOrder) {
  // A 20 km segment through earth's air and a cut-off height fog, split into
  // three pieces (before the fog, the fog, after its cutoff), each with the
  // node count, the cutoff placed by a root-find on a column with the same
  // count. Every piece rises from its start, so each is the midpoint rule of a
  // smooth integrand: Q_n = I + a h^2 + b h^4 + ... (Euler-Maclaurin), and the
  // observed order log2((Q_n - Q_2n) / (Q_2n - Q_4n)) is 2 + O(h^2), with the
  // h^4 term's relative weight (b/a) h^2. Held at the finest triple (n = 128,
  // 256, 512, h^2 ~ 6e-5) to 2 +- 0.1, which leaves b/a up to ~1e3; a step in
  // the density inside a piece (not split at the fog's start or cutoff) makes
  // the observed order erratic, first order at best.
  const AtmosphereParams p = earth_with_height_fog();
  const glm::dvec3 camera(0.0, 0.0, kBottom + 20.0);
  const glm::dvec3 sun = direction_from_angles(radians(20.0), 0.0);
  const glm::dvec3 dir = direction_from_angles(radians(2.0), 1.0);
  std::vector<double> radiance, transmittance;
  for (int n : {32, 64, 128, 256, 512}) {
    const RayResult r =
        ReferenceIntegrator(p, options(n, 64)).trace_segment(camera, dir, sun, 20e3);
    radiance.push_back(r.radiance[1]);
    transmittance.push_back(r.transmittance[1]);
  }
  for (const auto* q : {&radiance, &transmittance}) {
    const auto order = [&](size_t i) {
      return std::log2(((*q)[i] - (*q)[i + 1]) / ((*q)[i + 1] - (*q)[i + 2]));
    };
    EXPECT_NEAR(order(0), 2.0, 0.1);
    EXPECT_NEAR(order(2), 2.0, 0.1);
  }
}

// An integrator whose fog is a GL mode, over an empty atmosphere.
ReferenceIntegrator gl_fog(FogMode mode) {
  FogParams fog;
  fog.mode = mode;
  fog.start_m = 100.0;
  fog.end_m = 500.0;
  fog.density_per_m = 0.01;
  fog.colour = glm::dvec3(10.0, 20.0, 30.0);
  return ReferenceIntegrator(fog_only(fog), options());
}

TEST(ReferenceFog, CompositeAppliesTheGlFogModes) {
  // C_out = f (T C + S) + (1 - f) C_fog with f from the GL 2.1 formulas, clamped
  // to [0, 1]. Each f is two or three correctly rounded operations and one exp:
  // within a few ulps, which EXPECT_DOUBLE_EQ (4 ulps) allows.
  RayResult segment;
  segment.transmittance = {0.5, 0.5, 0.5};
  segment.radiance = {0.01, 0.02, 0.03};
  const glm::dvec3 colour(100.0, 80.0, 60.0);
  const auto check = [&](FogMode mode, double c, double f) {
    const ReferenceIntegrator ref = gl_fog(mode);
    const CompositedPoint point = ref.composite(segment, colour, c);
    EXPECT_DOUBLE_EQ(point.fog_factor, f) << static_cast<int>(mode) << " c " << c;
    const glm::dvec3 s = xyz_to_linear_srgb(spectrum_to_xyz(ref.xyz_weights(), segment.radiance));
    EXPECT_EQ(point.inscatter_srgb, s);
    // A grey T acts on each channel as T (the weights sum to 1 per channel).
    expect_near(point.transmittance_srgb, glm::dvec3(0.5), 4.0 * DBL_EPSILON, "T");
    const glm::dvec3 expected = f * (0.5 * colour + s) + (1.0 - f) * glm::dvec3(10.0, 20.0, 30.0);
    expect_near(point.srgb, expected, 8.0 * DBL_EPSILON * 100.0, "srgb");
  };
  check(FogMode::kLinear, 100.0, 1.0);          // at start
  check(FogMode::kLinear, 500.0, 0.0);          // at end
  check(FogMode::kLinear, 300.0, 0.5);          // midway
  check(FogMode::kLinear, 20.0, 1.0);           // clamped before start
  check(FogMode::kLinear, 900.0, 0.0);          // clamped beyond end
  check(FogMode::kExp, 100.0, std::exp(-1.0));  // at 1 / density
  check(FogMode::kExp, 0.0, 1.0);
  check(FogMode::kExp, -50.0, 1.0);              // clamped
  check(FogMode::kExp2, 100.0, std::exp(-1.0));  // at 1 / density
  check(FogMode::kExp2, 200.0, std::exp(-4.0));
  // No GL fog: f = 1 and C_out = T C + S, for a medium fog and for none.
  for (const AtmosphereParams& p : {fog_only(fog_medium(0.0, 1.0, 0.0, 0.0)), AtmosphereParams{}}) {
    const ReferenceIntegrator ref(p, options());
    const CompositedPoint point = ref.composite(segment, colour, 1e6);
    EXPECT_EQ(point.fog_factor, 1.0);
    EXPECT_EQ(point.srgb, point.transmittance_srgb * colour + point.inscatter_srgb);
  }
}

TEST(ReferenceFog, RenderedSceneUsesEyePlaneOrRadialDistance) {
  // A wall at eye-plane depth Z in front of a perspective camera, over the
  // bottom half of the image: each of its pixels is composite(trace_segment())
  // of its point with c = Z (eye plane: the distance times the cosine to the
  // forward axis) or c = the distance (radial); the top half is the sky, as
  // without a scene. Under kEyePlane a flat wall gets one fog factor.
  AtmosphereParams p = earth_preset();
  FogParams fog;
  fog.mode = FogMode::kLinear;
  fog.start_m = 100.0;
  fog.end_m = 1100.0;
  fog.colour = glm::dvec3(500.0, 600.0, 700.0);
  SkyView view;
  view.camera.model = CameraModel::kPerspective;
  view.camera.width = 8;
  view.camera.height = 6;
  view.camera.fov_rad = radians(90.0);
  view.altitude_m = 2.0;
  view.sun_elevation_rad = radians(30.0);
  const double depth = 600.0;
  const glm::dvec3 forward = camera_forward(view.camera);
  const glm::dvec3 colour(80.0, 70.0, 60.0);
  const Scene wall = [&](const glm::dvec3&, const glm::dvec3& dir) -> std::optional<ScenePoint> {
    if (dir.z > 0.0) return std::nullopt;
    return ScenePoint{depth / glm::dot(dir, forward), colour};
  };
  const ReferenceOptions o = options(32, 16);
  for (FogDistance distance : {FogDistance::kEyePlane, FogDistance::kRadial}) {
    fog.distance = distance;
    p.fog = fog;
    const ReferenceIntegrator ref(p, o);
    const Image sky = ref.render(view);
    const Image image = ref.render(view, nullptr, {}, wall);
    const glm::dvec3 position = camera_position(p.bottom_radius_m, view);
    const glm::dvec3 sun = sun_direction(view);
    int wall_pixels = 0;
    for (int y = 0; y < view.camera.height; ++y) {
      for (int x = 0; x < view.camera.width; ++x) {
        const glm::dvec3 dir = *view_direction(view.camera, x + 0.5, y + 0.5);
        const auto point = wall(position, dir);
        if (!point) {
          EXPECT_EQ(image.at(x, y), sky.at(x, y)) << x << "," << y;
          continue;
        }
        ++wall_pixels;
        const double c = distance == FogDistance::kEyePlane
                             ? point->distance_m * glm::dot(dir, forward)
                             : point->distance_m;
        const CompositedPoint expected =
            ref.composite(ref.trace_segment(position, dir, sun, point->distance_m), colour, c);
        EXPECT_EQ(image.at(x, y), glm::vec4(glm::vec3(expected.srgb), 1.0f)) << x << "," << y;
        if (distance == FogDistance::kEyePlane) {
          // c = Z up to the rounding of Z / cos * cos: f = 0.5 to a few ulps.
          EXPECT_NEAR(expected.fog_factor, 0.5, 16.0 * DBL_EPSILON);
        } else {
          EXPECT_LT(expected.fog_factor, 0.5);  // off-axis pixels are farther than Z
        }
      }
    }
    EXPECT_EQ(wall_pixels, view.camera.width * view.camera.height / 2);
  }
}

TEST(ReferenceFog, ShadowRaysSeeThePlainFogAndTheSunDiskTheWindowedOne) {
  // A non-scattering fog (albedo 0) in a 1 km shell, starting 100 m out. The
  // sun disk at the zenith from 10 m up is seen through the fog's window
  // [100, 990] m: T = exp(-k 890). The ground seen from 200 m straight down is
  // lit through the plain fog (the shadow ray has no start distance),
  // exp(-k 1000), and seen through [100, 200]: exp(-k 100). Constant densities
  // make every column exact.
  const double k = 1e-3, top = kBottom + 1000.0;
  FogParams fog = fog_medium(k, 0.0, 0.0, 0.0);
  fog.start_distance_m = 100.0;
  AtmosphereParams p = fog_only(fog, top);
  p.ground_albedo = SpectrumSpec::constant(0.3);
  const ReferenceIntegrator ref(p, options());
  const double solid_angle = 2.0 * kPi * (1.0 - std::cos(p.sun_angular_radius_rad));
  const RayResult up = ref.trace({0.0, 0.0, kBottom + 10.0}, kUp, kUp);
  const double disk = kSun / solid_angle * std::exp(-k * 890.0);
  for (double l : up.sun_radiance) EXPECT_NEAR(l, disk, kRounding * disk);
  const RayResult down = ref.trace({0.0, 0.0, kBottom + 200.0}, -kUp, kUp);
  ASSERT_TRUE(down.meets_ground);
  const double ground = 0.3 / kPi * kSun * std::exp(-k * 1000.0) * std::exp(-k * 100.0);
  for (double l : down.radiance) EXPECT_NEAR(l, ground, kRounding * ground);
}

}  // namespace
}  // namespace atmosphere
