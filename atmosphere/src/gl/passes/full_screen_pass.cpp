#include "gl/passes/full_screen_pass.h"

#include <utility>

#include "gl/core/shader_library.h"
#include "shader_types.h"

namespace atmosphere::gl {
namespace {

// Binds uniform block `name` of `program` to `binding`, after checking that its
// std140 size is the C++ struct's.
Status bind_block(const GlApi& gl, GLuint program, const std::string& program_name,
                  const char* name, GLuint binding, std::size_t cpp_size) {
  const GLuint index = gl.GetUniformBlockIndex(program, name);
  if (index == GL_INVALID_INDEX) return {};  // not used by this program
  GLint size = 0;
  gl.GetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  if (static_cast<std::size_t>(size) != cpp_size) {
    return Error{"atmosphere: program " + program_name + ": uniform block " + name + " is " +
                 std::to_string(size) + " bytes in GLSL but " + std::to_string(cpp_size) +
                 " in C++ (shaders/shared/params.glsl must keep to rows of 16 bytes)"};
  }
  gl.UniformBlockBinding(program, index, binding);
  return {};
}

const char* flag(bool on) { return on ? "true" : "false"; }

}  // namespace

std::vector<std::string> PassVariant::defines() const {
  return {"ATMOSPHERE_BANDS " + std::to_string(bands),
          std::string("ATMOSPHERE_RAYLEIGH ") + flag(rayleigh),
          std::string("ATMOSPHERE_MIE ") + flag(mie),
          std::string("ATMOSPHERE_OZONE ") + flag(ozone),
          std::string("ATMOSPHERE_FOG_MEDIUM ") + flag(fog_medium),
          std::string("ATMOSPHERE_MULTIPLE_SCATTERING ") + flag(multiple_scattering),
          std::string("ATMOSPHERE_AERIAL_PERSPECTIVE ") + flag(aerial_perspective),
          std::string("ATMOSPHERE_AERIAL_VOLUME ") + flag(aerial_volume),
          std::string("ATMOSPHERE_SKY_VIEW_TABLE ") + flag(sky_view_table),
          "ATMOSPHERE_CAMERA_MODEL " + std::to_string(camera_model),
          "ATMOSPHERE_OUTPUT_MODE " + std::to_string(output_mode)};
}

std::string PassVariant::describe() const {
  std::string media;
  for (const auto& [on, name] : {std::pair{rayleigh, "rayleigh"}, std::pair{mie, "mie"},
                                 std::pair{ozone, "ozone"}, std::pair{fog_medium, "fog"}}) {
    if (on) media += (media.empty() ? "" : "+") + std::string(name);
  }
  static const char* const kCameras[] = {"perspective", "fisheye", "equirect", "matrices",
                                         "cubemap"};
  static const char* const kOutputs[] = {"linear", "tone-mapped sRGB", "view direction"};
  std::string text =
      "bands " + std::to_string(bands) + ", media " + (media.empty() ? "none" : media) +
      ", camera " + (camera_model >= 0 && camera_model < 5 ? kCameras[camera_model] : "?") +
      ", output " + (output_mode >= 0 && output_mode < 3 ? kOutputs[output_mode] : "?");
  text += multiple_scattering ? ", multiple scattering" : ", single scattering";
  if (sky_view_table) text += ", sky-view table";
  if (!aerial_perspective) text += ", no aerial perspective";
  if (aerial_volume) text += ", aerial-perspective volume";
  return text;
}

namespace {

// Binds the program's uniform blocks to the renderer's binding points (their
// sizes checked) and its sampler (or image) uniforms to their units.
Result<GlName> finish_program(const GlApi& gl, GLuint built, const std::string& name,
                              const PassBindings& bindings,
                              const std::vector<std::pair<std::string, int>>& samplers) {
  GlName program = adopt_program(gl, built);
  const auto binding = static_cast<GLuint>(bindings.uniform_binding);
  if (Status s = bind_block(gl, program.get(), name, "AtmosphereBlock", binding,
                            sizeof(shader::AtmosphereUniforms));
      !s) {
    return Error{s.message()};
  }
  if (Status s = bind_block(gl, program.get(), name, "ViewBlock", binding + 1,
                            sizeof(shader::ViewParameters));
      !s) {
    return Error{s.message()};
  }
  GlStateDeclaration current_program;
  current_program.program = true;
  GlStateScope scope(gl, current_program);
  gl.UseProgram(program.get());
  for (const auto& [uniform, unit] : samplers) {
    gl.Uniform1i(gl.GetUniformLocation(program.get(), uniform.c_str()), unit);
  }
  return program;
}

}  // namespace

Result<GlName> build_pass_program(const GlApi& gl, const std::string& vertex_name,
                                  const std::string& fragment_name,
                                  const std::vector<std::string>& defines,
                                  const PassBindings& bindings,
                                  const std::vector<std::pair<std::string, int>>& samplers) {
  Result<ShaderSource> vertex = embedded_shader(vertex_name, defines);
  if (!vertex) return Error{vertex.message()};
  Result<ShaderSource> fragment = embedded_shader(fragment_name, defines);
  if (!fragment) return Error{fragment.message()};
  Result<GLuint> built = build_program(gl, fragment_name, *vertex, *fragment);
  if (!built) return Error{built.message()};
  return finish_program(gl, *built, fragment_name, bindings, samplers);
}

Result<GlName> build_compute_pass_program(const GlApi& gl, const std::string& compute_name,
                                          const std::vector<std::string>& defines,
                                          const PassBindings& bindings,
                                          const std::vector<std::pair<std::string, int>>& units) {
  Result<ShaderSource> compute = embedded_shader(compute_name, defines);
  if (!compute) return Error{compute.message()};
  Result<GLuint> built = build_compute_program(gl, compute_name, *compute);
  if (!built) return Error{built.message()};
  return finish_program(gl, *built, compute_name, bindings, units);
}

Result<GlName> build_full_screen_program(const GlApi& gl, const std::string& fragment_name,
                                         const PassVariant& variant, const PassBindings& bindings,
                                         const std::vector<std::pair<std::string, int>>& samplers) {
  std::vector<std::pair<std::string, int>> all = samplers;
  all.emplace_back("u_multiple_scattering", bindings.multiple_scattering_unit());
  return build_pass_program(gl, "fullscreen.vert.glsl", fragment_name, variant.defines(), bindings,
                            all);
}

GlStateDeclaration full_screen_pass_state(const PassBindings& bindings, std::vector<int> units,
                                          bool blend) {
  GlStateDeclaration d;
  d.program = true;
  d.vertex_array = true;
  d.framebuffers = true;
  d.viewport = true;
  d.texture_units = std::move(units);
  d.texture_units.push_back(bindings.multiple_scattering_unit());
  d.uniform_binding_first = bindings.uniform_binding;
  d.uniform_binding_count = 2;
  d.raster = true;
  d.depth = true;
  d.blend = blend;
  return d;
}

void begin_full_screen_pass(const GlApi& gl, GLuint framebuffer, const Viewport& viewport,
                            GLuint program, GLuint vertex_array) {
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.Viewport(viewport.x, viewport.y, viewport.width, viewport.height);
  set_plain_raster_state(gl);
  gl.DepthMask(GL_FALSE);
  gl.UseProgram(program);
  gl.BindVertexArray(vertex_array);
}

void draw_full_screen_triangle(const GlApi& gl) { gl.DrawArrays(GL_TRIANGLES, 0, 3); }

}  // namespace atmosphere::gl
