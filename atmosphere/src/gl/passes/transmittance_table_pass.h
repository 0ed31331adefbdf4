// The transmittance table (shaders/shared/transmittance.glsl) built on the
// GPU, into a GL_TEXTURE_2D_ARRAY of RGBA32F with the CPU table's layout
// (transmittance_table.h: one layer of optical depth per band of four
// wavelengths, width texels of view zenith cosine by height texels of
// altitude), from the atmosphere block: each texel's column densities are
// integrated once (compute_transmittance_table_texel_column, which the CPU
// build runs too) and turned into every band's optical depth.
//
// Two paths, the same texels:
//  - kCompute (OpenGL 4.3): one dispatch of transmittance_table.comp.glsl,
//    one invocation per texel, writing every layer by image stores;
//  - kFragment (every OpenGL 3.3 context): full-screen triangles of
//    transmittance_table.frag.glsl into the layers attached as draw buffers,
//    up to GL_MAX_DRAW_BUFFERS (at least 8) layers per draw.
#pragma once

#include <optional>
#include <vector>

#include "atmosphere/renderer.h"
#include "atmosphere/result.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/core/gl_state.h"
#include "gl/passes/full_screen_pass.h"
#include "gl/passes/layered_table.h"
#include "transmittance_table.h"

namespace atmosphere::gl {

enum class TablePath { kFragment, kCompute };

// The path RendererOptions::table_build asks for on this context: kAuto is
// kCompute where the context has compute shaders. An error if kComputeShader
// is asked of a context without them.
Result<TablePath> choose_table_path(const GlApi& gl, TableBuild build);

// The image unit the compute path writes the table through (its binding is
// saved and restored).
inline constexpr int kTableImageUnit = 0;

// What a table is built for.
struct TransmittanceTableShape {
  int bands = 1;  // layers
  int width = 0;
  int height = 0;
  int samples = 0;  // quadrature intervals per part of each texel's ray
  bool operator==(const TransmittanceTableShape& o) const {
    return bands == o.bands && width == o.width && height == o.height && samples == o.samples;
  }
  bool operator!=(const TransmittanceTableShape& o) const { return !(*this == o); }
};

class TransmittanceTablePass {
 public:
  // The programs and the texture for `shape` (sizes >= 2, samples >= 1, bands
  // in [1, kMaxBands], within the context's texture limits) on `path`.
  static Result<TransmittanceTablePass> create(const GlApi& gl, const PassBindings& bindings,
                                               TablePath path,
                                               const TransmittanceTableShape& shape);

  // Builds every layer from the atmosphere block in `atmosphere_buffer` (its
  // transmittance_width and _height this table's size, its bands this
  // table's). The caller's GL state is restored (renderer.h, "Atmosphere tables").
  void build(GLuint atmosphere_buffer) const;

  // Reads the table back (for tests and benchmarks: it waits for the GPU) into
  // data, width, height and layers of a TransmittanceTable; the caller fills
  // in the mapping's radii and the wavelengths.
  TransmittanceTable read() const;

  GLuint texture() const { return texture_.get(); }
  const TransmittanceTableShape& shape() const { return shape_; }
  TablePath path() const { return path_; }

 private:
  TransmittanceTablePass() = default;
  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  TablePath path_ = TablePath::kFragment;
  TransmittanceTableShape shape_;
  GlName texture_;
  GlName compute_program_;
  std::optional<LayeredTableDraws> draws_;  // the fragment path
};

}  // namespace atmosphere::gl
