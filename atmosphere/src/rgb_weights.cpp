#include "atmosphere/rgb_weights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/units.h"
#include "marched_spectra.h"
#include "sky_colour_fit.h"

namespace atmosphere {

namespace {

// Solves a x = b for each of the three right-hand sides (columns of b) by Gaussian
// elimination with partial pivoting; a is n x n, row-major, symmetric positive
// definite here (normal equations plus a ridge), so pivoting is only a safeguard.
std::vector<glm::dvec3> solve(std::vector<double> a, std::vector<glm::dvec3> b) {
  const size_t n = b.size();
  for (size_t c = 0; c < n; ++c) {
    size_t pivot = c;
    for (size_t r = c + 1; r < n; ++r) {
      if (std::abs(a[r * n + c]) > std::abs(a[pivot * n + c])) pivot = r;
    }
    if (pivot != c) {
      for (size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[pivot * n + k]);
      std::swap(b[c], b[pivot]);
    }
    for (size_t r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      for (size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  std::vector<glm::dvec3> x(n);
  for (size_t c = n; c-- > 0;) {
    glm::dvec3 s = b[c];
    for (size_t k = c + 1; k < n; ++k) s -= a[c * n + k] * x[k];
    x[c] = s / a[c * n + c];
  }
  return x;
}

struct Training {
  std::vector<std::vector<double>> samples;  // L at the fit's wavelengths, / Y
  std::vector<glm::dvec3> xyz;               // the full spectrum's XYZ, / Y
};

}  // namespace

std::vector<SkyColourTrainingRay> sky_colour_training_rays(const SkyColourFitOptions& options) {
  std::vector<SkyColourTrainingRay> rays;
  for (double altitude : options.altitudes_m) {
    for (double elevation : options.sun_elevations_deg) {
      SkyColourTrainingRay ray;
      ray.altitude_m = altitude;
      ray.sun = direction_from_angles(elevation * kPi / 180.0, 0.0);
      for (int e = 0; e < options.view_elevations; ++e) {
        const double view_elevation = kPi * ((e + 0.5) / options.view_elevations - 0.5);
        for (int a = 0; a < options.view_azimuths; ++a) {
          const double view_azimuth = kPi * (a + 0.5) / options.view_azimuths;
          ray.direction = direction_from_angles(view_elevation, view_azimuth);
          rays.push_back(ray);
        }
      }
      // The sun disk, where the sun is above the camera's horizon (the disk adds
      // to the sky there): the sky along the sun without it, then with it.
      ray.direction = ray.sun;
      ray.kind = SkyColourTrainingRay::kSunSky;
      rays.push_back(ray);
      ray.kind = SkyColourTrainingRay::kSunDisk;
      rays.push_back(ray);
    }
  }
  return rays;
}

SkyColourFit fit_sky_xyz_weights(const AtmosphereParams& params,
                                 const std::vector<double>& wavelengths_nm,
                                 const SkyColourFitOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  // Two outputs of the march per ray: the fit's wavelengths' radiance (groups
  // of three) and the full spectrum's XYZ (one march over all its bands).
  std::vector<MarchedGroup> groups = radiance_groups(wavelengths_nm);
  MarchedGroup full;
  full.wavelengths_nm = options.reference_wavelengths_nm;
  full.weights = spectrum_to_xyz_weights(full.wavelengths_nm);
  groups.push_back(full);
  MarchedSpectraOptions march_options;
  march_options.view_samples = options.view_samples;
  march_options.table_width = options.table_width;
  march_options.table_height = options.table_height;
  march_options.table_samples = options.table_samples;
  const MarchedSpectra march(params, groups, march_options);

  const std::vector<SkyColourTrainingRay> rays = sky_colour_training_rays(options);
  std::vector<SkyColourTrainingSpectrum> spectra(rays.size());
  for (size_t t = 0; t < rays.size(); ++t) {
    const SkyColourTrainingRay& ray = rays[t];
    const std::vector<glm::dvec3> out =
        march.radiance(ray.altitude_m, ray.direction, ray.sun, ray.sun_disk());
    for (size_t i = 0; i < wavelengths_nm.size(); ++i) {
      spectra[t].samples.push_back(out[i / 3][static_cast<glm::length_t>(i % 3)]);
    }
    spectra[t].xyz = out.back();
  }
  SkyColourFit fit = fit_sky_xyz_weights_to_spectra(rays, spectra, wavelengths_nm, options);
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return fit;
}

SkyColourFit fit_sky_xyz_weights_to_spectra(const std::vector<SkyColourTrainingRay>& rays,
                                            const std::vector<SkyColourTrainingSpectrum>& spectra,
                                            const std::vector<double>& wavelengths_nm,
                                            const SkyColourFitOptions& options) {
  const size_t n = wavelengths_nm.size();
  // The training spectra: the sky rays, and the sun disk where it is visible
  // (where it changes what the ray sees).
  std::vector<size_t> used;
  for (size_t t = 0; t < rays.size() && t < spectra.size(); ++t) {
    if (rays[t].kind == SkyColourTrainingRay::kSunSky) continue;
    if (rays[t].kind == SkyColourTrainingRay::kSunDisk && t > 0 &&
        rays[t - 1].kind == SkyColourTrainingRay::kSunSky && spectra[t].xyz == spectra[t - 1].xyz &&
        spectra[t].samples == spectra[t - 1].samples) {
      continue;
    }
    used.push_back(t);
  }
  double brightest_sky = 0.0;
  for (size_t t : used) {
    if (rays[t].kind == SkyColourTrainingRay::kSky) {
      brightest_sky = std::max(brightest_sky, spectra[t].xyz.y);
    }
  }
  Training training;
  for (size_t t : used) {
    const double y = spectra[t].xyz.y;
    if (!(y > options.min_relative_luminance * brightest_sky) || !std::isfinite(y)) continue;
    std::vector<double> samples(n);
    for (size_t i = 0; i < n; ++i) samples[i] = spectra[t].samples[i] / y;
    training.samples.push_back(std::move(samples));
    training.xyz.push_back(spectra[t].xyz / y);
  }

  // Weighted normal equations of the three (X, Y, Z) least-squares problems,
  // which share their matrix, plus the ridge toward the hat weights.
  const std::vector<glm::dvec3> prior = spectrum_to_xyz_weights(wavelengths_nm);
  const size_t count = training.samples.size();
  std::vector<double> robust_weight(count, 1.0);
  auto residual = [&](const std::vector<glm::dvec3>& w, size_t t) {
    glm::dvec3 xyz(0.0);
    for (size_t i = 0; i < n; ++i) xyz += w[i] * training.samples[t][i];
    const glm::dvec3 e = xyz - training.xyz[t];
    return std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
  };
  SkyColourFit fit;
  fit.training_spectra = static_cast<int>(count);
  fit.xyz_weights = prior;
  for (int iteration = 0; iteration <= options.robust_iterations && n > 0; ++iteration) {
    if (iteration > 0) {
      // Iteratively reweighted least squares toward the sum of |residual|: a
      // spectrum's weight is 1 / |residual| of the previous solution (floored).
      for (size_t t = 0; t < count; ++t) {
        robust_weight[t] = 1.0 / std::max(residual(fit.xyz_weights, t), options.robust_floor);
      }
    }
    std::vector<double> a(n * n, 0.0);
    std::vector<glm::dvec3> b(n, glm::dvec3(0.0));
    for (size_t t = 0; t < count; ++t) {
      const std::vector<double>& s = training.samples[t];
      const double w = robust_weight[t];
      for (size_t i = 0; i < n; ++i) {
        for (size_t k = 0; k < n; ++k) a[i * n + k] += w * s[i] * s[k];
        b[i] += w * s[i] * training.xyz[t];
      }
    }
    double trace = 0.0;
    for (size_t i = 0; i < n; ++i) trace += a[i * n + i];
    if (!(trace > 0.0)) break;  // no training spectra: the hat weights
    const double ridge = options.ridge * trace / static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
      a[i * n + i] += ridge;
      b[i] += ridge * prior[i];
    }
    fit.xyz_weights = solve(std::move(a), std::move(b));
  }

  double sum = 0.0, sum_sq = 0.0;
  for (size_t t = 0; t < count; ++t) {
    const double r = residual(fit.xyz_weights, t);
    sum += r;
    sum_sq += r * r;
  }
  if (count > 0) {
    fit.mean_relative_error = sum / static_cast<double>(count);
    fit.rms_relative_error = std::sqrt(sum_sq / static_cast<double>(count));
  }
  return fit;
}

AtmosphereParams sky_colour_fit_inputs(const AtmosphereParams& params) {
  AtmosphereParams inputs = params;
  if (!inputs.fog) return inputs;
  if (inputs.fog->mode != FogMode::kMedium) {
    inputs.fog.reset();
    return inputs;
  }
  // A medium: its GL-mode fields (start, end, density, colour, distance) are
  // not read (make_fog_parameters passes them on, the march never looks).
  const FogParams defaults;
  FogParams& fog = *inputs.fog;
  fog.start_m = defaults.start_m;
  fog.end_m = defaults.end_m;
  fog.density_per_m = defaults.density_per_m;
  fog.colour = defaults.colour;
  fog.distance = defaults.distance;
  return inputs;
}

std::vector<glm::dvec3> fitted_linear_srgb_weights(const AtmosphereParams& params,
                                                   const std::vector<double>& wavelengths_nm,
                                                   const SkyColourFitOptions& options) {
  std::vector<glm::dvec3> w = fit_sky_xyz_weights(params, wavelengths_nm, options).xyz_weights;
  for (glm::dvec3& x : w) x = xyz_to_linear_srgb(x);
  return w;
}

}  // namespace atmosphere
