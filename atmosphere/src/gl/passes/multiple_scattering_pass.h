// The multiple-scattering table (shaders/shared/multiple_scattering.glsl)
// built on the GPU when the atmosphere changes: full-screen triangles of
// multiple_scattering_table.frag.glsl into a GL_TEXTURE_2D_ARRAY of RGBA32F
// (a layer of ln Psi_ms per band, then a layer of its anisotropy per band;
// width texels of the sun's zenith cosine by
// height texels of altitude, and a top row of the ground's sky irradiance),
// reading the transmittance table; then `iterations` passes of the fixed-point
// iteration (multiple_scattering.glsl), each reading the table before it, into
// the other of two textures. Every OpenGL
// 3.3 context runs it (the table is small: no compute path).
#pragma once

#include <optional>
#include <vector>

#include "atmosphere/result.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/passes/full_screen_pass.h"
#include "gl/passes/layered_table.h"

namespace atmosphere::gl {

// What a table is built for (QualitySettings' multiple_scattering_* knobs).
struct MultipleScatteringShape {
  int bands = 1;  // layers
  int width = 0;
  int height = 0;
  int zenith_directions = 0;
  int azimuth_directions = 0;
  int samples = 0;
  int iterations = 0;       // passes of the fixed-point iteration after Hillaire's
  bool fog_medium = false;  // the fog medium scatters too
  bool operator==(const MultipleScatteringShape& o) const {
    return bands == o.bands && width == o.width && height == o.height &&
           zenith_directions == o.zenith_directions && azimuth_directions == o.azimuth_directions &&
           samples == o.samples && fog_medium == o.fog_medium;
  }
  bool operator!=(const MultipleScatteringShape& o) const { return !(*this == o); }
};

class MultipleScatteringPass {
 public:
  // The programs and the texture for `shape`; the table reads the
  // transmittance table on bindings.texture_unit and is created through unit
  // bindings.multiple_scattering_unit().
  static Result<MultipleScatteringPass> create(const GlApi& gl, const PassBindings& bindings,
                                               const MultipleScatteringShape& shape);

  // Builds every layer from the atmosphere block in `atmosphere_buffer` (its
  // multiple_scattering_width and _height this table's size) and the
  // transmittance table `transmittance` with `sampler`. The caller's GL state
  // is restored.
  void build(GLuint atmosphere_buffer, GLuint transmittance, GLuint sampler) const;

  // The table's texels (for tests: it waits for the GPU), layer by layer.
  std::vector<float> read() const;

  // The table the last pass wrote.
  GLuint texture() const { return textures_[shape_.iterations % 2].get(); }
  const MultipleScatteringShape& shape() const { return shape_; }

 private:
  MultipleScatteringPass() = default;
  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  MultipleScatteringShape shape_;
  GlName textures_[2];
  std::optional<LayeredTableDraws> first_;          // Hillaire's, into textures_[0]
  std::optional<LayeredTableDraws> iterations_[2];  // an iteration into textures_[i]
};

}  // namespace atmosphere::gl
