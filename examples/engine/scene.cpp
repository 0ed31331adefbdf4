#include "scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace example_engine {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The terrain: a square grid of kCells x kCells quads, kHalfSizeM on each side
// of the camera's foot. Its hills fade out between kFlatFromM and kHalfSizeM,
// so that its edge meets the planet's surface without a cliff.
constexpr int kCells = 192;
constexpr double kHalfSizeM = 6000.0;
constexpr double kFlatFromM = 2500.0;

const glm::vec3 kTerrainAlbedo(0.10f, 0.13f, 0.06f);  // grass and soil
const glm::vec3 kTowerAlbedo(0.35f, 0.25f, 0.20f);    // one colour for every tower

// Rolling hills, m above sea level (-25 to 105 m: the camera at 150 m stays
// above them).
double hills_m(double x, double z) {
  return 40.0 + 45.0 * std::sin(x / 700.0) * std::cos(z / 1000.0) +
         20.0 * std::sin((x + 0.6 * z) / 380.0);
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The planet's surface below sea level at the origin's tangent plane: -d^2 / 2R
// (the exact sphere, written without cancellation).
double curvature_drop_m(double d, double radius) {
  return -d * d / (radius + std::sqrt(std::max(0.0, radius * radius - d * d)));
}

void add_terrain(Scene& scene, double radius) {
  const double step = 2.0 * kHalfSizeM / kCells;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      const double x = -kHalfSizeM + i * step;
      const double z = -kHalfSizeM + j * step;
      // The normal from central differences of the height field.
      const double e = 0.5 * step;
      const double dhdx =
          (terrain_height_m(x + e, z, radius) - terrain_height_m(x - e, z, radius)) / (2.0 * e);
      const double dhdz =
          (terrain_height_m(x, z + e, radius) - terrain_height_m(x, z - e, radius)) / (2.0 * e);
      const glm::dvec3 normal = glm::normalize(glm::dvec3(-dhdx, 1.0, -dhdz));
      scene.vertices.push_back(
          {glm::vec3(x, terrain_height_m(x, z, radius), z), glm::vec3(normal), kTerrainAlbedo});
    }
  }
  const auto index = [](int i, int j) { return static_cast<std::uint32_t>(j * (kCells + 1) + i); };
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      // Counter-clockwise seen from above (+y): (i, j) -> (i, j + 1) -> (i + 1, j).
      scene.indices.insert(scene.indices.end(), {index(i, j), index(i, j + 1), index(i + 1, j)});
      scene.indices.insert(scene.indices.end(),
                           {index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)});
    }
  }
}

// A box of half-widths (hx, hz) from y0 to y1 around (cx, cz), one normal per face.
void add_box(Scene& scene, double cx, double cz, double hx, double hz, double y0, double y1) {
  const glm::dvec3 lo(cx - hx, y0, cz - hz);
  const glm::dvec3 hi(cx + hx, y1, cz + hz);
  const auto corner = [&](int bx, int by, int bz) {
    return glm::dvec3(bx ? hi.x : lo.x, by ? hi.y : lo.y, bz ? hi.z : lo.z);
  };
  // Each face: its normal and its corners counter-clockwise seen from outside.
  struct Face {
    glm::dvec3 normal;
    int c[4][3];
  };
  const Face faces[] = {
      {{1, 0, 0}, {{1, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}}},
      {{-1, 0, 0}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}},
      {{0, 1, 0}, {{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}}},
      {{0, -1, 0}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}},
      {{0, 0, 1}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},
      {{0, 0, -1}, {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}}},
  };
  for (const Face& f : faces) {
    const auto first = static_cast<std::uint32_t>(scene.vertices.size());
    for (const auto& c : f.c) {
      scene.vertices.push_back(
          {glm::vec3(corner(c[0], c[1], c[2])), glm::vec3(f.normal), kTowerAlbedo});
    }
    scene.indices.insert(scene.indices.end(),
                         {first, first + 1, first + 2, first, first + 2, first + 3});
  }
}

}  // namespace

double terrain_height_m(double x, double z, double planet_radius_m) {
  const double d = std::sqrt(x * x + z * z);
  const double hills = hills_m(x, z) * (1.0 - smoothstep(kFlatFromM, kHalfSizeM, d));
  return hills + curvature_drop_m(d, planet_radius_m);
}

Scene make_scene(double planet_radius_m) {
  Scene scene;
  add_terrain(scene, planet_radius_m);
  // Towers ahead of the camera (it looks along -z), each about 0.1 of its
  // distance tall and 0.04 wide, so that all appear about the same size on screen;
  // azimuths (degrees, + to the right) keep them apart in the image.
  struct Placement {
    const char* name;
    double distance_m;
    double azimuth_deg;
  };
  const Placement placements[] = {{"tower_1km", 1000.0, -30.0},
                                  {"tower_3km", 3000.0, 22.0},
                                  {"tower_8km", 8000.0, -10.0},
                                  {"tower_20km", 20000.0, 8.0},
                                  {"tower_40km", 40000.0, -20.0}};
  for (const Placement& p : placements) {
    const double azimuth = p.azimuth_deg * kPi / 180.0;
    const double cx = p.distance_m * std::sin(azimuth);
    const double cz = -p.distance_m * std::cos(azimuth);
    const double half_width = 0.02 * p.distance_m;
    const double base = terrain_height_m(cx, cz, planet_radius_m) - 20.0;  // sunk into the ground
    // 100 m more, so that the nearest tower too rises above the camera's eye
    // (150 m) into the sky.
    const double top = base + 20.0 + 0.1 * p.distance_m + 100.0;
    add_box(scene, cx, cz, half_width, half_width, base, top);
    // The face toward the camera is the +z one (the towers lie toward -z);
    // probe at 60% of its height, where no terrain hides it.
    const double probe_y = base + 0.6 * (top - base);
    scene.towers.push_back({p.name, p.distance_m, glm::dvec3(cx, probe_y, cz + half_width),
                            glm::dvec3(cx, top, cz + half_width)});
  }
  return scene;
}

}  // namespace example_engine
