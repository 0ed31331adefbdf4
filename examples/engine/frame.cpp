#include "frame.h"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <utility>

namespace example_engine {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;

namespace {

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kNormalAttribute = 1;
constexpr GLuint kAlbedoAttribute = 2;

// The engine's geometry shading: Lambertian surfaces lit by the sun and the
// sky, radiance = albedo / pi * (E_sun max(0, n . l) + E_sky (1 + n . up) / 2),
// in cd m^-2 because the illuminances are in lx (lighting.h).
// The sky term is the horizontal surface's irradiance, scaled by the fraction
// of the sky dome a tilted surface sees (a wall half, a floor all of it).
constexpr const char* kGeometryVertexShader = R"(#version 330 core
uniform mat4 u_world_to_clip;
in vec3 a_position;  // world, m
in vec3 a_normal;
in vec3 a_albedo;
out vec3 v_normal;
out vec3 v_albedo;
void main() {
  gl_Position = u_world_to_clip * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_albedo = a_albedo;
}
)";
constexpr const char* kGeometryFragmentShader = R"(#version 330 core
uniform vec3 u_sun_direction;   // world, unit
uniform vec3 u_sun_illuminance; // lx per linear sRGB channel
uniform vec3 u_sky_illuminance; // lx, on a horizontal surface
in vec3 v_normal;
in vec3 v_albedo;
out vec4 colour;
void main() {
  vec3 n = normalize(v_normal);
  float cos_theta = max(dot(n, u_sun_direction), 0.0);
  vec3 irradiance = u_sun_illuminance * cos_theta + u_sky_illuminance * (0.5 + 0.5 * n.y);
  colour = vec4(v_albedo / 3.14159265 * irradiance, 1.0);  // cd m^-2; alpha 1: geometry
}
)";

// The engine's tone map: exposure (scene luminance -> relative), the ACES
// filmic curve fitted by Narkowicz (2015), the sRGB transfer curve; one
// full-screen triangle, one texel per pixel.
constexpr const char* kToneMapVertexShader = R"(#version 330 core
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
)";
constexpr const char* kToneMapFragmentShader = R"(#version 330 core
uniform sampler2D u_colour;  // linear sRGB, cd m^-2
uniform float u_exposure;    // cd^-1 m^2
out vec4 colour;
vec3 aces_fit(vec3 x) {
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
vec3 srgb_encode(vec3 c) {
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  vec3 radiance = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  colour = vec4(srgb_encode(aces_fit(radiance * u_exposure)), 1.0);
}
)";

}  // namespace

Result<Frame> Frame::create(const Gl& gl, const Scene& scene, int width, int height,
                            bool reversed_z, bool offscreen_display) {
  Frame frame;
  frame.gl_ = &gl;
  frame.width_ = width;
  frame.height_ = height;
  frame.reversed_z_ = reversed_z;

  // The colour is linear radiance in cd m^-2, the module's output unit. A
  // 32-bit float target holds the whole range: the sun disk is about 1e9 cd
  // m^-2, beyond GL_RGBA16F's largest value (65504, where a daylight sky is
  // 2e3-1e4). An engine with a half-float target turns the module's sun disk
  // off (DrawOptions::sun_disk) and draws its own, clamped.
  Result<GlName> colour = make_texture(gl, GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
  if (!colour) return Error{colour.message()};
  // Any depth format works for the module (it decodes the depth with the
  // SceneView's projection); a float one is what reversed Z wants.
  Result<GlName> depth =
      make_texture(gl, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, width, height);
  if (!depth) return Error{depth.message()};
  Result<GlName> scene_fb = make_framebuffer(gl, colour->get(), depth->get());
  if (!scene_fb) return Error{"the scene framebuffer: " + scene_fb.message()};
  // The composite reads the depth texture, so it draws into a framebuffer
  // that has the same colour texture but no depth attachment.
  Result<GlName> composite_fb = make_framebuffer(gl, colour->get(), 0);
  if (!composite_fb) return Error{"the composite framebuffer: " + composite_fb.message()};
  frame.colour_ = std::move(colour).value();
  frame.depth_ = std::move(depth).value();
  frame.scene_framebuffer_ = std::move(scene_fb).value();
  frame.composite_framebuffer_ = std::move(composite_fb).value();
  if (offscreen_display) {
    Result<GlName> display = make_texture(gl, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
    if (!display) return Error{display.message()};
    Result<GlName> display_fb = make_framebuffer(gl, display->get(), 0);
    if (!display_fb) return Error{"the display framebuffer: " + display_fb.message()};
    frame.display_colour_ = std::move(display).value();
    frame.display_framebuffer_ = std::move(display_fb).value();
  }

  Result<GlName> geometry =
      make_program(gl, "the geometry program", kGeometryVertexShader, kGeometryFragmentShader,
                   {{kPositionAttribute, "a_position"},
                    {kNormalAttribute, "a_normal"},
                    {kAlbedoAttribute, "a_albedo"}});
  if (!geometry) return Error{geometry.message()};
  frame.geometry_program_ = std::move(geometry).value();
  Result<GlName> tone_map =
      make_program(gl, "the tone-map program", kToneMapVertexShader, kToneMapFragmentShader, {});
  if (!tone_map) return Error{tone_map.message()};
  frame.tone_map_program_ = std::move(tone_map).value();

  // The mesh: one vertex buffer, one index buffer, one vertex array.
  while (gl.GetError() != GL_NO_ERROR) {
  }
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  frame.mesh_vertex_array_ = GlName(name, [del = gl.DeleteVertexArrays](GLuint n) { del(1, &n); });
  gl.GenVertexArrays(1, &name);
  frame.empty_vertex_array_ = GlName(name, [del = gl.DeleteVertexArrays](GLuint n) { del(1, &n); });
  gl.GenBuffers(1, &name);
  frame.mesh_vertices_ = GlName(name, [del = gl.DeleteBuffers](GLuint n) { del(1, &n); });
  gl.GenBuffers(1, &name);
  frame.mesh_indices_ = GlName(name, [del = gl.DeleteBuffers](GLuint n) { del(1, &n); });
  gl.BindVertexArray(frame.mesh_vertex_array_.get());
  gl.BindBuffer(GL_ARRAY_BUFFER, frame.mesh_vertices_.get());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.vertices.size() * sizeof(Vertex)),
                scene.vertices.data(), GL_STATIC_DRAW);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, frame.mesh_indices_.get());
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(scene.indices.size() * sizeof(std::uint32_t)),
                scene.indices.data(), GL_STATIC_DRAW);
  const auto attribute = [&gl](GLuint location, size_t offset) {
    gl.VertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           reinterpret_cast<const void*>(offset));
    gl.EnableVertexAttribArray(location);
  };
  attribute(kPositionAttribute, offsetof(Vertex, position));
  attribute(kNormalAttribute, offsetof(Vertex, normal));
  attribute(kAlbedoAttribute, offsetof(Vertex, albedo));
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  frame.index_count_ = static_cast<GLsizei>(scene.indices.size());
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"uploading the scene's mesh failed: GL error " + gl_hex(error)};
  }
  return frame;
}

void Frame::draw_geometry(const FrameInputs& inputs) const {
  const Gl& gl = *gl_;
  // The SceneView holds the very matrices the engine draws with: the module
  // reconstructs each pixel's position from the depth written here.
  const glm::mat4 world_to_clip(inputs.view.projection * inputs.view.view);
  gl.UseProgram(geometry_program_.get());
  gl.UniformMatrix4fv(gl.GetUniformLocation(geometry_program_.get(), "u_world_to_clip"), 1,
                      GL_FALSE, glm::value_ptr(world_to_clip));
  const glm::vec3 sun(inputs.view.sun_direction);
  const glm::vec3 e_sun(inputs.sun.illuminance_lux);
  const glm::vec3 e_sky(inputs.sky_lux_up);
  gl.Uniform3f(gl.GetUniformLocation(geometry_program_.get(), "u_sun_direction"), sun.x, sun.y,
               sun.z);
  gl.Uniform3f(gl.GetUniformLocation(geometry_program_.get(), "u_sun_illuminance"), e_sun.x,
               e_sun.y, e_sun.z);
  gl.Uniform3f(gl.GetUniformLocation(geometry_program_.get(), "u_sky_illuminance"), e_sky.x,
               e_sky.y, e_sky.z);
  gl.BindVertexArray(mesh_vertex_array_.get());
  gl.DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

void Frame::tone_map(double exposure) const {
  const Gl& gl = *gl_;
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, display_framebuffer_.get());
  gl.Viewport(0, 0, width_, height_);
  gl.UseProgram(tone_map_program_.get());
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, colour_.get());
  gl.Uniform1i(gl.GetUniformLocation(tone_map_program_.get(), "u_colour"), 0);
  gl.Uniform1f(gl.GetUniformLocation(tone_map_program_.get(), "u_exposure"),
               static_cast<float>(exposure));
  gl.BindVertexArray(empty_vertex_array_.get());
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.UseProgram(0);
}

Result<FrameReport> Frame::render(atmosphere::SkyRenderer& renderer, const FrameInputs& inputs,
                                  const atmosphere::DrawOptions& sky_options,
                                  const atmosphere::CompositeOptions& composite_options,
                                  FrameCapture* capture) {
  FrameReport report;
  const Gl& gl = *gl_;
  const atmosphere::Viewport viewport{0, 0, width_, height_};

  // 1. The engine's opaque pass. Colour cleared to alpha 0 (only the capture
  //    looks at it: the sky pass overwrites every pixel the geometry leaves).
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, scene_framebuffer_.get());
  gl.Viewport(0, 0, width_, height_);
  const GLfloat clear_colour[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLfloat far_depth = reversed_z_ ? 0.0f : 1.0f;
  gl.ClearBufferfv(GL_COLOR, 0, clear_colour);
  gl.DepthMask(GL_TRUE);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(reversed_z_ ? GL_GREATER : GL_LESS);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  draw_geometry(inputs);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DEPTH_TEST);
  if (capture != nullptr) capture->geometry = read_linear();

  // 2. The sky, behind the geometry: the same SceneView the composite gets, so
  //    that the two meet at the far plane without a seam. The module sets the
  //    depth test it needs (GL_LEQUAL, or GL_GEQUAL for reversed Z) and
  //    restores ours; it builds what is out of date first (its programs on the
  //    first frame; the transmittance and multiple-scattering tables when the
  //    atmosphere changed; the sky-view table when the sun or the camera's
  //    altitude moved).
  if (Status s = renderer.draw(inputs.view, {scene_framebuffer_.get(), viewport}, sky_options);
      !s) {
    return Error{"the sky pass: " + s.message()};
  }
  report.sky = renderer.last_report();
  // 3. Aerial perspective and fog over the geometry, read from our depth
  //    texture. Its aerial-perspective volume is rebuilt when the camera moves
  //    or turns (last_report() says so).
  const atmosphere::CompositeTarget composite{composite_framebuffer_.get(), viewport, depth_.get(),
                                              atmosphere::SceneDepth::kDepthTexture};
  if (Status s = renderer.composite(inputs.view, composite, composite_options); !s) {
    return Error{"the aerial perspective: " + s.message()};
  }
  report.composite = renderer.last_report();
  if (capture != nullptr) capture->composited = read_linear();

  // 4. The engine's tone map into the display.
  tone_map(inputs.exposure);
  if (capture != nullptr) capture->display = read_display();
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"the frame left GL error " + gl_hex(error)};
  }
  return report;
}

std::vector<glm::vec4> Frame::read_linear() const {
  const Gl& gl = *gl_;
  std::vector<glm::vec4> pixels(static_cast<size_t>(width_) * height_);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, composite_framebuffer_.get());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return pixels;
}

std::vector<std::uint8_t> Frame::read_display() const {
  const Gl& gl = *gl_;
  std::vector<std::uint8_t> pixels(static_cast<size_t>(width_) * height_ * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, display_framebuffer_.get());
  // The window's default framebuffer: its back buffer, before the swap.
  gl.ReadBuffer(display_framebuffer_.get() != 0 ? GL_COLOR_ATTACHMENT0 : GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return pixels;
}

}  // namespace example_engine
