// The empty full-screen pass and glFinish-ended frame times.
#include "atmosphere/frame_timing.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"

namespace atmosphere {

struct EmptyPass::Impl {
  gl::GlApi gl;
  GLuint program = 0;
  GLuint vertex_array = 0;
  ~Impl() {
    if (vertex_array != 0) gl.DeleteVertexArrays(1, &vertex_array);
    if (program != 0) gl.DeleteProgram(program);
  }
};

EmptyPass::EmptyPass(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EmptyPass::EmptyPass(EmptyPass&&) noexcept = default;
EmptyPass& EmptyPass::operator=(EmptyPass&&) noexcept = default;
EmptyPass::~EmptyPass() = default;

Result<EmptyPass> EmptyPass::create(const GlProcLoader& loader) {
  Result<gl::GlApi> api = gl::GlApi::load(loader, "atmosphere empty pass");
  if (!api) return Error{api.message()};
  // One triangle over the whole viewport, as the renderer's passes draw.
  const gl::ShaderSource vertex{"empty.vert.glsl",
                                "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID "
                                "<< 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - "
                                "1.0, 0.0, 1.0); }\n",
                                {},
                                {}};
  const gl::ShaderSource fragment{
      "empty.frag.glsl",
      "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.25, 0.5, 1.0, 1.0); }\n",
      {},
      {}};
  Result<GLuint> program = gl::build_program(*api, "empty", vertex, fragment);
  if (!program) return Error{program.message()};
  auto impl = std::make_unique<Impl>();
  impl->gl = *api;
  impl->program = *program;
  impl->gl.GenVertexArrays(1, &impl->vertex_array);
  return EmptyPass(std::move(impl));
}

void EmptyPass::draw(unsigned framebuffer, int width, int height) const {
  const gl::GlApi& gl = impl_->gl;
  gl.BindVertexArray(impl_->vertex_array);
  gl.UseProgram(impl_->program);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.Viewport(0, 0, width, height);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

Result<FrameClock> FrameClock::create(const GlProcLoader& loader) {
  void* finish = loader ? loader("glFinish") : nullptr;
  if (finish == nullptr) return Error{"atmosphere frame clock: the loader has no glFinish"};
  FrameClock clock;
  clock.finish_ = reinterpret_cast<void (*)()>(finish);
  return clock;
}

void FrameClock::finish() const { finish_(); }

double FrameClock::time_ms(const std::function<void()>& frame) const {
  finish_();
  const auto begin = std::chrono::steady_clock::now();
  frame();
  finish_();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
      .count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace atmosphere
