// Renderers side by side and after they are gone: two renderers with
// different atmospheres and colour modes in one context, interleaved, draw
// what each draws alone; two OSMesa contexts in one process, a renderer in
// each, rendering alternately, draw what one context draws; and a destroyed
// renderer (moved from, moved to) leaves no GL object behind and deletes
// nothing of its caller's.
//
// "The same image" is bit for bit: the same programs run on the same inputs
// through the same GL implementation, and no renderer's state leaks into
// another's (each binds what it reads before every pass), so not one float
// may differ.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "atmosphere/headless.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"
#include "support/gl_test_functions.h"
#include "support/gpu_support.h"
#include "support/recording_gl_loader.h"

namespace atmosphere {
namespace {

using testing::GlObjectKind;
using testing::make_view;
using testing::RecordingGlLoader;
using testing::shared_context;

constexpr int kSize = 24;  // pixels, square targets

// The two renderers' settings: earth in the spectral mode, earth-hazy in RGB.
struct Setup {
  AtmosphereParams params;
  ColourSettings colour;
};
const Setup kClear{earth_preset(), ColourSettings::spectral(8)};
const Setup kHazy{earth_hazy_preset(), ColourSettings::rgb()};

Result<SkyRenderer> make_renderer(const GlProcLoader& loader, const Setup& setup,
                                  const RendererOptions& options = {}) {
  Result<SkyRenderer> r = SkyRenderer::create(loader, options);
  if (!r) return r;
  for (Status s : {r->set_quality(testing::small_tables_quality()), r->set_atmosphere(setup.params),
                   r->set_colour(setup.colour)}) {
    if (!s) return Error{s.message()};
  }
  return r;
}

// The frames each renderer draws, in order: the sun moves (the sky-view table
// is rebuilt), an engine camera's sky, a composite over a distance scene.
// Each in the current context, into a fresh target of that context.
using Frame = std::function<Result<Image>(SkyRenderer&, HeadlessContext&)>;

Result<Image> draw_into_fresh_target(HeadlessContext& context,
                                     const std::function<Status(const DrawTarget&)>& draw) {
  if (Status s = context.make_current(); !s) return Error{s.message()};
  Result<OffscreenTarget> target = OffscreenTarget::create(context.loader(), kSize, kSize);
  if (!target) return Error{target.message()};
  target->clear(0.0f);
  if (Status s = draw(target->draw_target()); !s) return Error{s.message()};
  return target->read();
}

std::vector<Frame> frames() {
  std::vector<Frame> list;
  for (double sun_deg : {30.0, 8.0}) {
    list.push_back([sun_deg](SkyRenderer& r, HeadlessContext& context) {
      const SkyView view = make_view(CameraModel::kFisheye, kSize, kSize, 1.0, sun_deg, 20.0);
      return draw_into_fresh_target(context, [&](const DrawTarget& t) { return r.draw(view, t); });
    });
  }
  list.push_back([](SkyRenderer& r, HeadlessContext& context) {
    const SkyView sky = make_view(CameraModel::kPerspective, kSize, kSize, 100.0, 20.0, 30.0);
    const SceneView scene = perspective_scene_view(sky, DepthConvention::kStandard, 1.0, 1e5);
    return draw_into_fresh_target(context, [&](const DrawTarget& t) { return r.draw(scene, t); });
  });
  list.push_back([](SkyRenderer& r, HeadlessContext& context) {
    const SkyView view = make_view(CameraModel::kFisheye, kSize, kSize, 1.0, 30.0, 20.0);
    return testing::composite_distance_scene(context, r, view, 5000.0,
                                             glm::dvec3(100.0, 200.0, 300.0));
  });
  return list;
}

// The number of pixels that differ in any channel (bit for bit).
int differing_pixels(const Image& a, const Image& b) {
  if (a.pixels.size() != b.pixels.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

std::vector<Image> alone(const Setup& setup) {
  Result<SkyRenderer> r = make_renderer(shared_context().loader(), setup);
  EXPECT_TRUE(r.ok()) << r.message();
  std::vector<Image> images;
  if (!r) return images;
  for (const Frame& frame : frames()) {
    Result<Image> image = frame(r.value(), shared_context());
    EXPECT_TRUE(image.ok()) << image.message();
    images.push_back(image.ok() ? *image : Image{});
  }
  return images;
}

TEST(GpuRendererLifetime, TwoRenderersInOneContextInterleavedDrawWhatEachDrawsAlone) {
  const std::vector<Image> clear_alone = alone(kClear);
  const std::vector<Image> hazy_alone = alone(kHazy);
  HeadlessContext& context = shared_context();
  Result<SkyRenderer> clear = make_renderer(context.loader(), kClear);
  Result<SkyRenderer> hazy = make_renderer(context.loader(), kHazy);
  ASSERT_TRUE(clear.ok() && hazy.ok());
  const std::vector<Frame> list = frames();
  for (size_t i = 0; i < list.size(); ++i) {
    Result<Image> a = list[i](clear.value(), context);
    Result<Image> b = list[i](hazy.value(), context);
    ASSERT_TRUE(a.ok() && b.ok()) << "frame " << i;
    EXPECT_EQ(differing_pixels(*a, clear_alone[i]), 0) << "earth, frame " << i;
    EXPECT_EQ(differing_pixels(*b, hazy_alone[i]), 0) << "earth-hazy, frame " << i;
    // Not vacuous: the two atmospheres' images differ.
    EXPECT_GT(differing_pixels(*a, *b), kSize * kSize / 2) << "frame " << i;
  }
}

TEST(GpuRendererLifetime, TwoContextsRenderingAlternatelyDrawWhatOneContextDraws) {
  const std::vector<Image> clear_alone = alone(kClear);
  const std::vector<Image> hazy_alone = alone(kHazy);
  Result<HeadlessContext> second = HeadlessContext::create();
  ASSERT_TRUE(second.ok()) << second.message();
  {
    // One renderer per context, each made with its context current.
    Result<SkyRenderer> in_second = make_renderer(second->loader(), kHazy);
    ASSERT_TRUE(in_second.ok()) << in_second.message();
    HeadlessContext& first = shared_context();
    Result<SkyRenderer> in_first = make_renderer(first.loader(), kClear);
    ASSERT_TRUE(in_first.ok()) << in_first.message();
    const std::vector<Frame> list = frames();
    for (size_t i = 0; i < list.size(); ++i) {
      // Each frame makes its context current first.
      Result<Image> a = list[i](in_first.value(), first);
      Result<Image> b = list[i](in_second.value(), second.value());
      ASSERT_TRUE(a.ok() && b.ok()) << "frame " << i;
      EXPECT_EQ(differing_pixels(*a, clear_alone[i]), 0) << "first context, frame " << i;
      EXPECT_EQ(differing_pixels(*b, hazy_alone[i]), 0) << "second context, frame " << i;
    }
    // Each renderer goes with its own context current.
    ASSERT_TRUE(second->make_current().ok());
    in_second = Error{"released"};
    shared_context();
  }
}

// Makes one of each kind of object the renderer could, as a caller would,
// with the unwrapped loader; checks they all still exist.
struct CallersObjects {
  const gl::GlApi& gl;
  const testing::GlTestFunctions& more;
  GLuint texture = 0, buffer = 0, framebuffer = 0, vertex_array = 0, sampler = 0, query = 0,
         renderbuffer = 0, program = 0;
  CallersObjects(const gl::GlApi& g, const testing::GlTestFunctions& m) : gl(g), more(m) {
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl.GenFramebuffers(1, &framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.GenVertexArrays(1, &vertex_array);
    gl.BindVertexArray(vertex_array);
    gl.BindVertexArray(0);
    gl.GenSamplers(1, &sampler);
    gl.GenQueries(1, &query);
    gl.BeginQuery(GL_TIME_ELAPSED, query);
    gl.EndQuery(GL_TIME_ELAPSED);
    more.GenRenderbuffers(1, &renderbuffer);
    more.BindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
    more.BindRenderbuffer(GL_RENDERBUFFER, 0);
    const gl::ShaderSource vertex{
        "v", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
    const gl::ShaderSource fragment{
        "f", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", {}, {}};
    Result<GLuint> built = gl::build_program(gl, "caller", vertex, fragment);
    program = built ? *built : 0;
  }
  ~CallersObjects() {
    gl.DeleteTextures(1, &texture);
    gl.DeleteBuffers(1, &buffer);
    gl.DeleteFramebuffers(1, &framebuffer);
    gl.DeleteVertexArrays(1, &vertex_array);
    gl.DeleteSamplers(1, &sampler);
    gl.DeleteQueries(1, &query);
    more.DeleteRenderbuffers(1, &renderbuffer);
    gl.DeleteProgram(program);
  }
  void expect_alive(const std::string& when) const {
    EXPECT_TRUE(more.IsTexture(texture)) << when;
    EXPECT_TRUE(more.IsBuffer(buffer)) << when;
    EXPECT_TRUE(more.IsFramebuffer(framebuffer)) << when;
    EXPECT_TRUE(more.IsVertexArray(vertex_array)) << when;
    EXPECT_TRUE(more.IsSampler(sampler)) << when;
    EXPECT_TRUE(more.IsQuery(query)) << when;
    EXPECT_TRUE(more.IsRenderbuffer(renderbuffer)) << when;
    EXPECT_TRUE(more.IsProgram(program)) << when;
  }
};

GLboolean exists(const testing::GlTestFunctions& more, GlObjectKind kind, GLuint name) {
  switch (kind) {
    case GlObjectKind::kTexture:
      return more.IsTexture(name);
    case GlObjectKind::kBuffer:
      return more.IsBuffer(name);
    case GlObjectKind::kFramebuffer:
      return more.IsFramebuffer(name);
    case GlObjectKind::kRenderbuffer:
      return more.IsRenderbuffer(name);
    case GlObjectKind::kVertexArray:
      return more.IsVertexArray(name);
    case GlObjectKind::kSampler:
      return more.IsSampler(name);
    case GlObjectKind::kQuery:
      return more.IsQuery(name);
    case GlObjectKind::kProgram:
      return more.IsProgram(name);
    case GlObjectKind::kShader:
      return more.IsShader(name);
    default:
      return GL_TRUE;  // no glIs* here: such objects must not be made at all (below)
  }
}

// Every GL object the renderers made (every table path, colour mode and
// pass, so every kind of object they make) is gone once they are: deleted
// exactly once (no delete of a name not its own: no double delete through a
// moved-from renderer, none of the caller's objects), and glIs* false on every
// name. (A shader deleted while attached to a program would live on until
// the program went, OpenGL 4.6 section 7.3: the renderer detaches first.)
TEST(GpuRendererLifetime, DestroyedRenderersLeaveNoGlObjects) {
  HeadlessContext& context = shared_context();
  Result<gl::GlApi> gl = gl::GlApi::load(context.loader());
  Result<testing::GlTestFunctions> more = testing::GlTestFunctions::load(context.loader());
  ASSERT_TRUE(gl.ok() && more.ok());
  const CallersObjects callers(*gl, *more);
  ASSERT_NE(callers.program, 0u);
  callers.expect_alive("before the renderers");
  RecordingGlLoader recorder(context.loader());
  {
    RendererOptions compute;
    compute.table_build = TableBuild::kComputeShader;
    RendererOptions fragment;
    fragment.table_build = TableBuild::kFragmentShader;
    Result<SkyRenderer> a = make_renderer(recorder.loader(), kClear, compute);
    Result<SkyRenderer> b = make_renderer(recorder.loader(), kHazy, fragment);
    Result<SkyRenderer> c = make_renderer(recorder.loader(), kHazy, compute);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    for (SkyRenderer* r : {&a.value(), &b.value(), &c.value()}) {
      for (const Frame& frame : frames()) {
        Result<Image> image = frame(*r, context);
        ASSERT_TRUE(image.ok()) << image.message();
      }
    }
    // A fog medium: its own programs; other table sizes: new tables.
    AtmosphereParams foggy = earth_preset();
    foggy.fog = FogParams{};
    foggy.fog->mode = FogMode::kMedium;
    foggy.fog->extinction_per_m = SpectrumSpec::constant(1e-4);
    QualitySettings other = testing::small_tables_quality();
    other.transmittance_width = 16;
    other.aerial_volume_depth = 4;
    ASSERT_TRUE(c->set_atmosphere(foggy).ok() && c->set_quality(other).ok());
    for (const Frame& frame : frames()) ASSERT_TRUE(frame(c.value(), context).ok());

    for (GlObjectKind kind :
         {GlObjectKind::kTexture, GlObjectKind::kBuffer, GlObjectKind::kFramebuffer,
          GlObjectKind::kVertexArray, GlObjectKind::kSampler, GlObjectKind::kProgram,
          GlObjectKind::kShader}) {
      EXPECT_FALSE(recorder.created(kind).empty()) << "no " << to_string(kind) << " recorded";
    }
    // The check can fail: the live programs exist now. Their shaders are
    // detached after linking and deleted (gl_program.cpp), so none lives on:
    // a shader deleted while still attached would live until its program went.
    for (GLuint program : recorder.live(GlObjectKind::kProgram)) {
      EXPECT_TRUE(more->IsProgram(program)) << program;
    }
    for (GLuint shader : recorder.created(GlObjectKind::kShader)) {
      EXPECT_FALSE(more->IsShader(shader)) << "shader " << shader << " kept after linking";
    }

    // Moved: from a into a new renderer, then b over it (a's objects go), c
    // into b's old place; each name still deleted once.
    SkyRenderer moved(std::move(a.value()));
    ASSERT_TRUE(frames()[0](moved, context).ok());
    moved = std::move(b.value());
    ASSERT_TRUE(frames()[0](moved, context).ok());
    b.value() = std::move(c.value());
    ASSERT_TRUE(frames()[0](b.value(), context).ok());
  }
  EXPECT_EQ(gl->GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(recorder.foreign_deletes().empty())
      << "deleted names it did not hold: " << ::testing::PrintToString(recorder.foreign_deletes());
  for (int k = 0; k < static_cast<int>(GlObjectKind::kCount); ++k) {
    const auto kind = static_cast<GlObjectKind>(k);
    EXPECT_TRUE(recorder.live(kind).empty())
        << recorder.live(kind).size() << " " << to_string(kind) << " names never deleted";
    for (GLuint name : recorder.created(kind)) {
      EXPECT_FALSE(exists(*more, kind, name)) << to_string(kind) << " " << name << " survives";
    }
  }
  EXPECT_EQ(recorder.live_syncs(), 0u);
  EXPECT_EQ(recorder.created(GlObjectKind::kTransformFeedback).size(), 0u);
  EXPECT_EQ(recorder.created(GlObjectKind::kProgramPipeline).size(), 0u);
  callers.expect_alive("after the renderers");
}

}  // namespace
}  // namespace atmosphere
