// Internal (the renderer's plumbing; tests include it from atmosphere/src).
// The multiple-scattering table (shaders/shared/multiple_scattering.glsl)
// built on the CPU from the shared shader maths: the GPU pass's twin
// (gl/passes/multiple_scattering_pass.h), which the tests compare it with, and
// the table of the CPU's march (tests, measurements).
//
// Layout as TransmittanceTable's: `layers` layers (one per band), each
// `height` rows: quality.multiple_scattering_height rows of altitude from the
// ground up, then the ground's sky irradiance (W m^-2 nm^-1); each row `width`
// texels of the sun's zenith cosine from -1 to 1, 4 floats per texel (ln of
// Psi_ms in W m^-2 sr^-1 nm^-1, per wavelength of the band: see
// encode_multiple_scattering in multiple_scattering.glsl).
#pragma once

#include <vector>

#include "atmosphere/quality.h"
#include "glsl_cpp.h"
#include "shader_types.h"

namespace atmosphere {

struct MultipleScatteringTable {
  int width = 0;
  int height = 0;
  int layers = 0;
  std::vector<float> data;
  double build_seconds = 0.0;  // wall time of the build

  // The table as the shared maths read it (sampler2DArray of glsl_cpp.h),
  // from layer `first_layer` on; valid while the table lives.
  shader::sampler2DArray sampler(int first_layer = 0) const;
};

// The table (Hillaire's, then multiple_scattering_iterations passes of the
// fixed-point iteration) of QualitySettings' multiple_scattering_* knobs for the
// atmosphere block `uniforms` (its multiple_scattering_width and _height are
// set from `quality`) and its transmittance table `transmittance`, on
// `threads` threads (0: every hardware thread).
MultipleScatteringTable build_multiple_scattering_table(shader::AtmosphereUniforms& uniforms,
                                                        const shader::sampler2DArray& transmittance,
                                                        const QualitySettings& quality,
                                                        int threads = 0);

}  // namespace atmosphere
