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
  const TableSize size{shape.width, shape.height, shape.bands};
  const std::string what = "the transmittance table (" + shape_text(shape) + ")";
  Result<GlName> texture = make_table_texture(gl, bindings.texture_unit, size, what);
  if (!texture) return Error{texture.message()};
  pass.texture_ = std::move(texture).value();
  const std::vector<std::string> defines = table_defines(shape);
  if (path == TablePath::kCompute) {
    Result<GlName> program = build_compute_pass_program(
        gl, "transmittance_table.comp.glsl", defines, bindings, {{"u_table", kTableImageUnit}});
    if (!program) return Error{program.message()};
    pass.compute_program_ = std::move(program).value();
  } else {
    Result<LayeredTableDraws> draws =
        LayeredTableDraws::create(gl, bindings, pass.texture_.get(), size,
                                  "transmittance_table.frag.glsl", defines, {}, what);
    if (!draws) return Error{draws.message()};
    pass.draws_.emplace(std::move(draws).value());
  }
  if (Status s = check_gl_errors(gl, "creating " + what); !s) return Error{s.message()};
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
  draws_->run({}, [&] { gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffer); });
}

TransmittanceTable TransmittanceTablePass::read() const {
  const GlApi& gl = *gl_;
  TransmittanceTable table;
  table.width = shape_.width;
  table.height = shape_.height;
  table.layers = shape_.bands;
  table.data = read_table_texture(gl, bindings_.texture_unit, texture_.get(),
                                  {shape_.width, shape_.height, shape_.bands});
  return table;
}

}  // namespace atmosphere::gl
