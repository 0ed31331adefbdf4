#include "atmosphere/rgb_weights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/units.h"
#include "marched_spectra.h"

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

SkyColourFit fit_sky_xyz_weights(const AtmosphereParams& params,
                                 const std::vector<double>& wavelengths_nm,
                                 const SkyColourFitOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const size_t n = wavelengths_nm.size();
  const std::vector<double>& full = options.reference_wavelengths_nm;
  const std::vector<glm::dvec3> full_weights = spectrum_to_xyz_weights(full);

  // One march gives both: the full spectrum's wavelengths, then those of the
  // fit that are not among them.
  std::vector<double> marched = full;
  std::vector<size_t> sample_index(n);
  for (size_t i = 0; i < n; ++i) {
    const auto found = std::find(full.begin(), full.end(), wavelengths_nm[i]);
    if (found != full.end()) {
      sample_index[i] = static_cast<size_t>(found - full.begin());
    } else {
      sample_index[i] = marched.size();
      marched.push_back(wavelengths_nm[i]);
    }
  }
  MarchedSpectraOptions march_options;
  march_options.view_samples = options.view_samples;
  const MarchedSpectra spectra_of(params, marched, march_options);

  // Training spectra, kept with their luminance until the darkest are known.
  std::vector<std::vector<double>> spectra;
  std::vector<bool> is_sun_disk;
  for (double altitude : options.altitudes_m) {
    for (double elevation : options.sun_elevations_deg) {
      const glm::dvec3 sun = direction_from_angles(elevation * kPi / 180.0, 0.0);
      for (int e = 0; e < options.view_elevations; ++e) {
        const double view_elevation = kPi * ((e + 0.5) / options.view_elevations - 0.5);
        for (int a = 0; a < options.view_azimuths; ++a) {
          const double view_azimuth = kPi * (a + 0.5) / options.view_azimuths;
          spectra.push_back(spectra_of.radiance(
              altitude, direction_from_angles(view_elevation, view_azimuth), sun, false));
          is_sun_disk.push_back(false);
        }
      }
      // The sun disk, where the sun is above the camera's horizon (the disk adds
      // to the sky there).
      const std::vector<double> sky = spectra_of.radiance(altitude, sun, sun, false);
      std::vector<double> disk = spectra_of.radiance(altitude, sun, sun, true);
      if (disk == sky) continue;
      spectra.push_back(std::move(disk));
      is_sun_disk.push_back(true);
    }
  }
  auto luminance = [&](const std::vector<double>& l) {
    double y = 0.0;
    for (size_t j = 0; j < full.size(); ++j) y += full_weights[j].y * l[j];
    return y;
  };
  double brightest_sky = 0.0;
  for (size_t t = 0; t < spectra.size(); ++t) {
    if (!is_sun_disk[t]) brightest_sky = std::max(brightest_sky, luminance(spectra[t]));
  }
  Training training;
  for (const std::vector<double>& l : spectra) {
    const double y = luminance(l);
    if (!(y > options.min_relative_luminance * brightest_sky) || !std::isfinite(y)) continue;
    glm::dvec3 xyz(0.0);
    for (size_t j = 0; j < full.size(); ++j) xyz += full_weights[j] * l[j];
    std::vector<double> samples(n);
    for (size_t i = 0; i < n; ++i) samples[i] = l[sample_index[i]] / y;
    training.samples.push_back(std::move(samples));
    training.xyz.push_back(xyz / y);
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
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return fit;
}

std::vector<glm::dvec3> fitted_linear_srgb_weights(const AtmosphereParams& params,
                                                   const std::vector<double>& wavelengths_nm,
                                                   const SkyColourFitOptions& options) {
  std::vector<glm::dvec3> w = fit_sky_xyz_weights(params, wavelengths_nm, options).xyz_weights;
  for (glm::dvec3& x : w) x = xyz_to_linear_srgb(x);
  return w;
}

}  // namespace atmosphere
