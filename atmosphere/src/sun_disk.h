// The sun disk of the sky pass's sky-view path (shaders/passes/sky.frag.glsl):
// its radiance across the disk as ln L = c0 + c1 x + c2 x^2 per linear sRGB
// channel, x in [-1, 1] from the disk's lower edge to its upper, fitted through
// three points of its visible part (above the horizon) where the sky-view table
// is rebuilt. Each point is the march's own disk radiance, E_sun over the
// disk's solid angle times the transmittance along the view ray (its column
// densities by the shared quadrature, the fog's in closed form), computed on the
// CPU from the shared functions: a few rays per rebuild instead of a band loop
// at every pixel. The transmittance of a ray at the horizon changes by large
// factors across the disk's 0.53 degrees; the log-quadratic follows an
// exponential of a smooth optical depth (measured in tests/test_sun_disk.cpp).
#pragma once

#include <glm/vec4.hpp>

#include "shader_types.h"

namespace atmosphere {

struct SunDiskFit {
  glm::vec4 frame{0.0f};  // ViewParameters::sky_view_frame: (theta_h, mu_low, mu_high, 0)
  glm::vec4 c0{0.0f};
  glm::vec4 c1{0.0f};
  glm::vec4 c2{0.0f};
};

// For a camera at radius r and altitude h (m) in the atmosphere of `u`, the
// sun at zenith cosine mu_s.
SunDiskFit fit_sun_disk(const shader::AtmosphereUniforms& u, float r, float h, float mu_s);

}  // namespace atmosphere
