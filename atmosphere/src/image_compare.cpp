#include "atmosphere/image_compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/units.h"

namespace atmosphere {

glm::dvec3 d65_white_xyz() { return linear_srgb_to_xyz(glm::dvec3(1.0)); }

glm::dvec3 xyz_to_lab(const glm::dvec3& xyz, const glm::dvec3& white) {
  // f(t) = t^(1/3) above (6/29)^3, linear below (CIE 15).
  const auto f = [](double t) {
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
  };
  const double fx = f(xyz.x / white.x);
  const double fy = f(xyz.y / white.y);
  const double fz = f(xyz.z / white.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// CIEDE2000 as written in Sharma, Wu and Dalal (2005), equations (1)-(22).
double ciede2000(const glm::dvec3& lab1, const glm::dvec3& lab2) {
  const double l1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
  const double l2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
  const double c1 = std::hypot(a1, b1);
  const double c2 = std::hypot(a2, b2);
  const double c_mean = 0.5 * (c1 + c2);
  const double c_mean7 = std::pow(c_mean, 7.0);
  const double g = 0.5 * (1.0 - std::sqrt(c_mean7 / (c_mean7 + std::pow(25.0, 7.0))));
  const double a1p = (1.0 + g) * a1;
  const double a2p = (1.0 + g) * a2;
  const double c1p = std::hypot(a1p, b1);
  const double c2p = std::hypot(a2p, b2);
  const auto hue = [](double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    double h = degrees(std::atan2(b, a));
    return h < 0.0 ? h + 360.0 : h;
  };
  const double h1p = hue(b1, a1p);
  const double h2p = hue(b2, a2p);

  const double dlp = l2 - l1;
  const double dcp = c2p - c1p;
  double dhp = 0.0;
  if (c1p * c2p != 0.0) {
    dhp = h2p - h1p;
    if (dhp > 180.0) dhp -= 360.0;
    if (dhp < -180.0) dhp += 360.0;
  }
  const double dhp_big = 2.0 * std::sqrt(c1p * c2p) * std::sin(radians(0.5 * dhp));

  const double lp_mean = 0.5 * (l1 + l2);
  const double cp_mean = 0.5 * (c1p + c2p);
  double hp_mean = h1p + h2p;
  if (c1p * c2p != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0) {
      hp_mean *= 0.5;
    } else if (h1p + h2p < 360.0) {
      hp_mean = 0.5 * (h1p + h2p + 360.0);
    } else {
      hp_mean = 0.5 * (h1p + h2p - 360.0);
    }
  }
  const double t = 1.0 - 0.17 * std::cos(radians(hp_mean - 30.0)) +
                   0.24 * std::cos(radians(2.0 * hp_mean)) +
                   0.32 * std::cos(radians(3.0 * hp_mean + 6.0)) -
                   0.20 * std::cos(radians(4.0 * hp_mean - 63.0));
  const double d_theta = 30.0 * std::exp(-std::pow((hp_mean - 275.0) / 25.0, 2.0));
  const double cp_mean7 = std::pow(cp_mean, 7.0);
  const double rc = 2.0 * std::sqrt(cp_mean7 / (cp_mean7 + std::pow(25.0, 7.0)));
  const double l50 = (lp_mean - 50.0) * (lp_mean - 50.0);
  const double sl = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double sc = 1.0 + 0.045 * cp_mean;
  const double sh = 1.0 + 0.015 * cp_mean * t;
  const double rt = -std::sin(radians(2.0 * d_theta)) * rc;
  const double tl = dlp / sl;
  const double tc = dcp / sc;
  const double th = dhp_big / sh;
  return std::sqrt(tl * tl + tc * tc + th * th + rt * tc * th);
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size()));
  const size_t index = static_cast<size_t>(std::max(rank, 1.0)) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

double relative_luminance_error(const glm::dvec3& test, const glm::dvec3& reference,
                                double luminance_floor) {
  const double y_r = luminance_of_linear_srgb(reference);
  const double y_t = luminance_of_linear_srgb(test);
  return std::isfinite(y_t) ? std::abs(y_t - y_r) / std::max(y_r, luminance_floor) : 1e30;
}

ImageDifference compare_images(const Image& test, const Image& reference,
                               const CompareOptions& options) {
  ImageDifference out;
  if (test.width != reference.width || test.height != reference.height) {
    out.alpha_mismatches = reference.width * reference.height;
    return out;
  }
  double luminance_sum = 0.0;
  int sky_pixels = 0;
  for (size_t i = 0; i < reference.pixels.size(); ++i) {
    const glm::vec4& r = reference.pixels[i];
    if (r.w > 0.0f) {
      luminance_sum += luminance_of_linear_srgb(glm::dvec3(r));
      ++sky_pixels;
    }
  }
  out.mean_luminance = sky_pixels > 0 ? luminance_sum / sky_pixels : 0.0;
  out.exposure = options.display_values     ? 0.0
                 : options.exposure > 0.0   ? options.exposure
                 : out.mean_luminance > 0.0 ? std::log(2.0) / out.mean_luminance
                                            : kDefaultExposure;
  // What a display shows: the tone-mapped radiance, or the display values as given.
  const auto displayed = [&](const glm::dvec3& rgb) {
    return options.display_values ? rgb : tone_map(rgb, out.exposure);
  };
  const glm::dvec3 white = d65_white_xyz();
  std::vector<double> relative;
  std::vector<double> delta_e;
  relative.reserve(reference.pixels.size());
  delta_e.reserve(reference.pixels.size());
  for (size_t i = 0; i < reference.pixels.size(); ++i) {
    const glm::vec4& r = reference.pixels[i];
    const glm::vec4& t = test.pixels[i];
    if ((r.w > 0.0f) != (t.w > 0.0f)) ++out.alpha_mismatches;
    if (r.w <= 0.0f || t.w <= 0.0f) continue;
    const glm::dvec3 rgb_r(r);
    const glm::dvec3 rgb_t(t);
    relative.push_back(relative_luminance_error(rgb_t, rgb_r, options.luminance_floor));
    const glm::dvec3 lab_r = xyz_to_lab(linear_srgb_to_xyz(displayed(rgb_r)), white);
    const glm::dvec3 lab_t = xyz_to_lab(linear_srgb_to_xyz(displayed(rgb_t)), white);
    const double de = ciede2000(lab_r, lab_t);
    delta_e.push_back(std::isfinite(de) ? de : 1e30);
  }
  out.pixels = static_cast<int>(relative.size());
  if (relative.empty()) return out;
  double sum_e = 0.0;
  double sum_de = 0.0;
  for (double e : relative) sum_e += e;
  for (double de : delta_e) sum_de += de;
  out.mean_relative_luminance_error = sum_e / static_cast<double>(relative.size());
  out.mean_delta_e2000 = sum_de / static_cast<double>(delta_e.size());
  out.max_relative_luminance_error = *std::max_element(relative.begin(), relative.end());
  out.max_delta_e2000 = *std::max_element(delta_e.begin(), delta_e.end());
  out.p99_relative_luminance_error = quantile(relative, 0.99);
  out.p99_delta_e2000 = quantile(delta_e, 0.99);
  return out;
}

}  // namespace atmosphere
