// CPU vs GPU: the shared maths of shaders/shared/*.glsl evaluated by the GPU (a
// test fragment shader, one input per texel, results in an RGBA32F target) and by
// its C++ compilation (shader_functions.h) on bit-identical float inputs (read by
// texelFetch from a float texture), through one switch of test cases that both
// compile (evaluate_test_function in tests/support/shader_test_functions.glsl),
// with the atmosphere uploaded as the passes get it: the std140 uniform block
// filled from its C++ twin. Both run the same function bodies in float, so they
// differ only by the rounding of the built-ins (sqrt, exp, pow, asin are not
// correctly rounded on either side) and by how the compilers contract a*b+c into
// fused multiply-adds. The bounds are therefore float tolerances: a few units of
// 2^-24 relative to each quantity's natural scale, scaled by how many rounded
// operations feed it (see each check).
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"
#include "gl/core/shader_library.h"
#include "support/gpu_support.h"
#include "support/shader_test_functions.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;
using testing::shared_context;

constexpr double kEps = 0x1p-24;  // float unit roundoff
constexpr int kWidth = 64;

const char kTestShader[] = R"glsl(#version 330 core
#include "uniforms.glsl"
#include "shader_test_functions.glsl"
uniform sampler2D u_inputs;   // (r, mu, mu_s, nu) per texel
uniform sampler2D u_inputs2;  // (d, unused...) per texel
uniform int u_function;
out vec4 result;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  result = evaluate_test_function(u_function, u_transmittance, texelFetch(u_inputs, p, 0),
                                  texelFetch(u_inputs2, p, 0));
}
)glsl";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The atmospheres the functions run with: earth alone, with a height fog (the
// fog medium, an exponential profile of 200 m, lit by the sun and an ambient
// radiance, from 20 m on), and with GL EXP2 fog.
enum class Fog { kNone, kHeightFog, kGlFog };

AtmosphereParams atmosphere_with(Fog fog) {
  AtmosphereParams p = earth_preset();
  if (fog == Fog::kHeightFog) {
    FogParams f;
    f.mode = FogMode::kMedium;
    f.extinction_per_m = SpectrumSpec::constant(2e-3);
    f.albedo = SpectrumSpec::constant(0.9);
    f.g = 0.6;
    f.density = DensityProfile::exponential(200.0);
    f.ambient_radiance = SpectrumSpec::constant(0.02);
    f.start_distance_m = 20.0;
    f.max_opacity = 0.995;
    p.fog = f;
  } else if (fog == Fog::kGlFog) {
    FogParams f;
    f.mode = FogMode::kExp2;
    f.density_per_m = 1e-4;
    f.colour = {500.0, 600.0, 700.0};
    p.fog = f;
  }
  return p;
}

struct Inputs {
  std::vector<float> a;  // (r, mu, mu_s, nu) per texel
  std::vector<float> b;  // (d, 0, 0, 0)
  int height = 0;
};

// Radii from the ground to 100 km above the top (incl. the ground's float
// neighbour), zenith cosines on a grid plus the horizon's neighbourhood, four sun
// positions (one exactly along the view, for the sun disk), distances at fractions
// of the way to the boundary.
Inputs make_inputs(double bottom, double top) {
  Inputs in;
  const auto b = static_cast<float>(bottom);
  const std::vector<float> radii = {b,
                                    std::nextafter(b, 1e9f),
                                    b + 1.0f,
                                    b + 10.0f,
                                    b + 1000.0f,
                                    b + 8000.0f,
                                    b + 30e3f,
                                    static_cast<float>(top) - 1.0f,
                                    static_cast<float>(top),
                                    static_cast<float>(top) + 40e3f};
  for (float r : radii) {
    std::vector<double> mus;
    for (int i = 0; i <= 16; ++i) mus.push_back(-1.0 + 0.125 * i);
    const double rr = std::min<double>(r, top);
    const double mu_h = -std::sqrt(std::max(0.0, (rr - bottom) * (rr + bottom))) / rr;
    for (double e : {0.0, 1e-5, 1e-3, -1e-5, -1e-3}) mus.push_back(std::clamp(mu_h + e, -1.0, 1.0));
    for (double mu : mus) {
      const double sin_v = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      const double view[3] = {sin_v, 0.0, mu};
      const double sun_cases[4][2] = {{0.5, 0.0}, {0.05, 2.0}, {-0.02, 3.0}, {mu, 0.0}};
      for (int k = 0; k < 4; ++k) {
        const double mu_s = sun_cases[k][0];
        const double sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
        const double sun[3] = {sin_s * std::cos(sun_cases[k][1]), sin_s * std::sin(sun_cases[k][1]),
                               mu_s};
        const double nu =
            std::clamp(view[0] * sun[0] + view[1] * sun[1] + view[2] * sun[2], -1.0, 1.0);
        const double fraction = 0.1 + 0.3 * k;
        const double d = fraction * 200e3;
        in.a.insert(in.a.end(),
                    {r, static_cast<float>(mu), static_cast<float>(mu_s), static_cast<float>(nu)});
        in.b.insert(in.b.end(), {static_cast<float>(d), 0.0f, 0.0f, 0.0f});
      }
    }
  }
  // Pad to whole rows.
  while ((in.a.size() / 4) % kWidth != 0) {
    in.a.insert(in.a.end(), in.a.end() - 4, in.a.end());
    in.b.insert(in.b.end(), in.b.end() - 4, in.b.end());
  }
  in.height = static_cast<int>(in.a.size() / 4 / kWidth);
  return in;
}

class GpuShaderFunctions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    HeadlessContext& context = shared_context();
    Result<gl::GlApi> api = gl::GlApi::load(context.loader());
    ASSERT_TRUE(api.ok()) << api.message();
    gl_ = new gl::GlApi(*api);
    const gl::GlApi& gl = *gl_;
    TransmittanceTableOptions options;
    options.width = 64;  // small and coarse on purpose: interpolation is exercised
    options.height = 16;
    Result<TransmittanceTable> built =
        build_transmittance_table(earth_preset(), rgb_wavelengths_nm(), options);
    ASSERT_TRUE(built.ok()) << built.message();
    table_ = new TransmittanceTable(std::move(built).value());
    inputs_ = new Inputs(make_inputs(earth_preset().bottom_radius_m, earth_preset().top_radius_m));

    // One band, the RGB mode's (ATMOSPHERE_BANDS is the passes' compile-time band
    // count), and the fog medium tested at run time, for all the atmospheres.
    const std::vector<std::string> defines = {
        "ATMOSPHERE_BANDS 1",
        "ATMOSPHERE_RAYLEIGH true",
        "ATMOSPHERE_MIE true",
        "ATMOSPHERE_OZONE true",
        "ATMOSPHERE_FOG_MEDIUM (u_atmosphere.fog.mode == kFogMedium)",
        "ATMOSPHERE_AERIAL_PERSPECTIVE (u_view.aerial_perspective != 0)",
        "ATMOSPHERE_CAMERA_MODEL (u_view.camera_model)",
        "ATMOSPHERE_OUTPUT_MODE (u_view.output_mode)"};
    Result<gl::ShaderSource> vertex = gl::embedded_shader("fullscreen.vert.glsl", defines);
    ASSERT_TRUE(vertex.ok()) << vertex.message();
    gl::ShaderSource fragment{"functions_test.frag.glsl", kTestShader, defines,
                              gl::embedded_shader_files()};
    fragment.includes["shader_test_functions.glsl"] =
        read_text(std::string(ATMOSPHERE_SOURCE_DIR) + "/tests/support/shader_test_functions.glsl");
    Result<GLuint> program = gl::build_program(gl, "functions_test", *vertex, fragment);
    ASSERT_TRUE(program.ok()) << program.message();
    program_ = *program;
    gl.UniformBlockBinding(program_, gl.GetUniformBlockIndex(program_, "AtmosphereBlock"), 0);
    gl.UniformBlockBinding(program_, gl.GetUniformBlockIndex(program_, "ViewBlock"), 1);
  }

  // A suite whose set-up failed must fail each test, not skip it (googletest
  // marks them skipped, which ctest counts as passing).
  void SetUp() override {
    ASSERT_NE(program_, 0u) << "the test program was not built (the set-up's failure is above)";
  }

  static void TearDownTestSuite() {
    shared_context();
    if (gl_ != nullptr && program_ != 0) gl_->DeleteProgram(program_);
    delete gl_;
    delete table_;
    delete inputs_;
  }

  // The uniform blocks for function f and an atmosphere: band 0 is the RGB
  // mode's, with its fog (for the one-band march, 14 to 16, its lanes apart);
  // the view asks for 16 view and shadow intervals (16: marched shadow rays),
  // the sun disk and the ground.
  static sh::AtmosphereUniforms uniforms(int f, Fog fog) {
    const sh::AtmosphereUniforms u = make_atmosphere_uniforms(
        atmosphere_with(fog), rgb_wavelengths_nm(), spectrum_to_xyz_weights(rgb_wavelengths_nm()),
        table_->width, table_->height);
    return f >= 14 && f <= 16 ? sh::lane_uniforms(u) : u;
  }
  static sh::ViewParameters view(int f) {
    sh::ViewParameters v{};
    v.view_samples = 16;
    v.shadow_samples = 16;
    v.shadow_march = f == 16 ? 1 : 0;
    v.sun_disk = 1;
    v.ground = 1;
    v.aerial_perspective = 1;
    return v;
  }

  // Runs function `f` on the GPU over all inputs.
  static std::vector<sh::vec4> run_gpu(int f, Fog fog) {
    shared_context();
    const gl::GlApi& gl = *gl_;
    GLuint textures[3] = {};
    gl.GenTextures(3, textures);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, textures[0]);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, table_->width, table_->height, table_->layers,
                  0, GL_RGBA, GL_FLOAT, table_->data.data());
    for (int i = 0; i < 2; ++i) {
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE1 + i));
      gl.BindTexture(GL_TEXTURE_2D, textures[1 + i]);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kWidth, inputs_->height, 0, GL_RGBA, GL_FLOAT,
                    i == 0 ? inputs_->a.data() : inputs_->b.data());
    }
    GLuint buffers[2] = {};
    gl.GenBuffers(2, buffers);
    const sh::AtmosphereUniforms u = uniforms(f, fog);
    const sh::ViewParameters v = view(f);
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    gl.BufferData(GL_UNIFORM_BUFFER, sizeof u, &u, GL_STATIC_DRAW);
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[1]);
    gl.BufferData(GL_UNIFORM_BUFFER, sizeof v, &v, GL_STATIC_DRAW);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, buffers[0]);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, buffers[1]);
    gl.UseProgram(program_);
    auto loc = [&](const char* n) { return gl.GetUniformLocation(program_, n); };
    gl.Uniform1i(loc("u_transmittance"), 0);
    gl.Uniform1i(loc("u_inputs"), 1);
    gl.Uniform1i(loc("u_inputs2"), 2);
    gl.Uniform1i(loc("u_function"), f);

    Result<OffscreenTarget> target =
        OffscreenTarget::create(shared_context().loader(), kWidth, inputs_->height);
    EXPECT_TRUE(target.ok());
    GLuint vao = 0;
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target->framebuffer());
    gl.Viewport(0, 0, kWidth, inputs_->height);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.BindVertexArray(0);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteTextures(3, textures);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, 0);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, 0);
    gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
    gl.DeleteBuffers(2, buffers);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.UseProgram(0);
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
    Result<Image> image = target->read();
    std::vector<sh::vec4> out;
    // Image rows run from the top; inputs row 0 is the texture's bottom row.
    for (int y = inputs_->height - 1; y >= 0; --y) {
      for (int x = 0; x < kWidth; ++x) {
        const glm::vec4 value = image->at(x, y);
        out.emplace_back(value.x, value.y, value.z, value.w);
      }
    }
    return out;
  }

  static std::vector<sh::vec4> run_cpu(int f, Fog fog) {
    const sh::AtmosphereUniforms u = uniforms(f, fog);
    const sh::ViewParameters v = view(f);
    sh::sampler2DArray tex;
    tex.data = table_->data.data();
    tex.width = table_->width;
    tex.height = table_->height;
    tex.layers = table_->layers;
    std::vector<sh::vec4> out;
    for (size_t i = 0; i < inputs_->a.size(); i += 4) {
      const float* a = &inputs_->a[i];
      const float* b = &inputs_->b[i];
      out.push_back(sh::evaluate_test_function(u, v, f, tex, sh::vec4(a[0], a[1], a[2], a[3]),
                                               sh::vec4(b[0], b[1], b[2], b[3])));
    }
    return out;
  }

  // Compares each channel of function `f`: |gpu - cpu| <= rel * |cpu| + abs.
  static void expect_agree(int f, const char* name, double rel, const double abs_tol[4],
                           Fog fog = Fog::kNone) {
    const std::vector<sh::vec4> gpu = run_gpu(f, fog);
    const std::vector<sh::vec4> cpu = run_cpu(f, fog);
    ASSERT_EQ(gpu.size(), cpu.size());
    double worst_rel[4] = {};
    int failures = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
      for (int c = 0; c < 4; ++c) {
        const double g = gpu[i][c];
        const double e = cpu[i][c];
        const double diff = std::abs(g - e);
        ASSERT_TRUE(std::isfinite(g)) << name << " input " << i << " channel " << c;
        ASSERT_TRUE(std::isfinite(e)) << name << " input " << i << " channel " << c;
        worst_rel[c] = std::max(worst_rel[c], diff / (std::abs(e) + abs_tol[c] / rel));
        if (diff > rel * std::abs(e) + abs_tol[c] && ++failures <= 5) {
          ADD_FAILURE() << name << " input " << i << " (r " << inputs_->a[4 * i] << ", mu "
                        << inputs_->a[4 * i + 1] << ", mu_s " << inputs_->a[4 * i + 2] << ", nu "
                        << inputs_->a[4 * i + 3] << ", d " << inputs_->b[4 * i] << ") channel " << c
                        << ": gpu " << g << " cpu " << e;
        }
      }
    }
    std::printf("%-40s worst |gpu-cpu| / (|cpu| + abs/rel): %.2e %.2e %.2e %.2e (bound %.1e)\n",
                name, worst_rel[0], worst_rel[1], worst_rel[2], worst_rel[3], rel);
  }

  static gl::GlApi* gl_;
  static TransmittanceTable* table_;
  static Inputs* inputs_;
  static GLuint program_;
};

gl::GlApi* GpuShaderFunctions::gl_ = nullptr;
TransmittanceTable* GpuShaderFunctions::table_ = nullptr;
Inputs* GpuShaderFunctions::inputs_ = nullptr;
GLuint GpuShaderFunctions::program_ = 0;

// Lengths: a distance or radius built from r ~ 6.4e6 m carries the rounding of r
// itself, ~r * kEps = 0.4 m, times the few operations of the stable quadratic.
constexpr double kRadius = 6.46e6;
constexpr double kLength = 16 * kRadius * kEps;  // 6 m

TEST_F(GpuShaderFunctions, RaySphereGeometry) {
  const double abs_tol[4] = {kLength, kLength, 0.0, kLength};
  expect_agree(0, "distances, ground test, radius_at", 64 * kEps, abs_tol);
}

// Texture coordinates and cosines in [0, 1] / [-1, 1]: computed from lengths
// (above) divided by lengths of at least ~1 km near the ground (d_max - d_min), so
// an absolute 6 m / 1 km ~ 1e-2 would be the worst case for a texture coordinate
// at the ground's float neighbour; the fraction and cosine are O(1) with a few
// dozen roundings.
TEST_F(GpuShaderFunctions, TableMappingSunFractionAndCosines) {
  const double abs_tol[4] = {1e-3, 1e-4, 1e-4, 64 * kEps};
  expect_agree(1, "uv mapping, sun fraction, cosine", 64 * kEps, abs_tol);
}

TEST_F(GpuShaderFunctions, PhaseFunctions) {
  const double abs_tol[4] = {0.0, 0.0, 0.0, 0.0};
  // HG at g = 0.8 has a 1 / denom^1.5 with denom down to 0.04: 1.5 * 25 roundings.
  expect_agree(2, "phase functions", 256 * kEps, abs_tol);
}

TEST_F(GpuShaderFunctions, DensitiesAndRadiusClamp) {
  // exp(-h / H) with h ~ 1e5 m: relative error h / H * kEps grows to ~12 kEps.
  const double abs_tol[4] = {1e-7, 1e-7, 1e-7, kLength};
  expect_agree(3, "densities", 256 * kEps, abs_tol);
}

// A 2 x 41-node quadrature: the sum of ~80 rounded terms.
TEST_F(GpuShaderFunctions, OpticalDepthQuadrature) {
  const double abs_tol[4] = {1e-6, 1e-6, 1e-6, 1e-6};
  expect_agree(4, "optical depth quadrature", 1024 * kEps, abs_tol);
}

// Table lookups: llvmpipe filters GL_LINEAR in float (measured: T agrees to
// ~1e-7), so the bound is the sum of a few float roundings of tau ~ 10 (1e-5
// relative and absolute). The sun's visible fraction (lane 3 of
// get_transmittance_to_sun, where tau = 0) is x = (mu_s - cos_h) / (sin_h alpha):
// the rounding of mu_s and cos_h (a few kEps) is amplified by 1 / alpha = 214, so
// it agrees to 214 * 64 kEps ~ 1e-3 absolute.
TEST_F(GpuShaderFunctions, TransmittanceLookups) {
  const double abs_tol[4] = {1e-5, 1e-5, 1e-5, 1e-5};
  expect_agree(5, "transmittance to top (table)", 1e-5, abs_tol);
  expect_agree(6, "transmittance between points", 1e-5, abs_tol);
  const double sun_tol[4] = {1e-5, 1e-5, 1e-5, 1e-3};
  expect_agree(12, "transmittance to sun", 1e-5, sun_tol);
}

// Single scattering: 17 nodes, each a product of the lookups above; nodes near the
// planet's shadow carry the sun fraction's 1e-3 (above), relative to a radiance of
// the same order as the sum: 2e-3 relative (measured worst: 1e-3, Mie at the
// terminator). With the shadow march (no fraction, no table) it is a sum of
// quadratures: 1e-5. Ground and sun disk: a few lookups, as the lookups.
TEST_F(GpuShaderFunctions, SingleScatteringAndGroundAndSun) {
  const double tiny[4] = {1e-9, 1e-9, 1e-9, 0.0};
  expect_agree(7, "single scattering rayleigh", 2e-3, tiny);
  expect_agree(8, "single scattering mie", 2e-3, tiny);
  expect_agree(9, "single scattering, shadow march", 1e-5, tiny);
  expect_agree(10, "ground radiance", 2e-5, tiny);
  expect_agree(11, "sun disk radiance", 2e-5, tiny);
}

// The view march for one band (8 segments of 2 intervals, Simpson's rule): a
// sum of table lookups (1e-5 each, above) weighted by column steps; the view
// transmittance is a sum of 17 rounded column steps times coefficients,
// exponentiated (tau up to ~40 at the horizon: 40 * 64 kEps relative to T).
// The sunlight steps at the planet's shadow, whose edges are found once per
// ray and are nodes (no visible fraction of the sun's disk per node any more,
// which amplified rounding by 1 / alpha: bound 2e-3, measured 7e-4 then; 6e-7
// now). With the shadow march: a sum of quadratures. The node distances and
// the shadow's edges: lengths from a few roundings of lengths (the edges: of
// the stable quadratic's roots, whose coefficients reach (r mu)^2 ~ 4e13 m^2,
// 2.4e6 m^2 of rounding: a few metres on a root ~1e5 m away).
TEST_F(GpuShaderFunctions, ViewMarchForOneBand) {
  const double tiny[4] = {1e-9, 1e-9, 1e-9, 0.0};
  expect_agree(14, "marched single scattering", 1e-4, tiny);
  expect_agree(15, "marched view transmittance", 1e-4, tiny);
  expect_agree(16, "marched, shadow march", 1e-4, tiny);
  const double length_tol[4] = {kLength, kLength, kLength, kLength};
  expect_agree(17, "march node distances", 64 * kEps, length_tol);
  expect_agree(23, "march shadow edges, perigee", 64 * kEps, length_tol);
}

// With the height fog: the fog's columns are closed forms whose largest rounding
// is that of exp(-h / H)'s argument, amplified by h / H (up to 6e4 m / 200 m =
// 300: 300 kEps = 2e-5 relative, times 4 for erfcx's ~20 roundings: 1e-4); the
// marched radiance and transmittance add that to their 1e-4 above.
constexpr double kFogColumn = 1e-4;
TEST_F(GpuShaderFunctions, ViewMarchThroughHeightFog) {
  const double tiny[4] = {1e-9, 1e-9, 1e-9, 0.0};
  expect_agree(14, "fog: marched single scattering", 1e-4 + kFogColumn, tiny, Fog::kHeightFog);
  expect_agree(15, "fog: marched view transmittance", 1e-4 + kFogColumn, tiny, Fog::kHeightFog);
  expect_agree(16, "fog: marched, shadow march", 1e-4 + kFogColumn, tiny, Fog::kHeightFog);
}

// The fog functions: the GL factor (EXP2 and, for the medium, 1) to 1e-6
// absolute, as the issue asks; the closed-form columns to kFogColumn (above,
// plus 1 mm absolute); erfcx, a polynomial and one exp: 16 kEps. The fitted
// weights: a polynomial or a few exps, 64 kEps.
TEST_F(GpuShaderFunctions, FogFunctions) {
  const double factor_tol[4] = {1e-6, 1e-3, 1e-3, 0.0};
  expect_agree(18, "gl fog factor (exp2)", 16 * kEps, factor_tol, Fog::kGlFog);
  expect_agree(18, "fog columns (height fog)", kFogColumn, factor_tol, Fog::kHeightFog);
  const double weights_tol[4] = {0.0, 0.0, 0.0, 0.0};
  expect_agree(19, "fitted trapezoid weights", 64 * kEps, weights_tol);
}

// Whole view rays, as the passes run them (view_ray.glsl): the sky (march,
// ground, sun disk) and the aerial perspective in front of a point at distance d,
// bounded by the march (1e-4) and the ground, whose sunlight keeps the sun's
// visible fraction (1e-3 of it absolute near the terminator, see the lookups
// above): 2e-3, with and without fog. Values are in
// cd m^-2 (up to ~1e9 for the sun disk): the absolute floor is 1e-6 of a daylight
// sky's 1e4.
TEST_F(GpuShaderFunctions, WholeViewRays) {
  const double floor[4] = {1e-2, 1e-2, 1e-2, 0.0};
  const double unit[4] = {1e-6, 1e-6, 1e-6, 0.0};
  for (Fog fog : {Fog::kNone, Fog::kHeightFog, Fog::kGlFog}) {
    const double rel = fog == Fog::kHeightFog ? 2e-3 + kFogColumn : 2e-3;
    expect_agree(20, "sky radiance", rel, floor, fog);
    expect_agree(21, "aerial perspective inscatter", rel, floor, fog);
    expect_agree(22, "aerial perspective transmittance", rel, unit, fog);
  }
}

TEST_F(GpuShaderFunctions, MoveToTopBoundary) {
  const double abs_tol[4] = {kLength, 64 * kEps, kLength, 0.0};
  expect_agree(13, "move to top boundary", 64 * kEps, abs_tol);
}

}  // namespace
}  // namespace atmosphere
