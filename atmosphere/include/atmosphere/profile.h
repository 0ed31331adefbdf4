// Density profiles: the relative number density of a medium as a function of
// altitude above the ground, in [0, 1]. A medium's coefficients are given at
// density 1.
#pragma once

namespace atmosphere {

struct DensityProfile {
  enum class Type { kExponential, kTent, kConstant };
  Type type = Type::kConstant;
  double scale_height_m = 8000.0;  // kExponential: exp(-altitude / H), H > 0
  double center_m = 25000.0;       // kTent: 1 at the centre ...
  double half_width_m = 15000.0;   // ... falling linearly to 0 at centre +- W, W > 0

  static DensityProfile exponential(double scale_height_m);
  static DensityProfile tent(double center_m, double half_width_m);
  static DensityProfile constant();
};

// Relative density at `altitude_m` above the ground (negative altitudes, inside
// the planet, are clamped to the ground value).
double density(const DensityProfile& profile, double altitude_m);

// The largest relative density over altitudes [0, thickness_m] (exact: an
// exponential peaks at the ground, a tent at its centre clamped into the
// range). validate() bounds each medium's optical depth with it (envelope.h).
double max_density(const DensityProfile& profile, double thickness_m);

}  // namespace atmosphere
