#include "stress/stress_corners.h"

#include <cmath>

#include "atmosphere/units.h"
#include "stress/stress_scale.h"

namespace atmosphere::stress {

const std::vector<AtmosphereCorner>& atmosphere_corners() {
  constexpr double kEarthR = 6360e3;
  constexpr double kEarthH = 60e3;
  static const std::vector<AtmosphereCorner> corners = {
      {"earth", kEarthR, kEarthH, 1.0, 0.8, true},
      {"earth_sparse", kEarthR, kEarthH, kMinDensityScale, 0.8, true},
      {"earth_dense", kEarthR, kEarthH, kMaxDensityScale, 0.8, true},
      {"earth_g_backward", kEarthR, kEarthH, 1.0, -kMaxAbsG, false},
      {"earth_g_forward", kEarthR, kEarthH, 1.0, kMaxAbsG, true},
      {"earth_g_zero", kEarthR, kEarthH, 1.0, 0.0, false},
      {"earth_thinnest", kEarthR, thinnest_atmosphere_m(kEarthR), 1.0, 0.8, false},
      {"earth_thickest", kEarthR, kMaxThicknessM, 1.0, 0.8, false},
      {"tiny_planet", kMinBottomRadiusM, kEarthH, 1.0, 0.8, false},
      {"tiny_planet_thinnest", kMinBottomRadiusM, thinnest_atmosphere_m(kMinBottomRadiusM), 1.0,
       0.8, false},
      {"tiny_planet_thickest", kMinBottomRadiusM, kMaxThicknessM, 1.0, 0.8, true},
      {"huge_planet", kMaxBottomRadiusM, kEarthH, 1.0, 0.8, false},
      {"huge_planet_thinnest", kMaxBottomRadiusM, thinnest_atmosphere_m(kMaxBottomRadiusM), 1.0,
       0.8, true},
      {"huge_planet_thickest", kMaxBottomRadiusM, kMaxThicknessM, 1.0, 0.8, false},
      // Combinations of the extremes.
      {"tiny_thickest_dense_forward", kMinBottomRadiusM, kMaxThicknessM, kMaxDensityScale, kMaxAbsG,
       true},
      {"tiny_thinnest_sparse_backward", kMinBottomRadiusM, thinnest_atmosphere_m(kMinBottomRadiusM),
       kMinDensityScale, -kMaxAbsG, false},
      {"huge_thinnest_dense_backward", kMaxBottomRadiusM, thinnest_atmosphere_m(kMaxBottomRadiusM),
       kMaxDensityScale, -kMaxAbsG, true},
      {"huge_thickest_dense_forward", kMaxBottomRadiusM, kMaxThicknessM, kMaxDensityScale, kMaxAbsG,
       false},
      {"huge_thickest_sparse", kMaxBottomRadiusM, kMaxThicknessM, kMinDensityScale, 0.8, false},
  };
  return corners;
}

std::vector<const AtmosphereCorner*> selected_corners() {
  std::vector<const AtmosphereCorner*> out;
  for (const AtmosphereCorner& c : atmosphere_corners()) {
    if (stress_scale().full || c.quick) out.push_back(&c);
  }
  return out;
}

double thinnest_atmosphere_m(double bottom_radius_m) {
  const float radius = static_cast<float>(bottom_radius_m);
  const double spacing = static_cast<double>(std::nextafter(radius, 2.0f * radius) - radius);
  return std::fmax(kMinThicknessM, 3.0 * spacing);
}

AtmosphereParams make_params(const AtmosphereCorner& corner) {
  AtmosphereParams p = earth_preset();
  p.bottom_radius_m = corner.bottom_radius_m;
  p.top_radius_m = corner.bottom_radius_m + corner.thickness_m;
  const double s = corner.density_scale;
  p.rayleigh->scattering_per_m = p.rayleigh->scattering_per_m.scaled(s);
  p.mie->scattering_per_m = p.mie->scattering_per_m.scaled(s);
  p.mie->extinction_per_m = p.mie->extinction_per_m.scaled(s);
  p.mie->g = corner.mie_g;
  p.ozone->absorption_per_m = p.ozone->absorption_per_m.scaled(s);
  return p;
}

std::vector<AltitudeCorner> altitude_corners(const AtmosphereCorner& corner) {
  const double h = corner.thickness_m;
  return {{"ground", 0.0},
          {"inside", 0.5 * h},
          {"top", h},
          {"above_top", 1.5 * h},
          {"far_above", 100.0 * (corner.bottom_radius_m + h)},
          {"highest", kMaxCameraAltitudeM}};
}

namespace {

// x and its float neighbours, clamped to [-1, 1].
void add_with_neighbours(std::vector<float>& out, double x) {
  const float f = static_cast<float>(x);
  for (float v : {std::nextafter(f, -2.0f), f, std::nextafter(f, 2.0f)}) {
    out.push_back(std::fmax(-1.0f, std::fmin(1.0f, v)));
  }
}

// The zenith cosine of the ray from r tangent to the sphere of radius R <= r:
// -sqrt(1 - (R / r)^2), as (r - R)(r + R) so that it keeps its digits.
double tangent_cosine(double big_r, double r) {
  return -std::sqrt(std::fmax((r - big_r) * (r + big_r), 0.0)) / r;
}

}  // namespace

std::vector<float> grazing_cosines(double bottom_radius_m, double top_radius_m, double r_m) {
  std::vector<float> mu;
  add_with_neighbours(mu, 0.0);
  add_with_neighbours(mu, tangent_cosine(bottom_radius_m, r_m));
  if (r_m > top_radius_m) add_with_neighbours(mu, tangent_cosine(top_radius_m, r_m));
  return mu;
}

std::vector<float> corner_cosines(double bottom_radius_m, double top_radius_m, double r_m,
                                  int grid) {
  std::vector<float> mu = grazing_cosines(bottom_radius_m, top_radius_m, r_m);
  mu.push_back(-1.0f);
  mu.push_back(1.0f);
  mu.push_back(std::nextafter(-1.0f, 0.0f));
  mu.push_back(std::nextafter(1.0f, 0.0f));
  for (int i = 0; i <= grid; ++i) {
    mu.push_back(static_cast<float>(-1.0 + 2.0 * i / grid));
  }
  return mu;
}

std::vector<float> corner_azimuths(int grid) {
  std::vector<float> phi = {0.0f, static_cast<float>(kPi / 2), static_cast<float>(kPi)};
  for (int i = 0; i < grid; ++i) phi.push_back(static_cast<float>(kPi * (i + 0.5) / grid));
  return phi;
}

}  // namespace atmosphere::stress
