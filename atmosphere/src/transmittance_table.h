// Internal (the renderer's plumbing; tests include it from atmosphere/src).
// The transmittance table: the optical depth tau(r, mu) from radius r along zenith
// cosine mu to the top of the atmosphere, for every ray that does not meet the
// ground, at a set of wavelengths (T = exp(-tau)). Computed once per atmosphere on
// the CPU from the shared shader maths (shaders/atmosphere_functions.glsl), and
// uploaded by the renderer as a float texture the shaders sample for every shadow
// ray and for the transmittance between two points.
//
// Why optical depth rather than T, and the (r, mu) <-> (u, v) mapping (Bruneton
// 2017's, with texel centres on the table's edges): see the comments at
// "Transmittance table mapping" in shaders/atmosphere_functions.glsl.
//
// Layout (as glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, width, height,
// layers, 0, GL_RGBA, GL_FLOAT, data.data()) takes it, with GL_LINEAR filtering and
// GL_CLAMP_TO_EDGE wrapping): `layers` layers, one per band of four wavelengths;
// each layer `height` rows from v = 0 (the ground) upward, each row `width` texels
// from u = 0 (the zenith) to u = 1 (the horizon), each texel 4 floats (RGBA).
// Wavelength i is channel i % 4 of layer i / 4: the RGB mode (680, 550, 440 nm) is
// R, G, B of layer 0; N spectral wavelengths fill ceil(N / 4) layers, the unused
// channels of the last layer holding 0 (T = 1).
#pragma once

#include <memory>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/result.h"

namespace atmosphere {

// Default size and quadrature, chosen by measurement (the earth preset, 48
// wavelengths, lookup error of T where T > 1e-4 against the double-precision
// optical depth over tests/test_transmittance_table.cpp's dense (r, mu) grid;
// tests/benchmarks/bench_transmittance_table prints the full sweep). Rays that do
// not meet the ground, max / mean relative error of T:
//     128 x 32: 1.9e-2 / 6.5e-4     256 x 64: 8.3e-3 / 1.7e-4
//    256 x 128: 1.9e-3 / 7.0e-5    512 x 128: 1.8e-3 / 5.1e-5
//    256 x 256: 1.7e-3 / 6.3e-5    512 x 192: 6.9e-4 / 4.4e-5
//    512 x 256: 5.7e-4 / 4.2e-5 (default)   1024 x 256: 5.4e-4 / 3.9e-5
// (Bruneton's original mapping, without the horizon warp, gave 1.9e-2 at 256 x 64
// on a coarser grid.)
// Below 256 rows the worst error sits where a ray's perigee crosses the kinks of
// the ozone tent (10, 25, 40 km), which only more rows resolve; past 512 x 256 the
// quadrature and the float rounding of the inputs dominate. 512 x 256 is the
// smallest size measured with a 2x margin under max 1e-3: 2 MiB per layer (24 MiB
// for 48 wavelengths) and 0.6-1.2 s to build on two (shared) cores. 125 quadrature intervals
// raise the max by ~4e-4; 1000 gain < 1e-4.
constexpr int kDefaultTransmittanceWidth = 512;   // u: view zenith cosine
constexpr int kDefaultTransmittanceHeight = 256;  // v: altitude
// Quadrature intervals per part of each texel's ray (split at its perigee).
constexpr int kDefaultTransmittanceSamples = 250;

struct TransmittanceTableOptions {
  int width = kDefaultTransmittanceWidth;      // >= 2
  int height = kDefaultTransmittanceHeight;    // >= 2
  int samples = kDefaultTransmittanceSamples;  // >= 1
  int threads = 0;                             // 0: every hardware thread
};

struct TransmittanceTable {
  int width = 0;
  int height = 0;
  int layers = 0;                      // bands: ceil(wavelengths / 4)
  std::vector<double> wavelengths_nm;  // wavelength i is channel i % 4 of layer i / 4
  // The mapping's parameters (the table's size above is the rest).
  float bottom_radius_m = 0.0f;
  float top_radius_m = 0.0f;
  // Optical depth (dimensionless), layers * height * width * 4 floats (see above).
  std::vector<float> data;
  double build_seconds = 0.0;  // wall time of the build

  const float* layer_data(int layer) const;
  // T(r, mu) to the top at wavelength index i, by the same bilinear lookup the
  // shaders do (for a ray that does not meet the ground; below the horizon the
  // lookup clamps to the horizon).
  double transmittance_to_top(int wavelength_index, double r_m, double mu) const;
  // T along the whole ray from (r, mu) to the top, or to the ground if the ray
  // meets it (the shaders' get_transmittance_to_nearest_atmosphere_boundary).
  double transmittance_to_boundary(int wavelength_index, double r_m, double mu) const;
  // Whether the shaders, in float, see the ray from (r, mu) meet the ground.
  bool meets_ground(double r_m, double mu) const;
};

// Builds the table for `params` (validated) at `wavelengths_nm` (non-empty, in
// [360, 830] nm, any order).
Result<TransmittanceTable> build_transmittance_table(const AtmosphereParams& params,
                                                     const std::vector<double>& wavelengths_nm,
                                                     const TransmittanceTableOptions& options = {});

// Exactly what a table is computed from: the float shader parameters it reads
// (radii, density profiles, each band's extinction coefficients), the
// wavelengths, and the size and sample count (not the thread count). Two calls
// whose keys are equal build the same table; parameters that differ only below
// float precision are no change. Empty for parameters that do not validate.
std::vector<double> transmittance_table_key(const AtmosphereParams& params,
                                            const std::vector<double>& wavelengths_nm,
                                            const TransmittanceTableOptions& options);

// Keeps the last table built and rebuilds it only when something it depends on
// changed: the radii, the media's presence, extinction coefficients (at the
// wavelengths) and density profiles, the wavelengths, and the size and sample
// count. Solar irradiance, albedo, scattering-versus-absorption split, phase and
// sun size do not affect it. Not thread-safe; one cache per renderer.
class TransmittanceTableCache {
 public:
  struct Lookup {
    const TransmittanceTable* table = nullptr;  // valid until the next get()
    bool rebuilt = false;                       // whether this call built it
  };
  Result<Lookup> get(const AtmosphereParams& params, const std::vector<double>& wavelengths_nm,
                     const TransmittanceTableOptions& options = {});
  int builds() const { return builds_; }  // tables built so far
  void clear();

 private:
  std::vector<double> key_;
  std::unique_ptr<TransmittanceTable> table_;
  int builds_ = 0;
};

}  // namespace atmosphere
