// The shared shader maths (shaders/atmosphere_functions.glsl) compiled as C++, in
// namespace atmosphere::shader. The repository root is on the include path of the
// library and of the tests.
//
// The GLSL file is written once for both languages and has no `inline`, so it is
// included into an unnamed namespace: every translation unit that includes this
// header gets its own internal-linkage copy (no ODR clash between the library and
// a test that both include it). A translation unit uses only some of the
// functions, so -Wunused-function is silenced around the include (the only
// warning switched off; -Wconversion stays on: the file writes float literals
// with an `f` suffix and converts explicitly).
#pragma once

#include "glsl_cpp.h"

namespace atmosphere::shader {
namespace {  // NOLINT(google-build-namespaces): see above

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-const-variable"
#include "shaders/atmosphere_functions.glsl"
#pragma GCC diagnostic pop

}  // namespace
}  // namespace atmosphere::shader

#include "atmosphere/shader_atmosphere.h"

namespace atmosphere::shader {
namespace {  // NOLINT(google-build-namespaces)

// The public plain-float ShaderAtmosphere as the shader structs (the uniforms'
// C++ twins).
inline DensityProfile to_shader(const ShaderDensityProfile& p) {
  DensityProfile out;
  out.type = p.type;
  out.scale_height = p.scale_height;
  out.center = p.center;
  out.half_width = p.half_width;
  return out;
}

inline AtmosphereParameters to_shader(const ShaderAtmosphere& a) {
  AtmosphereParameters out;
  out.bottom_radius = a.bottom_radius;
  out.top_radius = a.top_radius;
  out.rayleigh_density = to_shader(a.rayleigh_density);
  out.mie_density = to_shader(a.mie_density);
  out.ozone_density = to_shader(a.ozone_density);
  out.mie_phase_model = a.mie_phase_model;
  out.mie_g = a.mie_g;
  out.sun_angular_radius = a.sun_angular_radius;
  out.transmittance_width = a.transmittance_width;
  out.transmittance_height = a.transmittance_height;
  return out;
}

inline AtmosphereBand to_shader(const ShaderBand& b) {
  AtmosphereBand out;
  out.rayleigh_scattering = b.rayleigh_scattering;
  out.mie_scattering = b.mie_scattering;
  out.mie_extinction = b.mie_extinction;
  out.ozone_absorption = b.ozone_absorption;
  out.solar_irradiance = b.solar_irradiance;
  out.ground_albedo = b.ground_albedo;
  return out;
}

}  // namespace
}  // namespace atmosphere::shader
