// The GL plumbing: OSMesa contexts, the loader and version check, shader errors,
// two renderers and two contexts, the GL state contract, the work-skipping report,
// the camera mapping and the output modes.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "atmosphere/colour.h"
#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

TEST(GpuContext, CreatesCoreProfileContextOfAtLeast33) {
  HeadlessContext& context = shared_context();
  Result<gl::GlApi> api = gl::GlApi::load(context.loader());
  ASSERT_TRUE(api.ok()) << api.message();
  EXPECT_TRUE(api->major_version > 3 || (api->major_version == 3 && api->minor_version >= 3))
      << api->version_string;
  EXPECT_TRUE(api->core_profile) << api->version_string;
  EXPECT_NE(context.description().find("Core"), std::string::npos) << context.description();
}

TEST(GpuContext, RefusesVersionsBelow33) {
  Result<HeadlessContext> old = HeadlessContext::create(2, 1);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.message().find("3.3"), std::string::npos) << old.message();
  shared_context();
}

// A loader that serves OSMesa's functions but reports an old context.
const GLubyte* APIENTRY old_get_string(GLenum name) {
  static const char kOld[] = "2.1 Mesa fake";
  static const char kRenderer[] = "fake";
  return reinterpret_cast<const GLubyte*>(name == GL_VERSION ? kOld : kRenderer);
}
void* old_context_loader(const char* name) {
  if (std::strcmp(name, "glGetString") == 0) return reinterpret_cast<void*>(&old_get_string);
  return shared_context().loader()(name);
}

TEST(GpuContext, RendererRejectsContextsBelow33) {
  shared_context();
  Result<SkyRenderer> renderer = SkyRenderer::create(&old_context_loader);
  ASSERT_FALSE(renderer.ok());
  EXPECT_NE(renderer.message().find("3.3"), std::string::npos) << renderer.message();
  EXPECT_NE(renderer.message().find("2.1"), std::string::npos) << renderer.message();
}

TEST(GpuContext, RendererNamesAMissingEntryPoint) {
  Result<SkyRenderer> none = SkyRenderer::create(GlProcLoader{});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("loader"), std::string::npos) << none.message();
  Result<SkyRenderer> missing = SkyRenderer::create([](const char* name) -> void* {
    if (std::strcmp(name, "glTexImage3D") == 0) return nullptr;
    return shared_context().loader()(name);
  });
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("glTexImage3D"), std::string::npos) << missing.message();
}

TEST(GpuContext, ShaderCompileErrorCarriesTheLogAndTheShaderName) {
  Result<gl::GlApi> api = gl::GlApi::load(shared_context().loader());
  ASSERT_TRUE(api.ok()) << api.message();
  const gl::ShaderSource vertex{
      "sky.vert.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource broken{"broken.frag.glsl",
                                "#version 330 core\nout vec4 c;\nvoid main() {\n  c = "
                                "undeclared_thing;\n}\n",
                                {},
                                {}};
  Result<GLuint> program = gl::build_program(*api, "test", vertex, broken);
  ASSERT_FALSE(program.ok());
  const std::string& message = program.message();
  EXPECT_NE(message.find("broken.frag.glsl"), std::string::npos) << message;
  EXPECT_NE(message.find("fragment"), std::string::npos) << message;
  // Mesa's info log names the identifier and the line (source string 0, line 4).
  EXPECT_NE(message.find("undeclared_thing"), std::string::npos) << message;
  EXPECT_NE(message.find("0:4"), std::string::npos) << message;

  // An error inside an included file points into that file (source string 1).
  const gl::ShaderSource with_include{
      "main.frag.glsl",
      "#version 330 core\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() { c = f(); }\n",
      {},
      {{"lib.glsl", "vec4 f() {\n  return nope;\n}\n"}}};
  Result<GLuint> included = gl::build_program(*api, "test", vertex, with_include);
  ASSERT_FALSE(included.ok());
  EXPECT_NE(included.message().find("1:2"), std::string::npos) << included.message();
  EXPECT_NE(included.message().find("1 = lib.glsl"), std::string::npos) << included.message();

  const gl::ShaderSource unknown{
      "main.frag.glsl", "#version 330 core\n#include \"missing.glsl\"\n", {}, {}};
  Result<GLuint> missing = gl::build_program(*api, "test", vertex, unknown);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("missing.glsl"), std::string::npos) << missing.message();
}

TEST(GpuContext, LinkErrorNamesTheProgram) {
  Result<gl::GlApi> api = gl::GlApi::load(shared_context().loader());
  ASSERT_TRUE(api.ok()) << api.message();
  // A function declared but defined nowhere compiles and fails to link.
  const gl::ShaderSource vertex{
      "v.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource fragment{"f.glsl",
                                  "#version 330 core\nvec4 never_defined();\nout vec4 c;\n"
                                  "void main() { c = never_defined(); }\n",
                                  {},
                                  {}};
  Result<GLuint> program = gl::build_program(*api, "linktest", vertex, fragment);
  ASSERT_FALSE(program.ok());
  EXPECT_NE(program.message().find("linktest"), std::string::npos) << program.message();
  EXPECT_NE(program.message().find("never_defined"), std::string::npos) << program.message();
}

SkyView small_fisheye(double sun_elevation_deg = 30.0) {
  return make_view(CameraModel::kFisheye, 24, 24, 1.0, sun_elevation_deg, 20.0);
}

float max_abs_difference(const Image& a, const Image& b) {
  float d = 0.0f;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec4 e = glm::abs(a.pixels[i] - b.pixels[i]);
    d = std::max({d, e.x, e.y, e.z, e.w});
  }
  return d;
}

TEST(GpuContext, TwoRenderersInOneContextAreIndependent) {
  Result<SkyRenderer> a = SkyRenderer::create(shared_context().loader());
  Result<SkyRenderer> b = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(a.value().set_atmosphere(earth_preset()).ok());
  ASSERT_TRUE(b.value().set_atmosphere(earth_hazy_preset()).ok());
  ASSERT_TRUE(b.value().set_colour(ColourSettings::rgb()).ok());
  Result<Image> a1 = render_view(a.value(), small_fisheye());
  Result<Image> b1 = render_view(b.value(), small_fisheye());
  Result<Image> a2 = render_view(a.value(), small_fisheye());
  ASSERT_TRUE(a1.ok() && b1.ok() && a2.ok());
  EXPECT_EQ(max_abs_difference(*a1, *a2), 0.0f);  // b's draw left a untouched
  EXPECT_GT(max_abs_difference(*a1, *b1), 1.0f);  // and they differ
}

TEST(GpuContext, TwoContextsRenderTheSameSky) {
  Result<HeadlessContext> second = HeadlessContext::create();
  ASSERT_TRUE(second.ok()) << second.message();
  Result<SkyRenderer> in_second = SkyRenderer::create(second->loader());
  ASSERT_TRUE(in_second.ok()) << in_second.message();
  Result<OffscreenTarget> target = OffscreenTarget::create(second->loader(), 24, 24);
  ASSERT_TRUE(target.ok()) << target.message();
  ASSERT_TRUE(in_second.value().draw(small_fisheye(), target->draw_target()).ok());
  Result<Image> from_second = target->read();
  ASSERT_TRUE(from_second.ok());

  Result<SkyRenderer> in_first = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(in_first.ok());
  Result<Image> from_first = render_view(in_first.value(), small_fisheye());
  ASSERT_TRUE(from_first.ok());
  EXPECT_EQ(max_abs_difference(*from_first, *from_second), 0.0f);

  // Back to the second context: its renderer still works there.
  ASSERT_TRUE(second.value().make_current().ok());
  ASSERT_TRUE(in_second.value().draw(small_fisheye(), target->draw_target()).ok());
  EXPECT_FALSE(in_second->last_report().table_built);
  Result<Image> again = target->read();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(max_abs_difference(*again, *from_second), 0.0f);
  // Objects of the second context go before it does.
  in_second = Error{"released"};
  target = Error{"released"};
  shared_context();
}

// Every piece of state renderer.h lists is set to a non-default value, a draw is
// made, and each is read back unchanged.
TEST(GpuContext, DrawAndCompositeRestoreTheGlStateTheyTouch) {
  HeadlessContext& context = shared_context();
  Result<gl::GlApi> loaded = gl::GlApi::load(context.loader());
  ASSERT_TRUE(loaded.ok());
  const gl::GlApi& gl = *loaded;
  RendererOptions options;
  options.texture_unit = 2;
  Result<SkyRenderer> renderer = SkyRenderer::create(context.loader(), options);
  ASSERT_TRUE(renderer.ok());
  Result<OffscreenTarget> target = OffscreenTarget::create(context.loader(), 24, 24);
  Result<OffscreenTarget> callers = OffscreenTarget::create(context.loader(), 8, 8);
  ASSERT_TRUE(target.ok() && callers.ok());
  target->clear(0.0f);

  // The caller's state.
  const gl::ShaderSource vertex{
      "v.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource fragment{
      "f.glsl", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", {}, {}};
  Result<GLuint> program = gl::build_program(gl, "caller", vertex, fragment);
  ASSERT_TRUE(program.ok()) << program.message();
  GLuint vao = 0, buffer = 0, pbo = 0, tex_array = 0, tex_other = 0, sampler = 0;
  gl.GenVertexArrays(1, &vao);
  gl.GenBuffers(1, &buffer);
  gl.GenBuffers(1, &pbo);
  gl.GenTextures(1, &tex_array);
  gl.GenTextures(1, &tex_other);
  gl.GenSamplers(1, &sampler);
  gl.UseProgram(*program);
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, callers->framebuffer());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, callers->framebuffer());
  gl.Viewport(1, 2, 3, 4);
  gl.ActiveTexture(GL_TEXTURE2);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, tex_array);
  gl.BindSampler(2, sampler);
  gl.ActiveTexture(GL_TEXTURE5);
  gl.BindTexture(GL_TEXTURE_2D, tex_other);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  const GLenum enabled[] = {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST,
                            GL_FRAMEBUFFER_SRGB};
  for (GLenum e : enabled) gl.Enable(e);
  gl.Disable(GL_MULTISAMPLE);
  // What the composite and the scene view's sky change besides: unit 3 (the
  // renderer's T + 1), the uniform buffer bindings, blending and depth state.
  GLuint ubo[2] = {}, tex_unit3 = 0, sampler3 = 0, distance_texture = 0;
  gl.GenBuffers(2, ubo);
  gl.GenTextures(1, &tex_unit3);
  gl.GenSamplers(1, &sampler3);
  for (GLuint b : ubo) {
    gl.BindBuffer(GL_UNIFORM_BUFFER, b);
    gl.BufferData(GL_UNIFORM_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
  }
  GLint alignment = 256;
  gl.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  gl.BindBufferRange(GL_UNIFORM_BUFFER, 0, ubo[0], alignment, 256);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, ubo[1]);
  gl.BindBuffer(GL_UNIFORM_BUFFER, ubo[1]);
  gl.ActiveTexture(GL_TEXTURE3);
  gl.BindTexture(GL_TEXTURE_2D, tex_unit3);
  gl.BindSampler(3, sampler3);
  gl.ActiveTexture(GL_TEXTURE5);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  gl.BlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
  gl.DepthFunc(GL_GREATER);
  gl.DepthMask(GL_FALSE);
  // A distance texture for the composite (made with the caller's unpack state
  // reset, then restored to the caller's values above).
  {
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    const std::vector<float> distances(24 * 24, 2000.0f);
    gl.GenTextures(1, &distance_texture);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, distance_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, 24, 24, 0, GL_RED, GL_FLOAT, distances.data());
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.ActiveTexture(GL_TEXTURE5);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  }
  SceneView scene;
  scene.view = glm::lookAt(glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.1), glm::dvec3(0.0, 0.0, 1.0));
  scene.projection = glm::perspective(1.0, 1.0, 1.0, 1e4);
  scene.up = UpAxis::kPositiveZ;
  scene.sun_direction = glm::normalize(glm::dvec3(1.0, 0.2, 0.3));
  ASSERT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));

  // Twice: the first builds the programs and uploads the table (through the
  // unpack state the caller left), the second only draws.
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(renderer.value().draw(small_fisheye(), target->draw_target()).ok());
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
    const CompositeTarget composite{
        target->framebuffer(), {0, 0, 24, 24}, distance_texture, SceneDepth::kDistanceTexture};
    const Status composited = renderer.value().composite(small_fisheye(), composite);
    ASSERT_TRUE(composited.ok()) << composited.message();
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
    ASSERT_TRUE(renderer.value().draw(scene, target->draw_target()).ok());
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
    auto get = [&](GLenum name) {
      GLint v = 0;
      gl.GetIntegerv(name, &v);
      return v;
    };
    EXPECT_EQ(get(GL_CURRENT_PROGRAM), static_cast<GLint>(*program));
    EXPECT_EQ(get(GL_VERTEX_ARRAY_BINDING), static_cast<GLint>(vao));
    EXPECT_EQ(get(GL_ARRAY_BUFFER_BINDING), static_cast<GLint>(buffer));
    EXPECT_EQ(get(GL_PIXEL_UNPACK_BUFFER_BINDING), static_cast<GLint>(pbo));
    EXPECT_EQ(get(GL_DRAW_FRAMEBUFFER_BINDING), static_cast<GLint>(callers->framebuffer()));
    EXPECT_EQ(get(GL_READ_FRAMEBUFFER_BINDING), static_cast<GLint>(callers->framebuffer()));
    std::array<GLint, 4> viewport{};
    gl.GetIntegerv(GL_VIEWPORT, viewport.data());
    EXPECT_EQ(viewport, (std::array<GLint, 4>{1, 2, 3, 4}));
    EXPECT_EQ(get(GL_ACTIVE_TEXTURE), GL_TEXTURE5);
    EXPECT_EQ(get(GL_TEXTURE_BINDING_2D), static_cast<GLint>(tex_other));
    gl.ActiveTexture(GL_TEXTURE2);
    EXPECT_EQ(get(GL_TEXTURE_BINDING_2D_ARRAY), static_cast<GLint>(tex_array));
    EXPECT_EQ(get(GL_SAMPLER_BINDING), static_cast<GLint>(sampler));
    gl.ActiveTexture(GL_TEXTURE5);
    EXPECT_EQ(get(GL_UNPACK_ALIGNMENT), 1);
    EXPECT_EQ(get(GL_UNPACK_ROW_LENGTH), 7);
    EXPECT_EQ(get(GL_UNPACK_SKIP_ROWS), 2);
    std::array<GLboolean, 4> mask{};
    gl.GetBooleanv(GL_COLOR_WRITEMASK, mask.data());
    EXPECT_EQ(mask, (std::array<GLboolean, 4>{GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE}));
    std::array<GLint, 2> polygon_mode{};
    gl.GetIntegerv(GL_POLYGON_MODE, polygon_mode.data());
    EXPECT_EQ(polygon_mode[0], GL_LINE);
    for (GLenum e : enabled) EXPECT_TRUE(gl.IsEnabled(e)) << "capability 0x" << std::hex << e;
    EXPECT_FALSE(gl.IsEnabled(GL_MULTISAMPLE));
    EXPECT_FALSE(gl.IsEnabled(GL_STENCIL_TEST));
    EXPECT_EQ(get(GL_UNIFORM_BUFFER_BINDING), static_cast<GLint>(ubo[1]));
    GLint bound = 0;
    GLint64 start = 0, size = 0;
    gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &bound);
    gl.GetInteger64i_v(GL_UNIFORM_BUFFER_START, 0, &start);
    gl.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, 0, &size);
    EXPECT_EQ(bound, static_cast<GLint>(ubo[0]));
    EXPECT_EQ(start, alignment);
    EXPECT_EQ(size, 256);
    gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 1, &bound);
    EXPECT_EQ(bound, static_cast<GLint>(ubo[1]));
    gl.ActiveTexture(GL_TEXTURE3);
    EXPECT_EQ(get(GL_TEXTURE_BINDING_2D), static_cast<GLint>(tex_unit3));
    EXPECT_EQ(get(GL_SAMPLER_BINDING), static_cast<GLint>(sampler3));
    gl.ActiveTexture(GL_TEXTURE5);
    EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_SRC_ALPHA);
    EXPECT_EQ(get(GL_BLEND_DST_RGB), GL_ONE_MINUS_SRC_ALPHA);
    EXPECT_EQ(get(GL_BLEND_SRC_ALPHA), GL_ONE);
    EXPECT_EQ(get(GL_BLEND_DST_ALPHA), GL_ZERO);
    EXPECT_EQ(get(GL_BLEND_EQUATION_RGB), GL_FUNC_SUBTRACT);
    EXPECT_EQ(get(GL_BLEND_EQUATION_ALPHA), GL_MAX);
    EXPECT_EQ(get(GL_DEPTH_FUNC), GL_GREATER);
    GLboolean depth_mask = GL_TRUE;
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    EXPECT_EQ(depth_mask, GL_FALSE);
  }
  // The sky went to the target, not to the caller's bound framebuffer.
  Result<Image> sky = target->read();
  ASSERT_TRUE(sky.ok());
  EXPECT_GT(sky->at(12, 12).z, 100.0f);
  Result<Image> untouched = callers->read();
  ASSERT_TRUE(untouched.ok());
  EXPECT_EQ(untouched->at(4, 4), glm::vec4(0.0f));

  gl.UseProgram(0);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteProgram(*program);
  gl.DeleteVertexArrays(1, &vao);
  gl.DeleteBuffers(1, &buffer);
  gl.DeleteBuffers(1, &pbo);
  gl.DeleteTextures(1, &tex_array);
  gl.DeleteTextures(1, &tex_other);
  gl.DeleteSamplers(1, &sampler);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, 0);
  gl.DeleteBuffers(2, ubo);
  gl.DeleteTextures(1, &tex_unit3);
  gl.DeleteTextures(1, &distance_texture);
  gl.DeleteSamplers(1, &sampler3);
  gl.BlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
  gl.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  for (GLenum e : enabled) gl.Disable(e);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
}

// The table builds (the transmittance table on either path, the RGB mode's
// colour fit) restore what they change, as renderer.h lists it ("Atmosphere
// tables"): every piece of state they could touch is set to a non-default
// value, the tables are built (prepare(), then a rebuild after an atmosphere
// change) and each is read back unchanged, on both paths and in both colour
// modes.
TEST(GpuContext, TableBuildsRestoreTheGlStateTheyTouch) {
  HeadlessContext& context = shared_context();
  Result<gl::GlApi> loaded = gl::GlApi::load(context.loader());
  ASSERT_TRUE(loaded.ok());
  const gl::GlApi& gl = *loaded;
  ASSERT_TRUE(gl.compute_shaders);
  Result<OffscreenTarget> callers = OffscreenTarget::create(context.loader(), 8, 8);
  ASSERT_TRUE(callers.ok());
  const gl::ShaderSource vertex{
      "v.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource fragment{
      "f.glsl", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", {}, {}};
  Result<GLuint> program = gl::build_program(gl, "caller", vertex, fragment);
  ASSERT_TRUE(program.ok()) << program.message();
  GLuint vao = 0, buffer = 0, unpack = 0, pack = 0, image = 0, ubo[2] = {};
  GLuint textures[3] = {}, samplers[2] = {};
  gl.GenVertexArrays(1, &vao);
  gl.GenBuffers(1, &buffer);
  gl.GenBuffers(1, &unpack);
  gl.GenBuffers(1, &pack);
  gl.GenBuffers(2, ubo);
  gl.GenTextures(1, &image);
  gl.GenTextures(3, textures);
  gl.GenSamplers(2, samplers);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, image);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, 4, 4, 0, GL_RED, GL_FLOAT, nullptr);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  for (GLuint b : ubo) {
    gl.BindBuffer(GL_UNIFORM_BUFFER, b);
    gl.BufferData(GL_UNIFORM_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
  }
  GLint alignment = 256;
  gl.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  // The renderer's units T = 2, T + 1 = 3 and bindings B = 1, B + 1 = 2.
  RendererOptions options;
  options.texture_unit = 2;
  options.uniform_buffer_binding = 1;
  auto set_callers_state = [&] {
    gl.UseProgram(*program);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, unpack);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, pack);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, callers->framebuffer());
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, callers->framebuffer());
    gl.Viewport(1, 2, 3, 4);
    for (int unit = 2; unit <= 3; ++unit) {
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      gl.BindTexture(GL_TEXTURE_2D_ARRAY, textures[unit - 2]);
      gl.BindSampler(static_cast<GLuint>(unit), samplers[unit - 2]);
    }
    gl.ActiveTexture(GL_TEXTURE5);
    gl.BindTexture(GL_TEXTURE_2D, textures[2]);
    gl.BindImageTexture(0, image, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    gl.BindBufferRange(GL_UNIFORM_BUFFER, 1, ubo[0], alignment, 256);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 2, ubo[1]);
    gl.BindBuffer(GL_UNIFORM_BUFFER, ubo[1]);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 5);
    gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (GLenum e : {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST}) gl.Enable(e);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    gl.DepthFunc(GL_GREATER);
    gl.DepthMask(GL_FALSE);
  };
  auto get = [&](GLenum name) {
    GLint v = 0;
    gl.GetIntegerv(name, &v);
    return v;
  };
  auto get_indexed = [&](GLenum name, GLuint index) {
    GLint v = 0;
    gl.GetIntegeri_v(name, index, &v);
    return v;
  };
  auto expect_callers_state = [&](const std::string& what) {
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR)) << what;
    EXPECT_EQ(get(GL_CURRENT_PROGRAM), static_cast<GLint>(*program)) << what;
    EXPECT_EQ(get(GL_VERTEX_ARRAY_BINDING), static_cast<GLint>(vao)) << what;
    EXPECT_EQ(get(GL_ARRAY_BUFFER_BINDING), static_cast<GLint>(buffer)) << what;
    EXPECT_EQ(get(GL_PIXEL_UNPACK_BUFFER_BINDING), static_cast<GLint>(unpack)) << what;
    EXPECT_EQ(get(GL_PIXEL_PACK_BUFFER_BINDING), static_cast<GLint>(pack)) << what;
    EXPECT_EQ(get(GL_DRAW_FRAMEBUFFER_BINDING), static_cast<GLint>(callers->framebuffer())) << what;
    EXPECT_EQ(get(GL_READ_FRAMEBUFFER_BINDING), static_cast<GLint>(callers->framebuffer())) << what;
    std::array<GLint, 4> viewport{};
    gl.GetIntegerv(GL_VIEWPORT, viewport.data());
    EXPECT_EQ(viewport, (std::array<GLint, 4>{1, 2, 3, 4})) << what;
    EXPECT_EQ(get(GL_ACTIVE_TEXTURE), GL_TEXTURE5) << what;
    EXPECT_EQ(get(GL_TEXTURE_BINDING_2D), static_cast<GLint>(textures[2])) << what;
    for (int unit = 2; unit <= 3; ++unit) {
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      EXPECT_EQ(get(GL_TEXTURE_BINDING_2D_ARRAY), static_cast<GLint>(textures[unit - 2]))
          << what << ", unit " << unit;
      EXPECT_EQ(get(GL_SAMPLER_BINDING), static_cast<GLint>(samplers[unit - 2]))
          << what << ", unit " << unit;
    }
    gl.ActiveTexture(GL_TEXTURE5);
    EXPECT_EQ(get_indexed(GL_IMAGE_BINDING_NAME, 0), static_cast<GLint>(image)) << what;
    EXPECT_EQ(get_indexed(GL_IMAGE_BINDING_LAYERED, 0), GL_FALSE) << what;
    EXPECT_EQ(get_indexed(GL_IMAGE_BINDING_ACCESS, 0), GL_READ_ONLY) << what;
    EXPECT_EQ(get_indexed(GL_IMAGE_BINDING_FORMAT, 0), GL_R32F) << what;
    EXPECT_EQ(get(GL_UNIFORM_BUFFER_BINDING), static_cast<GLint>(ubo[1])) << what;
    GLint64 start = 0, size = 0;
    gl.GetInteger64i_v(GL_UNIFORM_BUFFER_START, 1, &start);
    gl.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, 1, &size);
    EXPECT_EQ(get_indexed(GL_UNIFORM_BUFFER_BINDING, 1), static_cast<GLint>(ubo[0])) << what;
    EXPECT_EQ(start, alignment) << what;
    EXPECT_EQ(size, 256) << what;
    EXPECT_EQ(get_indexed(GL_UNIFORM_BUFFER_BINDING, 2), static_cast<GLint>(ubo[1])) << what;
    EXPECT_EQ(get(GL_UNPACK_ALIGNMENT), 1) << what;
    EXPECT_EQ(get(GL_UNPACK_ROW_LENGTH), 7) << what;
    EXPECT_EQ(get(GL_PACK_ALIGNMENT), 2) << what;
    EXPECT_EQ(get(GL_PACK_ROW_LENGTH), 5) << what;
    std::array<GLboolean, 4> mask{};
    gl.GetBooleanv(GL_COLOR_WRITEMASK, mask.data());
    EXPECT_EQ(mask, (std::array<GLboolean, 4>{GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE})) << what;
    std::array<GLint, 2> polygon_mode{};
    gl.GetIntegerv(GL_POLYGON_MODE, polygon_mode.data());
    EXPECT_EQ(polygon_mode[0], GL_LINE) << what;
    for (GLenum e : {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST}) {
      EXPECT_TRUE(gl.IsEnabled(e)) << what << ", capability 0x" << std::hex << e;
    }
    EXPECT_FALSE(gl.IsEnabled(GL_STENCIL_TEST)) << what;
    EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_SRC_ALPHA) << what;
    EXPECT_EQ(get(GL_BLEND_DST_ALPHA), GL_ZERO) << what;
    EXPECT_EQ(get(GL_DEPTH_FUNC), GL_GREATER) << what;
    GLboolean depth_mask = GL_TRUE;
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    EXPECT_EQ(depth_mask, GL_FALSE) << what;
  };
  for (TableBuild build : {TableBuild::kComputeShader, TableBuild::kFragmentShader}) {
    for (const ColourSettings& colour : {ColourSettings::rgb(), ColourSettings::spectral()}) {
      const std::string what =
          std::string(build == TableBuild::kComputeShader ? "compute" : "fragment") + ", " +
          (colour.mode == ColourMode::kRgb ? "rgb" : "spectral");
      options.table_build = build;
      Result<SkyRenderer> renderer = SkyRenderer::create(context.loader(), options);
      ASSERT_TRUE(renderer.ok()) << renderer.message();
      ASSERT_TRUE(renderer->set_colour(colour).ok());
      set_callers_state();
      ASSERT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
      ASSERT_TRUE(renderer->prepare().ok()) << what;
      EXPECT_TRUE(renderer->last_report().table_built) << what;
      EXPECT_EQ(renderer->last_report().table_compute_shader, build == TableBuild::kComputeShader)
          << what;
      EXPECT_EQ(renderer->last_report().colour_fit_built, colour.mode == ColourMode::kRgb) << what;
      expect_callers_state(what + ", first build");
      ASSERT_TRUE(renderer->set_atmosphere(earth_hazy_preset()).ok());
      ASSERT_TRUE(renderer->prepare().ok()) << what;
      EXPECT_TRUE(renderer->last_report().table_built) << what;
      expect_callers_state(what + ", rebuild");
    }
  }
  gl.UseProgram(0);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 2, 0);
  for (int unit = 2; unit <= 3; ++unit) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, 0);
    gl.BindSampler(static_cast<GLuint>(unit), 0);
  }
  gl.ActiveTexture(GL_TEXTURE5);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8);
  gl.DeleteProgram(*program);
  gl.DeleteVertexArrays(1, &vao);
  gl.DeleteBuffers(1, &buffer);
  gl.DeleteBuffers(1, &unpack);
  gl.DeleteBuffers(1, &pack);
  gl.DeleteBuffers(2, ubo);
  gl.DeleteTextures(1, &image);
  gl.DeleteTextures(3, textures);
  gl.DeleteSamplers(2, samplers);
  gl.BlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  for (GLenum e : {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST}) gl.Disable(e);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
}

TEST(GpuContext, ReportSaysWhatWasRebuiltAndWhatWasSkipped) {
  Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(created.ok());
  SkyRenderer& renderer = created.value();
  const SkyView view = small_fisheye();
  ASSERT_TRUE(render_view(renderer, view).ok());
  RenderReport r = renderer.last_report();
  EXPECT_TRUE(r.program_built && r.table_built && r.uniforms_uploaded && r.drawn) << r.summary();
  EXPECT_FALSE(r.colour_fit_built) << "the spectral mode fits nothing: " << r.summary();
  EXPECT_EQ(r.bands, 6);
  EXPECT_EQ(r.wavelengths, 24);
  EXPECT_GT(r.table_build_ms, 0.0);
  // OSMesa's llvmpipe has compute shaders: the automatic choice takes them.
  EXPECT_TRUE(r.table_compute_shader) << r.summary();
  EXPECT_NE(r.summary().find("rebuilt on the GPU"), std::string::npos) << r.summary();

  // Same frame again: nothing but the pass.
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_FALSE(r.program_built || r.table_built || r.uniforms_uploaded) << r.summary();
  EXPECT_TRUE(r.drawn);
  EXPECT_NE(r.summary().find("table: skipped"), std::string::npos) << r.summary();

  // The same parameters set again are no change.
  ASSERT_TRUE(renderer.set_atmosphere(earth_preset()).ok());
  EXPECT_FALSE(renderer.last_report().params_changed);
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_FALSE(renderer.last_report().table_built);

  // The albedo does not enter the table: uniforms only.
  AtmosphereParams brighter = earth_preset();
  brighter.ground_albedo = SpectrumSpec::constant(0.3);
  ASSERT_TRUE(renderer.set_atmosphere(brighter).ok());
  EXPECT_TRUE(renderer.last_report().params_changed);
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_FALSE(r.table_built || r.program_built) << r.summary();
  EXPECT_TRUE(r.uniforms_uploaded);

  // Nor does a fog: a GL mode is uniforms only; the fog medium is a program of
  // its own (march.glsl's ATMOSPHERE_FOG_MEDIUM), still on the same table.
  AtmosphereParams foggy = brighter;
  foggy.fog = FogParams{};
  foggy.fog->mode = FogMode::kExp;
  foggy.fog->density_per_m = 1e-3;
  ASSERT_TRUE(renderer.set_atmosphere(foggy).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_FALSE(r.table_built || r.program_built) << r.summary();
  EXPECT_TRUE(r.uniforms_uploaded);
  foggy.fog->mode = FogMode::kMedium;
  foggy.fog->extinction_per_m = SpectrumSpec::constant(1e-3);
  ASSERT_TRUE(renderer.set_atmosphere(foggy).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_FALSE(r.table_built) << r.summary();
  EXPECT_TRUE(r.program_built && r.uniforms_uploaded) << r.summary();

  // The aerosols do: table rebuilt and uploaded.
  ASSERT_TRUE(renderer.set_atmosphere(earth_hazy_preset()).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_TRUE(r.table_built && r.uniforms_uploaded) << r.summary();
  EXPECT_TRUE(r.program_built) << "the fog medium went: " << r.summary();
  ASSERT_TRUE(render_view(renderer, view).ok());
  EXPECT_FALSE(renderer.last_report().program_built);

  // Fewer bands: a new program (the band count is compiled in) and a new table.
  ASSERT_TRUE(renderer.set_colour(ColourSettings::rgb()).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_TRUE(r.program_built && r.table_built && r.colour_fit_built) << r.summary();
  EXPECT_EQ(r.bands, 1);
  EXPECT_GT(r.colour_fit_ms, 0.0);
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_FALSE(r.table_built || r.colour_fit_built || r.uniforms_uploaded) << r.summary();

  // In the RGB mode, a GL fog (its colour, its density) changes neither the
  // table nor the colour fit, which trains on the sky alone: uniforms only.
  AtmosphereParams hazy_fog = earth_hazy_preset();
  hazy_fog.fog = FogParams{};
  hazy_fog.fog->mode = FogMode::kExp;
  hazy_fog.fog->density_per_m = 1e-3;
  hazy_fog.fog->colour = glm::dvec3(0.5, 0.6, 0.7);
  for (const glm::dvec3& colour : {glm::dvec3(0.5, 0.6, 0.7), glm::dvec3(2.0, 1.0, 0.5)}) {
    hazy_fog.fog->colour = colour;
    ASSERT_TRUE(renderer.set_atmosphere(hazy_fog).ok());
    EXPECT_TRUE(renderer.last_report().params_changed);
    ASSERT_TRUE(render_view(renderer, view).ok());
    r = renderer.last_report();
    EXPECT_FALSE(r.table_built || r.colour_fit_built || r.program_built) << r.summary();
    EXPECT_TRUE(r.uniforms_uploaded) << r.summary();
  }
  // The albedo enters the fit (the ground is in its training spectra), not
  // the table.
  hazy_fog.ground_albedo = SpectrumSpec::constant(0.3);
  ASSERT_TRUE(renderer.set_atmosphere(hazy_fog).ok());
  ASSERT_TRUE(render_view(renderer, view).ok());
  r = renderer.last_report();
  EXPECT_TRUE(r.colour_fit_built && !r.table_built) << r.summary();

  // prepare() builds without drawing.
  ASSERT_TRUE(renderer.set_colour(ColourSettings::spectral(8)).ok());
  ASSERT_TRUE(renderer.prepare().ok());
  r = renderer.last_report();
  EXPECT_TRUE(r.program_built && r.table_built && !r.drawn) << r.summary();
}

TEST(GpuContext, InvalidInputsAreErrorsThatNameTheField) {
  Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(created.ok());
  SkyRenderer& renderer = created.value();
  AtmosphereParams bad = earth_preset();
  bad.top_radius_m = bad.bottom_radius_m - 1.0;
  Status s = renderer.set_atmosphere(bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("top_radius_m"), std::string::npos) << s.message();
  ColourSettings colour;
  colour.wavelengths_nm = {550.0, 900.0};
  s = renderer.set_colour(colour);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("wavelengths_nm[1]"), std::string::npos) << s.message();
  DrawOptions options;
  options.view_samples = 0;
  s = renderer.draw(small_fisheye(), DrawTarget{0, {0, 0, 24, 24}}, options);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("view_samples"), std::string::npos) << s.message();
  RendererOptions unit;
  unit.texture_unit = -1;
  Result<SkyRenderer> bad_unit = SkyRenderer::create(shared_context().loader(), unit);
  ASSERT_FALSE(bad_unit.ok());
  EXPECT_NE(bad_unit.message().find("texture_unit"), std::string::npos);
}

// The shader's camera mapping is camera.h's view_direction, pixel by pixel.
TEST(GpuContext, CameraMappingMatchesViewDirection) {
  Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(created.ok());
  DrawOptions options;
  options.output = OutputMode::kViewDirection;
  for (CameraModel model : {CameraModel::kPerspective, CameraModel::kFisheye,
                            CameraModel::kEquirect, CameraModel::kCubemap}) {
    SkyView view = make_view(model, 40, 30, 1.0, 10.0);  // a cubemap cross of 10-pixel faces
    view.camera.fov_rad = radians(70.0);
    view.camera.yaw_rad = radians(35.0);
    view.camera.pitch_rad = radians(20.0);
    Result<Image> image = render_view(created.value(), view, options);
    ASSERT_TRUE(image.ok()) << image.message();
    int outside = 0;
    for (int y = 0; y < view.camera.height; ++y) {
      for (int x = 0; x < view.camera.width; ++x) {
        const auto expected = view_direction(view.camera, x + 0.5, y + 0.5);
        const glm::vec4 got = image->at(x, y);
        if (!expected) {
          EXPECT_EQ(got, glm::vec4(0.0f)) << x << "," << y;
          ++outside;
          continue;
        }
        EXPECT_EQ(got.w, 1.0f);
        // Float trigonometry: a few ulps of the angles.
        EXPECT_LT(glm::length(glm::dvec3(got) - *expected), 2e-6)
            << "model " << static_cast<int>(model) << " pixel " << x << "," << y;
      }
    }
    if (model == CameraModel::kFisheye) {
      EXPECT_GT(outside, 0);
    }
    if (model == CameraModel::kCubemap) {
      EXPECT_EQ(outside, 6 * 10 * 10);  // the cross's six empty cells
    }
  }
}

// Tone-mapped output equals colour.h's tone_map + to_srgb8 of the linear output.
TEST(GpuContext, ToneMappedOutputMatchesColourH) {
  Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(created.ok());
  const SkyView view = make_view(CameraModel::kEquirect, 32, 16, 1.0, 5.0);
  DrawOptions linear;
  DrawOptions mapped;
  mapped.output = OutputMode::kToneMappedSrgb;
  mapped.exposure = 2e-4;
  Result<Image> a = render_view(created.value(), view, linear);
  Result<Image> b = render_view(created.value(), view, mapped);
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t i = 0; i < a->pixels.size(); ++i) {
    const glm::dvec3 tm = tone_map(glm::dvec3(a->pixels[i]), mapped.exposure);
    for (int c = 0; c < 3; ++c) {
      const double expected = to_srgb8(tm[c]);
      const double got = std::round(b->pixels[i][c] * 255.0);
      EXPECT_LE(std::abs(expected - got), 1.0) << "pixel " << i << " channel " << c;
    }
    EXPECT_EQ(b->pixels[i].w, 1.0f);
  }
}

// The viewport places the camera's image; nothing outside it is written.
TEST(GpuContext, DrawsOnlyInsideTheViewport) {
  Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(created.ok());
  Result<OffscreenTarget> target = OffscreenTarget::create(shared_context().loader(), 40, 30);
  ASSERT_TRUE(target.ok());
  target->clear(-1.0f);
  const SkyView view = make_view(CameraModel::kEquirect, 20, 10, 1.0, 20.0);
  ASSERT_TRUE(created.value().draw(view, DrawTarget{target->framebuffer(), {5, 4, 20, 10}}).ok());
  Result<Image> image = target->read();
  ASSERT_TRUE(image.ok());
  Result<Image> alone = render_view(created.value(), view);
  ASSERT_TRUE(alone.ok());
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      // Image rows run from the top: the viewport's rows 4..13 from the bottom.
      const bool inside = x >= 5 && x < 25 && y >= 30 - 14 && y < 30 - 4;
      if (inside) {
        EXPECT_EQ(image->at(x, y), alone->at(x - 5, y - 16)) << x << "," << y;
      } else {
        EXPECT_EQ(image->at(x, y), glm::vec4(-1.0f)) << x << "," << y;
      }
    }
  }
}

TEST(GpuContext, RenderSkyHeadlessInOneCall) {
  const SkyView view = make_view(CameraModel::kFisheye, 16, 16, 1.0, 30.0);
  Result<Image> image = render_sky_headless(earth_preset(), view);
  ASSERT_TRUE(image.ok()) << image.message();
  EXPECT_EQ(image->width, 16);
  EXPECT_GT(image->at(8, 8).z, image->at(8, 8).x);  // a blue sky
  EXPECT_EQ(image->at(0, 0).w, 0.0f);               // outside the circle
  shared_context();
}

}  // namespace
}  // namespace atmosphere
