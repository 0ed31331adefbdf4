// The SceneView of atmosphere-render's perspective camera
// (demo/atmosphere_render/scene_camera.h): each pixel centre's ray of camera.h
// projects to that pixel centre through its matrices, in both depth
// conventions, so the GPU's rasterised scene and the reference's ray-cast one
// correspond pixel for pixel.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/params.h"
#include "atmosphere/scene_view.h"
#include "atmosphere/units.h"
#include "scene_camera.h"

namespace atmosphere_render {
namespace {

using atmosphere::DepthConvention;

std::vector<atmosphere::SkyView> views() {
  std::vector<atmosphere::SkyView> out;
  struct Spec {
    int width, height;
    double fov_deg, yaw_deg, pitch_deg, altitude_m;
  };
  for (const Spec& s : {Spec{96, 64, 90, 0, 0, 1}, Spec{33, 71, 40, 123, -20, 250},
                        Spec{64, 64, 150, -60, 89.9, 10e3}, Spec{20, 10, 60, 200, -90, 0}}) {
    atmosphere::SkyView v;
    v.camera.model = atmosphere::CameraModel::kPerspective;
    v.camera.width = s.width;
    v.camera.height = s.height;
    v.camera.fov_rad = atmosphere::radians(s.fov_deg);
    v.camera.yaw_rad = atmosphere::radians(s.yaw_deg);
    v.camera.pitch_rad = atmosphere::radians(s.pitch_deg);
    v.altitude_m = s.altitude_m;
    v.sun_elevation_rad = 0.3;
    v.sun_azimuth_rad = 1.1;
    out.push_back(v);
  }
  return out;
}

TEST(SceneCamera, PixelCentreRaysProjectToTheirPixelCentres) {
  for (const DepthConvention depth : {DepthConvention::kReversedZ, DepthConvention::kStandard}) {
    for (const atmosphere::SkyView& view : views()) {
      const atmosphere::SceneView scene = perspective_scene_view(view, depth);
      const glm::dmat4 world_to_clip = scene.projection * scene.view;
      const glm::dvec3 forward =
          atmosphere::direction_from_angles(view.camera.pitch_rad, view.camera.yaw_rad);
      const int w = view.camera.width, h = view.camera.height;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const glm::dvec3 d = *atmosphere::view_direction(view.camera, x + 0.5, y + 0.5);
          const double distance = 37.0;
          const glm::dvec4 clip =
              world_to_clip * glm::dvec4(camera_world_position(view) + distance * d, 1.0);
          const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
          ASSERT_NEAR(ndc.x, 2.0 * (x + 0.5) / w - 1.0, 1e-9) << x << "," << y;
          ASSERT_NEAR(ndc.y, 1.0 - 2.0 * (y + 0.5) / h, 1e-9) << x << "," << y;
          const double eye_depth = distance * glm::dot(d, forward);
          EXPECT_NEAR(clip.w, eye_depth, 1e-9);
          if (depth == DepthConvention::kReversedZ) {
            EXPECT_NEAR(ndc.z, kNearPlaneM / eye_depth, 1e-12);
          } else {
            const double n = kNearPlaneM, f = kFarPlaneM;
            EXPECT_NEAR(ndc.z, (f + n) / (f - n) - 2.0 * f * n / ((f - n) * eye_depth), 1e-12);
          }
        }
      }
    }
  }
}

TEST(SceneCamera, IsAValidEngineViewOfTheCameraOnThePlanet) {
  const atmosphere::AtmosphereParams earth = atmosphere::earth_preset();
  for (const atmosphere::SkyView& view : views()) {
    const atmosphere::SceneView scene = perspective_scene_view(view, DepthConvention::kReversedZ);
    EXPECT_TRUE(atmosphere::validate(scene, earth.bottom_radius_m).ok());
    EXPECT_EQ(scene.up, atmosphere::UpAxis::kPositiveZ);
    EXPECT_EQ(scene.metres_per_unit, 1.0);
    EXPECT_EQ(scene.camera_altitude_m, view.altitude_m);
    EXPECT_EQ(scene.sun_direction, atmosphere::sun_direction(view));
    const glm::dvec3 eye = atmosphere::camera_world_position(scene);
    EXPECT_NEAR(glm::length(eye - camera_world_position(view)), 0.0, 1e-9);
    // A rigid motion: the rotation part is orthonormal with determinant 1.
    const glm::dmat3 r(scene.view);
    const glm::dmat3 identity = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(identity[i][j], i == j ? 1.0 : 0.0, 1e-12);
    }
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
    // The planet-centred camera is where camera.h puts it.
    const glm::dvec3 planet = atmosphere::camera_planet_position(scene, earth.bottom_radius_m);
    EXPECT_EQ(planet, atmosphere::camera_position(earth.bottom_radius_m, view));
  }
}

}  // namespace
}  // namespace atmosphere_render
