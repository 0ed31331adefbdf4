// The demo scene of `atmosphere-render render --scene demo`: a flat ground out to
// kGroundRadiusM and a few towers (boxes) and balls (spheres) between 100 m and
// 50 km, all inside the default perspective camera's view (yaw 0, 90 degrees
// wide). It is one list of triangles that both backends see: the GPU backend
// rasterises it, the reference backend ray-casts it (intersect(), Moller-Trumbore
// over the same triangles), so the two images show the same geometry.
//
// World frame: that of camera.h at the camera (+z up, azimuth from +x toward +y),
// in metres, with the ground at z = 0 and the camera at (0, 0, altitude). Each
// triangle has one colour, its object's base colour shaded flat by the sun
// (shade()), computed once here for both backends.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/reference.h"

namespace atmosphere_render {

// The ground is a disc of this radius (a 32-gon, m) around the camera's foot.
constexpr double kGroundRadiusM = 60e3;

struct SceneTriangle {
  std::array<glm::dvec3, 3> vertices;  // world, m
  glm::dvec3 normal{0.0, 0.0, 1.0};    // unit, outward
  glm::dvec3 colour{0.0};              // shaded, linear sRGB, cd m^-2
};

// One object: a run of triangles and the box around them (for the ray caster).
struct SceneObject {
  std::string name;
  size_t first_triangle = 0;
  size_t triangle_count = 0;
  glm::dvec3 box_min{0.0};  // world, m
  glm::dvec3 box_max{0.0};
};

struct DemoScene {
  std::vector<SceneTriangle> triangles;
  std::vector<SceneObject> objects;  // the ground first
};

// A surface of base colour `base` (linear sRGB, cd m^-2) with unit normal
// `normal`, lit by the sun from unit direction `sun`: base (0.3 + 0.7 max(0,
// n . sun)). A stand-in for sunlight plus skylight, not a physical model: the
// base colour is what a face turned to the sun shows.
glm::dvec3 shade(const glm::dvec3& base, const glm::dvec3& normal, const glm::dvec3& sun);

// The demo scene lit by the sun from unit direction `sun` (world frame).
DemoScene make_demo_scene(const glm::dvec3& sun);

// The nearest triangle that the ray from `origin` (world, m) along unit
// `direction` meets at a distance > 0: the distance (m) and its colour.
struct SceneHit {
  double distance_m = 0.0;
  glm::dvec3 colour{0.0};  // linear sRGB, cd m^-2
  int object = -1;         // index into DemoScene::objects
};
std::optional<SceneHit> intersect(const DemoScene& scene, const glm::dvec3& origin,
                                  const glm::dvec3& direction);

// The scene as the reference integrator's Scene callback (reference.h), which
// gets the camera's planet-centred position, (0, 0, bottom radius + altitude):
// the world's ground is at z = 0 below it.
atmosphere::Scene reference_scene(std::shared_ptr<const DemoScene> scene, double bottom_radius_m);

}  // namespace atmosphere_render
