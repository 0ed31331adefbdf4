// The shared shader maths (shader_functions.h) plus the functions only the
// tests use (shader_test_functions.glsl), compiled as C++, and the builders of
// the shader structs (shader_uniforms.h).
#pragma once

#include "shader_functions.h"
#include "shader_uniforms.h"

namespace atmosphere::shader {
namespace {  // NOLINT(google-build-namespaces): see shader_functions.h

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include "support/shader_test_functions.glsl"
#pragma GCC diagnostic pop

// `u` with only band 0, whose lanes 0, 1, 2 go to the red, green and blue sums
// unweighted: march_view_ray then returns band 0's radiance lane by lane.
inline AtmosphereUniforms lane_uniforms(AtmosphereUniforms u) {
  u.atmosphere.band_count = 1;
  u.colours[0] = BandColour{};
  u.colours[0].radiance_to_red = vec4(1.0f, 0.0f, 0.0f, 0.0f);
  u.colours[0].radiance_to_green = vec4(0.0f, 1.0f, 0.0f, 0.0f);
  u.colours[0].radiance_to_blue = vec4(0.0f, 0.0f, 1.0f, 0.0f);
  return u;
}

}  // namespace
}  // namespace atmosphere::shader
