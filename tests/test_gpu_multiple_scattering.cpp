// Multiple scattering on the GPU: the multiple-scattering table
// (gl/passes/multiple_scattering_pass.h) texel for texel against its CPU twin
// (multiple_scattering_table.h, the same shared maths compiled as C++), what
// rebuilds it, and the renderer's sky with it against the reference: the
// reference integrator's single scattering plus the path tracer's orders 2 and
// up (path_tracer.h). atmosphere-compare --scattering-orders all runs the same
// comparison at any size (README: multiple scattering).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"
#include "atmosphere/path_tracer.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "gl/gpu_atmosphere.h"
#include "multiple_scattering_table.h"
#include "shader_functions.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

constexpr double kEps = 5.960464477539063e-8;  // 2^-24, float's unit roundoff

const gl::GlApi& api() {
  static const gl::GlApi loaded = gl::GlApi::load(shared_context().loader()).value();
  shared_context();
  return loaded;
}

AtmosphereParams with_height_fog() {
  AtmosphereParams p = earth_preset();
  p.fog =
      load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/height-fog.json").value();
  return p;
}

// Every float of the GPU table against the CPU twin's. Both sum, in float, the
// contributions of zenith x azimuth x samples nodes per texel, each a
// transmittance exp(-tau) times positive terms, tau itself a sum of as many
// terms: each side rounds by at most n eps (1 + tau_max) of the texel (n the
// node count, tau_max the largest optical depth, taken as the transmittance
// table's largest plus the fog's along the same ray; exp's relative error
// is tau's absolute one). The bound is twice that (both sides), on the texel
// or, for texels far below their layer's largest (the planet's shadow), on
// a thousandth of that largest. (The texels store ln Psi, whose float
// rounding, eps |ln Psi| <= 80 eps relative, is far below that.)
TEST(GpuMultipleScattering, TableIsItsCpuTwins) {
  const gl::GlApi& gl = api();
  QualitySettings q;
  const double n = static_cast<double>(q.multiple_scattering_zenith_directions) *
                   q.multiple_scattering_azimuth_directions * q.multiple_scattering_samples;
  for (const auto& [name, params] :
       {std::pair{"earth", earth_preset()}, std::pair{"earth-hazy", earth_hazy_preset()},
        std::pair{"earth + height fog", with_height_fog()}}) {
    gl::GpuAtmosphere atmosphere(gl, RendererOptions{});
    RenderReport report;
    ASSERT_TRUE(atmosphere.update(params, ColourSettings::spectral(8), q, true, report).ok());
    ASSERT_TRUE(atmosphere.update_multiple_scattering(q, report).ok());
    EXPECT_TRUE(report.multiple_scattering_built);
    // The first half of the layers holds ln Psi (multiple_scattering.glsl),
    // compared as values; the second half the anisotropy k, compared where
    // its texel's Psi is above the floor below (elsewhere k is the ratio of
    // two sums that round to nothing).
    const std::vector<float> gpu_texels = atmosphere.multiple_scattering()->read();
    const TransmittanceTable t = atmosphere.table()->read();
    shader::sampler2DArray transmittance;
    transmittance.data = t.data.data();
    transmittance.width = t.width;
    transmittance.height = t.height;
    transmittance.layers = t.layers;
    shader::AtmosphereUniforms u = atmosphere.uniforms();
    const MultipleScatteringTable cpu = build_multiple_scattering_table(u, transmittance, q);
    ASSERT_EQ(gpu_texels.size(), cpu.data.size());
    double tau_max = 0.0;
    for (float tau : t.data) tau_max = std::max(tau_max, static_cast<double>(tau));
    if (params.fog) {
      // Its column along the ground's horizon ray to the top, by the reference's quadrature.
      const ColumnDensity c = column_density_to_boundary(params, params.bottom_radius_m, 0.0);
      tau_max += c.fog_m * fog_max_extinction_per_m(*params.fog);
    }
    const double bound = 2.0 * n * kEps * (1.0 + tau_max);
    const auto decode = [](float l) {
      return l <= shader::kMinMultipleScatteringLog + 1.0f ? 0.0 : std::exp(static_cast<double>(l));
    };
    const int bands = cpu.layers / 2;
    const std::size_t per_layer = cpu.data.size() / static_cast<std::size_t>(cpu.layers);
    double worst = 0.0;
    long failures = 0;
    for (int layer = 0; layer < bands; ++layer) {
      const std::size_t first = static_cast<std::size_t>(layer) * per_layer;
      double largest = 0.0;
      for (std::size_t i = first; i < first + per_layer; ++i) {
        largest = std::max(largest, decode(cpu.data[i]));
      }
      const double floor = 1e-3 * largest;
      for (std::size_t i = first; i < first + per_layer; ++i) {
        const double c = decode(cpu.data[i]);
        const double g = decode(gpu_texels[i]);
        ASSERT_TRUE(std::isfinite(g)) << name << " texel float " << i << ": " << g;
        double relative = std::abs(g - c) / std::max(c, floor);
        if (c > floor) {
          const std::size_t a = i + static_cast<std::size_t>(bands) * per_layer;  // its k
          const double k = cpu.data[a];
          relative = std::max(relative, std::abs(gpu_texels[a] - k) / std::max(std::abs(k), 1e-30));
        }
        worst = std::max(worst, relative);
        if (relative > bound) ++failures;
      }
    }
    std::printf(
        "%-20s max |gpu - cpu| / texel %.2e (bound %.2e, tau_max %.1f); CPU build %.0f ms\n", name,
        worst, bound, tau_max, 1e3 * cpu.build_seconds);
    EXPECT_EQ(failures, 0) << name;
  }
}

// The table is built when a draw first asks for multiple scattering, rebuilt
// when what it reads changes (the ground's albedo, a fog medium, its phase
// function), and not for what it does not read (a GL fog mode) or for a draw
// without multiple scattering.
TEST(GpuMultipleScattering, RebuiltOnlyWhenItsInputsChange) {
  Result<SkyRenderer> r = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(r.ok()) << r.message();
  SkyRenderer& renderer = r.value();
  const SkyView view = make_view(CameraModel::kFisheye, 8, 8, 0.0, 30.0);
  ASSERT_TRUE(render_view(renderer, view, testing::single_scattering_draw()).ok());
  EXPECT_FALSE(renderer.last_report().multiple_scattering_built);
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_TRUE(renderer.last_report().multiple_scattering_built);
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_FALSE(renderer.last_report().multiple_scattering_built);
  AtmosphereParams params = earth_preset();
  params.fog = load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/exp.json").value();
  ASSERT_TRUE(renderer.set_atmosphere(params).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_FALSE(renderer.last_report().multiple_scattering_built) << "a GL fog mode";
  params.ground_albedo = SpectrumSpec::constant(0.3);
  ASSERT_TRUE(renderer.set_atmosphere(params).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_TRUE(renderer.last_report().multiple_scattering_built) << "the ground's albedo";
  params = with_height_fog();
  ASSERT_TRUE(renderer.set_atmosphere(params).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_TRUE(renderer.last_report().multiple_scattering_built) << "a fog medium";
  params.fog->g = params.fog->g + 0.1;
  ASSERT_TRUE(renderer.set_atmosphere(params).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_TRUE(renderer.last_report().multiple_scattering_built) << "the fog's phase function";
}

// The reference for multiple scattering: the reference integrator's single
// scattering plus the path tracer's orders 2 and up (16 wavelengths, 1024
// paths per wavelength per pixel), and the noise of that sum: the p99 over the
// pixels of the path tracer's standard error relative to the total luminance.
struct MultipleScatteringReference {
  Image image;
  double share = 0.0;      // orders >= 2 over all, of the summed luminance
  double p99_noise = 0.0;  // relative
};

MultipleScatteringReference reference_with_path_tracer(const AtmosphereParams& params,
                                                       const SkyView& view) {
  ReferenceOptions reference_options;
  reference_options.wavelengths_nm = uniform_wavelengths(16);
  PathTracerOptions tracer_options;
  tracer_options.samples = 1024;
  tracer_options.min_order = 2;
  tracer_options.sun_disk = false;
  MultipleScatteringReference out;
  out.image = ReferenceIntegrator(params, reference_options).render(view);
  const PathTracer::Rendered ms = PathTracer(params, tracer_options).render(view);
  double total = 0.0, part = 0.0;
  std::vector<double> noise;
  for (std::size_t i = 0; i < out.image.pixels.size(); ++i) {
    out.image.pixels[i] += glm::vec4(glm::vec3(ms.image.pixels[i]), 0.0f);
    const double l = luminance_of_linear_srgb(glm::dvec3(out.image.pixels[i]));
    total += l;
    part += luminance_of_linear_srgb(glm::dvec3(ms.image.pixels[i]));
    if (l > 0.0) {
      noise.push_back(luminance_of_linear_srgb(glm::dvec3(ms.standard_error.pixels[i])) / l);
    }
  }
  if (!noise.empty()) {
    std::sort(noise.begin(), noise.end());
    out.p99_noise = noise[static_cast<std::size_t>(0.99 * static_cast<double>(noise.size() - 1))];
  }
  out.share = total > 0.0 ? part / total : 0.0;
  return out;
}

// The sky with multiple scattering (the default table) against that
// reference, for the earth preset: from the ground (sun 30 and 2 deg), from
// 10 km and looking down from 100 km. The targets, mean <= 2 % and
// p99 <= 5 %, bound the mean as they are and the p99 plus twice the
// reference's own p99 noise, which adds to the measured error. The iterated
// table must beat Hillaire's alone (multiple_scattering_iterations 0) on
// every view. atmosphere-compare --scattering-orders all prints the same for
// the whole suite (README: multiple scattering).
TEST(GpuMultipleScattering, SkyAgainstTheReferencePlusThePathTracer) {
  const AtmosphereParams params = earth_preset();
  Result<SkyRenderer> iterated = SkyRenderer::create(shared_context().loader());
  Result<SkyRenderer> hillaire = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(iterated.ok() && hillaire.ok()) << iterated.message() << hillaire.message();
  QualitySettings q;
  q.multiple_scattering_iterations = 0;
  ASSERT_TRUE(hillaire.value().set_quality(q).ok());
  struct Case {
    CameraModel camera;
    double altitude_m;
    double sun_deg;
  };
  std::printf("%-9s %7s %5s | %7s %7s %7s | %-15s | %8s %9s\n", "camera", "alt_m", "sun", "mean%",
              "p99%", "p99dE", "Hillaire mean/p99", "ms_share", "p99_noise");
  for (const Case& c :
       {Case{CameraModel::kFisheye, 0.0, 30.0}, Case{CameraModel::kFisheye, 0.0, 2.0},
        Case{CameraModel::kFisheye, 10000.0, 30.0}, Case{CameraModel::kEquirect, 100000.0, 30.0}}) {
    const SkyView view = c.camera == CameraModel::kEquirect
                             ? make_view(c.camera, 16, 8, c.altitude_m, c.sun_deg, 30.0)
                             : make_view(c.camera, 16, 16, c.altitude_m, c.sun_deg, 30.0);
    const MultipleScatteringReference expected = reference_with_path_tracer(params, view);
    Result<Image> actual = render_view(iterated.value(), view);
    Result<Image> alone = render_view(hillaire.value(), view);
    ASSERT_TRUE(actual.ok() && alone.ok()) << actual.message() << alone.message();
    const ImageDifference d = compare_images(*actual, expected.image);
    const ImageDifference h = compare_images(*alone, expected.image);
    char what[64];
    std::snprintf(what, sizeof what, "%s %.0f m, sun %.0f deg",
                  c.camera == CameraModel::kEquirect ? "equirect" : "fisheye", c.altitude_m,
                  c.sun_deg);
    std::printf("%-9s %7.0f %5.1f | %7.3f %7.3f %7.3f | %6.3f / %6.3f | %7.2f%% %8.3f%%\n",
                c.camera == CameraModel::kEquirect ? "equirect" : "fisheye", c.altitude_m,
                c.sun_deg, 100 * d.mean_relative_luminance_error,
                100 * d.p99_relative_luminance_error, d.p99_delta_e2000,
                100 * h.mean_relative_luminance_error, 100 * h.p99_relative_luminance_error,
                100 * expected.share, 100 * expected.p99_noise);
    EXPECT_GT(expected.share, 0.05) << what << ": multiple scattering adds over 5 %";
    EXPECT_LE(d.mean_relative_luminance_error, 0.02) << what;
    EXPECT_LE(d.p99_relative_luminance_error, 0.05 + 2.0 * expected.p99_noise) << what;
    EXPECT_LT(d.mean_relative_luminance_error, h.mean_relative_luminance_error) << what;
  }
}

}  // namespace
}  // namespace atmosphere
