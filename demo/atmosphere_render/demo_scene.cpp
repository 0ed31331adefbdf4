#include "demo_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <utility>

#include "atmosphere/units.h"

namespace atmosphere_render {
namespace {

using glm::dvec3;

// The ground's tessellation: a fan to the first ring, then rings whose radii grow
// by kGroundRingRatio out to kGroundRadiusM. A rasteriser interpolates depth over
// each triangle from its vertices in single precision, so one triangle spanning
// metres to kilometres would give its far pixels depths with a large relative
// error (the near vertices' depths are thousands of times larger); with rings
// each triangle's far and near depths differ by at most this ratio.
constexpr double kGroundInnerRadiusM = 2.0;
constexpr double kGroundRingRatio = 1.5;
constexpr int kGroundSegments = 32;
constexpr int kSphereStacks = 8;
constexpr int kSphereSlices = 16;

// Base colours, linear sRGB, cd m^-2: about what sunlit surfaces of these
// albedos show under a sun 10-30 degrees high, so that the default exposure
// (4e-4 cd^-1 m^2) shows them in mid-grey to light tones.
constexpr dvec3 kGroundColour{1100.0, 1200.0, 800.0};

struct BoxSpec {
  const char* name;
  double distance_m;   // of the base's centre from the camera's foot
  double azimuth_deg;  // from +x toward +y
  double width_m;      // across, before rotation
  double depth_m;      // along, before rotation
  double height_m;
  double rotation_deg;  // about the vertical axis, from the line of sight
  dvec3 colour;
};
struct SphereSpec {
  const char* name;
  double distance_m;
  double azimuth_deg;
  double radius_m;
  double centre_height_m;  // 0: a dome, half in the ground
  dvec3 colour;
};

// Each object spans several pixels and lies inside the default camera's view
// (azimuth within +-45 degrees) without hiding another; their angular sizes are
// 3-14 degrees, so they also show at the tests' 48x32 and 96x64.
constexpr BoxSpec kBoxes[] = {
    {"shed", 100.0, 25.0, 12.0, 12.0, 15.0, 30.0, {2600.0, 900.0, 600.0}},
    {"tower", 1e3, -35.0, 50.0, 50.0, 250.0, 20.0, {2800.0, 2800.0, 2600.0}},
    {"high-rise", 10e3, 35.0, 500.0, 500.0, 1800.0, 40.0, {2400.0, 2400.0, 2400.0}},
    {"mesa", 25e3, -8.0, 4000.0, 3000.0, 2500.0, 15.0, {2500.0, 1700.0, 1000.0}},
    {"spire", 50e3, 15.0, 3000.0, 3000.0, 7000.0, 45.0, {3000.0, 3000.0, 3000.0}},
};
constexpr SphereSpec kSpheres[] = {
    {"ball", 300.0, -20.0, 30.0, 30.0, {3000.0, 2600.0, 700.0}},
    {"dome", 3e3, 5.0, 300.0, 0.0, {800.0, 1300.0, 2800.0}},
};

dvec3 at_azimuth(double distance_m, double azimuth_deg, double z_m) {
  const double a = atmosphere::radians(azimuth_deg);
  return {distance_m * std::cos(a), distance_m * std::sin(a), z_m};
}

class Builder {
 public:
  Builder(DemoScene& scene, const dvec3& sun) : scene_(scene), sun_(sun) {}

  void begin(const char* name) {
    SceneObject object;
    object.name = name;
    object.first_triangle = scene_.triangles.size();
    scene_.objects.push_back(object);
  }
  // A triangle with the given outward normal.
  void add(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& normal, const dvec3& base) {
    scene_.triangles.push_back({{a, b, c}, normal, shade(base, normal, sun_)});
  }
  // A triangle whose normal points away from `inside` (a point inside the object).
  void add_facing_out(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& inside,
                      const dvec3& base) {
    dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    if (glm::dot(n, (a + b + c) / 3.0 - inside) < 0.0) n = -n;
    add(a, b, c, n, base);
  }
  void end() {
    SceneObject& object = scene_.objects.back();
    object.triangle_count = scene_.triangles.size() - object.first_triangle;
    dvec3 lo(std::numeric_limits<double>::infinity());
    dvec3 hi(-std::numeric_limits<double>::infinity());
    for (size_t i = object.first_triangle; i < scene_.triangles.size(); ++i) {
      for (const dvec3& v : scene_.triangles[i].vertices) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
      }
    }
    object.box_min = lo;
    object.box_max = hi;
  }

 private:
  DemoScene& scene_;
  dvec3 sun_;
};

void add_ground(Builder& b) {
  std::vector<double> radii = {0.0, kGroundInnerRadiusM};
  while (radii.back() < kGroundRadiusM) {
    radii.push_back(std::min(radii.back() * kGroundRingRatio, kGroundRadiusM));
  }
  auto vertex = [&](size_t ring, int segment) {
    const double a = 2.0 * atmosphere::kPi * segment / kGroundSegments;
    return dvec3(radii[ring] * std::cos(a), radii[ring] * std::sin(a), 0.0);
  };
  const dvec3 up(0.0, 0.0, 1.0);
  b.begin("ground");
  for (size_t ring = 0; ring + 1 < radii.size(); ++ring) {
    for (int s = 0; s < kGroundSegments; ++s) {
      const dvec3 inner0 = vertex(ring, s), inner1 = vertex(ring, s + 1);
      const dvec3 outer0 = vertex(ring + 1, s), outer1 = vertex(ring + 1, s + 1);
      b.add(inner0, outer0, outer1, up, kGroundColour);
      if (ring > 0) b.add(inner0, outer1, inner1, up, kGroundColour);  // ring 0 is a fan
    }
  }
  b.end();
}

// A box standing on the ground (no bottom face: it would lie in the ground).
void add_box(Builder& b, const BoxSpec& box) {
  const dvec3 base = at_azimuth(box.distance_m, box.azimuth_deg, 0.0);
  const double a = atmosphere::radians(box.azimuth_deg + box.rotation_deg);
  const dvec3 along(std::cos(a), std::sin(a), 0.0);
  const dvec3 across(-std::sin(a), std::cos(a), 0.0);
  const dvec3 up(0.0, 0.0, box.height_m);
  dvec3 corner[4];
  for (int i = 0; i < 4; ++i) {
    const double su = (i == 1 || i == 2) ? 0.5 : -0.5;
    const double sv = i >= 2 ? 0.5 : -0.5;
    corner[i] = base + su * box.depth_m * along + sv * box.width_m * across;
  }
  const dvec3 inside = base + 0.5 * up;
  b.begin(box.name);
  for (int i = 0; i < 4; ++i) {
    const dvec3 p = corner[i], q = corner[(i + 1) % 4];
    b.add_facing_out(p, q, q + up, inside, box.colour);
    b.add_facing_out(p, q + up, p + up, inside, box.colour);
  }
  b.add_facing_out(corner[0] + up, corner[1] + up, corner[2] + up, inside, box.colour);
  b.add_facing_out(corner[0] + up, corner[2] + up, corner[3] + up, inside, box.colour);
  b.end();
}

// A UV sphere, faceted (one normal per triangle).
void add_sphere(Builder& b, const SphereSpec& sphere) {
  const dvec3 centre = at_azimuth(sphere.distance_m, sphere.azimuth_deg, sphere.centre_height_m);
  auto vertex = [&](int stack, int slice) {
    const double theta = atmosphere::kPi * stack / kSphereStacks;  // from the top
    const double phi = 2.0 * atmosphere::kPi * slice / kSphereSlices;
    return centre + sphere.radius_m * dvec3(std::sin(theta) * std::cos(phi),
                                            std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  b.begin(sphere.name);
  for (int i = 0; i < kSphereStacks; ++i) {
    for (int j = 0; j < kSphereSlices; ++j) {
      const dvec3 p00 = vertex(i, j), p01 = vertex(i, j + 1);
      const dvec3 p10 = vertex(i + 1, j), p11 = vertex(i + 1, j + 1);
      if (i > 0) b.add_facing_out(p00, p10, p01, centre, sphere.colour);
      if (i + 1 < kSphereStacks) b.add_facing_out(p01, p10, p11, centre, sphere.colour);
    }
  }
  b.end();
}

// Whether the ray meets the box before `max_distance` (slab test).
bool meets_box(const SceneObject& object, const dvec3& origin, const dvec3& inverse_direction,
               double max_distance) {
  double near = 0.0;
  double far = max_distance;
  for (int axis = 0; axis < 3; ++axis) {
    double t0 = (object.box_min[axis] - origin[axis]) * inverse_direction[axis];
    double t1 = (object.box_max[axis] - origin[axis]) * inverse_direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    // A ray in the slab's plane gives 0 * inf = nan: treat it as inside.
    if (!std::isnan(t0)) near = std::max(near, t0);
    if (!std::isnan(t1)) far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

}  // namespace

dvec3 shade(const dvec3& base, const dvec3& normal, const dvec3& sun) {
  return base * (0.3 + 0.7 * std::max(0.0, glm::dot(normal, sun)));
}

DemoScene make_demo_scene(const dvec3& sun) {
  DemoScene scene;
  Builder builder(scene, sun);
  add_ground(builder);
  for (const BoxSpec& box : kBoxes) add_box(builder, box);
  for (const SphereSpec& sphere : kSpheres) add_sphere(builder, sphere);
  return scene;
}

std::optional<SceneHit> intersect(const DemoScene& scene, const dvec3& origin,
                                  const dvec3& direction) {
  const dvec3 inverse_direction = 1.0 / direction;  // +-inf along an axis the ray is level with
  std::optional<SceneHit> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    if (!meets_box(object, origin, inverse_direction, best_distance)) continue;
    for (size_t i = object.first_triangle; i < object.first_triangle + object.triangle_count; ++i) {
      // Moller-Trumbore, both faces (the GPU draws without culling).
      const SceneTriangle& tri = scene.triangles[i];
      const dvec3 e1 = tri.vertices[1] - tri.vertices[0];
      const dvec3 e2 = tri.vertices[2] - tri.vertices[0];
      const dvec3 p = glm::cross(direction, e2);
      const double det = glm::dot(e1, p);
      if (det == 0.0) continue;  // the ray lies in the triangle's plane
      const double inv_det = 1.0 / det;
      const dvec3 s = origin - tri.vertices[0];
      const double u = glm::dot(s, p) * inv_det;
      if (u < 0.0 || u > 1.0) continue;
      const dvec3 q = glm::cross(s, e1);
      const double v = glm::dot(direction, q) * inv_det;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = glm::dot(e2, q) * inv_det;
      if (t > 0.0 && t < best_distance) {
        best_distance = t;
        best = SceneHit{t, tri.colour, static_cast<int>(o)};
      }
    }
  }
  return best;
}

atmosphere::Scene reference_scene(std::shared_ptr<const DemoScene> scene, double bottom_radius_m) {
  return [scene = std::move(scene), bottom_radius_m](
             const dvec3& position_m,
             const dvec3& direction) -> std::optional<atmosphere::ScenePoint> {
    const dvec3 origin = position_m - dvec3(0.0, 0.0, bottom_radius_m);
    const std::optional<SceneHit> hit = intersect(*scene, origin, direction);
    if (!hit) return std::nullopt;
    return atmosphere::ScenePoint{hit->distance_m, hit->colour};
  };
}

}  // namespace atmosphere_render
