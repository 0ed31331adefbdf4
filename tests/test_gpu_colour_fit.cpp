// The RGB mode's colour fit with its training spectra marched on the GPU
// (gl/passes/colour_fit_pass.h), on both table paths, against its CPU twin
// (marched_spectra.h, the same march compiled as C++, and the same fit):
// every training ray's XYZ and radiance samples, and the fitted weights'
// colours.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/rgb_weights.h"
#include "gl/core/gl_api.h"
#include "gl/passes/colour_fit_pass.h"
#include "marched_spectra.h"
#include "sky_colour_fit.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::shared_context;

const gl::GlApi& api() {
  static const gl::GlApi loaded = gl::GlApi::load(shared_context().loader()).value();
  shared_context();
  return loaded;
}

// The training rays' outputs from the CPU twin: the fit's samples (one group
// of three) and the full spectrum's XYZ (one group of its 48 wavelengths).
std::vector<SkyColourTrainingSpectrum> cpu_spectra(const AtmosphereParams& params,
                                                   const std::vector<SkyColourTrainingRay>& rays,
                                                   const SkyColourFitOptions& options) {
  std::vector<MarchedGroup> groups = radiance_groups(rgb_wavelengths_nm());
  MarchedGroup full;
  full.wavelengths_nm = options.reference_wavelengths_nm;
  full.weights = spectrum_to_xyz_weights(full.wavelengths_nm);
  groups.push_back(full);
  MarchedSpectraOptions march;
  march.view_samples = options.view_samples;
  march.table_width = options.table_width;
  march.table_height = options.table_height;
  march.table_samples = options.table_samples;
  const MarchedSpectra marched(params, groups, march);
  std::vector<SkyColourTrainingSpectrum> out;
  for (const SkyColourTrainingRay& ray : rays) {
    const std::vector<glm::dvec3> l =
        marched.radiance(ray.altitude_m, ray.direction, ray.sun, ray.sun_disk());
    SkyColourTrainingSpectrum s;
    s.samples = {l[0].x, l[0].y, l[0].z};
    s.xyz = l[1];
    out.push_back(s);
  }
  return out;
}

// The march on the GPU and on the CPU, for the same float inputs (the rays'
// directions, radii and altitudes rounded to float the same way) and the same
// table texels (the GPU table equals the CPU's to ~1e-5 relative,
// test_gpu_transmittance_table): tests/test_gpu_shader_functions.cpp bounds
// one band's view march at 2e-3 relative (the sun's visible fraction near the
// planet's shadow amplifies its rounding; measured 7e-4) and a sum of bands
// is bounded as each band is; spectra darker than 1e-6 of the brightest (deep
// in the planet's shadow, below the fit's own cut of 1e-7) get that floor.
TEST(GpuColourFit, TrainingSpectraAreTheCpuMarchs) {
  const SkyColourFitOptions options;
  for (gl::TablePath path : {gl::TablePath::kCompute, gl::TablePath::kFragment}) {
    Result<gl::ColourFitPass> pass = gl::ColourFitPass::create(api(), {}, path, options);
    ASSERT_TRUE(pass.ok()) << pass.message();
    for (const char* name : {"earth", "earth-hazy"}) {
      const AtmosphereParams params = *preset(name);
      bool built = false;
      Result<SkyColourFit> fit = pass->fit(params, rgb_wavelengths_nm(), built);
      ASSERT_TRUE(fit.ok()) << fit.message();
      EXPECT_EQ(api().GetError(), static_cast<GLenum>(GL_NO_ERROR));
      const std::vector<SkyColourTrainingSpectrum>& gpu = pass->spectra();
      const std::vector<SkyColourTrainingSpectrum> cpu = cpu_spectra(params, pass->rays(), options);
      ASSERT_EQ(gpu.size(), cpu.size());
      double brightest = 0.0;
      glm::dvec3 brightest_samples(0.0);
      for (const SkyColourTrainingSpectrum& s : cpu) {
        brightest = std::max(brightest, s.xyz.y);
        for (int i = 0; i < 3; ++i) {
          brightest_samples[i] = std::max(brightest_samples[i], s.samples[static_cast<size_t>(i)]);
        }
      }
      double worst = 0.0;
      for (size_t t = 0; t < cpu.size(); ++t) {
        for (int c = 0; c < 3; ++c) {
          const double x = cpu[t].xyz[c];
          const double e = std::abs(gpu[t].xyz[c] - x) / (std::abs(x) + 1e-6 * brightest);
          worst = std::max(worst, e);
          ASSERT_LE(e, 2e-3) << name << " ray " << t << " XYZ " << c << ": " << gpu[t].xyz[c]
                             << " vs " << x;
          const double l = cpu[t].samples[static_cast<size_t>(c)];
          const double el = std::abs(gpu[t].samples[static_cast<size_t>(c)] - l) /
                            (std::abs(l) + 1e-6 * brightest_samples[c]);
          worst = std::max(worst, el);
          ASSERT_LE(el, 2e-3) << name << " ray " << t << " sample " << c;
        }
      }
      std::printf("%-9s %-10s %zu rays: worst relative difference of XYZ and samples %.2e\n",
                  path == gl::TablePath::kCompute ? "compute" : "fragment", name, gpu.size(),
                  worst);
    }
  }
}

// The fits from the two: both convert every training spectrum to the same
// XYZ, to the spectra's own agreement (2e-3 of Y, above; the fit is linear in
// its training data through a well-conditioned weighted average of 600+
// spectra), and they use the same spectra (the disk and luminance cuts agree
// but for spectra within that rounding of the cut).
TEST(GpuColourFit, WeightsAreTheCpuFits) {
  Result<gl::ColourFitPass> pass =
      gl::ColourFitPass::create(api(), {}, gl::choose_table_path(api(), TableBuild::kAuto).value());
  ASSERT_TRUE(pass.ok()) << pass.message();
  for (const char* name : {"earth", "earth-hazy", "earth-rayleigh-only"}) {
    const AtmosphereParams params = *preset(name);
    bool built = false;
    const Result<SkyColourFit> gpu = pass->fit(params, rgb_wavelengths_nm(), built);
    ASSERT_TRUE(gpu.ok()) << gpu.message();
    const SkyColourFit cpu = fit_sky_xyz_weights(params, rgb_wavelengths_nm());
    EXPECT_NEAR(gpu->training_spectra, cpu.training_spectra, 2) << name;
    double worst = 0.0;
    for (const SkyColourTrainingSpectrum& s : pass->spectra()) {
      if (!(s.xyz.y > 0.0)) continue;
      glm::dvec3 a(0.0);
      glm::dvec3 b(0.0);
      for (size_t i = 0; i < 3; ++i) {
        a += gpu->xyz_weights[i] * s.samples[i];
        b += cpu.xyz_weights[i] * s.samples[i];
      }
      const glm::dvec3 d = glm::abs(a - b) / s.xyz.y;
      worst = std::max({worst, d.x, d.y, d.z});
    }
    std::printf("%-19s gpu fit %.1f ms, cpu fit %.1f ms; colours differ by %.2e of Y at worst\n",
                name, 1e3 * gpu->seconds, 1e3 * cpu.seconds, worst);
    EXPECT_LE(worst, 2e-3) << name;
    EXPECT_NEAR(gpu->mean_relative_error, cpu.mean_relative_error, 2e-3) << name;
  }
}

// More than three wavelengths are the CPU's to fit.
TEST(GpuColourFit, HandlesTheRgbModesWavelengths) {
  EXPECT_TRUE(gl::ColourFitPass::handles(rgb_wavelengths_nm()));
  EXPECT_TRUE(gl::ColourFitPass::handles({550.0}));
  EXPECT_FALSE(gl::ColourFitPass::handles(uniform_wavelengths(4)));
  EXPECT_FALSE(gl::ColourFitPass::handles({}));
}

}  // namespace
}  // namespace atmosphere
