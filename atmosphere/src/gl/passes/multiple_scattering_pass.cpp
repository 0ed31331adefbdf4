#include "gl/passes/multiple_scattering_pass.h"

#include <string>
#include <utility>

#include "gl/core/gl_state.h"
#include "shader_types.h"

namespace atmosphere::gl {

Result<MultipleScatteringPass> MultipleScatteringPass::create(
    const GlApi& gl, const PassBindings& bindings, const MultipleScatteringShape& shape) {
  const std::string what = "the multiple-scattering table (" + std::to_string(shape.width) + "x" +
                           std::to_string(shape.height) + ", " + std::to_string(shape.bands) +
                           " layers)";
  if (shape.bands < 1 || shape.bands > shader::kMaxBands || shape.width < 2 || shape.height < 2 ||
      shape.zenith_directions < 1 || shape.azimuth_directions < 1 || shape.samples < 2) {
    return Error{"atmosphere renderer: invalid shape of " + what};
  }
  MultipleScatteringPass pass;
  pass.gl_ = &gl;
  pass.bindings_ = bindings;
  pass.shape_ = shape;
  // The altitude rows and the ground's sky irradiance (multiple_scattering.glsl).
  const TableSize size{shape.width, shape.height + 1, shape.bands};
  Result<GlName> texture = make_table_texture(gl, bindings.multiple_scattering_unit(), size, what);
  if (!texture) return Error{texture.message()};
  pass.texture_ = std::move(texture).value();
  const std::vector<std::string> defines = {
      "ATMOSPHERE_BANDS " + std::to_string(shape.bands),
      std::string("ATMOSPHERE_FOG_MEDIUM ") + (shape.fog_medium ? "true" : "false"),
      "ATMOSPHERE_MS_ZENITH_DIRECTIONS " + std::to_string(shape.zenith_directions),
      "ATMOSPHERE_MS_AZIMUTH_DIRECTIONS " + std::to_string(shape.azimuth_directions),
      "ATMOSPHERE_MS_SAMPLES " + std::to_string(shape.samples)};
  Result<LayeredTableDraws> draws = LayeredTableDraws::create(
      gl, bindings, pass.texture_.get(), size, "multiple_scattering_table.frag.glsl", defines,
      {{"u_transmittance", bindings.texture_unit}}, what);
  if (!draws) return Error{draws.message()};
  pass.draws_.emplace(std::move(draws).value());
  return pass;
}

void MultipleScatteringPass::build(GLuint atmosphere_buffer, GLuint transmittance,
                                   GLuint sampler) const {
  const GlApi& gl = *gl_;
  GlStateDeclaration declared;
  declared.texture_units = {bindings_.texture_unit};
  draws_->run(declared, [&] {
    const auto unit = static_cast<GLuint>(bindings_.texture_unit);
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, transmittance);
    gl.BindSampler(unit, sampler);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(bindings_.uniform_binding),
                      atmosphere_buffer);
  });
}

std::vector<float> MultipleScatteringPass::read() const {
  return read_table_texture(*gl_, bindings_.multiple_scattering_unit(), texture_.get(),
                            {shape_.width, shape_.height + 1, shape_.bands});
}

}  // namespace atmosphere::gl
