// Camera models: the directions at known image positions.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "atmosphere/camera.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

void expect_dir(const std::optional<glm::dvec3>& d, const glm::dvec3& expected) {
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x, expected.x, 1e-12);
  EXPECT_NEAR(d->y, expected.y, 1e-12);
  EXPECT_NEAR(d->z, expected.z, 1e-12);
}

TEST(Camera, FisheyeCentreIsZenithAndEdgeIsHorizon) {
  Camera c;
  c.model = CameraModel::kFisheye;
  c.width = c.height = 100;
  expect_dir(view_direction(c, 50, 50), {0, 0, 1});
  expect_dir(view_direction(c, 50, 0), {1, 0, 0});  // top edge: azimuth 0
  expect_dir(view_direction(c, 0, 50), {0, 1, 0});  // left edge: azimuth 90
  EXPECT_FALSE(view_direction(c, 1, 1).has_value());
}

TEST(Camera, EquirectCoversTheSphere) {
  Camera c;
  c.model = CameraModel::kEquirect;
  c.width = 360;
  c.height = 180;
  expect_dir(view_direction(c, 180, 90), {1, 0, 0});  // centre: yaw 0 on the horizon
  expect_dir(view_direction(c, 90, 90), {0, 1, 0});   // left of centre: +y
  expect_dir(view_direction(c, 180, 0), {0, 0, 1});
  expect_dir(view_direction(c, 180, 180), {0, 0, -1});
}

TEST(Camera, PerspectiveFieldOfView) {
  Camera c;
  c.model = CameraModel::kPerspective;
  c.width = 200;
  c.height = 100;
  c.fov_rad = radians(90.0);
  c.yaw_rad = radians(90.0);
  c.pitch_rad = 0.0;
  expect_dir(view_direction(c, 100, 50), {0, 1, 0});
  // The right edge is 45 degrees to the right of +y, i.e. toward +x.
  expect_dir(view_direction(c, 200, 50), glm::normalize(glm::dvec3(1, 1, 0)));
  // Straight up is well defined.
  c.pitch_rad = radians(90.0);
  expect_dir(view_direction(c, 100, 50), {0, 0, 1});
}

TEST(Camera, AnglesToDirection) {
  expect_dir(direction_from_angles(radians(90.0), 1.0), {0, 0, 1});
  expect_dir(direction_from_angles(0.0, radians(90.0)), {0, 1, 0});
}

}  // namespace
}  // namespace atmosphere
