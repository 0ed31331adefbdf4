#include "gl/passes/transmittance_table_pass.h"

#include <algorithm>
#include <string>
#include <utility>

#include "shader_types.h"

namespace atmosphere::gl {
namespace {

// The compute path's work group: 8 x 8 texels.
constexpr int kGroupWidth = 8;
constexpr int kGroupHeight = 8;

std::vector<std::string> table_defines(const TransmittanceTableShape& shape) {
  return {"ATMOSPHERE_BANDS " + std::to_string(shape.bands),
          "ATMOSPHERE_TABLE_SAMPLES " + std::to_string(shape.samples),
          "ATMOSPHERE_TABLE_GROUP_WIDTH " + std::to_string(kGroupWidth),
          "ATMOSPHERE_TABLE_GROUP_HEIGHT " + std::to_string(kGroupHeight)};
}

std::string shape_text(const TransmittanceTableShape& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + ", " + std::to_string(s.bands) +
         " layers";
}

}  // namespace

Result<TablePath> choose_table_path(const GlApi& gl, TableBuild build) {
  switch (build) {
    case TableBuild::kFragmentShader:
      return TablePath::kFragment;
    case TableBuild::kComputeShader:
      if (!gl.compute_shaders) {
        return Error{
            "atmosphere renderer: options.table_build = kComputeShader needs compute shaders "
            "(OpenGL 4.3), which this context lacks (\"" +
            gl.version_string + "\"); use kAuto or kFragmentShader"};
      }
      return TablePath::kCompute;
    case TableBuild::kAuto:
      break;
  }
  return gl.compute_shaders ? TablePath::kCompute : TablePath::kFragment;
}

Result<TransmittanceTablePass> TransmittanceTablePass::create(
    const GlApi& gl, const PassBindings& bindings, TablePath path,
    const TransmittanceTableShape& shape) {
  GLint max_layers = 0;
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (shape.bands < 1 || shape.bands > shader::kMaxBands || shape.width < 2 || shape.height < 2 ||
      shape.samples < 1) {
    return Error{"atmosphere renderer: invalid transmittance table shape (" + shape_text(shape) +
                 ", " + std::to_string(shape.samples) + " samples)"};
  }
  if (shape.bands > max_layers || shape.width > max_size || shape.height > max_size) {
    return Error{"atmosphere renderer: the transmittance table (" + shape_text(shape) +
                 ") exceeds this context's limits (GL_MAX_TEXTURE_SIZE " +
                 std::to_string(max_size) + ", GL_MAX_ARRAY_TEXTURE_LAYERS " +
                 std::to_string(max_layers) + ")"};
  }
  TransmittanceTablePass pass;
  pass.gl_ = &gl;
  pass.bindings_ = bindings;
  pass.path_ = path;
  pass.shape_ = shape;
  const std::vector<std::string> defines = table_defines(shape);
  if (path == TablePath::kCompute) {
    Result<GlName> program = build_compute_pass_program(
        gl, "transmittance_table.comp.glsl", defines, bindings, {{"u_table", kTableImageUnit}});
    if (!program) return Error{program.message()};
    pass.compute_program_ = std::move(program).value();
  } else {
    GLint max_draw_buffers = 1;
    GLint max_attachments = 1;
    gl.GetIntegerv(GL_MAX_DRAW_BUFFERS, &max_draw_buffers);
    gl.GetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &max_attachments);
    const int per_draw = std::clamp(std::min(max_draw_buffers, max_attachments), 1, 8);
    for (int first = 0; first < shape.bands; first += per_draw) {
      Draw draw;
      draw.first = first;
      draw.count = std::min(per_draw, shape.bands - first);
      std::vector<std::string> draw_defines = defines;
      draw_defines.push_back("ATMOSPHERE_TABLE_FIRST_BAND " + std::to_string(draw.first));
      draw_defines.push_back("ATMOSPHERE_TABLE_OUTPUTS " + std::to_string(draw.count));
      Result<GlName> program = build_pass_program(
          gl, "table.vert.glsl", "transmittance_table.frag.glsl", draw_defines, bindings, {});
      if (!program) return Error{program.message()};
      draw.program = std::move(program).value();
      draw.framebuffer = make_framebuffer(gl);
      pass.draws_.push_back(std::move(draw));
    }
    pass.vertex_array_ = make_vertex_array(gl);
  }

  pass.texture_ = make_texture(gl);
  GlStateDeclaration declared;
  declared.texture_units = {bindings.texture_unit};
  declared.unpack = true;  // a null pointer reads a bound pixel-unpack buffer
  declared.framebuffers = true;
  GlStateScope scope(gl, declared);
  set_default_unpack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings.texture_unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, pass.texture_.get());
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, shape.width, shape.height, shape.bands, 0,
                GL_RGBA, GL_FLOAT, nullptr);
  for (const Draw& draw : pass.draws_) {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, draw.framebuffer.get());
    std::vector<GLenum> buffers;
    for (int k = 0; k < draw.count; ++k) {
      const auto attachment = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + k);
      gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, attachment, pass.texture_.get(), 0,
                                 draw.first + k);
      buffers.push_back(attachment);
    }
    gl.DrawBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
    const GLenum status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      return Error{
          "atmosphere renderer: the transmittance table's framebuffer is incomplete (status 0x" +
          std::to_string(status) + ")"};
    }
  }
  if (Status s =
          check_gl_errors(gl, "creating the transmittance table (" + shape_text(shape) + ")");
      !s) {
    return Error{s.message()};
  }
  return pass;
}

void TransmittanceTablePass::build(GLuint atmosphere_buffer) const {
  const GlApi& gl = *gl_;
  const auto binding = static_cast<GLuint>(bindings_.uniform_binding);
  if (path_ == TablePath::kCompute) {
    GlStateDeclaration declared;
    declared.program = true;
    declared.uniform_binding_first = bindings_.uniform_binding;
    declared.uniform_binding_count = 1;
    declared.image_unit = kTableImageUnit;
    GlStateScope scope(gl, declared);
    gl.UseProgram(compute_program_.get());
    gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffer);
    gl.BindImageTexture(kTableImageUnit, texture_.get(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    gl.DispatchCompute(static_cast<GLuint>((shape_.width + kGroupWidth - 1) / kGroupWidth),
                       static_cast<GLuint>((shape_.height + kGroupHeight - 1) / kGroupHeight), 1);
    // The passes read the table with texture(), read() with glGetTexImage:
    // make the image stores visible to both.
    gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    return;
  }
  GlStateDeclaration declared = full_screen_pass_state(bindings_, {}, false);
  declared.uniform_binding_count = 1;
  GlStateScope scope(gl, declared);
  for (const Draw& draw : draws_) {
    begin_full_screen_pass(gl, draw.framebuffer.get(), {0, 0, shape_.width, shape_.height},
                           draw.program.get(), vertex_array_.get());
    gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffer);
    draw_full_screen_triangle(gl);
  }
}

TransmittanceTable TransmittanceTablePass::read() const {
  const GlApi& gl = *gl_;
  TransmittanceTable table;
  table.width = shape_.width;
  table.height = shape_.height;
  table.layers = shape_.bands;
  table.data.assign(static_cast<std::size_t>(shape_.width) *
                        static_cast<std::size_t>(shape_.height) *
                        static_cast<std::size_t>(shape_.bands) * 4,
                    0.0f);
  GlStateDeclaration declared;
  declared.texture_units = {bindings_.texture_unit};
  declared.pack = true;
  GlStateScope scope(gl, declared);
  set_default_pack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings_.texture_unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, texture_.get());
  gl.GetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, table.data.data());
  return table;
}

}  // namespace atmosphere::gl
