// The cube map's faces and the cubemap camera: each face's centre is its axis and
// its s and t axes are the GL specification's; neighbouring faces meet along
// their edges (in the cube and in the cross); every direction maps back to one
// face and the same (s, t); the camera's image is the cross; the pixels' exact
// solid angles sum to the sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <string>

#include "atmosphere/camera.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

// Directions built from exact values: a few ulps of double.
constexpr double kTolerance = 1e-12;
// cube_direction passes its face coordinates through float (environment_map.cpp):
// 2^-24 relative of coordinates at most 1, which moves the unit direction by
// less than 2 * 2^-24.
constexpr double kFloatCoordinates = 2.0 * 5.96e-8;

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tolerance,
                 const std::string& what) {
  EXPECT_LT(glm::length(got - want), tolerance)
      << what << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x
      << ", " << want.y << ", " << want.z << ")";
}

// The GL specification's cube map table (OpenGL 4.6 core, table 8.19), as data:
// for each face, the major axis and its sign, and which cube-axes component
// (with which sign) is sc and tc.
struct FaceRow {
  int major_axis;
  double major_sign;
  int sc_axis;
  double sc_sign;
  int tc_axis;
  double tc_sign;
};
constexpr FaceRow kGlTable[kCubeFaceCount] = {
    {0, +1, 2, -1, 1, -1},  // +X: sc = -rz, tc = -ry
    {0, -1, 2, +1, 1, -1},  // -X: sc = +rz, tc = -ry
    {1, +1, 0, +1, 2, +1},  // +Y: sc = +rx, tc = +rz
    {1, -1, 0, +1, 2, -1},  // -Y: sc = +rx, tc = -rz
    {2, +1, 0, +1, 1, -1},  // +Z: sc = +rx, tc = -ry
    {2, -1, 0, -1, 1, -1},  // -Z: sc = -rx, tc = -ry
};

TEST(EnvironmentMap, FaceCentresAreTheirAxes) {
  // In world terms: cube +X is azimuth 0, +Y the zenith, +Z azimuth -90 degrees.
  const glm::dvec3 world_axes[kCubeFaceCount] = {{1, 0, 0},  {-1, 0, 0}, {0, 0, 1},
                                                 {0, 0, -1}, {0, -1, 0}, {0, 1, 0}};
  for (int face = 0; face < kCubeFaceCount; ++face) {
    expect_near(cube_direction(face, 0.5, 0.5), world_axes[face], kTolerance,
                std::string("face ") + cube_face_name(face));
    glm::dvec3 axis(0.0);
    axis[kGlTable[face].major_axis] = kGlTable[face].major_sign;
    expect_near(world_to_cube_axes(world_axes[face]), axis, kTolerance, "cube axis");
  }
  EXPECT_STREQ(cube_face_name(0), "px");
  EXPECT_STREQ(cube_face_name(5), "nz");
  EXPECT_EQ(cube_face_name(6), nullptr);
  // The cube axes are a rotation of the world (right-handed, lengths kept).
  const glm::dvec3 x = world_to_cube_axes({1, 0, 0});
  const glm::dvec3 y = world_to_cube_axes({0, 1, 0});
  const glm::dvec3 z = world_to_cube_axes({0, 0, 1});
  EXPECT_NEAR(glm::dot(glm::cross(x, y), z), 1.0, kTolerance);
  expect_near(cube_axes_to_world(world_to_cube_axes({0.3, -0.4, 0.5})), {0.3, -0.4, 0.5},
              kTolerance, "round trip");
}

TEST(EnvironmentMap, FaceAxesFollowTheGlTable) {
  for (int face = 0; face < kCubeFaceCount; ++face) {
    const FaceRow& row = kGlTable[face];
    for (double s : {0.0, 0.1, 0.5, 0.75, 1.0}) {
      for (double t : {0.0, 0.3, 0.5, 0.9, 1.0}) {
        const glm::dvec3 r = world_to_cube_axes(cube_direction(face, s, t));
        const double ma = r[row.major_axis];
        ASSERT_GT(ma * row.major_sign, 0.0) << cube_face_name(face);
        // s = (sc / |ma| + 1) / 2 and t = (tc / |ma| + 1) / 2.
        EXPECT_NEAR(0.5 * (row.sc_sign * r[row.sc_axis] / std::fabs(ma) + 1.0), s,
                    kFloatCoordinates)
            << cube_face_name(face) << " s " << s << " t " << t;
        EXPECT_NEAR(0.5 * (row.tc_sign * r[row.tc_axis] / std::fabs(ma) + 1.0), t,
                    kFloatCoordinates)
            << cube_face_name(face) << " s " << s << " t " << t;
      }
    }
  }
}

// Every direction maps to one face and (s, t) in [0, 1]^2, and back to itself;
// a face's interior maps to that face.
TEST(EnvironmentMap, EveryDirectionMapsBackToOneFace) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  int counts[kCubeFaceCount] = {};
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
    const CubeTexel texel = cube_texel_of(d);
    ASSERT_GE(texel.face, 0);
    ASSERT_LT(texel.face, kCubeFaceCount);
    ASSERT_GE(texel.s, 0.0);
    ASSERT_LE(texel.s, 1.0);
    ASSERT_GE(texel.t, 0.0);
    ASSERT_LE(texel.t, 1.0);
    ++counts[texel.face];
    expect_near(cube_direction(texel.face, texel.s, texel.t), d, kFloatCoordinates + kTolerance,
                "direction " + std::to_string(i));
  }
  for (int face = 0; face < kCubeFaceCount; ++face) {
    // Each face holds a sixth of the sphere: 20000 / 6 = 3333, binomial sigma 53.
    EXPECT_NEAR(counts[face], 20000.0 / 6.0, 5 * 53.0) << cube_face_name(face);
    for (double s : {0.01, 0.5, 0.99}) {
      for (double t : {0.01, 0.5, 0.99}) {
        const CubeTexel texel = cube_texel_of(cube_direction(face, s, t));
        EXPECT_EQ(texel.face, face);
        EXPECT_NEAR(texel.s, s, kFloatCoordinates);
        EXPECT_NEAR(texel.t, t, kFloatCoordinates);
      }
    }
  }
}

// On each face's four edges the direction also lies on an edge of the
// neighbouring face (the other major axis), at the same point.
TEST(EnvironmentMap, FaceEdgesMeetTheNeighbouringFaces) {
  for (int face = 0; face < kCubeFaceCount; ++face) {
    for (int edge = 0; edge < 4; ++edge) {
      for (double u : {0.0, 0.2, 0.5, 0.8, 1.0}) {
        const double s = edge == 0 ? 0.0 : edge == 1 ? 1.0 : u;
        const double t = edge == 2 ? 0.0 : edge == 3 ? 1.0 : u;
        const glm::dvec3 d = cube_direction(face, s, t);
        const glm::dvec3 r = world_to_cube_axes(d);
        // The neighbour: the largest component other than this face's axis.
        int other = -1;
        double largest = -1.0;
        for (int axis = 0; axis < 3; ++axis) {
          if (axis == kGlTable[face].major_axis) continue;
          if (std::fabs(r[axis]) > largest) {
            largest = std::fabs(r[axis]);
            other = axis;
          }
        }
        EXPECT_NEAR(largest, std::fabs(r[kGlTable[face].major_axis]), kFloatCoordinates);
        const int neighbour = 2 * other + (r[other] >= 0.0 ? 0 : 1);
        const FaceRow& row = kGlTable[neighbour];
        const double ns = 0.5 * (row.sc_sign * r[row.sc_axis] / std::fabs(r[other]) + 1.0);
        const double nt = 0.5 * (row.tc_sign * r[row.tc_axis] / std::fabs(r[other]) + 1.0);
        const bool on_edge = std::fabs(ns) < 1e-6 || std::fabs(ns - 1.0) < 1e-6 ||
                             std::fabs(nt) < 1e-6 || std::fabs(nt - 1.0) < 1e-6;
        EXPECT_TRUE(on_edge) << cube_face_name(face) << " edge " << edge << " u " << u;
        expect_near(cube_direction(neighbour, ns, nt), d, 4 * kFloatCoordinates,
                    std::string(cube_face_name(face)) + " -> " + cube_face_name(neighbour));
      }
    }
  }
}

// In the cross, cells that touch share their edge: the right edge of a cell is
// the left edge of the cell to its right (and -Z wraps around to -X), the bottom
// of +Y is the top of +Z, the bottom of +Z the top of -Y.
TEST(EnvironmentMap, CrossNeighboursShareTheirEdges) {
  EXPECT_EQ(cross_face(1, 0), 2);
  EXPECT_EQ(cross_face(0, 1), 1);
  EXPECT_EQ(cross_face(1, 1), 4);
  EXPECT_EQ(cross_face(2, 1), 0);
  EXPECT_EQ(cross_face(3, 1), 5);
  EXPECT_EQ(cross_face(1, 2), 3);
  int empty = 0;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 4; ++column) empty += cross_face(column, row) < 0 ? 1 : 0;
  }
  EXPECT_EQ(empty, 6);
  for (int face = 0; face < kCubeFaceCount; ++face) {
    EXPECT_EQ(cross_face(cross_cell(face).x, cross_cell(face).y), face);
  }
  for (double u : {0.0, 0.25, 0.5, 1.0}) {
    for (int column = 0; column < 4; ++column) {
      const int left = cross_face(column, 1);
      const int right = cross_face((column + 1) % 4, 1);
      expect_near(cube_direction(left, 1.0, u), cube_direction(right, 0.0, u), kFloatCoordinates,
                  std::string(cube_face_name(left)) + " | " + cube_face_name(right));
    }
    expect_near(cube_direction(2, u, 1.0), cube_direction(4, u, 0.0), kFloatCoordinates, "+Y/+Z");
    expect_near(cube_direction(4, u, 1.0), cube_direction(3, u, 0.0), kFloatCoordinates, "+Z/-Y");
  }
}

TEST(EnvironmentMap, CubemapCameraImageIsTheCross) {
  Camera camera;
  camera.model = CameraModel::kCubemap;
  camera.width = 40;
  camera.height = 30;
  camera.yaw_rad = 1.0;  // unused: the cube map is world-aligned
  const int n = 10;
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const auto d = view_direction(camera, x + 0.5, y + 0.5);
      const int face = cross_face(x / n, y / n);
      if (face < 0) {
        EXPECT_FALSE(d.has_value()) << x << "," << y;
        continue;
      }
      ASSERT_TRUE(d.has_value()) << x << "," << y;
      const double s = (x % n + 0.5) / n;
      const double t = (y % n + 0.5) / n;
      expect_near(*d, cube_direction(face, s, t), kTolerance, "pixel");
    }
  }
  // The centre of the middle face (+Z) is world -y, the camera's forward.
  expect_near(*view_direction(camera, 15.0, 15.0), {0, -1, 0}, kTolerance, "+Z centre");
  expect_near(camera_forward(camera), {0, -1, 0}, kTolerance, "forward");
  // The centre of +Y (the top cell) is the zenith.
  expect_near(*view_direction(camera, 15.0, 5.0), {0, 0, 1}, kTolerance, "zenith");
}

TEST(EnvironmentMap, CrossSizes) {
  EXPECT_TRUE(is_cross_size(4, 3));
  EXPECT_TRUE(is_cross_size(1024, 768));
  EXPECT_FALSE(is_cross_size(1024, 769));
  EXPECT_FALSE(is_cross_size(1026, 769));  // 4N + 2: no whole face
  EXPECT_FALSE(is_cross_size(0, 0));
  EXPECT_FALSE(is_cross_size(512, 256));
}

TEST(EnvironmentMap, SplitAndJoinTheCross) {
  Image cross(8, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      cross.at(x, y) = glm::vec4(static_cast<float>(x), static_cast<float>(y),
                                 static_cast<float>(cross_face(x / 2, y / 2)),
                                 cross_face(x / 2, y / 2) < 0 ? 0.0f : 1.0f);
    }
  }
  const auto faces = split_cross(cross);
  for (int face = 0; face < kCubeFaceCount; ++face) {
    const Image& f = faces[static_cast<size_t>(face)];
    ASSERT_EQ(f.width, 2);
    ASSERT_EQ(f.height, 2);
    const glm::ivec2 cell = cross_cell(face);
    EXPECT_EQ(f.at(1, 0),
              glm::vec4(static_cast<float>(2 * cell.x + 1), static_cast<float>(2 * cell.y),
                        static_cast<float>(face), 1.0f));
  }
  const Image joined = join_cross(faces);
  ASSERT_EQ(joined.width, 8);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      const glm::vec4 want = cross_face(x / 2, y / 2) < 0 ? glm::vec4(0.0f) : cross.at(x, y);
      EXPECT_EQ(joined.at(x, y), want) << x << "," << y;
    }
  }
  EXPECT_EQ(split_cross(Image(8, 5))[0].width, 0);
}

// A dense midpoint sum of the solid angle element dA / (1 + u^2 + v^2)^(3/2).
constexpr int kMidpointSteps = 400;
double numeric_face_solid_angle(double u0, double v0, double u1, double v1) {
  const int steps = kMidpointSteps;
  double sum = 0.0;
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < steps; ++j) {
      const double u = u0 + (u1 - u0) * (i + 0.5) / steps;
      const double v = v0 + (v1 - v0) * (j + 0.5) / steps;
      sum += std::pow(1.0 + u * u + v * v, -1.5);
    }
  }
  return sum * (u1 - u0) * (v1 - v0) / (steps * steps);
}

TEST(EnvironmentMap, PixelSolidAnglesAreExact) {
  EXPECT_NEAR(cube_face_solid_angle(-1, -1, 1, 1), 4.0 * kPi / 6.0, kTolerance);
  // The midpoint rule's error over a rectangle is at most area / 24 * (h_u^2
  // max|f_uu| + h_v^2 max|f_vv|); f_uu = (1 + r^2)^(-7/2) (15 u^2 - 3 (1 + r^2)),
  // at most 15 in magnitude on a face (u^2 <= 1, r^2 <= 2), as f_vv.
  for (const auto& [u0, v0, u1, v1] :
       {std::array<double, 4>{0.2, -0.9, 0.9, -0.4}, std::array<double, 4>{-1, -1, -0.5, 1}}) {
    const double exact = cube_face_solid_angle(u0, v0, u1, v1);
    const double hu = (u1 - u0) / kMidpointSteps;
    const double hv = (v1 - v0) / kMidpointSteps;
    const double bound = (u1 - u0) * (v1 - v0) / 24.0 * 15.0 * (hu * hu + hv * hv);
    EXPECT_NEAR(exact, numeric_face_solid_angle(u0, v0, u1, v1), bound);
  }
  for (CameraModel model : {CameraModel::kCubemap, CameraModel::kEquirect}) {
    Camera camera;
    camera.model = model;
    camera.width = model == CameraModel::kCubemap ? 48 : 64;
    camera.height = model == CameraModel::kCubemap ? 36 : 32;
    double sum = 0.0;
    for (int y = 0; y < camera.height; ++y) {
      for (int x = 0; x < camera.width; ++x) {
        const auto omega = pixel_solid_angle(camera, x, y);
        ASSERT_TRUE(omega.has_value());
        ASSERT_GE(*omega, 0.0);
        EXPECT_EQ(*omega == 0.0, !view_direction(camera, x + 0.5, y + 0.5).has_value());
        sum += *omega;
      }
    }
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-12) << static_cast<int>(model);
  }
  Camera fisheye;
  EXPECT_FALSE(pixel_solid_angle(fisheye, 0, 0).has_value());
  Camera cube;
  cube.model = CameraModel::kCubemap;
  cube.width = 40;
  cube.height = 30;
  EXPECT_FALSE(pixel_solid_angle(cube, 40, 0).has_value());
  // A texel at a face's centre spans about (2 / N)^2 sr; one in its corner less.
  const double centre = *pixel_solid_angle(cube, 15, 15);
  EXPECT_NEAR(centre, 0.04, 0.04 * 0.05);
  EXPECT_LT(*pixel_solid_angle(cube, 10, 10), centre);
}

}  // namespace
}  // namespace atmosphere
