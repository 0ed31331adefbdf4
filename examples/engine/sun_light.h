// The sunlight that lights the engine's own geometry, in the units of the
// atmosphere module's output: the sun's illuminance after its path through the
// atmosphere, as linear sRGB "lux per channel", so that a Lambertian surface
// of albedo a shows a radiance a E cos(theta) / pi in cd m^-2, the unit the
// module's sky and aerial perspective are in. Lit this way, the engine's
// geometry and the module's sky need no relative scale factor: one exposure
// serves both.
#pragma once

#include <glm/vec3.hpp>

#include "atmosphere/params.h"

namespace example_engine {

struct SunLight {
  glm::dvec3 illuminance_lux{0.0};  // on a surface facing the sun, linear sRGB, lx
};

// The sun at `elevation_rad` above the horizon, seen from `altitude_m` above
// the ground of `params`: the spectral solar irradiance at the top times the
// transmittance along the sun's ray (zero once the ground hides the sun),
// converted to linear sRGB with the CIE 1931 observer. Computed on the CPU in
// double precision from the library's physics functions (optical_depth.h,
// colour.h): once per sun change, not per frame.
SunLight sun_light(const atmosphere::AtmosphereParams& params, double altitude_m,
                   double elevation_rad);

}  // namespace example_engine
