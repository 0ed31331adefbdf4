#include "atmosphere/spherical_harmonics.h"

#include <cmath>
#include <string>

#include "atmosphere/environment_map.h"
#include "atmosphere/units.h"

namespace atmosphere {

std::array<double, kShCoefficientCount> sh_basis(const glm::dvec3& d) {
  // The normalisations: sqrt((2l + 1) / (4 pi) * (l - |m|)! / (l + |m|)!), times
  // sqrt(2) for m != 0, with the associated Legendre polynomials written out.
  const double c0 = 0.5 * std::sqrt(1.0 / kPi);     // 0.282095
  const double c1 = std::sqrt(3.0 / (4.0 * kPi));   // 0.488603
  const double c2 = 0.5 * std::sqrt(15.0 / kPi);    // 1.092548
  const double c20 = 0.25 * std::sqrt(5.0 / kPi);   // 0.315392
  const double c22 = 0.25 * std::sqrt(15.0 / kPi);  // 0.546274
  return {c0,
          c1 * d.y,
          c1 * d.z,
          c1 * d.x,
          c2 * d.x * d.y,
          c2 * d.y * d.z,
          c20 * (3.0 * d.z * d.z - 1.0),
          c2 * d.x * d.z,
          c22 * (d.x * d.x - d.y * d.y)};
}

int sh_band(int k) { return k == 0 ? 0 : (k < 4 ? 1 : 2); }

double sh_cosine_factor(int band) {
  switch (band) {
    case 0:
      return kPi;
    case 1:
      return 2.0 * kPi / 3.0;
    case 2:
      return kPi / 4.0;
    default:
      return 0.0;
  }
}

void ShProjection::add(const glm::dvec3& unit_direction, double solid_angle_sr,
                       const glm::dvec3& value) {
  const auto y = sh_basis(unit_direction);
  for (int k = 0; k < kShCoefficientCount; ++k) {
    coefficients_[static_cast<size_t>(k)] += value * (y[static_cast<size_t>(k)] * solid_angle_sr);
  }
  solid_angle_sr_ += solid_angle_sr;
}

ShCoefficients sh_irradiance_from_radiance(const ShCoefficients& radiance) {
  ShCoefficients out{};
  for (int k = 0; k < kShCoefficientCount; ++k) {
    out[static_cast<size_t>(k)] = radiance[static_cast<size_t>(k)] * sh_cosine_factor(sh_band(k));
  }
  return out;
}

glm::dvec3 evaluate_sh(const ShCoefficients& c, const glm::dvec3& unit_direction) {
  const auto y = sh_basis(unit_direction);
  glm::dvec3 sum(0.0);
  for (int k = 0; k < kShCoefficientCount; ++k) {
    sum += c[static_cast<size_t>(k)] * y[static_cast<size_t>(k)];
  }
  return sum;
}

Result<ShCoefficients> project_environment_map(const Image& image, const Camera& camera,
                                               ShFrame frame) {
  if (camera.model != CameraModel::kEquirect && camera.model != CameraModel::kCubemap) {
    return Error{
        "spherical harmonics need an image of the whole sphere: an equirect or cubemap "
        "camera's"};
  }
  if (image.width != camera.width || image.height != camera.height ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height) {
    return Error{"the image (" + std::to_string(image.width) + "x" + std::to_string(image.height) +
                 ") does not match the camera (" + std::to_string(camera.width) + "x" +
                 std::to_string(camera.height) + ")"};
  }
  if (camera.model == CameraModel::kCubemap && !is_cross_size(camera.width, camera.height)) {
    return Error{"a cubemap cross is 4N x 3N pixels, not " + std::to_string(camera.width) + "x" +
                 std::to_string(camera.height)};
  }
  ShProjection projection;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      if (!(p.a > 0.0f)) continue;
      const auto direction = view_direction(camera, x + 0.5, y + 0.5);
      const auto solid_angle = pixel_solid_angle(camera, x, y);
      if (!direction || !solid_angle) continue;
      projection.add(frame == ShFrame::kCubeAxes ? world_to_cube_axes(*direction) : *direction,
                     *solid_angle, glm::dvec3(p.r, p.g, p.b));
    }
  }
  return projection.coefficients();
}

}  // namespace atmosphere
