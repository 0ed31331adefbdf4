// The transmittance table built on the GPU (gl/passes/transmittance_table_pass.h),
// on both paths (compute shaders and fragment-shader passes, both available on
// llvmpipe): texel for texel against the CPU build (transmittance_table.h, the
// same shared maths compiled as C++), its lookups against the double-precision
// optical depth with the CPU table's own bounds, and what rebuilds it in the
// renderer's GPU atmosphere (not the fog).
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/spectrum.h"
#include "gl/core/gl_api.h"
#include "gl/gpu_atmosphere.h"
#include "gl/passes/transmittance_table_pass.h"
#include "shader_functions.h"
#include "shader_uniforms.h"
#include "support/gpu_support.h"
#include "support/transmittance_error.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

using testing::shared_context;

constexpr double kEps = 5.960464477539063e-8;  // 2^-24, float's unit roundoff

const gl::GlApi& api() {
  static const gl::GlApi loaded = gl::GlApi::load(shared_context().loader()).value();
  shared_context();
  return loaded;
}

const char* path_name(gl::TablePath path) {
  return path == gl::TablePath::kCompute ? "compute" : "fragment";
}

// The table of `params` at `wavelengths` and `options`' size and samples, built
// on the GPU on `path` from an atmosphere block filled as the renderer fills it,
// and read back (its mapping's radii and wavelengths filled in, so that the
// CPU lookups of transmittance_table.h work on it).
TransmittanceTable build_on_gpu(gl::TablePath path, const AtmosphereParams& params,
                                const std::vector<double>& wavelengths,
                                const TransmittanceTableOptions& options) {
  const gl::GlApi& gl = api();
  const shader::AtmosphereUniforms uniforms = make_atmosphere_uniforms(
      params, wavelengths, spectrum_to_xyz_weights(wavelengths), options.width, options.height);
  gl::GlName buffer = gl::make_buffer(gl);
  gl.BindBuffer(GL_UNIFORM_BUFFER, buffer.get());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof uniforms, &uniforms, GL_STATIC_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  const gl::TransmittanceTableShape shape{band_count(static_cast<int>(wavelengths.size())),
                                          options.width, options.height, options.samples};
  Result<gl::TransmittanceTablePass> pass =
      gl::TransmittanceTablePass::create(gl, gl::PassBindings{}, path, shape);
  EXPECT_TRUE(pass.ok()) << pass.message();
  if (!pass) return {};
  pass->build(buffer.get());
  TransmittanceTable table = pass->read();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  table.wavelengths_nm = wavelengths;
  table.bottom_radius_m = uniforms.atmosphere.bottom_radius;
  table.top_radius_m = uniforms.atmosphere.top_radius;
  return table;
}

// The CPU build of the same table, once per (wavelengths, size, samples).
const TransmittanceTable& cpu_table(const std::vector<double>& wavelengths,
                                    const TransmittanceTableOptions& options) {
  static std::map<std::vector<double>, TransmittanceTable> tables;
  std::vector<double> key = wavelengths;
  key.insert(key.end(), {static_cast<double>(options.width), static_cast<double>(options.height),
                         static_cast<double>(options.samples)});
  auto found = tables.find(key);
  if (found == tables.end()) {
    found =
        tables.emplace(key, build_transmittance_table(earth_preset(), wavelengths, options).value())
            .first;
  }
  return found->second;
}

// Texel for texel, GPU against CPU. Both evaluate the same float expressions
// (compute_transmittance_table_texel_column, then get_extinction) in the same
// order, so they differ only where the GPU may round otherwise:
//  - exp(-h / H) in each node's densities: GLSL allows 3 + 2 |x| ulp, with
//    |x| = h / H up to (top - bottom) / H_Mie = 60 km / 1.2 km = 50: 103 ulp;
//    all terms of the sum are positive, so a relative difference of each term
//    is at most the same relative difference of the sum;
//  - the running sum of the 2 (n + 1) nodes (two parts of the ray): once the
//    terms differ, each addition may round the other way, half an ulp of the
//    sum each, 2 (n + 1) / 2 ulp at most;
//  - a dozen roundings of the radius, the weight and the coefficients;
// so |tau_gpu - tau_cpu| <= (103 + (n + 1) + 12) kEps tau; and
//  - the texel's (r, mu) (get_r_mu_from_transmittance_texture_uv: a division
//    and two square roots): if these round differently, the texel is another
//    ray a few ulps away; where the difference exceeds the bound above, it is
//    checked against tau's own change over (r, mu) +- 4 ulps (the CPU's float
//    quadrature at the neighbouring inputs).
struct TexelComparison {
  double max_relative = 0.0;  // max |tau_gpu - tau_cpu| / tau_cpu where tau_cpu > 1e-6
  double max_absolute = 0.0;
  long beyond_rounding = 0;  // texels past the rounding bound (then checked for conditioning)
  long failures = 0;         // texels past both
};

TexelComparison compare_texels(const TransmittanceTable& gpu, const TransmittanceTable& cpu,
                               const std::vector<double>& wavelengths, int samples) {
  TexelComparison c;
  const double relative_bound = (103.0 + (samples + 1) + 12.0) * kEps;
  const std::vector<shader::AtmosphereBand> bands =
      make_atmosphere_bands(earth_preset(), wavelengths);
  const shader::AtmosphereParameters atmosphere = make_atmosphere_parameters(
      earth_preset(), static_cast<int>(bands.size()), cpu.width, cpu.height);
  EXPECT_EQ(gpu.data.size(), cpu.data.size());
  if (gpu.data.size() != cpu.data.size()) return c;
  const std::size_t layer_floats = static_cast<std::size_t>(cpu.width * cpu.height) * 4;
  for (std::size_t i = 0; i < cpu.data.size(); ++i) {
    const double a = gpu.data[i];
    const double b = cpu.data[i];
    const double e = std::abs(a - b);
    c.max_absolute = std::max(c.max_absolute, e);
    if (b > 1e-6) c.max_relative = std::max(c.max_relative, e / b);
    if (!(e <= relative_bound * b) || !std::isfinite(a)) {
      ++c.beyond_rounding;
      // tau's spread over the texel's neighbouring float inputs.
      const std::size_t texel = (i % layer_floats) / 4;
      const auto band = static_cast<std::size_t>(i / layer_floats);
      const auto lane = static_cast<glm::length_t>(i % 4);
      const shader::vec2 centre(
          static_cast<float>(texel % static_cast<std::size_t>(cpu.width)) + 0.5f,
          static_cast<float>(texel / static_cast<std::size_t>(cpu.width)) + 0.5f);
      float r = 0.0f;
      float mu = 0.0f;
      shader::get_r_mu_from_transmittance_texture_uv(
          atmosphere,
          centre / shader::vec2(static_cast<float>(cpu.width), static_cast<float>(cpu.height)), r,
          mu);
      double spread = 0.0;
      for (int dr = -4; dr <= 4; dr += 8) {
        for (int dmu = -4; dmu <= 4; dmu += 4) {
          float rn = r;
          float mun = mu;
          for (int k = 0; k < std::abs(dr); ++k) rn = std::nextafter(rn, dr > 0 ? 1e30f : 0.0f);
          for (int k = 0; k < std::abs(dmu); ++k) mun = std::nextafter(mun, dmu > 0 ? 2.0f : -2.0f);
          rn = std::clamp(rn, atmosphere.bottom_radius, atmosphere.top_radius);
          mun = std::clamp(mun, -1.0f, 1.0f);
          const shader::vec4 tau = shader::get_extinction(
              bands[band], shader::compute_column_density_to_top_atmosphere_boundary(atmosphere, rn,
                                                                                     mun, samples));
          spread = std::max(spread, std::abs(static_cast<double>(tau[lane]) - b));
        }
      }
      if (!(e <= relative_bound * b + spread)) ++c.failures;
    }
  }
  return c;
}

struct Case {
  const char* name;
  std::vector<double> wavelengths;
  TransmittanceTableOptions options;
};

std::vector<Case> cases() {
  TransmittanceTableOptions defaults;  // the CPU build's: 512 x 256, 250 intervals
  TransmittanceTableOptions renderer;  // the renderer's default quality
  const QualitySettings quality;
  renderer.width = quality.transmittance_width;
  renderer.height = quality.transmittance_height;
  renderer.samples = quality.transmittance_samples;
  return {{"rgb, 512x256x250", rgb_wavelengths_nm(), defaults},
          {"24 wavelengths, 512x256x250", uniform_wavelengths(24), defaults},
          {"rgb, renderer's quality", rgb_wavelengths_nm(), renderer},
          {"24 wavelengths, renderer's quality", uniform_wavelengths(24), renderer}};
}

TEST(GpuTransmittanceTable, TexelsAreTheCpuBuildsOnBothPaths) {
  ASSERT_TRUE(api().compute_shaders) << "llvmpipe has compute shaders: " << api().version_string;
  for (const Case& c : cases()) {
    const TransmittanceTable& cpu = cpu_table(c.wavelengths, c.options);
    TransmittanceTable paths[2];
    for (gl::TablePath path : {gl::TablePath::kCompute, gl::TablePath::kFragment}) {
      const TransmittanceTable gpu = build_on_gpu(path, earth_preset(), c.wavelengths, c.options);
      ASSERT_EQ(gpu.width, cpu.width);
      ASSERT_EQ(gpu.height, cpu.height);
      ASSERT_EQ(gpu.layers, cpu.layers);
      const TexelComparison d = compare_texels(gpu, cpu, c.wavelengths, c.options.samples);
      std::printf(
          "%-36s %-8s: max |gpu - cpu| %.2e (relative %.2e); %ld texels past the rounding bound, "
          "%ld past their conditioning\n",
          c.name, path_name(path), d.max_absolute, d.max_relative, d.beyond_rounding, d.failures);
      EXPECT_EQ(d.failures, 0) << c.name << ", " << path_name(path);
      paths[path == gl::TablePath::kCompute ? 0 : 1] = gpu;
    }
    // The unused lanes of the last layer hold 0 on the GPU as on the CPU
    // (checked above: the comparison covers every float of every layer), and
    // the two paths agree as closely with each other.
    const TexelComparison between =
        compare_texels(paths[1], paths[0], c.wavelengths, c.options.samples);
    EXPECT_EQ(between.failures, 0) << c.name << ": fragment against compute";
  }
}

// The lookup error of `table` (earth preset) against the double-precision
// optical depth over rays to the ground or to the top, printed.
testing::TableErrorStats lookup_error(const TransmittanceTable& table, bool ground,
                                      const char* name) {
  testing::TableErrorGrid grid;
  grid.altitudes = 40;
  grid.directions = 200;
  grid.reference_samples = 2048;
  grid.ground_rays = ground;
  grid.sky_rays = !ground;
  const testing::TableErrorStats s = testing::measure_table_error(earth_preset(), table, grid);
  std::printf("%-36s rays to the %-6s: max %.3e mean %.3e beyond conditioning %.3e (%ld)\n", name,
              ground ? "ground" : "top", s.max_relative, s.mean_relative, s.max_beyond_conditioning,
              s.count);
  EXPECT_GT(s.count, 5000);
  return s;
}

// Against the double-precision optical depth (optical_depth.h): the GPU table
// at the CPU build's default size meets the CPU table's own bounds
// (tests/test_transmittance_table.cpp: max 1e-3 relative error of T where T >
// 1e-4, beyond the float conditioning of the inputs for rays to the ground;
// mean 1e-4). The bound is the quadrature's (250 intervals, second order) and
// the bilinear lookup's plus float rounding; the GPU's rounding adds at most
// the texel bound above (~2e-5 relative in tau), below 1e-3 by far.
TEST(GpuTransmittanceTable, LookupErrorMeetsTheCpuTablesBounds) {
  for (const Case& c : cases()) {
    if (c.options.samples != kDefaultTransmittanceSamples) continue;
    const TransmittanceTable gpu =
        build_on_gpu(gl::TablePath::kCompute, earth_preset(), c.wavelengths, c.options);
    for (bool ground : {false, true}) {
      const testing::TableErrorStats s = lookup_error(gpu, ground, c.name);
      EXPECT_LE(s.max_beyond_conditioning, 1e-3) << c.name;
      if (!ground) {
        EXPECT_LE(s.max_relative, 1e-3) << c.name;
      }
      EXPECT_LE(s.mean_relative, 1e-4) << c.name;
    }
  }
}

// The renderer's default table (QualitySettings: 128 x 64, 64 intervals) as
// the sky sees it, against the same double-precision optical depth. No bound
// derives from its quadrature and interpolation as simply as for the CPU
// default, so these are regression guards at the measured worst (rgb / 24
// wavelengths; rays to the top: max 5.7e-3 / 8.8e-3, mean 5.7e-4 / 5.0e-4;
// rays to the ground: beyond conditioning 1.4e-3 / 2.7e-3, mean 3.4e-4 /
// 3.1e-4) times 1.25: 15x the CPU default's max error of T to the top, from a
// table with 1/16 the texels and a quarter of the intervals. What it costs
// the sky is measured in quality.h (atmosphere-compare over the accuracy
// suite).
TEST(GpuTransmittanceTable, RenderersDefaultTableStaysWithinItsRegressionGuards) {
  constexpr double kRegressionMargin = 1.25;
  for (const Case& c : cases()) {
    if (c.options.samples == kDefaultTransmittanceSamples) continue;
    const TransmittanceTable gpu =
        build_on_gpu(gl::TablePath::kCompute, earth_preset(), c.wavelengths, c.options);
    for (bool ground : {false, true}) {
      const testing::TableErrorStats s = lookup_error(gpu, ground, c.name);
      if (ground) {
        EXPECT_LE(s.max_beyond_conditioning, kRegressionMargin * 2.7e-3) << c.name;
        EXPECT_LE(s.mean_relative, kRegressionMargin * 3.4e-4) << c.name;
      } else {
        EXPECT_LE(s.max_relative, kRegressionMargin * 8.8e-3) << c.name;
        EXPECT_LE(s.mean_relative, kRegressionMargin * 5.7e-4) << c.name;
      }
    }
  }
}

// The renderer's GPU atmosphere rebuilds the table only when what it is
// computed from changes: a fog (a GL mode, its colour, or a fog medium) is
// not, so the texels stay bit for bit; the aerosols are.
TEST(GpuTransmittanceTable, AFogChangesNothingInIt) {
  const gl::GlApi& gl = api();
  for (const ColourSettings& colour : {ColourSettings::rgb(), ColourSettings::spectral()}) {
    gl::GpuAtmosphere atmosphere(gl, RendererOptions{});
    const QualitySettings quality;
    AtmosphereParams params = earth_preset();
    RenderReport report;
    ASSERT_TRUE(atmosphere.update(params, colour, quality, true, report).ok());
    EXPECT_TRUE(report.table_built);
    const TransmittanceTable clear = atmosphere.table()->read();
    std::vector<AtmosphereParams> fogs;
    params.fog = FogParams{};
    params.fog->mode = FogMode::kLinear;
    params.fog->start_m = 10.0;
    params.fog->end_m = 5000.0;
    params.fog->colour = glm::dvec3(0.4, 0.5, 0.6);
    fogs.push_back(params);
    params.fog->colour = glm::dvec3(1.0, 0.2, 0.1);
    fogs.push_back(params);
    params.fog->mode = FogMode::kMedium;
    params.fog->extinction_per_m = SpectrumSpec::constant(2e-3);
    params.fog->density = DensityProfile::exponential(100.0);
    fogs.push_back(params);
    for (const AtmosphereParams& foggy : fogs) {
      report = RenderReport{};
      ASSERT_TRUE(atmosphere.update(foggy, colour, quality, true, report).ok());
      EXPECT_FALSE(report.table_built) << report.summary();
      EXPECT_TRUE(report.uniforms_uploaded);
      const TransmittanceTable again = atmosphere.table()->read();
      EXPECT_EQ(again.data, clear.data) << "the fog changed the table";
    }
    report = RenderReport{};
    ASSERT_TRUE(atmosphere.update(earth_hazy_preset(), colour, quality, true, report).ok());
    EXPECT_TRUE(report.table_built) << report.summary();
    EXPECT_NE(atmosphere.table()->read().data, clear.data);
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

// A context without compute shaders gets the fragment path; asking for the
// compute path there is an error that says why.
TEST(GpuTransmittanceTable, PathChoice) {
  gl::GlApi without = api();
  without.compute_shaders = false;
  EXPECT_EQ(gl::choose_table_path(without, TableBuild::kAuto).value(), gl::TablePath::kFragment);
  EXPECT_EQ(gl::choose_table_path(api(), TableBuild::kAuto).value(), gl::TablePath::kCompute);
  EXPECT_EQ(gl::choose_table_path(api(), TableBuild::kFragmentShader).value(),
            gl::TablePath::kFragment);
  const Result<gl::TablePath> refused = gl::choose_table_path(without, TableBuild::kComputeShader);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("4.3"), std::string::npos) << refused.message();
}

}  // namespace
}  // namespace atmosphere
