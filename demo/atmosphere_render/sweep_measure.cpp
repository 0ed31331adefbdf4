#include "sweep_measure.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/colour.h"
#include "atmosphere/units.h"

namespace atmosphere_render {

double measure_cone_deg(const atmosphere::Camera& camera) {
  double pitch_deg = 0.0;
  switch (camera.model) {
    case atmosphere::CameraModel::kPerspective:
      pitch_deg = atmosphere::degrees(camera.fov_rad) / camera.width;
      break;
    case atmosphere::CameraModel::kEquirect:
      pitch_deg = 360.0 / camera.width;
      break;
    case atmosphere::CameraModel::kFisheye:
      pitch_deg = 180.0 / std::min(camera.width, camera.height);
      break;
    case atmosphere::CameraModel::kCubemap:  // a cross of faces width / 4 wide, 90 degrees each
      pitch_deg = 90.0 / std::max(1, camera.width / 4);
      break;
  }
  return std::max(kMeasureConeDeg, pitch_deg);
}

ImageMeasures measure_image(const atmosphere::Image& image, const atmosphere::SkyView& view) {
  ImageMeasures out;
  atmosphere::Camera camera = view.camera;
  camera.width = image.width;
  camera.height = image.height;
  const double cos_cone = std::cos(atmosphere::radians(measure_cone_deg(camera)));
  const glm::dvec3 zenith(0.0, 0.0, 1.0);
  const glm::dvec3 horizon = atmosphere::direction_from_angles(
      atmosphere::radians(kHorizonElevationDeg), view.sun_azimuth_rad);
  double luminance = 0.0;
  long rays = 0;
  glm::dvec3 zenith_sum(0.0), horizon_sum(0.0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      if (!(p.a > 0.0f)) continue;
      const glm::dvec3 rgb(p.r, p.g, p.b);
      luminance += atmosphere::luminance_of_linear_srgb(rgb);
      ++rays;
      const auto direction = atmosphere::view_direction(camera, x + 0.5, y + 0.5);
      if (!direction) continue;
      if (glm::dot(*direction, zenith) >= cos_cone) {
        zenith_sum += rgb;
        ++out.zenith_pixels;
      }
      if (direction->z >= 0.0 && glm::dot(*direction, horizon) >= cos_cone) {
        horizon_sum += rgb;
        ++out.horizon_pixels;
      }
    }
  }
  if (rays > 0) out.mean_luminance_cd_m2 = luminance / static_cast<double>(rays);
  if (out.zenith_pixels > 0) out.zenith_linear_srgb = zenith_sum / double(out.zenith_pixels);
  if (out.horizon_pixels > 0) out.horizon_linear_srgb = horizon_sum / double(out.horizon_pixels);
  return out;
}

}  // namespace atmosphere_render
