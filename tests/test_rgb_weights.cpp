// The RGB mode's colour conversion (rgb_weights.h: XYZ weights for the 680, 550
// and 440 nm radiance samples, fitted to the atmosphere's own spectra) against the
// full spectrum: the XYZ of the reference integrator's 48 wavelengths, over many
// reference spectra per preset (earth, earth-hazy, earth-rayleigh-only): sun
// elevations -4..90 deg, the camera from the ground to 100 km, views over the whole
// sphere, and the sun disk. The test views, altitudes, sun elevations and
// quadrature are not those the fit is trained on. The error is the conversion's
// alone (the same spectrum is converted both ways): relative luminance error and
// CIEDE2000, with each colour tone-mapped so that the full spectrum's luminance
// maps to 1/2 (the convention of image_compare.h, per spectrum). The piecewise-
// linear (hat) weights of spectrum_to_xyz_weights, which the RGB mode used before,
// are measured on the same spectra. Also measured and printed: the same fit for
// the spectral mode's uniform wavelengths (8..24).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "atmosphere/rgb_weights.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

// Below this luminance (cd m^-2) a spectrum is left out, as image_compare.h's
// luminance floor leaves such pixels out of the relative error in effect.
constexpr double kLuminanceFloor = 1e-2;
const std::vector<int> kSpectralCounts = {8, 12, 16, 24};

struct TestSpectrum {
  std::vector<double> radiance;  // at TestSet::wavelengths_nm
  glm::dvec3 xyz;                // of the 48 reference wavelengths
  bool day = false;              // sun at 10 deg or higher
};

struct TestSet {
  std::vector<double> wavelengths_nm;  // the 48, then any others traced
  std::vector<TestSpectrum> spectra;
  double seconds = 0.0;
};

// The spectra of one preset, at the 48 reference wavelengths plus the RGB and
// spectral-mode wavelengths, computed once per test binary.
const TestSet& test_set(const std::string& name) {
  static std::map<std::string, TestSet> sets;
  auto found = sets.find(name);
  if (found != sets.end()) return found->second;
  const auto begin = std::chrono::steady_clock::now();
  const AtmosphereParams params = *preset(name);
  TestSet set;
  set.wavelengths_nm = uniform_wavelengths(48);
  std::vector<double> extra = rgb_wavelengths_nm();
  for (int count : kSpectralCounts) {
    for (double nm : uniform_wavelengths(count)) extra.push_back(nm);
  }
  for (double nm : extra) {
    if (std::find(set.wavelengths_nm.begin(), set.wavelengths_nm.end(), nm) ==
        set.wavelengths_nm.end()) {
      set.wavelengths_nm.push_back(nm);
    }
  }
  ReferenceOptions options;
  options.wavelengths_nm = set.wavelengths_nm;
  options.view_samples = 64;  // the fit trains on the march, at 32
  options.shadow_samples = 32;
  const ReferenceIntegrator reference(params, options);
  const std::vector<glm::dvec3> xyz_weights = spectrum_to_xyz_weights(uniform_wavelengths(48));
  auto add = [&](const std::vector<double>& radiance, bool day) {
    TestSpectrum s;
    s.radiance = radiance;
    s.xyz = glm::dvec3(0.0);
    for (size_t j = 0; j < xyz_weights.size(); ++j) s.xyz += xyz_weights[j] * radiance[j];
    s.day = day;
    if (s.xyz.y >= kLuminanceFloor) set.spectra.push_back(std::move(s));
  };
  for (double altitude : {0.0, 1000.0, 10000.0, 60000.0, 100000.0}) {
    const glm::dvec3 position(0.0, 0.0, params.bottom_radius_m + altitude);
    for (double elevation :
         {-4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0, 7.0, 10.0, 20.0, 30.0, 45.0, 60.0, 90.0}) {
      const glm::dvec3 sun = direction_from_angles(elevation * kPi / 180.0, 0.3);
      const bool day = elevation >= 10.0;
      for (int e = 0; e < 12; ++e) {
        // Elevations from -87 to 88 deg (the horizon within 2 deg), azimuths
        // 0.3 + 0 .. 150 deg from the sun's.
        const double view_elevation = kPi * ((e + 0.7) / 12.0 - 0.5);
        for (int a = 0; a < 4; ++a) {
          const double view_azimuth = 0.3 + kPi * a / 3.6;
          add(reference.trace(position, direction_from_angles(view_elevation, view_azimuth), sun)
                  .radiance,
              day);
        }
      }
      const RayResult ray = reference.trace(position, sun, sun);
      std::vector<double> disk = ray.radiance;
      for (size_t i = 0; i < disk.size(); ++i) disk[i] += ray.sun_radiance[i];
      add(disk, day);
    }
  }
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return sets.emplace(name, std::move(set)).first->second;
}

struct Stats {
  int count = 0;
  double mean_y = 0.0, p99_y = 0.0, max_y = 0.0;
  double mean_de = 0.0, p99_de = 0.0, max_de = 0.0;
};

// The conversion `weights` (XYZ per radiance sample at `wavelengths_nm`) on the
// day (sun >= 10 deg) or twilight spectra of `set`.
Stats measure(const TestSet& set, const std::vector<double>& wavelengths_nm,
              const std::vector<glm::dvec3>& weights, bool day) {
  std::vector<size_t> index;
  for (double nm : wavelengths_nm) {
    index.push_back(
        static_cast<size_t>(std::find(set.wavelengths_nm.begin(), set.wavelengths_nm.end(), nm) -
                            set.wavelengths_nm.begin()));
  }
  const glm::dvec3 white = d65_white_xyz();
  std::vector<double> ey, de;
  for (const TestSpectrum& s : set.spectra) {
    if (s.day != day) continue;
    glm::dvec3 xyz(0.0);
    for (size_t i = 0; i < index.size(); ++i) xyz += weights[i] * s.radiance[index[i]];
    ey.push_back(std::abs(xyz.y - s.xyz.y) / s.xyz.y);
    const double exposure = std::log(2.0) / s.xyz.y;
    auto lab = [&](const glm::dvec3& c) {
      return xyz_to_lab(linear_srgb_to_xyz(tone_map(xyz_to_linear_srgb(c), exposure)), white);
    };
    de.push_back(ciede2000(lab(s.xyz), lab(xyz)));
  }
  Stats st;
  st.count = static_cast<int>(ey.size());
  if (ey.empty()) return st;
  for (size_t k = 0; k < ey.size(); ++k) {
    st.mean_y += ey[k] / static_cast<double>(ey.size());
    st.mean_de += de[k] / static_cast<double>(de.size());
  }
  st.p99_y = quantile(ey, 0.99);
  st.p99_de = quantile(de, 0.99);
  st.max_y = *std::max_element(ey.begin(), ey.end());
  st.max_de = *std::max_element(de.begin(), de.end());
  return st;
}

// spectrum_to_xyz_weights for wavelengths in any order.
std::vector<glm::dvec3> hat_weights(const std::vector<double>& wavelengths_nm) {
  std::vector<double> sorted = wavelengths_nm;
  std::sort(sorted.begin(), sorted.end());
  const std::vector<glm::dvec3> w = spectrum_to_xyz_weights(sorted);
  std::vector<glm::dvec3> out;
  for (double nm : wavelengths_nm) {
    out.push_back(
        w[static_cast<size_t>(std::find(sorted.begin(), sorted.end(), nm) - sorted.begin())]);
  }
  return out;
}

void print(const char* preset_name, const char* regime, const char* method, const Stats& s) {
  std::printf("%-19s %-8s %-14s %5d | %7.3f %7.3f %7.2f | %6.2f %6.2f %6.2f\n", preset_name, regime,
              method, s.count, 100 * s.mean_y, 100 * s.p99_y, 100 * s.max_y, s.mean_de, s.p99_de,
              s.max_de);
}

void print_header() {
  std::printf("%-19s %-8s %-14s %5s | %7s %7s %7s | %6s %6s %6s\n", "preset", "sun", "weights", "n",
              "mean%", "p99%", "max%", "dE", "p99dE", "maxdE");
}

// Measured with the fitted weights (default options; the hat weights' values are
// printed beside them); "twilight" is the sun at -4..7 deg, "day" at 10..90 deg:
// luminance error mean / p99 / max, CIEDE2000 mean / p99 / max. These are
// regression bounds, not derived ones: the measured values times
// kRegressionMargin (re-measured when the fit began training on the renderer's
// own march instead of the reference: every value moved by under 2%). The
// computation is deterministic (no GPU), so the margin covers changes to what
// the fit is trained on, not noise:
// halving the training quadrature moves these statistics by up to ~10%
// (FitIsInsensitiveToItsTrainingQuadrature bounds that at 15%), and 1.25 leaves
// room beyond it for the reference integrator's own quadrature defaults.
struct Bound {
  const char* preset_name;
  bool day;
  double mean_y, p99_y, max_y, mean_de, p99_de, max_de;
};
const Bound kMeasured[] = {
    {"earth", false, 0.0078, 0.042, 0.154, 3.82, 9.37, 10.6},
    {"earth", true, 0.0028, 0.0075, 0.0090, 1.39, 4.27, 4.49},
    {"earth-hazy", false, 0.0075, 0.027, 0.143, 3.88, 10.4, 12.7},
    {"earth-hazy", true, 0.0026, 0.0069, 0.0091, 1.35, 4.61, 4.61},
    {"earth-rayleigh-only", false, 0.0047, 0.119, 0.358, 0.84, 7.73, 10.9},
    {"earth-rayleigh-only", true, 0.00047, 0.00125, 0.00125, 0.45, 1.85, 2.10},
};
constexpr double kRegressionMargin = 1.25;

TEST(RgbWeights, FittedWeightsStayWithinTheirRegressionBounds) {
  print_header();
  for (const Bound& bound : kMeasured) {
    const AtmosphereParams params = *preset(bound.preset_name);
    const TestSet& set = test_set(bound.preset_name);
    const std::vector<double> rgb = rgb_wavelengths_nm();
    const SkyColourFit fit = fit_sky_xyz_weights(params, rgb);
    const Stats hat = measure(set, rgb, hat_weights(rgb), bound.day);
    const Stats fitted = measure(set, rgb, fit.xyz_weights, bound.day);
    const char* regime = bound.day ? "day" : "twilight";
    SkyColourFitOptions squares;
    squares.robust_iterations = 0;
    const Stats l2 =
        measure(set, rgb, fit_sky_xyz_weights(params, rgb, squares).xyz_weights, bound.day);
    print(bound.preset_name, regime, "hat", hat);
    print(bound.preset_name, regime, "fitted (L2)", l2);
    print(bound.preset_name, regime, "fitted", fitted);
    ASSERT_GT(fitted.count, 100);
    EXPECT_LE(fitted.mean_y, kRegressionMargin * bound.mean_y)
        << bound.preset_name << " " << regime;
    EXPECT_LE(fitted.p99_y, kRegressionMargin * bound.p99_y) << bound.preset_name << " " << regime;
    EXPECT_LE(fitted.max_y, kRegressionMargin * bound.max_y) << bound.preset_name << " " << regime;
    EXPECT_LE(fitted.mean_de, kRegressionMargin * bound.mean_de)
        << bound.preset_name << " " << regime;
    EXPECT_LE(fitted.p99_de, kRegressionMargin * bound.p99_de)
        << bound.preset_name << " " << regime;
    EXPECT_LE(fitted.max_de, kRegressionMargin * bound.max_de)
        << bound.preset_name << " " << regime;
    // Much better than the hat reconstruction in luminance, and no worse in colour.
    EXPECT_LT(fitted.mean_y, hat.mean_y / 3.0) << bound.preset_name << " " << regime;
    EXPECT_LT(fitted.p99_y, hat.p99_y) << bound.preset_name << " " << regime;
    EXPECT_LT(fitted.mean_de, hat.mean_de) << bound.preset_name << " " << regime;
  }
}

// The statistics with weights trained at half the march's intervals (8 of
// the default 16) stay within 15% of the default's (or within 0.05% luminance
// / 0.1 dE00 where they are that small): what the bounds' margin is derived
// from.
TEST(RgbWeights, FitIsInsensitiveToItsTrainingQuadrature) {
  SkyColourFitOptions coarse;
  coarse.view_samples = SkyColourFitOptions{}.view_samples / 2;
  const std::vector<double> rgb = rgb_wavelengths_nm();
  double largest = 0.0;  // relative change, where above the floors
  for (const char* name : {"earth", "earth-hazy", "earth-rayleigh-only"}) {
    const AtmosphereParams params = *preset(name);
    const TestSet& set = test_set(name);
    const SkyColourFit a = fit_sky_xyz_weights(params, rgb);
    const SkyColourFit b = fit_sky_xyz_weights(params, rgb, coarse);
    for (bool day : {false, true}) {
      const Stats sa = measure(set, rgb, a.xyz_weights, day);
      const Stats sb = measure(set, rgb, b.xyz_weights, day);
      auto check = [&](double x, double y, double floor, const char* what) {
        EXPECT_LE(std::abs(x - y), std::max(0.15 * x, floor))
            << name << (day ? " day " : " twilight ") << what << ": " << x << " vs " << y;
        if (x > floor) largest = std::max(largest, std::abs(x - y) / x);
      };
      check(sa.mean_y, sb.mean_y, 5e-4, "mean luminance error");
      check(sa.p99_y, sb.p99_y, 5e-4, "p99 luminance error");
      check(sa.mean_de, sb.mean_de, 0.1, "mean dE00");
      check(sa.p99_de, sb.p99_de, 0.1, "p99 dE00");
    }
  }
  std::printf("largest relative change with half the training quadrature: %.1f%%\n", 100 * largest);
}

// Cost: the CPU fit per atmosphere (training spectra included), printed (the
// renderer marches the training spectra on the GPU instead:
// tests/test_gpu_colour_fit.cpp, bench_gpu_tables).
TEST(RgbWeights, FitCostAndTrainingSet) {
  for (const char* name : {"earth", "earth-hazy", "earth-rayleigh-only"}) {
    const SkyColourFit fit = fit_sky_xyz_weights(*preset(name), rgb_wavelengths_nm());
    std::printf("%-19s fit: %d training spectra, %.1f ms, relative XYZ error mean %.4f, rms %.4f\n",
                name, fit.training_spectra, 1e3 * fit.seconds, fit.mean_relative_error,
                fit.rms_relative_error);
    // 11 sun elevations x 4 altitudes x 9 x 2 views, less the darkest, plus
    // the sun disks: a training set far larger than the 9 weights it fits.
    EXPECT_GT(fit.training_spectra, 600);
    EXPECT_GT(fit.rms_relative_error, 0.0);
    EXPECT_LT(fit.rms_relative_error, 0.1);
  }
}

// The order of the wavelengths is the order of the weights.
TEST(RgbWeights, WeightsFollowTheOrderOfTheWavelengths) {
  const AtmosphereParams params = earth_preset();
  const std::vector<glm::dvec3> a = fit_sky_xyz_weights(params, {680.0, 550.0, 440.0}).xyz_weights;
  const std::vector<glm::dvec3> b = fit_sky_xyz_weights(params, {440.0, 680.0, 550.0}).xyz_weights;
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(a[0][c], b[1][c], 1e-9 * std::abs(a[0][c]));
    EXPECT_NEAR(a[1][c], b[2][c], 1e-9 * std::abs(a[1][c]));
    EXPECT_NEAR(a[2][c], b[0][c], 1e-9 * std::abs(a[2][c]));
  }
  // Linear sRGB weights are the XYZ ones through the matrix.
  const std::vector<glm::dvec3> rgb = fitted_linear_srgb_weights(params, {680.0, 550.0, 440.0});
  for (size_t i = 0; i < 3; ++i) {
    const glm::dvec3 expected = xyz_to_linear_srgb(a[i]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[i][c], expected[c], 1e-9 * glm::length(a[i]));
  }
}

// Without media every spectrum (the sun disk and the lit ground) is the solar
// spectrum times a constant: the fit reproduces its XYZ (to the ridge's 1e-6), and
// the ridge keeps the weights defined although the training spans one direction.
TEST(RgbWeights, AtmosphereWithoutMediaReproducesTheSolarSpectrum) {
  AtmosphereParams params = earth_preset();
  params.rayleigh.reset();
  params.mie.reset();
  params.ozone.reset();
  const std::vector<double> rgb = rgb_wavelengths_nm();
  const SkyColourFit fit = fit_sky_xyz_weights(params, rgb);
  EXPECT_GT(fit.training_spectra, 0);
  const std::vector<double> full = uniform_wavelengths(48);
  const std::vector<double> e_full = params.solar_irradiance.sample(full);
  const std::vector<double> e_rgb = params.solar_irradiance.sample(rgb);
  const glm::dvec3 expected = spectrum_to_xyz(spectrum_to_xyz_weights(full), e_full);
  const glm::dvec3 xyz = spectrum_to_xyz(fit.xyz_weights, e_rgb);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[c], expected[c], 1e-4 * expected.y);
  for (const glm::dvec3& w : fit.xyz_weights) {
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(w[c]));
  }
}

// Finding for the spectral mode (printed, not used by the renderer): the same fit
// at N uniform wavelengths against the hat weights spectrum_to_xyz_weights(N).
TEST(RgbWeights, SpectralModeFindings) {
  print_header();
  for (const char* name : {"earth", "earth-hazy", "earth-rayleigh-only"}) {
    const AtmosphereParams params = *preset(name);
    const TestSet& set = test_set(name);
    for (int count : kSpectralCounts) {
      const std::vector<double> nm = uniform_wavelengths(count);
      const SkyColourFit fit = fit_sky_xyz_weights(params, nm);
      char hat_label[32], fit_label[32];
      std::snprintf(hat_label, sizeof hat_label, "hat N=%d", count);
      std::snprintf(fit_label, sizeof fit_label, "fitted N=%d", count);
      for (bool day : {false, true}) {
        const Stats hat = measure(set, nm, spectrum_to_xyz_weights(nm), day);
        const Stats fitted = measure(set, nm, fit.xyz_weights, day);
        print(name, day ? "day" : "twilight", hat_label, hat);
        print(name, day ? "day" : "twilight", fit_label, fitted);
        EXPECT_LT(fitted.mean_y, hat.mean_y) << name << " " << count;
      }
    }
  }
}

}  // namespace
}  // namespace atmosphere
