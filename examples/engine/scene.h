// The engine's world: a height-field terrain around the camera and a row of
// towers at distances from 1 to 40 km, so that the aerial perspective shows
// (a near tower keeps its own colour, a far one fades toward the horizon sky).
//
// World frame (the engine's, not the library's): metres, +y up, the camera's
// foot at the origin, sea level at y = 0 there. The ground curves with the
// planet (y drops by d^2 / 2R at a horizontal distance d), so that distant
// geometry sits on the planet the atmosphere module draws beyond the terrain.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace example_engine {

// One vertex of the engine's mesh: what its geometry shader reads.
struct Vertex {
  glm::vec3 position;  // world, m
  glm::vec3 normal;    // world, unit
  glm::vec3 albedo;    // Lambertian reflectance per linear sRGB channel, [0, 1]
};

// A tower, for the screenshot check: where a pixel of it is, and how far.
struct Tower {
  std::string name;
  double distance_m = 0.0;  // horizontal, from the camera's foot
  glm::dvec3 probe_point;   // world, m: the centre of its face toward the camera
  glm::dvec3 top_front;     // world, m: the middle of that face's top edge
};

struct Scene {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::vector<Tower> towers;           // nearest first
};

// The terrain's height at (x, z), world m, on a planet of radius `planet_radius_m`.
double terrain_height_m(double x, double z, double planet_radius_m);

// The scene on a planet of radius `planet_radius_m` (the atmosphere's bottom
// radius, so that the engine's ground and the module's agree).
Scene make_scene(double planet_radius_m);

}  // namespace example_engine
