// The stability envelope (envelope.h, docs/stability.md): parameters just inside
// each edge are valid and give finite results on the double-precision reference
// and on the float march (the shader code compiled as C++) for views and suns at
// the zenith, the nadir and exactly on the horizon, from the ground, the top of
// the atmosphere and the highest camera; parameters just outside are rejected by
// validate() with a message that names the field and the limit. The stress
// suite (tests/stress) covers the corners with millions of rays; these are the
// edges of each bound one at a time, fast.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/envelope.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/rgb_weights.h"
#include "atmosphere/scene_view.h"
#include "atmosphere/units.h"
#include "marched_spectra.h"
#include "support/message_lines.h"

namespace atmosphere {
namespace {

namespace env = envelope;

using Edit = std::function<void(AtmosphereParams&)>;

// Earth's media on a planet of the given radius and thickness.
AtmosphereParams earth_on(double bottom_radius_m, double thickness_m) {
  AtmosphereParams p = earth_preset();
  p.bottom_radius_m = bottom_radius_m;
  p.top_radius_m = bottom_radius_m + thickness_m;
  return p;
}

// Earth's media with every coefficient times `factor`.
void scale_media(AtmosphereParams& p, double factor) {
  p.rayleigh->scattering_per_m = p.rayleigh->scattering_per_m.scaled(factor);
  p.mie->scattering_per_m = p.mie->scattering_per_m.scaled(factor);
  p.mie->extinction_per_m = p.mie->extinction_per_m.scaled(factor);
  p.ozone->absorption_per_m = p.ozone->absorption_per_m.scaled(factor);
}

// The longest chord through the atmosphere, as validate() bounds it.
double chord_m(const AtmosphereParams& p) {
  const double h = p.top_radius_m - p.bottom_radius_m;
  return 2.0 * std::sqrt(h * (p.top_radius_m + p.bottom_radius_m));
}

FogParams medium_fog(double extinction_per_m) {
  FogParams f;
  f.mode = FogMode::kMedium;
  f.extinction_per_m = SpectrumSpec::constant(extinction_per_m);
  f.density = DensityProfile::exponential(300.0);
  return f;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Traces rays from the ground, the top of the atmosphere and the highest camera
// along the zenith, the nadir and the horizon, with the sun at the zenith, on
// the horizon and at the nadir, on the reference (double) and on the float
// march, and checks every value: finite, radiance >= 0 and transmittance in
// [0, 1] on the reference, finite on the float march.
::testing::AssertionResult RendersFinite(const AtmosphereParams& p) {
  if (Status s = validate(p); !s) {
    return ::testing::AssertionFailure() << "rejected: " << s.message();
  }
  const std::vector<double> nm = {360.0, 440.0, 550.0, 680.0, 830.0};
  ReferenceOptions options;
  options.wavelengths_nm = nm;
  options.view_samples = 24;
  options.shadow_samples = 12;
  options.threads = 1;
  const ReferenceIntegrator reference(p, options);
  const std::vector<glm::dvec3> xyz_weights = spectrum_to_xyz_weights(nm);
  MarchedSpectraOptions march_options;
  march_options.view_samples = 16;
  march_options.table_width = 32;
  march_options.table_height = 16;
  march_options.table_samples = 16;
  const MarchedSpectra march(p, radiance_groups(nm), march_options);

  const double thickness = p.top_radius_m - p.bottom_radius_m;
  const std::vector<glm::dvec3> directions = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}};
  for (double altitude : {0.0, thickness, env::kMaxCameraAltitudeM}) {
    const glm::dvec3 position(0.0, 0.0, p.bottom_radius_m + altitude);
    for (const glm::dvec3& view : directions) {
      for (const glm::dvec3& sun :
           {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1)}) {
        const auto where = [&] {
          return "altitude " + std::to_string(altitude) + " m, view (" + std::to_string(view.x) +
                 ", " + std::to_string(view.y) + ", " + std::to_string(view.z) + "), sun (" +
                 std::to_string(sun.x) + ", " + std::to_string(sun.y) + ", " +
                 std::to_string(sun.z) + ")";
        };
        const RayResult r = reference.trace(position, view, sun);
        std::vector<double> total = r.radiance;
        for (size_t i = 0; i < nm.size(); ++i) {
          if (!(std::isfinite(r.radiance[i]) && r.radiance[i] >= 0.0 &&
                std::isfinite(r.sun_radiance[i]) && r.sun_radiance[i] >= 0.0 &&
                std::isfinite(r.optical_depth[i]) && r.transmittance[i] >= 0.0 &&
                r.transmittance[i] <= 1.0)) {
            return ::testing::AssertionFailure()
                   << "reference at " << nm[i] << " nm, " << where() << ": radiance "
                   << r.radiance[i] << ", sun " << r.sun_radiance[i] << ", optical depth "
                   << r.optical_depth[i] << ", transmittance " << r.transmittance[i];
          }
          total[i] += r.sun_radiance[i];
        }
        const glm::dvec3 srgb = xyz_to_linear_srgb(spectrum_to_xyz(xyz_weights, total));
        if (!finite(srgb)) {
          return ::testing::AssertionFailure() << "reference colour not finite, " << where();
        }
        for (const glm::dvec3& group : march.radiance(altitude, view, sun, true)) {
          if (!finite(group)) {
            return ::testing::AssertionFailure() << "float march not finite, " << where() << ": "
                                                 << group.x << ", " << group.y << ", " << group.z;
          }
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

struct Edge {
  std::string name;
  Edit inside;                       // just inside the envelope: valid, renders finite
  Edit outside;                      // just outside: rejected
  std::vector<std::string> message;  // what the rejection's line holds
};

std::vector<Edge> edges() {
  return {
      {"smallest planet",
       [](AtmosphereParams& p) { p = earth_on(env::kMinBottomRadiusM, 60e3); },
       [](AtmosphereParams& p) { p = earth_on(999.0, 60e3); },
       {"bottom_radius_m = 999", "out of range", "[1000, 1e8] m"}},
      {"largest planet",
       [](AtmosphereParams& p) { p = earth_on(env::kMaxBottomRadiusM, 60e3); },
       [](AtmosphereParams& p) { p = earth_on(1.000001e8, 60e3); },
       {"bottom_radius_m = 100000100", "[1000, 1e8] m"}},
      {"thinnest atmosphere",
       [](AtmosphereParams& p) { p = earth_on(env::kMinBottomRadiusM, env::kMinThicknessM); },
       [](AtmosphereParams& p) { p = earth_on(env::kMinBottomRadiusM, 0.999); },
       {"top_radius_m = 1000.999", "[bottom_radius_m + 1, bottom_radius_m + 1e7] m"}},
      {"thickest atmosphere",
       [](AtmosphereParams& p) { p = earth_on(env::kMinBottomRadiusM, env::kMaxThicknessM); },
       [](AtmosphereParams& p) { p = earth_on(env::kMinBottomRadiusM, 1.0000001e7); },
       {"top_radius_m = 10001001", "[bottom_radius_m + 1, bottom_radius_m + 1e7] m"}},
      // The float radii's spacing at 1e8 m is 8 m: 24 m (three spacings) is
      // always resolved, 2 m rounds to no atmosphere at all.
      {"thinnest atmosphere the float radii resolve on the largest planet",
       [](AtmosphereParams& p) { p = earth_on(env::kMaxBottomRadiusM, 24.0); },
       [](AtmosphereParams& p) { p = earth_on(env::kMaxBottomRadiusM, 2.0); },
       {"top_radius_m = 100000002", "0 m thick in single precision", "at least 24 m"}},
      {"densest media on the largest planet",
       [](AtmosphereParams& p) {
         p = earth_on(env::kMaxBottomRadiusM, env::kMaxThicknessM);
         scale_media(p, 1e3);
       },
       // Rayleigh's largest coefficient (at 360 nm) just past the optical-depth
       // bound on the chord of that atmosphere.
       [](AtmosphereParams& p) {
         p = earth_on(env::kMaxBottomRadiusM, env::kMaxThicknessM);
         p.rayleigh->scattering_per_m =
             SpectrumSpec::constant(env::kMaxOpticalDepth / chord_m(p) * 1.000001);
       },
       {"rayleigh.scattering_per_m = ", "an optical depth of up to", "valid range: [0, 10.9",
        "an optical depth of at most 1e9 per medium"}},
      {"sparsest media",
       [](AtmosphereParams& p) { scale_media(p, 1e-3); },
       [](AtmosphereParams& p) { p.mie->extinction_per_m = SpectrumSpec::constant(-1e-9); },
       {"mie.extinction_per_m = -1e-09", "[0, 1e7] m^-1"}},
      {"optical-depth bound",
       [](AtmosphereParams& p) {
         p.mie->extinction_per_m =
             SpectrumSpec::constant(env::kMaxOpticalDepth / chord_m(p) * 0.999999);
         p.mie->scattering_per_m = p.mie->extinction_per_m;
       },
       [](AtmosphereParams& p) {
         p.mie->extinction_per_m =
             SpectrumSpec::constant(env::kMaxOpticalDepth / chord_m(p) * 1.000001);
       },
       {"mie.extinction_per_m = ", "x mie.density's largest density 1", "per medium"}},
      // A tent centred far from a 60 km atmosphere is 0 throughout: the
      // optical depth does not bind, the coefficient's own bound does.
      {"largest coefficient",
       [](AtmosphereParams& p) {
         p.ozone->density = DensityProfile::tent(env::kMaxProfileCentreM, 1e3);
         p.ozone->absorption_per_m = SpectrumSpec::constant(env::kMaxCoefficientPerM);
       },
       [](AtmosphereParams& p) {
         p.ozone->density = DensityProfile::tent(env::kMaxProfileCentreM, 1e3);
         p.ozone->absorption_per_m = SpectrumSpec::constant(1.0000001e7);
       },
       {"ozone.absorption_per_m = 10000001", "[0, 1e7] m^-1"}},
      {"forward g",
       [](AtmosphereParams& p) { p.mie->g = env::kMaxAbsG; },
       [](AtmosphereParams& p) { p.mie->g = 0.9901; },
       {"mie.phase.g = 0.9901", "[-0.99, 0.99]"}},
      {"backward g, Cornette-Shanks",
       [](AtmosphereParams& p) {
         p.mie->phase_model = MiePhaseModel::kCornetteShanks;
         p.mie->g = -env::kMaxAbsG;
       },
       [](AtmosphereParams& p) { p.mie->g = -0.9901; },
       {"mie.phase.g = -0.9901", "[-0.99, 0.99]"}},
      {"brightest sun",
       [](AtmosphereParams& p) {
         p.solar_irradiance = SpectrumSpec::constant(env::kMaxSolarIrradiance);
       },
       [](AtmosphereParams& p) { p.solar_irradiance = SpectrumSpec::constant(1000001.0); },
       {"solar_irradiance = 1000001", "[0, 1e6] W m^-2 nm^-1"}},
      {"smallest sun",
       [](AtmosphereParams& p) { p.sun_angular_radius_rad = env::kMinSunAngularRadiusRad; },
       [](AtmosphereParams& p) { p.sun_angular_radius_rad = 0.99e-5; },
       {"sun_angular_radius_rad = 9.9e-06", "[1e-5, pi/2) rad"}},
      {"shortest scale height",
       [](AtmosphereParams& p) { p.mie->density.scale_height_m = env::kMinProfileLengthM; },
       [](AtmosphereParams& p) { p.mie->density.scale_height_m = 0.999e-3; },
       {"mie.density.scale_height_m = 0.000999", "[0.001, 1e10] m"}},
      {"longest scale height",
       [](AtmosphereParams& p) { p.rayleigh->density.scale_height_m = env::kMaxProfileLengthM; },
       [](AtmosphereParams& p) { p.rayleigh->density.scale_height_m = 1.0001e10; },
       {"rayleigh.density.scale_height_m = 10001000000", "[0.001, 1e10] m"}},
      {"narrowest tent",
       [](AtmosphereParams& p) { p.ozone->density = DensityProfile::tent(0.5, 1e-3); },
       [](AtmosphereParams& p) { p.ozone->density = DensityProfile::tent(0.5, 0.9e-3); },
       {"ozone.density.half_width_m = 0.0009", "[0.001, 1e10] m"}},
      {"tent far below the ground",
       [](AtmosphereParams& p) {
         p.ozone->density = DensityProfile::tent(-env::kMaxProfileCentreM, 15e3);
       },
       [](AtmosphereParams& p) { p.ozone->density = DensityProfile::tent(-1.0001e10, 15e3); },
       {"ozone.density.center_m = -10001000000", "[-1e10, 1e10] m"}},
      {"densest fog medium",
       [](AtmosphereParams& p) {
         p.fog = medium_fog(1.0);
         p.fog->density = DensityProfile::constant();
         p.fog->extinction_per_m =
             SpectrumSpec::constant(env::kMaxOpticalDepth / chord_m(p) * 0.999999);
         p.fog->ambient_radiance = SpectrumSpec::constant(env::kMaxAmbientRadiance);
         p.fog->g = env::kMaxAbsG;
       },
       [](AtmosphereParams& p) {
         p.fog = medium_fog(1.0);
         p.fog->density = DensityProfile::constant();
         p.fog->extinction_per_m =
             SpectrumSpec::constant(env::kMaxOpticalDepth / chord_m(p) * 1.000001);
       },
       {"fog.extinction_per_m = ", "x fog.density's largest density 1", "per medium"}},
      {"brightest ambient light",
       [](AtmosphereParams& p) {
         p.fog = medium_fog(1e-3);
         p.fog->ambient_radiance = SpectrumSpec::constant(env::kMaxAmbientRadiance);
       },
       [](AtmosphereParams& p) {
         p.fog = medium_fog(1e-3);
         p.fog->ambient_radiance = SpectrumSpec::power_law(1e6, 550.0, 1.0);  // 1.5e6 at 360
       },
       {"fog.ambient_radiance = ", "at 360 nm (power law)", "[0, 1e6] W m^-2 sr^-1 nm^-1"}},
  };
}

TEST(Envelope, EachEdgeJustInsideRendersFiniteAndJustOutsideIsRejected) {
  for (const Edge& edge : edges()) {
    SCOPED_TRACE(edge.name);
    AtmosphereParams inside = earth_preset();
    edge.inside(inside);
    EXPECT_TRUE(RendersFinite(inside));

    AtmosphereParams outside = earth_preset();
    edge.outside(outside);
    const Status status = validate(outside);
    ASSERT_FALSE(status.ok()) << "accepted";
    EXPECT_TRUE(testing::has_line_with_all(status.message(), edge.message));
  }
}

// The GL fog's fields: they act in the composite only, where the float
// formulas are f = (end - c) / (end - start), exp(-d c), exp(-(d c)^2) and
// f C + (1 - f) C_fog.
TEST(Envelope, GlFogEdges) {
  AtmosphereParams p = earth_preset();
  FogParams f;
  f.mode = FogMode::kExp2;
  f.density_per_m = env::kMaxGlFogDensityPerM;
  f.colour = glm::dvec3(env::kMaxFogColour);
  p.fog = f;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  // (d c)^2 at the largest fog distance is finite in float.
  const float dc =
      static_cast<float>(env::kMaxGlFogDensityPerM) * static_cast<float>(env::kMaxFogDistanceM);
  EXPECT_TRUE(std::isfinite(dc * dc));
  p.fog->density_per_m = 1.1e6;
  EXPECT_TRUE(testing::has_line_with_all(validate(p).message(),
                                         {"fog.density_per_m = 1100000", "[0, 1e6] m^-1"}));
  p.fog->density_per_m = 1e-3;
  p.fog->colour.y = 1.1e12;
  EXPECT_TRUE(testing::has_line_with_all(validate(p).message(),
                                         {"fog.colour[1] = 1100000000000", "[0, 1e12] cd m^-2"}));

  FogParams linear;
  linear.mode = FogMode::kLinear;
  linear.start_m = -env::kMaxFogDistanceM;
  linear.end_m = env::kMaxFogDistanceM;
  p.fog = linear;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  p.fog->end_m = 1.0001e10;
  EXPECT_TRUE(testing::has_line_with_all(validate(p).message(),
                                         {"fog.end_m = 10001000000", "[-1e10, 1e10] m"}));
  // Distinct doubles, one float: the GPU's (end - start) would be 0.
  p.fog->start_m = 1e8;
  p.fog->end_m = 1e8 + 1.0;
  EXPECT_TRUE(testing::has_line_with_all(
      validate(p).message(),
      {"fog.end_m = 100000001", "equal to fog.start_m in single precision", "as a float"}));
  p.fog->end_m = 1e8 + 16.0;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

// kMaxColourWeight (the float derivation's colour factor) bounds every colour
// weight the renderer multiplies radiance by: the hat weights' sum of
// magnitudes per sRGB channel at any wavelength count it accepts, and the
// RGB mode's fitted weights for the presets.
TEST(Envelope, ColourWeightsAreBelowTheDerivationsBound) {
  double largest = 0.0;
  const auto measure = [&](const std::vector<glm::dvec3>& srgb_weights) {
    glm::dvec3 sum(0.0);
    for (const glm::dvec3& w : srgb_weights) sum += glm::abs(w);
    largest = std::max({largest, sum.x, sum.y, sum.z});
  };
  for (int count = 1; count <= 64; ++count) {
    std::vector<glm::dvec3> srgb;
    for (const glm::dvec3& w : spectrum_to_xyz_weights(uniform_wavelengths(count))) {
      srgb.push_back(xyz_to_linear_srgb(w));
    }
    measure(srgb);
  }
  const double hat = largest;
  SkyColourFitOptions coarse;
  coarse.altitudes_m = {0.0, 15000.0};
  coarse.sun_elevations_deg = {-3.0, 2.0, 30.0};
  for (const std::string& name : preset_names()) {
    measure(fitted_linear_srgb_weights(*preset(name), {680.0, 550.0, 440.0}, coarse));
  }
  std::printf("largest colour weight: hat %.4g, with the fitted RGB weights %.4g (bound %.4g)\n",
              hat, largest, env::kMaxColourWeight);
  EXPECT_LT(largest, env::kMaxColourWeight);
}

// The phase-function peak the derivation uses.
TEST(Envelope, PhasePeakBound) {
  const double g = env::kMaxAbsG;
  const double hg = (1.0 + g) / (4.0 * kPi * (1.0 - g) * (1.0 - g));
  const double cs = 3.0 * (1.0 + g) / (4.0 * kPi * (2.0 + g * g) * (1.0 - g) * (1.0 - g));
  EXPECT_LT(hg, env::kMaxPhaseFunction);
  EXPECT_LT(cs, env::kMaxPhaseFunction);
  EXPECT_GT(cs, 0.99 * env::kMaxPhaseFunction);  // the bound is tight, not arbitrary
}

TEST(Envelope, SceneViewAltitude) {
  SceneView view;
  view.projection = glm::perspective(1.0, 1.0, 0.1, 100.0);
  view.sun_direction = glm::dvec3(0.0, 1.0, 0.0);
  for (double altitude : {env::kMinCameraAltitudeM, env::kMaxCameraAltitudeM}) {
    view.camera_altitude_m = altitude;
    EXPECT_TRUE(validate(view, 6360e3).ok())
        << altitude << ": " << validate(view, 6360e3).message();
  }
  view.camera_altitude_m = -0.001;
  EXPECT_TRUE(testing::has_line_with_all(validate(view, 6360e3).message(),
                                         {"view.camera_altitude_m = -0.001", "[0, 1e+09] m"}));
  view.camera_altitude_m = 1.001e9;
  EXPECT_TRUE(testing::has_line_with_all(validate(view, 6360e3).message(),
                                         {"view.camera_altitude_m = 1.001e+09", "[0, 1e+09] m"}));
}

}  // namespace
}  // namespace atmosphere
