// A spectral, double-precision Monte Carlo path tracer of the same atmosphere as
// the reference integrator (reference.h): the multiple-scattering reference.
// Each view ray is traced at each sampled wavelength by monochromatic paths from
// the camera, against the light, through the same media (SampledAtmosphere,
// densities_at, the phase functions of phase.h, the fog medium and its ambient
// light) and the same Lambertian ground:
//
//  - The primary (camera) segment, to the top of the atmosphere or the ground,
//    is the reference's view ray: the same pieces (the fog window, the planet's
//    shadow) and the same quadrature nodes (path_quadrature.h), each node's
//    densities held over its interval. Its optical depth is tabulated once per
//    ray and inverted exactly: every sample takes both branches, a FORCED
//    collision (its distance drawn from the exponential distribution truncated
//    to the segment, weight 1 - T) and the branch that reaches the ground or
//    escapes (weight T). The fog's view-ray window (fog_window.h) applies here
//    as in the reference.
//  - Later segments are sampled by delta tracking under a majorant (the largest
//    extinction over the segment's altitude range), unbiased; the fog has its
//    plain density there, as on shadow rays.
//  - At a collision, the throughput is weighted by the albedo (absorption
//    weighting); the sun is sampled by next-event estimation (a point sun, its
//    transmittance from column_density over shadow_samples nodes, zero where the
//    planet blocks it); the fog adds its isotropic ambient light; then a medium
//    is picked by its share of the scattering and its phase function sampled
//    exactly (phase_sampling.h).
//  - The ground reflects as a Lambertian surface of the sampled albedo: the sun
//    by next-event estimation (albedo / pi E mu_s T_sun), then a cosine-weighted
//    bounce with throughput *= albedo.
//  - A path leaving through the top adds throughput * ambient_radiance.
//  - Russian roulette, from the third vertex on, survives with probability
//    q = min(0.95, throughput / the branch's weight at its first vertex) and
//    divides the throughput by q: unbiased.
//
// Scattering orders. The vertices of a path are its scattering events (in the
// medium or on the ground) and, last, the top of the atmosphere if it escapes.
// Order k is what the path's k-th vertex adds: the sun and the fog's ambient
// light scattered at its k-th scattering event, or the ambient radiance at the
// top reached after k - 1 scattering events. So order 1 is the reference's
// radiance (single scattering and the directly lit ground) plus the ambient
// radiance seen straight through the atmosphere, and with max_orders N a path
// stops after its N-th scattering event.
//
// Determinism. Each (view ray, wavelength, sample, branch) draws from its own
// counter-based stream (random.h) keyed by a hash of (seed, ray index,
// wavelength index, sample index, branch); samples are summed in fixed chunks
// combined in order, so results are bit-identical whatever the thread count.
// Truncating the orders (max_orders) leaves the numbers drawn before the cut
// unchanged, so orders 1..N are bit-identical with and without it.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"
#include "atmosphere/result.h"
#include "atmosphere/spectrum.h"

namespace atmosphere {

struct PathTracerOptions {
  // Distinct, in [360, 830] nm; each is traced by its own monochromatic paths.
  std::vector<double> wavelengths_nm = uniform_wavelengths(16);
  int samples = 256;       // paths per wavelength per view ray, >= 2 (for the standard error)
  std::uint64_t seed = 1;  // any value; a different seed gives independent paths
  int max_orders = 0;      // 0: every order; N >= 1: a path stops after its N-th scattering
  // The first order `radiance` counts, >= 1 (and <= max_orders unless that is
  // 0): 2 gives the multiple scattering alone, with its own standard error.
  int min_order = 1;
  int recorded_orders = 4;   // orders 1..K reported one by one, K >= 0
  int view_samples = 256;    // quadrature nodes of the primary segment, as ReferenceOptions, >= 1
  int shadow_samples = 128;  // quadrature nodes of each sun (shadow) ray, as ReferenceOptions, >= 1
  int threads = 0;           // >= 0; 0: every hardware thread
  bool sun = true;           // sunlight (next-event estimation toward the sun, the sun disk)
  // Uniform radiance arriving at the top of the atmosphere from every direction,
  // W m^-2 sr^-1 nm^-1, >= 0 (the white-furnace test's light).
  SpectrumSpec ambient_radiance = SpectrumSpec::constant(0.0);
  bool sun_disk = true;  // the sun disk's transmitted radiance (sun_radiance, render)
};

// Checks every field; the message names each bad field, its value and the
// valid range, one per line.
Status validate(const PathTracerOptions& options);

// One view ray's result, per wavelength (in the order of wavelengths_nm).
struct PathTracedRay {
  // W m^-2 sr^-1 nm^-1: every order from min_order to max_orders, the sun disk excluded,
  // and the standard error of that mean over the samples.
  std::vector<double> radiance;
  std::vector<double> radiance_standard_error;
  // [order - 1][wavelength] for orders 1..recorded_orders, and their standard
  // errors. Their sum over every order (recorded_orders >= the longest path)
  // is `radiance`.
  std::vector<std::vector<double>> radiance_by_order;
  std::vector<std::vector<double>> standard_error_by_order;
  // The sun disk's transmitted radiance (deterministic), as RayResult::sun_radiance;
  // zero without the sun or the sun disk.
  std::vector<double> sun_radiance;
  bool meets_ground = false;
};

class PathTracer {
 public:
  // `params` must be valid (see validate()) and so must `options`;
  // make_path_tracer checks both.
  PathTracer(const AtmosphereParams& params, PathTracerOptions options = {});

  // The ray from planet-centred `position_m` along unit `direction`, sunlight
  // arriving from unit `sun_direction` (toward the sun). The samples are shared
  // among the threads. `ray_index` selects the random streams (render() passes
  // the pixel's index y * width + x, so a pixel's value is trace()'s).
  PathTracedRay trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                      const glm::dvec3& sun_direction, std::uint64_t ray_index = 0) const;

  // A view of the sky (no scene) in linear sRGB, cd m^-2, as
  // ReferenceIntegrator::render (the sun disk included), and the standard error
  // of each pixel's linear sRGB channels (the wavelengths are independent:
  // sqrt(sum_i w_ic^2 se_i^2), w_ic the weight of wavelength i in channel c).
  // The rows are shared among the threads; `progress`, if given, is called with
  // the fraction done, from the calling thread.
  struct Rendered {
    Image image;
    Image standard_error;
  };
  Rendered render(const SkyView& view, const std::function<void(double)>& progress = {}) const;

  const AtmosphereParams& params() const { return params_; }
  const PathTracerOptions& options() const { return options_; }
  const SampledAtmosphere& sampled() const { return sampled_; }

 private:
  AtmosphereParams params_;
  PathTracerOptions options_;
  SampledAtmosphere sampled_;
  std::vector<double> ambient_radiance_;  // options_.ambient_radiance sampled
  std::vector<glm::dvec3> srgb_weights_;  // linear sRGB per unit radiance, per wavelength
};

// A path tracer after validate(params) and validate(options), or the messages.
Result<PathTracer> make_path_tracer(const AtmosphereParams& params, PathTracerOptions options);

}  // namespace atmosphere
