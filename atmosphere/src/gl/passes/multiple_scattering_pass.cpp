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
  // The altitude rows and the ground's sky irradiance, Psi and its anisotropy
  // for each band (multiple_scattering.glsl).
  const TableSize size{shape.width, shape.height + 1, 2 * shape.bands};
  const std::vector<std::pair<std::string, int>> samplers = {
      {"u_transmittance", bindings.texture_unit},
      {"u_multiple_scattering", bindings.multiple_scattering_unit()}};
  for (int t = 0; t < (shape.iterations > 0 ? 2 : 1); ++t) {
    Result<GlName> texture =
        make_table_texture(gl, bindings.multiple_scattering_unit(), size, what);
    if (!texture) return Error{texture.message()};
    pass.textures_[t] = std::move(texture).value();
  }
  for (int iterate = 0; iterate < (shape.iterations > 0 ? 2 : 1); ++iterate) {
    const std::vector<std::string> defines = {
        "ATMOSPHERE_BANDS " + std::to_string(shape.bands),
        std::string("ATMOSPHERE_FOG_MEDIUM ") + (shape.fog_medium ? "true" : "false"),
        std::string("ATMOSPHERE_MS_ITERATE ") + (iterate != 0 ? "true" : "false"),
        "ATMOSPHERE_MS_ZENITH_DIRECTIONS " + std::to_string(shape.zenith_directions),
        "ATMOSPHERE_MS_AZIMUTH_DIRECTIONS " + std::to_string(shape.azimuth_directions),
        "ATMOSPHERE_MS_SAMPLES " + std::to_string(shape.samples)};
    for (int t = 0; t < (iterate != 0 ? 2 : 1); ++t) {
      Result<LayeredTableDraws> draws = LayeredTableDraws::create(
          gl, bindings, pass.textures_[t].get(), size, "multiple_scattering_table.frag.glsl",
          defines, samplers, what, 2);
      if (!draws) return Error{draws.message()};
      (iterate != 0 ? pass.iterations_[t] : pass.first_).emplace(std::move(draws).value());
    }
  }
  return pass;
}

void MultipleScatteringPass::build(GLuint atmosphere_buffer, GLuint transmittance,
                                   GLuint sampler) const {
  const GlApi& gl = *gl_;
  GlStateDeclaration declared;
  // The units bind() binds: the transmittance table's and the previous
  // iteration's (the multiple-scattering unit).
  declared.texture_units = {bindings_.texture_unit, bindings_.multiple_scattering_unit()};
  const auto bind = [&](GLuint previous) {
    const auto unit = static_cast<GLuint>(bindings_.texture_unit);
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, transmittance);
    gl.BindSampler(unit, sampler);
    const auto ms_unit = static_cast<GLuint>(bindings_.multiple_scattering_unit());
    gl.ActiveTexture(GL_TEXTURE0 + ms_unit);
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, previous);
    gl.BindSampler(ms_unit, sampler);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(bindings_.uniform_binding),
                      atmosphere_buffer);
  };
  first_->run(declared, [&] { bind(0); });
  for (int k = 1; k <= shape_.iterations; ++k) {
    iterations_[k % 2]->run(declared, [&] { bind(textures_[(k - 1) % 2].get()); });
  }
}

std::vector<float> MultipleScatteringPass::read() const {
  return read_table_texture(*gl_, bindings_.multiple_scattering_unit(), texture(),
                            {shape_.width, shape_.height + 1, 2 * shape_.bands});
}

}  // namespace atmosphere::gl
