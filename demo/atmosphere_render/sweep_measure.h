// What a sweep's manifest measures in each point's image (docs/sweeps.md): the
// mean luminance, and the colour toward the zenith and toward the horizon
// under the sun, each where the camera sees that direction.
#pragma once

#include <glm/vec3.hpp>
#include <optional>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"

namespace atmosphere_render {

// The cones the colours are averaged over: half-angle kMeasureConeDeg, or the
// camera's pixel pitch where that is coarser (so a small image still has pixels
// in them: measure_cone_deg), around the zenith and around the direction
// kHorizonElevationDeg above the horizon at the sun's azimuth (of which only
// the pixels at or above the horizon count: below it is the ground).
constexpr double kMeasureConeDeg = 5.0;
constexpr double kHorizonElevationDeg = 3.0;

struct ImageMeasures {
  // Mean of the luminance Y (cd m^-2) over the pixels with a view ray (alpha >
  // 0); 0 when there is none.
  double mean_luminance_cd_m2 = 0.0;
  // Mean linear sRGB (cd m^-2) over the pixels whose view direction (through
  // the pixel's centre) lies in the cone; nothing when the view has none there.
  std::optional<glm::dvec3> zenith_linear_srgb;
  std::optional<glm::dvec3> horizon_linear_srgb;
  int zenith_pixels = 0;
  int horizon_pixels = 0;
};

// The cones' half-angle for a camera, degrees: max(kMeasureConeDeg, the angle
// between neighbouring pixel centres: fov / width for the perspective camera,
// 360 / width for the equirect, 180 / min(width, height) for the fisheye, 90 /
// (width / 4) for the cubemap's cross).
double measure_cone_deg(const atmosphere::Camera& camera);

// `view` is the view `image` was rendered for (its camera gives each pixel's
// direction).
ImageMeasures measure_image(const atmosphere::Image& image, const atmosphere::SkyView& view);

}  // namespace atmosphere_render
