// Environment maps for image-based lighting: the faces of a GL cube map, the
// cubemap camera's horizontal cross (CameraModel::kCubemap), the conversion
// between the module's world frame and GL's cube axes, and the exact solid angle
// of an environment map's pixel, for integrals over the sphere
// (spherical_harmonics.h). docs/environment_maps.md shows the layout.
//
// Faces are numbered in GL's order (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face): 0 +X,
// 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z, with the GL specification's per-face s and t axes
// (shaders/shared/cubemap.glsl, which both the CPU and the GPU camera use). The
// cube axes are the world's with the zenith up: cube = (x, z, -y), i.e. cube +Y
// is the zenith, +X azimuth 0, -Z azimuth 90 degrees, +Z azimuth -90 degrees.
#pragma once

#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"

namespace atmosphere {

constexpr int kCubeFaceCount = 6;

// The face's short name for file names, in face order: "px", "nx", "py", "ny",
// "pz", "nz" (positive / negative x, y, z); nullptr for another number.
const char* cube_face_name(int face);

// A world direction in cube axes, and back (a rotation: lengths are kept).
glm::dvec3 world_to_cube_axes(const glm::dvec3& world);
glm::dvec3 cube_axes_to_world(const glm::dvec3& cube);

// The unit world direction through GL texture coordinates (s, t) in [0, 1] of
// `face` (0..5): t = 0 is the face's first row, the top row of its image.
glm::dvec3 cube_direction(int face, double s, double t);

// Where GL samples a direction: the face of its major axis (ties go to x, then
// y) and (s, t) in it.
struct CubeTexel {
  int face = 0;
  double s = 0.5;
  double t = 0.5;
};
CubeTexel cube_texel_of(const glm::dvec3& world_direction);

// The horizontal cross, 4 x 3 cells of N x N pixels:
//          +Y
//      -X  +Z  +X  -Z
//          -Y
// The face in cell (column, row), or -1 for an empty cell, and the cell of a face.
int cross_face(int column, int row);
glm::ivec2 cross_cell(int face);
// Whether width x height is a cross of whole faces: 4 N x 3 N, N >= 1.
bool is_cross_size(int width, int height);

// The six N x N faces of a cross image, in face order (each as GL samples it:
// row 0 is t = 0); the cross must have a cross size. And the cross of six faces
// (the empty cells transparent black).
std::array<Image, kCubeFaceCount> split_cross(const Image& cross);
Image join_cross(const std::array<Image, kCubeFaceCount>& faces);

// The solid angle (sr) the square [u0, u1] x [v0, v1] of face coordinates in
// [-1, 1] spans on its cube face (a face at unit distance), exactly:
// F(u1, v1) - F(u0, v1) - F(u1, v0) + F(u0, v0), F(u, v) = atan2(u v, sqrt(u^2 +
// v^2 + 1)). The six faces sum to 4 pi.
double cube_face_solid_angle(double u0, double v0, double u1, double v1);

// The exact solid angle (sr) of pixel (x, y) of an equirect or cubemap camera's
// image (0 in a cross's empty cells); nothing for the other models, whose images
// do not cover the sphere. An equirect row spans (2 pi / W)(cos(pi y / H) - cos(pi
// (y + 1) / H)).
std::optional<double> pixel_solid_angle(const Camera& camera, int x, int y);

}  // namespace atmosphere
