// The path tracer's paths (path_tracer.h says what they do): one monochromatic
// sample of one view ray, its primary segment tabulated once per ray, and the
// running means the samples are reduced into.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"
#include "atmosphere/path_tracer.h"

namespace atmosphere::detail {

// One wavelength's coefficients at density 1 (m^-1) and light sources.
struct Coefficients {
  double rayleigh_scattering = 0.0;
  double mie_scattering = 0.0;
  double mie_extinction = 0.0;
  double ozone_absorption = 0.0;
  double fog_scattering = 0.0;
  double fog_extinction = 0.0;
  double ground_albedo = 0.0;
  double solar_irradiance = 0.0;  // W m^-2 nm^-1
  double fog_ambient = 0.0;       // W m^-2 sr^-1 nm^-1, scattered by the fog
  double top_ambient = 0.0;       // W m^-2 sr^-1 nm^-1, arriving at the top
  double extinction(const ColumnDensity& d) const {
    return rayleigh_scattering * d.rayleigh_m + mie_extinction * d.mie_m +
           ozone_absorption * d.ozone_m + fog_extinction * d.fog_m;
  }
};

// What every path of one view (one sun direction) shares.
struct PathContext {
  const AtmosphereParams* params = nullptr;
  const PathTracerOptions* options = nullptr;
  std::vector<Coefficients> media;  // per wavelength
  glm::dvec3 sun{0.0, 0.0, 1.0};
};
PathContext make_context(const AtmosphereParams& params, const PathTracerOptions& options,
                         const SampledAtmosphere& sampled, const std::vector<double>& top_ambient,
                         const glm::dvec3& sun);

// The primary (camera) segment: the reference's view-ray quadrature, each node's
// densities (the fog inside the view ray's fog window only) held constant over
// the node's interval, and per wavelength the optical depth from the camera to
// each interval's start (one more entry: the whole segment).
struct PrimaryInterval {
  double start_m;
  double length_m;
  ColumnDensity density;
};
struct Primary {
  bool exists = false;  // the ray meets the atmosphere
  bool meets_ground = false;
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0.0, 0.0, 1.0};
  double end_m = 0.0;
  std::vector<PrimaryInterval> intervals;
  std::vector<std::vector<double>> optical_depth;  // [wavelength][interval boundary]
  double total_optical_depth(size_t wavelength) const {
    return exists ? optical_depth[wavelength].back() : 0.0;
  }
};
Primary build_primary(const PathContext& context, const glm::dvec3& position,
                      const glm::dvec3& dir);

// Traces sample `sample` of the view ray at wavelength index `wavelength`: adds
// its estimate of the radiance (W m^-2 sr^-1 nm^-1, every order up to
// max_orders) to out[0] and of order k (1 <= k <= recorded) to out[k].
void trace_sample(const PathContext& context, const Primary& primary, size_t wavelength,
                  std::uint64_t ray_index, std::uint64_t sample, double* out, size_t recorded);

// The mean and the sum of squared deviations of n values (Welford; Chan et al.'s
// pairwise merge), so that the variance keeps its digits when it is far below
// the squared mean (the white furnace).
struct RunningMean {
  double n = 0.0;
  double mean = 0.0;
  double m2 = 0.0;
  // Of values[0], values[stride], ... (n of them), by two passes.
  static RunningMean of(const double* values, size_t n, size_t stride) {
    RunningMean r;
    if (n == 0) return r;
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) sum += values[i * stride];
    r.n = static_cast<double>(n);
    r.mean = sum / r.n;
    for (size_t i = 0; i < n; ++i) {
      const double d = values[i * stride] - r.mean;
      r.m2 += d * d;
    }
    return r;
  }
  void merge(const RunningMean& b) {
    if (b.n == 0.0) return;
    const double total = n + b.n;
    const double delta = b.mean - mean;
    mean += delta * (b.n / total);
    m2 += b.m2 + delta * delta * (n * b.n / total);
    n = total;
  }
  // The standard error of the mean: sqrt(m2 / (n - 1) / n); 0 for fewer than 2.
  double standard_error() const { return n > 1.0 ? std::sqrt(m2 / ((n - 1.0) * n)) : 0.0; }
};

}  // namespace atmosphere::detail
