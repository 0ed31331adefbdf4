// The GPU atmosphere: the transmittance table (built on the GPU from the
// atmosphere block, gl/passes/transmittance_table_pass.h), the RGB mode's
// colour weights, and the two uniform buffers the passes read (the atmosphere
// block, re-sent when the atmosphere, its fog or the colour change, and the
// view block, re-sent every draw), bound for the passes. Each is redone only
// when what it is computed from changes: the table when its key
// (transmittance_table_key: the radii, profiles and extinction at the
// wavelengths, the size and the samples) does, the colour fit when its inputs
// (sky_colour_fit_inputs: all but the GL fog modes) or the wavelengths do.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/core/gl_state.h"
#include "gl/passes/colour_fit_pass.h"
#include "gl/passes/multiple_scattering_pass.h"
#include "gl/passes/transmittance_table_pass.h"
#include "shader_types.h"

namespace atmosphere::gl {

class GpuAtmosphere {
 public:
  GpuAtmosphere(const GlApi& gl, const RendererOptions& options);

  // Brings the table, the colour weights and the atmosphere block up to date
  // for `params` and `colour` (`changed`: either, or the quality, differs from
  // the last call's), doing only what their change needs, and says what it did
  // in `report`. The caller's GL state is restored (table builds and uniform
  // upload, renderer.h).
  Status update(const AtmosphereParams& params, const ColourSettings& colour,
                const QualitySettings& quality, bool changed, RenderReport& report);

  // Brings the multiple-scattering table up to date for the atmosphere of the
  // last update() (built only when the atmosphere block or the table's quality
  // changed since it was last built), and says so in `report`. Called by the
  // draws that ask for multiple scattering, so that a renderer that never
  // does never builds it. The caller's GL state is restored.
  Status update_multiple_scattering(const QualitySettings& quality, RenderReport& report);

  // Uploads one draw's view block (the uniform upload state of renderer.h).
  void upload_view(const shader::ViewParameters& view) const;

  // Binds the transmittance table and the multiple-scattering table (with
  // their sampler) to their texture units (PassBindings) and the blocks to
  // their binding points; the caller has declared that state.
  void bind() const;

  // The table as last built (null before the first update).
  const TransmittanceTablePass* table() const { return table_ ? &*table_ : nullptr; }
  // The multiple-scattering table as last built (null before the first build).
  const MultipleScatteringPass* multiple_scattering() const {
    return multiple_scattering_ ? &*multiple_scattering_ : nullptr;
  }
  // The RGB mode's colour fit on the GPU (null before its first fit).
  const ColourFitPass* colour_fit() const { return colour_fit_ ? &*colour_fit_ : nullptr; }
  // The atmosphere block as last uploaded.
  const shader::AtmosphereUniforms& uniforms() const { return uniforms_; }

 private:
  GlStateDeclaration uniform_upload_state() const;
  PassBindings bindings() const { return {options_.texture_unit, options_.uniform_buffer_binding}; }

  const GlApi& gl_;
  RendererOptions options_;
  std::optional<TransmittanceTablePass> table_;
  std::vector<double> table_key_;  // what table_ holds (empty: nothing yet)
  // The RGB mode's fitted weights and what they were fitted to
  // (params_to_json of sky_colour_fit_inputs, then the wavelengths).
  std::string fit_key_;
  std::vector<glm::dvec3> fit_weights_;
  std::optional<ColourFitPass> colour_fit_;  // the fit's GPU pass, made on the first fit
  std::optional<MultipleScatteringPass> multiple_scattering_;
  // What multiple_scattering_ holds: the atmosphere block without the GL fog
  // modes and the colour weights, which it does not depend on (its shape is
  // the pass's own).
  std::vector<unsigned char> multiple_scattering_key_;
  GlName sampler_;
  GlName atmosphere_buffer_;
  shader::AtmosphereUniforms uniforms_{};
  GlName view_buffer_;
};

}  // namespace atmosphere::gl
