// The stability envelope: the range of parameters and views inside which every
// result of this module (the double-precision reference, the float shaders on
// the CPU and the GPU) is finite, radiance non-negative and transmittance in
// [0, 1]. validate(AtmosphereParams) rejects a file outside it, naming the field,
// its value and the limit; the renderer, the scene view and the tools reject a
// camera outside it. docs/stability.md explains each bound; the stress suite
// (tests/stress) renders the envelope's corners.
//
// The numbers live here once. Each one is either a physical range with room to
// spare (the planet, the atmosphere, g, the altitude) or derived from the float
// range (FLT_MAX ~ 3.4e38), which the GPU path works in: the last section
// checks at compile time that the largest value the float shaders can form
// from parameters inside the envelope stays below FLT_MAX with a wide margin.
#pragma once

#include <cfloat>

namespace atmosphere::envelope {

// --- The planet and its atmosphere -------------------------------------------

// Planet radius (bottom_radius_m), m: a 1 km asteroid to a 1e8 m gas giant
// (Jupiter is 7e7 m).
constexpr double kMinBottomRadiusM = 1e3;
constexpr double kMaxBottomRadiusM = 1e8;
// Atmosphere thickness (top_radius_m - bottom_radius_m), m: 1 m to 1e7 m.
constexpr double kMinThicknessM = 1.0;
constexpr double kMaxThicknessM = 1e7;

// --- Density profiles ----------------------------------------------------------

// Exponential scale heights and tent half widths, m. 1 mm is a thousandth of
// the thinnest atmosphere (1 m): Earth's profiles shrunk with the atmosphere to
// 1 m (Mie's 1.2 km of 60 km: 2 cm) pass with room to spare, and in float
// altitude / H <= 1.1e7 / 1e-3 stays finite (exp of it underflows to 0, as it
// should). 1e10 m is a thousand times the thickest atmosphere, where an
// exponential differs from a constant by less than 0.1%: use "constant"
// beyond it. Both keep the value a normal float.
constexpr double kMinProfileLengthM = 1e-3;
constexpr double kMaxProfileLengthM = 1e10;
// A tent's centre, m above the ground: within +-1e10 m (the same reach; a
// tent centred farther away is 0 throughout any atmosphere inside the
// envelope, and the float difference altitude - centre stays exact enough).
constexpr double kMaxProfileCentreM = 1e10;

// The largest optical depth one medium (Rayleigh, Mie, ozone, a fog medium) may
// give any straight path through the atmosphere: its largest extinction over
// 360-830 nm times its profile's largest density over [0, thickness] times the
// longest chord through the shell, 2 sqrt(top^2 - bottom^2) (the chord tangent
// to the ground: a line's length inside the shell grows with its distance from
// the centre until it grazes the ground). This is the density bound: Earth's
// media scaled by 1e3 on the largest planet of the envelope (chord 9.2e7 m) give
// at most 6.8e6 (Rayleigh at 360 nm), and a fog with a visibility of 1 m
// (3.9 m^-1) filling it 3.6e8. A path
// beyond an optical depth of ~750 is black in double and beyond ~104 in float,
// so the bound costs nothing real.
constexpr double kMaxOpticalDepth = 1e9;
constexpr int kMaxMedia = 4;
// Every coefficient value (m^-1 at density 1), whatever its profile: the
// optical-depth bound at density 1 on the envelope's shortest chord (a 1 m
// atmosphere on a 1 km planet: 2 sqrt(1 m x 2001 m) = 89 m) allows 1.1e7 m^-1.
// It keeps a coefficient a finite float where its profile is 0 (a tent far
// from the atmosphere: the float density there may not be exactly 0).
constexpr double kMaxCoefficientPerM = 1e7;

// --- Phase functions -------------------------------------------------------------

// |g| of the Henyey-Greenstein and Cornette-Shanks phase functions (the Mie
// medium's and the fog's). At |g| = 0.99 the forward peak is 1.6e3 sr^-1 and
// 1 degree wide; closer to 1 it approaches a delta function that no quadrature
// over directions resolves (the multiple-scattering table's 16 x 4 directions,
// the path tracer's estimates). Measured aerosols and fog droplets have g of
// 0.6-0.9.
constexpr double kMaxAbsG = 0.99;
// The largest value either phase function takes at |g| <= kMaxAbsG, sr^-1:
// HG's (1 + g) / (4 pi (1 - g)^2) = 1584 and Cornette-Shanks' 3 (1 + g) / (4 pi
// (2 + g^2) (1 - g)^2) = 1595 at g = 0.99, rounded up.
constexpr double kMaxPhaseFunction = 1.6e3;

// --- Light --------------------------------------------------------------------------

// Solar irradiance at the top of the atmosphere, W m^-2 nm^-1, at every
// wavelength: half a million times the Sun's 2 at 1 AU (a planet grazing a
// hot star, or any unit a caller prefers). Derived below.
constexpr double kMaxSolarIrradiance = 1e6;
// A fog medium's ambient radiance, W m^-2 sr^-1 nm^-1: the same bound (it is
// scattered by the fog as the sunlight is).
constexpr double kMaxAmbientRadiance = 1e6;
// The sun's angular radius, rad, from this up to (but not including) pi/2. The
// sun disk's radiance is the irradiance over its solid angle 2 pi (1 - cos a):
// in double 1 - cos a keeps 2.2e-16 / (a^2 / 2) = 4e-6 of relative error at
// 1e-5 rad and is 0 (a division by zero) below ~1e-8. 1e-5 rad is the Sun seen
// from 470 AU.
constexpr double kMinSunAngularRadiusRad = 1e-5;

// --- Fog (fog.h) ------------------------------------------------------------------

// GL fog distances (start_m, end_m) and a fog medium's start distance, m, in
// [-1e10, 1e10] (start distance: [0, 1e10]): farther than anything seen from
// the highest camera (1e9 m), and their float difference (end - start, the GL
// linear formula's divisor) is finite. start_m and end_m must also differ as
// floats, not only as doubles.
constexpr double kMaxFogDistanceM = 1e10;
// GL fog density (EXP, EXP2), m^-1: f = exp(-(d c)^2) is below 1e-300 beyond
// 3e-5 m at this density, and d c stays finite in float (1e6 x 1e10 = 1e16,
// squared 1e32) for every distance up to kMaxFogDistanceM.
constexpr double kMaxGlFogDensityPerM = 1e6;
// GL fog colour, cd m^-2 (linear sRGB), each channel: 600 times the Sun's disk
// (1.6e9 cd m^-2).
constexpr double kMaxFogColour = 1e12;

// --- The camera ---------------------------------------------------------------------

// Camera altitude above the ground, m: on the ground (0) to 1e9 m, farther than
// the Moon (3.8e8 m); below the ground is an error, not a clamp.
constexpr double kMinCameraAltitudeM = 0.0;
constexpr double kMaxCameraAltitudeM = 1e9;

// --- Why the light bounds keep the float path finite ---------------------------
//
// Every radiance the shaders form is a sum of terms
//   E x p x (beta rho dt) x exp(-tau) x (colour weight)
// (single scattering: irradiance E, phase p, a node's share beta rho dt of the
// optical depth, the attenuation <= 1), and the multiple-scattering table's
// Psi_ms adds at most kMultipleScatteringGain times the second order. The
// quadrature's nodes never weigh more than twice the path (Simpson's weights),
// so the sum of beta rho dt over a path is at most 2 kMaxMedia kMaxOpticalDepth
// whatever the spacing (one node may carry a whole optically thick step unattenuated:
// the bound does not assume the attenuation helps). A colour weight (the CIE
// functions times 683 lm/W and the XYZ -> sRGB matrix, summed over the
// wavelengths; or the RGB mode's fitted weights) is below kMaxColourWeight
// (tests/test_envelope.cpp measures the largest: 1.5e5, the hat weights of one
// wavelength; the presets' fitted RGB weights are no larger).
constexpr double kMaxColourWeight = 1e7;
// The multiple-scattering table: the series 1 / (1 - f_ms) is capped at 100
// (multiple_scattering.glsl), and each of its up to 8 iterations adds at most
// twice the previous table (its transfer integral uses the midpoint
// attenuation, so it is below 2): 100 x 3^8 < 1e6.
constexpr double kMultipleScatteringGain = 1e6;
// The largest float the shaders can form, with the derivation's factors: the
// irradiance or ambient radiance (the sun disk's E / (pi a^2) is smaller: 3e15
// x kMaxColourWeight), the phase peak, twice the optical depth of all media,
// the gain and the colour weight: 1.3e32.
constexpr double kMaxFloatRadianceBound = kMaxSolarIrradiance * kMaxPhaseFunction * 2.0 *
                                          kMaxMedia * kMaxOpticalDepth * kMultipleScatteringGain *
                                          kMaxColourWeight;
// The margin left below FLT_MAX (3.4e38): 1e6, for what the bound leaves out
// (a caller's exposure, the composite's sums, tone mapping's intermediate
// products).
constexpr double kFloatMargin = 1e6;
static_assert(kMaxFloatRadianceBound * kFloatMargin < FLT_MAX,
              "the envelope's light and density bounds must keep the float path finite");

}  // namespace atmosphere::envelope
