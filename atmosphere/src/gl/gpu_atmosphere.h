// The GPU atmosphere: the transmittance table (built on the CPU, uploaded as a
// GL_TEXTURE_2D_ARRAY) and the two uniform buffers the passes read (the
// atmosphere block, rebuilt only when the atmosphere, its fog or the colour
// change, and the view block, re-sent every draw), bound for the passes.
#pragma once

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/core/gl_state.h"
#include "shader_types.h"
#include "transmittance_table.h"

namespace atmosphere::gl {

class GpuAtmosphere {
 public:
  GpuAtmosphere(const GlApi& gl, const RendererOptions& options);

  // Brings the table and the atmosphere block up to date for `params` and
  // `colour` (`changed`: either differs from the last call's), doing only what
  // their change needs, and says what it did in `report`. The caller's GL state
  // is restored (table upload and uniform upload, renderer.h).
  Status update(const AtmosphereParams& params, const ColourSettings& colour,
                const QualitySettings& quality, bool changed, RenderReport& report);

  // Uploads one draw's view block (the uniform upload state of renderer.h).
  void upload_view(const shader::ViewParameters& view) const;

  // Binds the table (and its sampler) to the texture unit and the blocks to
  // their binding points; the caller has declared that state.
  void bind() const;

  const TransmittanceTable* table() const { return table_; }
  // The atmosphere block as last uploaded.
  const shader::AtmosphereUniforms& uniforms() const { return uniforms_; }

 private:
  Status upload_table(const TransmittanceTable& table);
  GlStateDeclaration uniform_upload_state() const;

  const GlApi& gl_;
  RendererOptions options_;
  TransmittanceTableCache cache_;
  const TransmittanceTable* table_ = nullptr;
  GlName texture_;
  GlName sampler_;
  GlName atmosphere_buffer_;
  shader::AtmosphereUniforms uniforms_{};
  GlName view_buffer_;
};

}  // namespace atmosphere::gl
