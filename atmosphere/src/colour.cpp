#include "atmosphere/colour.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "atmosphere/spectral_data.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"

namespace atmosphere {

namespace {

// The weights for sorted wavelengths.
std::vector<glm::dvec3> sorted_spectrum_to_xyz_weights(const std::vector<double>& wavelengths_nm) {
  const size_t n = wavelengths_nm.size();
  std::vector<glm::dvec3> weights(n, glm::dvec3(0.0));
  if (n == 0) return weights;
  const CmfTable& cmf = cie1931_table();
  const size_t m = cmf.nm.size();
  for (size_t k = 0; k < m; ++k) {
    const double lambda = cmf.nm[k];
    // Trapezoidal weight of this CMF sample in the integral over 360-830 nm.
    const double left = k > 0 ? cmf.nm[k] - cmf.nm[k - 1] : 0.0;
    const double right = k + 1 < m ? cmf.nm[k + 1] - cmf.nm[k] : 0.0;
    const glm::dvec3 w = kMaxLuminousEfficacy * 0.5 * (left + right) * cmf.xyz_bar[k];
    // Hat-function weights of the samples that reconstruct L(lambda).
    if (lambda <= wavelengths_nm.front()) {
      weights.front() += w;
    } else if (lambda >= wavelengths_nm.back()) {
      weights.back() += w;
    } else {
      const size_t i = static_cast<size_t>(
          std::upper_bound(wavelengths_nm.begin(), wavelengths_nm.end(), lambda) -
          wavelengths_nm.begin());
      const double f =
          (lambda - wavelengths_nm[i - 1]) / (wavelengths_nm[i] - wavelengths_nm[i - 1]);
      weights[i - 1] += (1.0 - f) * w;
      weights[i] += f * w;
    }
  }
  return weights;
}

}  // namespace

std::vector<glm::dvec3> spectrum_to_xyz_weights(const std::vector<double>& wavelengths_nm) {
  std::vector<size_t> order(wavelengths_nm.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return wavelengths_nm[a] < wavelengths_nm[b]; });
  std::vector<double> sorted(order.size());
  for (size_t i = 0; i < order.size(); ++i) sorted[i] = wavelengths_nm[order[i]];
  const std::vector<glm::dvec3> sorted_weights = sorted_spectrum_to_xyz_weights(sorted);
  std::vector<glm::dvec3> weights(order.size());
  for (size_t i = 0; i < order.size(); ++i) weights[order[i]] = sorted_weights[i];
  return weights;
}

glm::dvec3 spectrum_to_xyz(const std::vector<glm::dvec3>& weights,
                           const std::vector<double>& radiance) {
  glm::dvec3 xyz(0.0);
  for (size_t i = 0; i < weights.size() && i < radiance.size(); ++i)
    xyz += weights[i] * radiance[i];
  return xyz;
}

std::vector<glm::dvec3> transmittance_to_linear_srgb_weights(
    const std::vector<glm::dvec3>& xyz_weights) {
  std::vector<glm::dvec3> m(xyz_weights.size());
  glm::dvec3 total(0.0);
  for (size_t i = 0; i < m.size(); ++i) {
    m[i] = xyz_to_linear_srgb(xyz_weights[i]);
    total += m[i];
  }
  // Equal-energy white has a positive sRGB in every channel, so the totals are
  // positive for any set of samples that covers the visible range.
  for (glm::dvec3& w : m) w /= total;
  return m;
}

glm::dvec3 transmittance_to_linear_srgb(const std::vector<glm::dvec3>& weights,
                                        const std::vector<double>& transmittance) {
  glm::dvec3 t(0.0);
  for (size_t i = 0; i < weights.size() && i < transmittance.size(); ++i)
    t += weights[i] * transmittance[i];
  return t;
}

glm::dvec3 xyz_to_linear_srgb(const glm::dvec3& c) {
  return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
          -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
          0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

glm::dvec3 linear_srgb_to_xyz(const glm::dvec3& c) {
  return {0.4124564 * c.x + 0.3575761 * c.y + 0.1804375 * c.z,
          0.2126729 * c.x + 0.7151522 * c.y + 0.0721750 * c.z,
          0.0193339 * c.x + 0.1191920 * c.y + 0.9503041 * c.z};
}

double luminance_of_linear_srgb(const glm::dvec3& c) { return linear_srgb_to_xyz(c).y; }

glm::dvec3 tone_map(const glm::dvec3& linear_srgb, double exposure) {
  const auto map = [exposure](double x) { return 1.0 - std::exp(-exposure * std::max(x, 0.0)); };
  return {map(linear_srgb.x), map(linear_srgb.y), map(linear_srgb.z)};
}

double srgb_encode(double linear) {
  const double x = std::clamp(linear, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  const double v = std::clamp(encoded, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

std::uint8_t to_srgb8(double linear) {
  return static_cast<std::uint8_t>(std::lround(srgb_encode(linear) * 255.0));
}

}  // namespace atmosphere
