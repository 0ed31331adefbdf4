#include "atmosphere/environment_map.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/units.h"
#include "shader_functions.h"

namespace atmosphere {

const char* cube_face_name(int face) {
  static const char* const kNames[kCubeFaceCount] = {"px", "nx", "py", "ny", "pz", "nz"};
  return face >= 0 && face < kCubeFaceCount ? kNames[face] : nullptr;
}

glm::dvec3 world_to_cube_axes(const glm::dvec3& world) { return {world.x, world.z, -world.y}; }
glm::dvec3 cube_axes_to_world(const glm::dvec3& cube) { return {cube.x, -cube.z, cube.y}; }

// The face table is the shared GLSL function the GPU camera runs. Its arguments
// pass through float (a relative 6e-8, far below a texel); the components it
// returns are +-1 or the arguments themselves, so nothing else is rounded.
glm::dvec3 cube_direction(int face, double s, double t) {
  const glm::vec2 sc_tc(static_cast<float>(2.0 * s - 1.0), static_cast<float>(2.0 * t - 1.0));
  const glm::vec3 cube = shader::get_cube_face_direction(face, sc_tc);
  return glm::normalize(cube_axes_to_world(glm::dvec3(cube)));
}

CubeTexel cube_texel_of(const glm::dvec3& world_direction) {
  const glm::dvec3 r = world_to_cube_axes(world_direction);
  const double ax = std::fabs(r.x), ay = std::fabs(r.y), az = std::fabs(r.z);
  CubeTexel texel;
  double sc = 0.0, tc = 0.0, ma = 1.0;
  if (ax >= ay && ax >= az) {  // the GL table, face by face
    texel.face = r.x >= 0.0 ? shader::kCubeFacePositiveX : shader::kCubeFaceNegativeX;
    sc = r.x >= 0.0 ? -r.z : r.z;
    tc = -r.y;
    ma = ax;
  } else if (ay >= az) {
    texel.face = r.y >= 0.0 ? shader::kCubeFacePositiveY : shader::kCubeFaceNegativeY;
    sc = r.x;
    tc = r.y >= 0.0 ? r.z : -r.z;
    ma = ay;
  } else {
    texel.face = r.z >= 0.0 ? shader::kCubeFacePositiveZ : shader::kCubeFaceNegativeZ;
    sc = r.z >= 0.0 ? r.x : -r.x;
    tc = -r.y;
    ma = az;
  }
  if (ma > 0.0) {
    texel.s = 0.5 * (sc / ma + 1.0);
    texel.t = 0.5 * (tc / ma + 1.0);
  }
  return texel;
}

int cross_face(int column, int row) { return shader::get_cross_face(column, row); }

glm::ivec2 cross_cell(int face) {
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 4; ++column) {
      if (cross_face(column, row) == face) return {column, row};
    }
  }
  return {-1, -1};
}

bool is_cross_size(int width, int height) {
  return width > 0 && height > 0 && width % 4 == 0 && width / 4 * 3 == height;
}

std::array<Image, kCubeFaceCount> split_cross(const Image& cross) {
  std::array<Image, kCubeFaceCount> faces;
  if (!is_cross_size(cross.width, cross.height)) return faces;
  const int n = cross.width / 4;
  for (int face = 0; face < kCubeFaceCount; ++face) {
    const glm::ivec2 cell = cross_cell(face);
    faces[static_cast<size_t>(face)] = Image(n, n);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        faces[static_cast<size_t>(face)].at(x, y) = cross.at(cell.x * n + x, cell.y * n + y);
      }
    }
  }
  return faces;
}

Image join_cross(const std::array<Image, kCubeFaceCount>& faces) {
  const int n = faces[0].width;
  for (const Image& face : faces) {
    if (face.width != n || face.height != n || n <= 0) return Image();
  }
  Image cross(4 * n, 3 * n);  // value-initialised: transparent black
  for (int face = 0; face < kCubeFaceCount; ++face) {
    const glm::ivec2 cell = cross_cell(face);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        cross.at(cell.x * n + x, cell.y * n + y) = faces[static_cast<size_t>(face)].at(x, y);
      }
    }
  }
  return cross;
}

double cube_face_solid_angle(double u0, double v0, double u1, double v1) {
  const auto corner = [](double u, double v) {
    return std::atan2(u * v, std::sqrt(u * u + v * v + 1.0));
  };
  return corner(u1, v1) - corner(u0, v1) - corner(u1, v0) + corner(u0, v0);
}

std::optional<double> pixel_solid_angle(const Camera& camera, int x, int y) {
  const int w = camera.width;
  const int h = camera.height;
  if (x < 0 || y < 0 || x >= w || y >= h) return std::nullopt;
  if (camera.model == CameraModel::kEquirect) {
    const double top = kPi * y / h;
    const double bottom = kPi * (y + 1) / h;
    return 2.0 * kPi / w * (std::cos(top) - std::cos(bottom));
  }
  if (camera.model == CameraModel::kCubemap && is_cross_size(w, h)) {
    const int n = w / 4;
    if (cross_face(x / n, y / n) < 0) return 0.0;
    const int i = x % n;
    const int j = y % n;
    const auto coordinate = [n](int k) { return 2.0 * k / n - 1.0; };
    return cube_face_solid_angle(coordinate(i), coordinate(j), coordinate(i + 1),
                                 coordinate(j + 1));
  }
  return std::nullopt;
}

}  // namespace atmosphere
