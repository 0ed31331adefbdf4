#include "display_pass.h"

#include <utility>

namespace atmosphere_demo {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere_render::EngineGl;
using atmosphere_render::GlObject;
using atmosphere_render::make_program;

namespace {

// One triangle that covers the viewport; positions from gl_VertexID.
constexpr const char* kVertexShader = R"(#version 330 core
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";
// texelFetch at the pixel: the frame and the window have the same size.
constexpr const char* kFragmentShader = R"(#version 330 core
uniform sampler2D u_frame;  // linear sRGB, cd m^-2
uniform float u_exposure;   // cd^-1 m^2
out vec4 colour;
float srgb_encode(float x) {
  x = clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}
void main() {
  vec3 linear = max(texelFetch(u_frame, ivec2(gl_FragCoord.xy), 0).rgb, vec3(0.0));
  vec3 mapped = vec3(1.0) - exp(-u_exposure * linear);
  colour = vec4(srgb_encode(mapped.r), srgb_encode(mapped.g), srgb_encode(mapped.b), 1.0);
}
)";

}  // namespace

Result<DisplayPass> DisplayPass::create(const EngineGl& gl) {
  DisplayPass pass;
  pass.gl_ = &gl;
  Result<GlObject> program = make_program(gl, "display pass", kVertexShader, kFragmentShader);
  if (!program) return Error{program.message()};
  pass.program_ = std::move(program).value();
  const GLuint program_name = pass.program_.get();
  pass.exposure_location_ = gl.GetUniformLocation(program_name, "u_exposure");
  gl.UseProgram(program_name);
  gl.Uniform1i(gl.GetUniformLocation(program_name, "u_frame"), 0);
  gl.UseProgram(0);
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  pass.vertex_array_ = GlObject(name, [del = gl.DeleteVertexArrays](GLuint n) { del(1, &n); });
  return pass;
}

void DisplayPass::draw(unsigned texture, int width, int height, double exposure) const {
  const EngineGl& gl = *gl_;
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.Viewport(0, 0, width, height);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.UseProgram(program_.get());
  gl.Uniform1f(exposure_location_, static_cast<float>(exposure));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.BindVertexArray(vertex_array_.get());
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.UseProgram(0);
}

}  // namespace atmosphere_demo
