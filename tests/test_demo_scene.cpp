// The demo scene of atmosphere-render (demo/atmosphere_render/demo_scene.h): its
// ground, its shading, its ray caster, and that each object shows in the default
// perspective view, which the GPU and the reference both render from it.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <string>

#include "atmosphere/camera.h"
#include "atmosphere/units.h"
#include "demo_scene.h"

namespace atmosphere_render {
namespace {

using glm::dvec3;

const dvec3 kSun = atmosphere::direction_from_angles(atmosphere::radians(30.0), 2.0);

TEST(DemoScene, ShadeScalesTheBaseColourBetweenAmbientAndFullSun) {
  const dvec3 base(1000.0, 2000.0, 3000.0);
  const dvec3 up(0.0, 0.0, 1.0);
  EXPECT_EQ(shade(base, up, up), base);
  EXPECT_EQ(shade(base, up, -up), 0.3 * base);
  const dvec3 half = shade(base, up, glm::normalize(dvec3(std::sqrt(3.0), 0.0, 1.0)));
  EXPECT_NEAR(half.g, 2000.0 * (0.3 + 0.7 * 0.5), 1e-9);
}

TEST(DemoScene, GroundIsAFlatDiscAtZeroOutToItsRadius) {
  const DemoScene scene = make_demo_scene(kSun);
  ASSERT_FALSE(scene.objects.empty());
  const SceneObject& ground = scene.objects.front();
  EXPECT_EQ(ground.name, "ground");
  double radius = 0.0;
  for (size_t i = ground.first_triangle; i < ground.first_triangle + ground.triangle_count; ++i) {
    const SceneTriangle& t = scene.triangles[i];
    EXPECT_EQ(t.normal, dvec3(0.0, 0.0, 1.0));
    for (const dvec3& v : t.vertices) {
      EXPECT_EQ(v.z, 0.0);
      radius = std::max(radius, glm::length(v));
    }
  }
  EXPECT_NEAR(radius, kGroundRadiusM, 1e-6);
}

TEST(DemoScene, TrianglesHaveUnitNormalsAcrossTheirPlaneAndLitColours) {
  const DemoScene scene = make_demo_scene(kSun);
  for (const SceneTriangle& t : scene.triangles) {
    const dvec3 across = glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]);
    ASSERT_GT(glm::length(across), 0.0) << "degenerate triangle";
    EXPECT_NEAR(glm::length(t.normal), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(glm::dot(t.normal, glm::normalize(across))), 1.0, 1e-9);
    for (int c = 0; c < 3; ++c) EXPECT_GT(t.colour[c], 0.0);
  }
}

TEST(DemoScene, RaysDownMeetTheGroundAtTheirSlantDistance) {
  const DemoScene scene = make_demo_scene(kSun);
  const dvec3 eye(0.0, 0.0, 1.7);
  // Behind the default view (azimuth 180), where only the ground is.
  for (double elevation_deg : {-89.0, -30.0, -1.0, -0.01, -0.002}) {
    const dvec3 d = atmosphere::direction_from_angles(atmosphere::radians(elevation_deg), 3.0);
    const auto hit = intersect(scene, eye, d);
    ASSERT_TRUE(hit) << elevation_deg;
    EXPECT_EQ(hit->object, 0);
    EXPECT_NEAR(hit->distance_m, eye.z / -d.z, 1e-9 * hit->distance_m) << elevation_deg;
  }
  // Beyond the ground's edge (1.7 m / 1e-6 = 1700 km), level, and up: the sky.
  EXPECT_FALSE(intersect(scene, eye, atmosphere::direction_from_angles(-1e-6, 3.0)));
  EXPECT_FALSE(intersect(scene, eye, atmosphere::direction_from_angles(0.0, 3.0)));
  EXPECT_FALSE(intersect(scene, eye, atmosphere::direction_from_angles(0.3, 3.0)));
}

TEST(DemoScene, TheNearestFaceIsHit) {
  const DemoScene scene = make_demo_scene(kSun);
  for (size_t o = 1; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    const dvec3 centre = 0.5 * (object.box_min + object.box_max);
    const dvec3 eye(0.0, 0.0, 1.0);
    const auto hit = intersect(scene, eye, glm::normalize(centre - eye));
    ASSERT_TRUE(hit) << object.name;
    EXPECT_EQ(hit->object, static_cast<int>(o)) << object.name;
    EXPECT_LT(hit->distance_m, glm::length(centre - eye)) << object.name;
  }
}

// The tool's defaults (render --scene demo): 640x360, 90 degrees wide, yaw and
// pitch 0, 1 m up; and the tests' sizes.
TEST(DemoScene, EveryObjectShowsInTheDefaultView) {
  const DemoScene scene = make_demo_scene(kSun);
  for (const auto& [width, height, least] :
       {std::tuple{640, 360, 1000}, {96, 64, 20}, {48, 32, 5}}) {
    atmosphere::Camera camera;
    camera.model = atmosphere::CameraModel::kPerspective;
    camera.width = width;
    camera.height = height;
    camera.fov_rad = atmosphere::radians(90.0);
    std::map<int, int> pixels;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const auto d = atmosphere::view_direction(camera, x + 0.5, y + 0.5);
        if (const auto hit = intersect(scene, dvec3(0.0, 0.0, 1.0), *d)) ++pixels[hit->object];
      }
    }
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      EXPECT_GE(pixels[static_cast<int>(o)], least)
          << scene.objects[o].name << " at " << width << "x" << height;
    }
  }
}

}  // namespace
}  // namespace atmosphere_render
