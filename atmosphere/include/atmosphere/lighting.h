// Sun and sky light for an engine's own lighting: the sun's transmitted
// illuminance for its directional light, and the sky's irradiance (on a
// horizontal surface, and as spherical harmonics for any normal) for its
// ambient light. Both are CPU calls on the parameters alone: no GL context, no
// renderer, so an engine may call them from any thread, e.g. once per frame or
// when the sun moves.
//
// Frame: the module's local frame at the point, +z the zenith (up), x and y
// horizontal (spherical_harmonics.h's ShFrame::kWorld). The point is above the
// planet's centre, at `altitude_m` above the ground; the sun direction is a
// vector toward the sun in that frame (any length > 0, normalised here).
//
// Units: illuminance and irradiance in linear sRGB (D65) whose Y is in lux
// (lm m^-2), through the CIE 1931 colour-matching functions times 683 lm/W
// (colour.h): the same scale as the renderer's radiance in cd m^-2, so a
// Lambertian surface of albedo rho lit by E reflects rho E / pi cd m^-2, which
// the engine then exposes and tone maps with the sky.
#pragma once

#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/quality.h"
#include "atmosphere/result.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/spherical_harmonics.h"

namespace atmosphere {

struct SunLightOptions {
  // Where the solar spectrum and the transmittance are sampled (each in
  // [360, 830] nm, distinct, 1 to 64 of them); the colour integrates them
  // piecewise-linearly against the CIE table (colour.h). The reference
  // integrator's default.
  std::vector<double> wavelengths_nm = uniform_wavelengths(48);
  // Quadrature intervals per part of the sun ray (split at its perigee), as
  // the transmittance table's texels are integrated; in [1, 100000].
  int samples = 250;
};

// The sun's light at the point.
struct SunLight {
  // Illuminance on a surface facing the sun (normal along the sun direction),
  // linear sRGB, lux, each >= 0: the solar irradiance E_sun(lambda) (the whole
  // disk's, AtmosphereParams::solar_irradiance) times the transmittance along
  // the ray from the point toward the sun's centre (air, ozone and a fog
  // medium), times the fraction of the sun's disk (angular radius
  // AtmosphereParams::sun_angular_radius_rad) above the planet's horizon. A
  // surface with unit normal n receives illuminance_lux * max(0, n . s).
  glm::dvec3 illuminance_lux{0.0};
  // The same on a horizontal surface (normal +z): illuminance_lux * max(0, s.z).
  glm::dvec3 horizontal_illuminance_lux{0.0};
  // The disk's radiance as the sky pass draws it (linear sRGB, cd m^-2):
  // illuminance_lux over the disk's solid angle 2 pi (1 - cos(angular radius)),
  // for an engine that draws its own sun.
  glm::dvec3 disk_radiance{0.0};
  double visible_fraction = 0.0;  // the disk's part above the horizon, [0, 1]
};

// The sun's light at `altitude_m` (m, in [0, top_radius_m - bottom_radius_m])
// for the sun toward `sun_direction` (any direction: below the horizon the
// planet's shadow gives 0). An error names the bad argument: invalid params
// (validate()), an altitude out of range, a zero or non-finite direction, bad
// options. The maths is the shaders' own (shaders/shared/transmittance.glsl
// compiled as C++, float), with the column densities integrated directly (no
// table), so it agrees with the sky pass's sun. Cost (measured by
// tests/test_lighting.cpp's SunLight.Cost, Release, a shared 2-core machine):
// 60-150 microseconds at the defaults (fewer wavelengths cost less); it
// allocates.
// Thread-safe: it reads only its arguments.
Result<SunLight> sun_light(const AtmosphereParams& params, double altitude_m,
                           const glm::dvec3& sun_direction, const SunLightOptions& options = {});

struct SkyLightOptions {
  // Where the sky's spectrum is sampled (each in [360, 830] nm, distinct, 1 to
  // 4 kMaxBands = 64 of them); a march costs per band of 4 wavelengths.
  std::vector<double> wavelengths_nm = uniform_wavelengths(16);
  // Light scattered more than once, from the multiple-scattering table (built
  // once by create(), with `quality`'s multiple_scattering_* knobs). Off: single
  // scattering and the sunlit ground only, which misses most of the sky's
  // light at low sun (README: multiple scattering).
  bool multiple_scattering = true;
  // The transmittance and multiple-scattering tables' sizes and quadratures.
  QualitySettings quality{};
  // The sphere's quadrature: Gauss-Legendre in the zenith cosine on each of
  // the intervals [-1, mu_horizon], [mu_horizon, 0], [0, 1] (the sky's
  // radiance steps at the planet's horizon mu_horizon, the cosine's clamp at
  // 0), `zenith_nodes` nodes each, times `azimuth_nodes` midpoints in the
  // azimuth over [0, pi] from the sun, mirrored (the sky is symmetric about
  // the plane of the zenith and the sun). Each in [2, 256].
  int zenith_nodes = 8;
  int azimuth_nodes = 8;
  int view_samples = 32;  // the march's intervals per view ray, [4, 4096]
  int threads = 0;        // create()'s table builds; 0: every hardware thread
};

// The sky's light at a point: everything but the sun's direct beam.
struct SkyIrradiance {
  // Irradiance of an upward-facing horizontal surface by the sky above it
  // (the hemisphere mu > 0), linear sRGB, lux.
  glm::dvec3 horizontal_lux{0.0};
  // Irradiance coefficients over the whole sphere (the sky above, the ground
  // and the atmosphere below the horizon): evaluate_sh(irradiance_sh, n) is the
  // irradiance of a surface with unit normal n (frame above), lux, band-limited
  // to l <= 2 (Ramamoorthi and Hanrahan's 9 coefficients). For any normal it
  // differs from the quadrature's own irradiance by at most 3/32 of the
  // integral of the radiance over the sphere (tests/test_lighting.cpp); for the
  // upward normal use horizontal_lux (the SH gave 4-5 % more, earth, sun 5 and
  // 45 deg).
  ShCoefficients irradiance_sh{};
  // The radiance's coefficients (cd m^-2 sr), for an engine that convolves
  // with another lobe.
  ShCoefficients radiance_sh{};
};

// The sky's irradiance from the shaders' own view march (march.glsl compiled
// as C++): the radiance of 3 zenith_nodes x 2 azimuth_nodes directions
// (sun disk excluded), each marched as the sky pass marches it, summed with the
// quadrature's weights. create() builds the tables once per atmosphere (a
// transmittance table and, with multiple_scattering, the multiple-scattering
// table: the renderer's CPU twins); irradiance() then costs 3 zenith_nodes x
// azimuth_nodes marches (12 ms at the defaults; create() 1.0-1.2 s, mostly the
// multiple-scattering table, on all threads; measured by tests/test_lighting.cpp's
// SkyLight.Cost on a shared 2-core machine). A SkyLight is immutable: irradiance()
// may be called from several threads at once. Rebuild it (create()) when the
// parameters change.
class SkyLight {
 public:
  // An error for invalid params (validate()), quality (validate()) or options.
  static Result<SkyLight> create(const AtmosphereParams& params,
                                 const SkyLightOptions& options = {});

  // The sky's light at `altitude_m` (m, in [0, top_radius_m - bottom_radius_m])
  // for the sun toward `sun_direction` (any direction; non-zero, finite).
  Result<SkyIrradiance> irradiance(double altitude_m, const glm::dvec3& sun_direction) const;

  const AtmosphereParams& params() const;
  const SkyLightOptions& options() const;
  double build_seconds() const;  // create()'s wall time (the tables)

  struct State;  // the tables and the quadrature (lighting.cpp)

 private:
  explicit SkyLight(std::shared_ptr<const State> state);
  std::shared_ptr<const State> state_;
};

}  // namespace atmosphere
