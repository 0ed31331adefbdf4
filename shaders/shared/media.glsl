// media.glsl -- the media: density profiles, extinction and phase functions.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_MEDIA_GLSL
#define ATMOSPHERE_MEDIA_GLSL

#include "params.glsl"

// Whether each medium is present: on the GPU compile-time constants the passes
// define (they are built per set of media), so that an absent medium's density
// profiles (an exponential and a tent per march node: llvmpipe evaluates both
// sides of the profile's type test) and phase function are compiled out. On the
// CPU, and in the passes that run once per atmosphere change (the table
// builds), true where not defined: an absent medium's coefficients are zero,
// so the results are the same.
#ifndef ATMOSPHERE_RAYLEIGH
#define ATMOSPHERE_RAYLEIGH true
#endif
#ifndef ATMOSPHERE_MIE
#define ATMOSPHERE_MIE true
#endif
#ifndef ATMOSPHERE_OZONE
#define ATMOSPHERE_OZONE true
#endif

// ---------------------------------------------------------------------------
// Density profiles
// ---------------------------------------------------------------------------

float get_profile_density(IN(DensityProfile) profile, float altitude) {
  float h = max(altitude, 0.0f);
  float density = 1.0f;
  if (profile.type == kDensityExponential) {
    density = exp(-h / profile.scale_height);
  } else if (profile.type == kDensityTent) {
    density = 1.0f - abs(h - profile.center) / profile.half_width;
  }
  return clamp(density, 0.0f, 1.0f);
}

// Relative densities (Rayleigh, Mie, ozone) at an altitude (0 for an absent
// medium).
vec3 get_densities(IN(AtmosphereParameters) atmosphere, float altitude) {
  return vec3(
      ATMOSPHERE_RAYLEIGH ? get_profile_density(atmosphere.rayleigh_density, altitude) : 0.0f,
      ATMOSPHERE_MIE ? get_profile_density(atmosphere.mie_density, altitude) : 0.0f,
      ATMOSPHERE_OZONE ? get_profile_density(atmosphere.ozone_density, altitude) : 0.0f);
}

// Extinction coefficient (m^-1) of one band for relative densities rho.
vec4 get_extinction(IN(AtmosphereBand) band, vec3 rho) {
  return band.rayleigh_scattering * rho.x + band.mie_extinction * rho.y +
         band.ozone_absorption * rho.z;
}

// ---------------------------------------------------------------------------
// Phase functions, sr^-1, normalised to integrate to 1 over the sphere; nu is the
// cosine of the scattering angle (1: forward).
// ---------------------------------------------------------------------------

float isotropic_phase_function() { return 1.0f / (4.0f * kPi); }

// Rayleigh: dipole scattering by molecules, 3 / (16 pi) (1 + nu^2).
float rayleigh_phase_function(float nu) {
  return 3.0f / (16.0f * kPi) * (1.0f + nu * nu);
}

// Henyey-Greenstein: (1 - g^2) / (4 pi (1 + g^2 - 2 g nu)^(3/2)); g is its mean
// cosine.
float henyey_greenstein_phase_function(float g, float nu) {
  float denom = 1.0f + g * g - 2.0f * g * nu;
  return (1.0f - g * g) / (4.0f * kPi * denom * sqrt(denom));
}

// Cornette-Shanks (1992): HG with a Rayleigh-like (1 + nu^2) factor, normalised by
// 3 (1 - g^2) / (8 pi (2 + g^2)).
float cornette_shanks_phase_function(float g, float nu) {
  float k = 3.0f / (8.0f * kPi) * (1.0f - g * g) / (2.0f + g * g);
  float denom = 1.0f + g * g - 2.0f * g * nu;
  return k * (1.0f + nu * nu) / (denom * sqrt(denom));
}

float mie_phase_function(IN(AtmosphereParameters) atmosphere, float nu) {
  if (!ATMOSPHERE_MIE) return 0.0f;
  return atmosphere.mie_phase_model == kPhaseCornetteShanks
             ? cornette_shanks_phase_function(atmosphere.mie_g, nu)
             : henyey_greenstein_phase_function(atmosphere.mie_g, nu);
}

#endif  // ATMOSPHERE_MEDIA_GLSL
