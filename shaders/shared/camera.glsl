// camera.glsl -- view rays: a pixel's view direction for the camera models of
// atmosphere/camera.h and for an engine's matrices (atmosphere/scene_view.h),
// and a scene point's distance from the engine's depth buffer.
// Rules of the shared source: see geometry.glsl; u_view: see
// ATMOSPHERE_VIEW_PARAMS in params.glsl.
#ifndef ATMOSPHERE_CAMERA_GLSL
#define ATMOSPHERE_CAMERA_GLSL

#include "cubemap.glsl"
#include "geometry.glsl"
#ifndef ATMOSPHERE_CPP
#include "uniforms.glsl"
#endif

// The camera model the passes are compiled for (a kCamera* code the pass
// defines: llvmpipe runs every branch of a run-time switch, and computing all
// four models' directions made the sky-view lookup 2x slower, measured with
// bench_sky_pass); on the CPU, the view's model.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_CAMERA_MODEL (u_view.camera_model)
#endif

// The position in the camera's image (pixels from its top-left corner) of a
// fragment at window coordinates `frag` (gl_FragCoord.xy): the camera's image is
// stretched over the viewport.
vec2 get_image_position(ATMOSPHERE_VIEW_PARAMS vec2 frag) {
  vec2 p = frag - vec2(u_view.viewport.x, u_view.viewport.y);
  return vec2(p.x * u_view.image.x / u_view.viewport.z,
              (u_view.viewport.w - p.y) * u_view.image.y / u_view.viewport.w);
}

// The unit world direction through image position `pixel` of the cubemap
// camera's horizontal cross (width 4 N, height 3 N for faces of N pixels; see
// cubemap.glsl), or false in the cross's six empty cells.
bool get_cubemap_view_direction(ATMOSPHERE_VIEW_PARAMS vec2 pixel, OUT(vec3) direction) {
  float n = u_view.image.x / 4.0f;
  float column = floor(pixel.x / n);
  float row = floor(pixel.y / n);
  int face = get_cross_face(int(column), int(row));
  direction = vec3(0.0f, 0.0f, 1.0f);
  if (face < 0) return false;
  // (sc, tc) in [-1, 1]: s runs with the image's x, t with its y (downward).
  vec2 sc_tc = 2.0f * (pixel - n * vec2(column, row)) / n - vec2(1.0f);
  direction = normalize(get_world_from_cube_axes(get_cube_face_direction(face, sc_tc)));
  return true;
}

// Normalised device coordinates (x, y) of an image position.
vec2 get_ndc_of_image_position(ATMOSPHERE_VIEW_PARAMS vec2 pixel) {
  return vec2(2.0f * pixel.x / u_view.image.x - 1.0f, 1.0f - 2.0f * pixel.y / u_view.image.y);
}

// The view-space point with NDC (xy, z), divided by w.
vec3 get_view_space_point(ATMOSPHERE_VIEW_PARAMS vec2 ndc, float z) {
  vec4 p = u_view.clip_to_view * vec4(ndc.x, ndc.y, z, 1.0f);
  return vec3(p.x, p.y, p.z) / p.w;
}

// Whether the camera model's view direction, unnormalised, is an affine
// function of the image position: then the full-screen triangle's vertices can
// carry it, interpolated exactly (fullscreen.vert.glsl), and a pixel only
// normalises it.
bool is_view_direction_affine(int camera_model) {
  return camera_model == kCameraPerspective || camera_model == kCameraMatrices;
}

// The unnormalised view direction through image position `pixel` of an affine
// model (is_view_direction_affine): for the matrices, the near plane's point
// (finite also with an infinite far plane) through the inverse projection,
// whose w is the same across the image, turned to the world; for the angles,
// forward + sx right + sy up.
vec3 get_affine_view_direction(ATMOSPHERE_VIEW_PARAMS vec2 pixel) {
  if (ATMOSPHERE_CAMERA_MODEL == kCameraMatrices) {
    vec3 p = get_view_space_point(
        ATMOSPHERE_VIEW_ARGS get_ndc_of_image_position(ATMOSPHERE_VIEW_ARGS pixel),
        u_view.near_depth);
    return mat3(u_view.view_to_world) * p;
  }
  float w = u_view.image.x;
  float h = u_view.image.y;
  float tan_half_fov = u_view.image.z;
  float sx = (2.0f * pixel.x / w - 1.0f) * tan_half_fov;
  float sy = (1.0f - 2.0f * pixel.y / h) * tan_half_fov * h / w;
  return vec3(u_view.forward) + sx * vec3(u_view.right) + sy * vec3(u_view.up);
}

// The unit view direction through image position `pixel`, in the frame of
// ViewParameters::camera (camera.h's view_direction for its models). Returns
// false outside a fisheye's circle and in a cubemap cross's empty cells.
bool get_view_direction(ATMOSPHERE_VIEW_PARAMS vec2 pixel, OUT(vec3) direction) {
  float w = u_view.image.x;
  float h = u_view.image.y;
  direction = vec3(0.0f, 0.0f, 1.0f);
  if (is_view_direction_affine(ATMOSPHERE_CAMERA_MODEL)) {
    direction = normalize(get_affine_view_direction(ATMOSPHERE_VIEW_ARGS pixel));
    return true;
  }
  if (ATMOSPHERE_CAMERA_MODEL == kCameraFisheye) {
    // Equidistant all-sky fisheye: the zenith angle grows linearly with the
    // distance from the centre, pi/2 on the inscribed circle; azimuth
    // atan2(-dx, -dy) puts +x up and +y left.
    float radius = 0.5f * min(w, h);
    float dx = (pixel.x - 0.5f * w) / radius;
    float dy = (pixel.y - 0.5f * h) / radius;
    float rho = sqrt(dx * dx + dy * dy);
    if (rho > 1.0f) return false;
    float zenith_angle = rho * 0.5f * kPi;
    float s = sin(zenith_angle);
    // (cos az, sin az) = (-dy, -dx) / rho, written without atan2 (undefined at 0).
    vec2 horizontal = rho > 0.0f ? vec2(-dy, -dx) / rho : vec2(1.0f, 0.0f);
    direction = vec3(s * horizontal.x, s * horizontal.y, cos(zenith_angle));
    return true;
  }
  if (ATMOSPHERE_CAMERA_MODEL == kCameraCubemap) {
    return get_cubemap_view_direction(ATMOSPHERE_VIEW_ARGS pixel, direction);
  }
  float yaw = u_view.image.w;
  float azimuth = yaw + kPi - 2.0f * kPi * pixel.x / w;
  float elevation = 0.5f * kPi - kPi * pixel.y / h;
  direction = vec3(cos(elevation) * cos(azimuth), cos(elevation) * sin(azimuth), sin(elevation));
  return true;
}

// Whether a value of the composite's scene texture is the far plane (the sky).
bool is_scene_sky(ATMOSPHERE_VIEW_PARAMS float value) {
  if (u_view.scene_depth == kSceneDistance) return !(value > 0.0f && value < 3.0e38f);
  return u_view.scene_depth == kSceneDepthReversed ? value <= 0.0f : value >= 1.0f;
}

// The distance (m) along the view ray through image position `pixel` to the
// scene point whose value in the scene texture is `value` (not the sky): the
// value itself for kSceneDistance; for a depth buffer, the point unprojected by
// the inverse projection, then measured in world units and scaled.
float get_scene_distance(ATMOSPHERE_VIEW_PARAMS vec2 pixel, float value) {
  if (u_view.scene_depth == kSceneDistance) return value;
  float z = u_view.scene_depth == kSceneDepthReversed ? value : 2.0f * value - 1.0f;
  vec3 p = get_view_space_point(
      ATMOSPHERE_VIEW_ARGS get_ndc_of_image_position(ATMOSPHERE_VIEW_ARGS pixel), z);
  return length(mat3(u_view.view_to_world) * p) * u_view.metres_per_unit;
}

#endif  // ATMOSPHERE_CAMERA_GLSL
