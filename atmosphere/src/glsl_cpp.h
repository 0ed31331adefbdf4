// The C++ prelude that lets shaders/atmosphere_functions.glsl compile as C++17
// with GLM (GLM mirrors GLSL's types and built-in functions), so the library's CPU
// paths and unit tests run the very function bodies the GPU runs.
//
// What it provides, inside namespace atmosphere::shader:
//  - GLSL's vector types and built-ins: `using namespace glm` (vec2/3/4, exp,
//    sqrt, clamp, mix, dot, ...); scalar built-ins resolve to GLM's templates or
//    to <cmath>'s float overloads, both float in, float out.
//  - IN(T) / OUT(T) / INOUT(T): GLSL's parameter qualifiers `const in`, `out`,
//    `inout` become const T& and T& (defined here, since the GLSL file defines
//    its own versions only when ATMOSPHERE_CPP is not defined).
//  - sampler2DArray and texture(sampler2DArray, vec3): an emulation of a
//    GL_TEXTURE_2D_ARRAY of RGBA32F texels with GL_LINEAR filtering (bilinear
//    within a layer, no mipmaps) and GL_CLAMP_TO_EDGE wrapping, the layer chosen
//    as GL does: clamp(floor(w + 0.5), 0, layers - 1).
//
// Include shader_functions.h to get the shared functions themselves.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#define ATMOSPHERE_CPP 1
#define IN(x) const x&
#define OUT(x) x&
#define INOUT(x) x&

namespace atmosphere::shader {

using namespace glm;  // NOLINT: the GLSL vocabulary, deliberately

// A read-only view of a 2D texture array's level 0: `layers` layers of `height`
// rows of `width` RGBA float texels, stored as glTexImage3D takes them (layer by
// layer, row by row from t = 0 upward, 4 floats per texel). The data is not owned.
struct sampler2DArray {  // NOLINT: named as GLSL names it
  const float* data = nullptr;
  int width = 0;
  int height = 0;
  int layers = 0;

  vec4 texel(int i, int j, int layer) const {
    const float* p = data + ((static_cast<std::size_t>(layer) * static_cast<std::size_t>(height) +
                              static_cast<std::size_t>(j)) *
                                 static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(i)) *
                                4;
    return vec4(p[0], p[1], p[2], p[3]);
  }
};

// texture(sampler, vec3(u, v, layer)) with GL_LINEAR + GL_CLAMP_TO_EDGE: texel i's
// centre is at u = (i + 0.5) / width; outside the outer texel centres the edge
// texel is repeated. Computed in float, as the GPU does (GPUs may use fewer bits
// for the blend weights; llvmpipe uses float).
inline vec4 texture(const sampler2DArray& sampler, const vec3& uvw) {
  if (sampler.data == nullptr || sampler.width <= 0 || sampler.height <= 0 || sampler.layers <= 0) {
    return vec4(0.0f);
  }
  const int layer = std::clamp(static_cast<int>(std::floor(uvw.z + 0.5f)), 0, sampler.layers - 1);
  const float x = uvw.x * static_cast<float>(sampler.width) - 0.5f;
  const float y = uvw.y * static_cast<float>(sampler.height) - 0.5f;
  const float x0 = std::floor(x);
  const float y0 = std::floor(y);
  const float a = x - x0;
  const float b = y - y0;
  // Clamp in float before converting, so that huge or NaN coordinates cannot
  // overflow the int conversion: fmax/fmin, not std::clamp, which returns a NaN
  // unchanged (a NaN coordinate then reads texel 0, and its NaN weight makes
  // the result NaN, as it would be on a GPU, instead of reading out of bounds).
  const float max_i = static_cast<float>(sampler.width - 1);
  const float max_j = static_cast<float>(sampler.height - 1);
  const auto texel_index = [](float t, float max_t) {
    return static_cast<int>(std::fmin(std::fmax(t, 0.0f), max_t));
  };
  const int i0 = texel_index(x0, max_i);
  const int i1 = texel_index(x0 + 1.0f, max_i);
  const int j0 = texel_index(y0, max_j);
  const int j1 = texel_index(y0 + 1.0f, max_j);
  const vec4 bottom = mix(sampler.texel(i0, j0, layer), sampler.texel(i1, j0, layer), a);
  const vec4 top = mix(sampler.texel(i0, j1, layer), sampler.texel(i1, j1, layer), a);
  return mix(bottom, top, b);
}

}  // namespace atmosphere::shader
