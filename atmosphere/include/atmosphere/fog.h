// Fog: OpenGL fixed-function fog (LINEAR, EXP, EXP2, exactly as the OpenGL 2.1
// specification defines it, section 3.10) and a physical fog medium that is
// integrated with the atmosphere as one more medium. A FogParams is part of
// AtmosphereParams (its `fog` section in the JSON file, docs/parameters.md).
//
// How fog combines with the atmosphere, on every path (reference, GPU):
//  - kMedium: the fog is a fourth medium. Along a view ray its extinction joins
//    the atmosphere's in one transmittance T, and its in-scattering (sunlight
//    through the atmosphere's and the fog's transmittance, times its phase
//    function, plus an isotropic ambient radiance) joins the atmosphere's in one
//    in-scattering integral S: a scene point of colour C is seen as T C + S, and
//    the sky is seen through the fog too.
//  - kLinear, kExp, kExp2: the GL modes act as the fixed-function stage does,
//    last, on scene colour that already has the atmosphere's aerial perspective:
//      C_out = f (T C_scene + S) + (1 - f) C_fog,
//    f = (end - c) / (end - start) (LINEAR), exp(-density c) (EXP),
//    exp(-(density c)^2) (EXP2), clamped to [0, 1], with c the eye-plane depth
//    or the radial distance to the scene point. They apply to scene geometry
//    only: as in fixed-function GL, the sky (no fragment, no distance) is not
//    fogged.
#pragma once

#include <glm/vec3.hpp>

#include "atmosphere/profile.h"
#include "atmosphere/spectrum.h"

namespace atmosphere {

enum class FogMode {
  kLinear,  // f = (end - c) / (end - start)
  kExp,     // f = exp(-density c)
  kExp2,    // f = exp(-(density c)^2)
  kMedium,  // a physical medium integrated with the atmosphere
};

// What `c` is for the GL modes (the GL default is the eye-plane depth).
enum class FogDistance {
  kEyePlane,  // the depth along the camera's forward axis (GL's eye-space -z)
  kRadial,    // the distance from the camera along the view ray
};

struct FogParams {
  FogMode mode = FogMode::kExp;

  // --- The GL modes ---
  double start_m = 0.0;        // kLinear: m, finite, != end_m
  double end_m = 1.0;          // kLinear: m, finite
  double density_per_m = 0.0;  // kExp, kExp2: m^-1, >= 0
  glm::dvec3 colour{0.0};      // linear sRGB, cd m^-2, each >= 0
  FogDistance distance = FogDistance::kEyePlane;

  // --- kMedium ---
  // Extinction coefficient at density 1, m^-1, >= 0.
  SpectrumSpec extinction_per_m = SpectrumSpec::constant(0.0);
  // Single-scattering albedo (scattering / extinction), [0, 1].
  SpectrumSpec albedo = SpectrumSpec::constant(1.0);
  // Henyey-Greenstein asymmetry parameter, (-1, 1).
  double g = 0.0;
  // kConstant (homogeneous fog, everywhere in the atmosphere's shell) or
  // kExponential (height fog, exp(-altitude / scale height), altitude above the
  // ground). Tent profiles are not supported for fog.
  DensityProfile density = DensityProfile::constant();
  // Isotropic ambient radiance lighting the fog (a stand-in for skylight),
  // W m^-2 sr^-1 nm^-1, >= 0. It is scattered by the fog only.
  SpectrumSpec ambient_radiance = SpectrumSpec::constant(0.0);
  // No fog closer to the camera than this distance along the view ray, m, >= 0.
  double start_distance_m = 0.0;
  // The fog's opacity 1 - T_fog along a view ray is at most this, [0, 1]: the
  // fog ends where its optical depth (at the wavelength where its extinction is
  // largest) reaches -ln(1 - max_opacity), so 1 keeps all of it.
  double max_opacity = 1.0;
};

// The fog medium's largest extinction over 360-830 nm, m^-1 (0 unless kMedium).
double fog_max_extinction_per_m(const FogParams& fog);
// Where a kMedium fog ends along a view ray, as the fog's column density (m, the
// integral of its relative density along the ray from start_distance_m) at which
// its optical depth at fog_max_extinction_per_m reaches -ln(1 - max_opacity).
// Infinity when max_opacity is 1 or the fog has no extinction; 0 when
// max_opacity is 0. Every path uses this one definition.
double fog_cutoff_column_m(const FogParams& fog);

}  // namespace atmosphere
