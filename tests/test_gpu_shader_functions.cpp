// CPU vs GPU: the shared maths of shaders/atmosphere_functions.glsl evaluated by
// the GPU (a test fragment shader that includes the file, one input per texel,
// results in an RGBA32F target) and by its C++ compilation (shader_functions.h)
// on bit-identical float inputs (read by texelFetch from a float texture). Both run
// the same function bodies in float, so they differ only by the rounding of the
// built-ins (sqrt, exp, pow, asin are not correctly rounded on either side) and by
// how the compilers contract a*b+c into fused multiply-adds. The bounds are
// therefore float tolerances: a few units of 2^-24 relative to each quantity's
// natural scale, scaled by how many rounded operations feed it (see each check).
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/shader_atmosphere.h"
#include "atmosphere/transmittance_table.h"
#include "gl/gl_api.h"
#include "gl/gl_program.h"
#include "shader_functions.h"
#include "support/gpu_support.h"

namespace atmosphere::embedded {
extern const char kAtmosphereFunctionsGlsl[];
}  // namespace atmosphere::embedded

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;
using testing::shared_context;

constexpr double kEps = 0x1p-24;  // float unit roundoff
constexpr int kWidth = 64;

// The functions under test, by id; each writes a vec4.
const char kTestShader[] = R"glsl(#version 330 core
#include "atmosphere_functions.glsl"
uniform AtmosphereParameters u_atmosphere;
uniform AtmosphereBand u_band;
uniform sampler2DArray u_transmittance;
uniform sampler2D u_inputs;   // (r, mu, mu_s, nu) per texel
uniform sampler2D u_inputs2;  // (d, unused...) per texel
uniform int u_function;
out vec4 result;

vec4 evaluate(int f, vec4 in0, vec4 in1) {
  float r = in0.x;
  float mu = in0.y;
  float mu_s = in0.z;
  float nu = in0.w;
  float d = in1.x;
  bool ground = ray_intersects_ground(u_atmosphere, r, mu);
  if (f == 0) {
    return vec4(distance_to_top_atmosphere_boundary(u_atmosphere, r, mu),
                ground ? distance_to_bottom_atmosphere_boundary(u_atmosphere, r, mu) : 0.0f,
                ground ? 1.0f : 0.0f, radius_at_distance(r, mu, d));
  }
  if (f == 1) {
    float r_d = clamp_radius(u_atmosphere, radius_at_distance(r, mu, d));
    return vec4(get_transmittance_texture_uv_from_r_mu(u_atmosphere, r, max(mu, -get_horizon_distance(u_atmosphere, r) / r)),
                get_sun_visible_fraction(u_atmosphere, r, mu_s),
                cosine_at_distance(r, mu_s, nu, d, r_d));
  }
  if (f == 2) {
    return vec4(rayleigh_phase_function(nu), henyey_greenstein_phase_function(u_atmosphere.mie_g, nu),
                cornette_shanks_phase_function(u_atmosphere.mie_g, nu),
                mie_phase_function(u_atmosphere, nu));
  }
  if (f == 3) {
    return vec4(get_densities(u_atmosphere, r - u_atmosphere.bottom_radius), clamp_radius(u_atmosphere, r));
  }
  if (f == 4) {
    return compute_optical_depth_to_top_atmosphere_boundary(u_atmosphere, u_band, r, abs(mu), 40);
  }
  if (f == 5) {
    return get_transmittance_to_top_atmosphere_boundary(u_atmosphere, u_transmittance, 0, r, mu);
  }
  if (f == 6) {
    return get_transmittance(u_atmosphere, u_transmittance, 0, r, mu, d, ground);
  }
  if (f == 7 || f == 8 || f == 9) {
    vec4 rayleigh;
    vec4 mie;
    float distance = distance_to_nearest_atmosphere_boundary(u_atmosphere, r, mu, ground);
    compute_single_scattering(u_atmosphere, u_band, u_transmittance, 0, r, mu, mu_s, nu,
                              distance, 16, f == 9, 16, rayleigh, mie);
    return f == 8 ? mie : rayleigh;
  }
  if (f == 10) {
    return compute_ground_radiance(u_atmosphere, u_band, u_transmittance, 0, r, mu, mu_s, nu);
  }
  if (f == 11) {
    return compute_sun_disk_radiance(u_atmosphere, u_band, u_transmittance, 0, r, mu, nu);
  }
  if (f == 12) {
    return get_transmittance_to_sun(u_atmosphere, u_transmittance, 0, r, mu_s);
  }
  if (f >= 14 && f <= 16) {
    vec4 radiance;
    vec4 transmittance;
    float distance = distance_to_nearest_atmosphere_boundary(u_atmosphere, r, mu, ground);
    compute_single_scattering_marched(u_atmosphere, u_band, u_transmittance, 0, r, mu, mu_s, nu,
                                      distance, 8, 2, f == 16, 16, radiance, transmittance);
    return f == 15 ? transmittance : radiance;
  }
  if (f == 17) {
    float distance = distance_to_nearest_atmosphere_boundary(u_atmosphere, r, mu, ground);
    float t_p = clamp(-r * mu, 0.0f, distance);
    int near = get_view_march_near_segments(t_p, distance, 8);
    int far = get_view_march_far_segments(t_p, distance, 8);
    return vec4(get_view_march_node_distance(t_p, distance, near, far, 3, 1),
                get_view_march_node_distance(t_p, distance, near, far, 3, 7),
                get_view_march_node_distance(t_p, distance, near, far, 3, 13),
                get_view_march_node_distance(t_p, distance, near, far, 3, 24));
  }
  float r2 = r;
  float mu2 = mu;
  float offset;
  bool inside = move_to_top_atmosphere_boundary(u_atmosphere, r2, mu2, offset);
  return vec4(r2, mu2, offset, inside ? 1.0f : 0.0f);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  result = evaluate(u_function, texelFetch(u_inputs, p, 0), texelFetch(u_inputs2, p, 0));
}
)glsl";

// The same in C++ (the functions come from shader_functions.h).
sh::vec4 evaluate_cpu(int f, const sh::AtmosphereParameters& atm, const sh::AtmosphereBand& band,
                      const sh::sampler2DArray& tex, sh::vec4 in0, sh::vec4 in1) {
  using namespace sh;  // NOLINT
  const float r = in0.x, mu = in0.y, mu_s = in0.z, nu = in0.w, d = in1.x;
  const bool ground = ray_intersects_ground(atm, r, mu);
  switch (f) {
    case 0:
      return vec4(distance_to_top_atmosphere_boundary(atm, r, mu),
                  ground ? distance_to_bottom_atmosphere_boundary(atm, r, mu) : 0.0f,
                  ground ? 1.0f : 0.0f, radius_at_distance(r, mu, d));
    case 1: {
      const float r_d = clamp_radius(atm, radius_at_distance(r, mu, d));
      return vec4(get_transmittance_texture_uv_from_r_mu(
                      atm, r, std::max(mu, -get_horizon_distance(atm, r) / r)),
                  get_sun_visible_fraction(atm, r, mu_s), cosine_at_distance(r, mu_s, nu, d, r_d));
    }
    case 2:
      return vec4(rayleigh_phase_function(nu), henyey_greenstein_phase_function(atm.mie_g, nu),
                  cornette_shanks_phase_function(atm.mie_g, nu), mie_phase_function(atm, nu));
    case 3:
      return vec4(get_densities(atm, r - atm.bottom_radius), clamp_radius(atm, r));
    case 4:
      return compute_optical_depth_to_top_atmosphere_boundary(atm, band, r, std::abs(mu), 40);
    case 5:
      return get_transmittance_to_top_atmosphere_boundary(atm, tex, 0, r, mu);
    case 6:
      return get_transmittance(atm, tex, 0, r, mu, d, ground);
    case 7:
    case 8:
    case 9: {
      vec4 rayleigh, mie;
      const float distance = distance_to_nearest_atmosphere_boundary(atm, r, mu, ground);
      compute_single_scattering(atm, band, tex, 0, r, mu, mu_s, nu, distance, 16, f == 9, 16,
                                rayleigh, mie);
      return f == 8 ? mie : rayleigh;
    }
    case 10:
      return compute_ground_radiance(atm, band, tex, 0, r, mu, mu_s, nu);
    case 11:
      return compute_sun_disk_radiance(atm, band, tex, 0, r, mu, nu);
    case 12:
      return get_transmittance_to_sun(atm, tex, 0, r, mu_s);
    case 14:
    case 15:
    case 16: {
      vec4 radiance, transmittance;
      const float distance = distance_to_nearest_atmosphere_boundary(atm, r, mu, ground);
      compute_single_scattering_marched(atm, band, tex, 0, r, mu, mu_s, nu, distance, 8, 2, f == 16,
                                        16, radiance, transmittance);
      return f == 15 ? transmittance : radiance;
    }
    case 17: {
      const float distance = distance_to_nearest_atmosphere_boundary(atm, r, mu, ground);
      const float t_p = clamp(-r * mu, 0.0f, distance);
      const int near = get_view_march_near_segments(t_p, distance, 8);
      const int far = get_view_march_far_segments(t_p, distance, 8);
      return vec4(get_view_march_node_distance(t_p, distance, near, far, 3, 1),
                  get_view_march_node_distance(t_p, distance, near, far, 3, 7),
                  get_view_march_node_distance(t_p, distance, near, far, 3, 13),
                  get_view_march_node_distance(t_p, distance, near, far, 3, 24));
    }
    default: {
      float r2 = r, mu2 = mu, offset = 0.0f;
      const bool inside = move_to_top_atmosphere_boundary(atm, r2, mu2, offset);
      return vec4(r2, mu2, offset, inside ? 1.0f : 0.0f);
    }
  }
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
    params_ = earth_preset();
    TransmittanceTableOptions options;
    options.width = 64;  // small and coarse on purpose: interpolation is exercised
    options.height = 16;
    Result<TransmittanceTable> built =
        build_transmittance_table(params_, rgb_wavelengths_nm(), options);
    ASSERT_TRUE(built.ok()) << built.message();
    table_ = new TransmittanceTable(std::move(built).value());
    shader_atmosphere_ = new ShaderAtmosphere(
        make_shader_atmosphere(params_, rgb_wavelengths_nm(), table_->width, table_->height));
    inputs_ = new Inputs(make_inputs(params_.bottom_radius_m, params_.top_radius_m));

    const gl::ShaderSource vertex{
        "sky.vert.glsl",
        "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), "
        "float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n",
        {},
        {}};
    const gl::ShaderSource fragment{
        "functions_test.frag.glsl",
        kTestShader,
        {},
        {{"atmosphere_functions.glsl", embedded::kAtmosphereFunctionsGlsl}}};
    Result<GLuint> program = gl::build_program(gl, "functions_test", vertex, fragment);
    ASSERT_TRUE(program.ok()) << program.message();
    program_ = *program;
  }

  static void TearDownTestSuite() {
    shared_context();
    if (gl_ != nullptr && program_ != 0) gl_->DeleteProgram(program_);
    delete gl_;
    delete table_;
    delete shader_atmosphere_;
    delete inputs_;
  }

  // Runs function `f` on the GPU over all inputs.
  static std::vector<sh::vec4> run_gpu(int f) {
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
    gl.UseProgram(program_);
    const ShaderAtmosphere& a = *shader_atmosphere_;
    auto loc = [&](const std::string& n) { return gl.GetUniformLocation(program_, n.c_str()); };
    gl.Uniform1f(loc("u_atmosphere.bottom_radius"), a.bottom_radius);
    gl.Uniform1f(loc("u_atmosphere.top_radius"), a.top_radius);
    const std::pair<const char*, const ShaderDensityProfile*> profiles[] = {
        {"rayleigh_density", &a.rayleigh_density},
        {"mie_density", &a.mie_density},
        {"ozone_density", &a.ozone_density}};
    for (const auto& [name, p] : profiles) {
      const std::string base = std::string("u_atmosphere.") + name + ".";
      gl.Uniform1i(loc(base + "type"), p->type);
      gl.Uniform1f(loc(base + "scale_height"), p->scale_height);
      gl.Uniform1f(loc(base + "center"), p->center);
      gl.Uniform1f(loc(base + "half_width"), p->half_width);
    }
    gl.Uniform1i(loc("u_atmosphere.mie_phase_model"), a.mie_phase_model);
    gl.Uniform1f(loc("u_atmosphere.mie_g"), a.mie_g);
    gl.Uniform1f(loc("u_atmosphere.sun_angular_radius"), a.sun_angular_radius);
    gl.Uniform1i(loc("u_atmosphere.transmittance_width"), a.transmittance_width);
    gl.Uniform1i(loc("u_atmosphere.transmittance_height"), a.transmittance_height);
    const ShaderBand& b = a.bands[0];
    const std::pair<const char*, glm::vec4> band[] = {
        {"rayleigh_scattering", b.rayleigh_scattering}, {"mie_scattering", b.mie_scattering},
        {"mie_extinction", b.mie_extinction},           {"ozone_absorption", b.ozone_absorption},
        {"solar_irradiance", b.solar_irradiance},       {"ground_albedo", b.ground_albedo}};
    for (const auto& [name, v] : band) {
      gl.Uniform4f(loc(std::string("u_band.") + name), v.x, v.y, v.z, v.w);
    }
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
    gl.ActiveTexture(GL_TEXTURE0);
    gl.UseProgram(0);
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
    Result<Image> image = target->read();
    std::vector<sh::vec4> out;
    // Image rows run from the top; inputs row 0 is the texture's bottom row.
    for (int y = inputs_->height - 1; y >= 0; --y) {
      for (int x = 0; x < kWidth; ++x) {
        const glm::vec4 v = image->at(x, y);
        out.emplace_back(v.x, v.y, v.z, v.w);
      }
    }
    return out;
  }

  static std::vector<sh::vec4> run_cpu(int f) {
    const sh::AtmosphereParameters atm = sh::to_shader(*shader_atmosphere_);
    const sh::AtmosphereBand band = sh::to_shader(shader_atmosphere_->bands[0]);
    sh::sampler2DArray tex;
    tex.data = table_->data.data();
    tex.width = table_->width;
    tex.height = table_->height;
    tex.layers = table_->layers;
    std::vector<sh::vec4> out;
    for (size_t i = 0; i < inputs_->a.size(); i += 4) {
      const float* a = &inputs_->a[i];
      const float* b = &inputs_->b[i];
      out.push_back(evaluate_cpu(f, atm, band, tex, sh::vec4(a[0], a[1], a[2], a[3]),
                                 sh::vec4(b[0], b[1], b[2], b[3])));
    }
    return out;
  }

  // Compares channel `c` of function `f`: |gpu - cpu| <= rel * |cpu| + abs.
  static void expect_agree(int f, const char* name, double rel, const double abs_tol[4]) {
    const std::vector<sh::vec4> gpu = run_gpu(f);
    const std::vector<sh::vec4> cpu = run_cpu(f);
    ASSERT_EQ(gpu.size(), cpu.size());
    double worst_rel[4] = {};
    int failures = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
      for (int c = 0; c < 4; ++c) {
        const double g = gpu[i][c];
        const double e = cpu[i][c];
        const double diff = std::abs(g - e);
        ASSERT_TRUE(std::isfinite(g)) << name << " input " << i << " channel " << c;
        worst_rel[c] = std::max(worst_rel[c], diff / (std::abs(e) + abs_tol[c] / rel));
        if (diff > rel * std::abs(e) + abs_tol[c] && ++failures <= 5) {
          ADD_FAILURE() << name << " input " << i << " (r " << inputs_->a[4 * i] << ", mu "
                        << inputs_->a[4 * i + 1] << ", mu_s " << inputs_->a[4 * i + 2] << ", nu "
                        << inputs_->a[4 * i + 3] << ") channel " << c << ": gpu " << g << " cpu "
                        << e;
        }
      }
    }
    std::printf("%-34s worst |gpu-cpu| / (|cpu| + abs/rel): %.2e %.2e %.2e %.2e (bound %.1e)\n",
                name, worst_rel[0], worst_rel[1], worst_rel[2], worst_rel[3], rel);
  }

  static gl::GlApi* gl_;
  static AtmosphereParams params_;
  static TransmittanceTable* table_;
  static ShaderAtmosphere* shader_atmosphere_;
  static Inputs* inputs_;
  static GLuint program_;
};

gl::GlApi* GpuShaderFunctions::gl_ = nullptr;
AtmosphereParams GpuShaderFunctions::params_;
TransmittanceTable* GpuShaderFunctions::table_ = nullptr;
ShaderAtmosphere* GpuShaderFunctions::shader_atmosphere_ = nullptr;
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

// The one-march single scattering of the sky pass (8 segments of 2 intervals,
// Simpson's rule): as compute_single_scattering above, the sun's visible fraction
// near the planet's shadow dominates (2e-3; measured worst 7e-4); the view
// transmittance is a sum of 17 rounded column steps times coefficients,
// exponentiated (tau up to ~40 at the horizon: 40 * 64 kEps relative to T). With
// the shadow march: a sum of quadratures. The node distances: lengths from a few
// roundings of lengths.
TEST_F(GpuShaderFunctions, SingleScatteringMarchedForAllBands) {
  const double tiny[4] = {1e-9, 1e-9, 1e-9, 0.0};
  expect_agree(14, "marched single scattering", 2e-3, tiny);
  expect_agree(15, "marched view transmittance", 1e-4, tiny);
  expect_agree(16, "marched, shadow march", 1e-4, tiny);
  const double length_tol[4] = {kLength, kLength, kLength, kLength};
  expect_agree(17, "march node distances", 64 * kEps, length_tol);
}

TEST_F(GpuShaderFunctions, MoveToTopBoundary) {
  const double abs_tol[4] = {kLength, 64 * kEps, kLength, 0.0};
  expect_agree(13, "move to top boundary", 64 * kEps, abs_tol);
}

}  // namespace
}  // namespace atmosphere
