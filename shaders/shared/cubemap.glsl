// cubemap.glsl -- the cube map's faces: OpenGL's cube map convention and the
// horizontal cross layout of the cubemap camera (atmosphere/environment_map.h,
// docs/environment_maps.md). Rules of the shared source: see geometry.glsl.
//
// Faces are numbered in GL's order, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face: 0 +X,
// 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z. Cube axes relate to the module's world frame
// (+z zenith, azimuth from +x toward +y) by cube = (x, z, -y): cube +Y is the
// zenith, cube +X azimuth 0, cube -Z azimuth +90 degrees (a right-handed, Y-up
// frame, as a GL engine's world).
#ifndef ATMOSPHERE_CUBEMAP_GLSL
#define ATMOSPHERE_CUBEMAP_GLSL

const int kCubeFacePositiveX = 0;
const int kCubeFaceNegativeX = 1;
const int kCubeFacePositiveY = 2;
const int kCubeFaceNegativeY = 3;
const int kCubeFacePositiveZ = 4;
const int kCubeFaceNegativeZ = 5;

// The unnormalised cube-axes direction through face coordinates (sc, tc) in
// [-1, 1] of `face`: the inverse of the GL specification's cube map table
// (major axis ma, s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2):
//   +X: sc = -rz, tc = -ry    -X: sc = +rz, tc = -ry
//   +Y: sc = +rx, tc = +rz    -Y: sc = +rx, tc = -rz
//   +Z: sc = +rx, tc = -ry    -Z: sc = -rx, tc = -ry
// Every component is +-1, +-sc or +-tc, so it is exact in any precision.
vec3 get_cube_face_direction(int face, vec2 sc_tc) {
  float sc = sc_tc.x;
  float tc = sc_tc.y;
  if (face == kCubeFacePositiveX) return vec3(1.0f, -tc, -sc);
  if (face == kCubeFaceNegativeX) return vec3(-1.0f, -tc, sc);
  if (face == kCubeFacePositiveY) return vec3(sc, 1.0f, tc);
  if (face == kCubeFaceNegativeY) return vec3(sc, -1.0f, -tc);
  if (face == kCubeFacePositiveZ) return vec3(sc, -tc, 1.0f);
  return vec3(-sc, -tc, -1.0f);
}

// The world direction of a cube-axes direction, and back.
vec3 get_world_from_cube_axes(vec3 r) { return vec3(r.x, -r.z, r.y); }
vec3 get_cube_axes_from_world(vec3 d) { return vec3(d.x, d.z, -d.y); }

// The face in cell (column, row) of the horizontal cross (4 x 3 cells of one
// face each), or -1 for the six empty cells:
//          +Y
//      -X  +Z  +X  -Z
//          -Y
// Each face is stored as GL samples it, column = s, row = t (the face's first
// row is t = 0), so neighbouring cells share their edges.
int get_cross_face(int column, int row) {
  if (row == 1) {
    if (column == 0) return kCubeFaceNegativeX;
    if (column == 1) return kCubeFacePositiveZ;
    if (column == 2) return kCubeFacePositiveX;
    if (column == 3) return kCubeFaceNegativeZ;
  }
  if (column == 1 && row == 0) return kCubeFacePositiveY;
  if (column == 1 && row == 2) return kCubeFaceNegativeY;
  return -1;
}

#endif  // ATMOSPHERE_CUBEMAP_GLSL
