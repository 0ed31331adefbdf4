// The skylight on the engine's geometry, from the module itself: the sky (sun
// disk left out: the sun is sun_light.h's) drawn into a small equirect
// environment map through SkyRenderer::draw(SkyView), read back, projected on
// spherical harmonics and convolved with the clamped cosine
// (spherical_harmonics.h): the irradiance of a surface facing the zenith. The
// engine redoes it when the sun or the camera's altitude changes, not per
// frame (a 64x32 map: a few milliseconds on llvmpipe).
#pragma once

#include <glm/vec3.hpp>

#include "atmosphere/renderer.h"
#include "atmosphere/result.h"
#include "gl_functions.h"

namespace example_engine {

// The sky's irradiance on a horizontal surface at `altitude_m`, linear sRGB,
// lx, with the sun `sun_elevation_rad` above the horizon.
atmosphere::Result<glm::dvec3> sky_irradiance_up(const Gl& gl, atmosphere::SkyRenderer& renderer,
                                                 double altitude_m, double sun_elevation_rad);

}  // namespace example_engine
