// The shared shader maths (shaders/shared/*.glsl) compiled as C++, in namespace
// atmosphere::shader. The repository root is on the include path of the
// library and of the tests.
//
// The GLSL files are written once for both languages and have no `inline`, so
// they are included into an unnamed namespace: every translation unit that
// includes this header gets its own internal-linkage copy of the functions (no
// ODR clash between the library and a test that both include it). Their structs
// (params.glsl) come first from shader_types.h, in the named namespace, and the
// include guards keep the files' own #include "params.glsl" from repeating
// them. A translation unit uses only some of the functions, so
// -Wunused-function is silenced around the includes (the only warnings
// switched off; -Wconversion stays on: the files write float literals with an
// `f` suffix and convert explicitly).
#pragma once

#include "shader_types.h"

namespace atmosphere::shader {
namespace {  // NOLINT(google-build-namespaces): see above

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-const-variable"
#include "shaders/shared/camera.glsl"
#include "shaders/shared/colour.glsl"
#include "shaders/shared/cubemap.glsl"
#include "shaders/shared/fog.glsl"
#include "shaders/shared/geometry.glsl"
#include "shaders/shared/march.glsl"
#include "shaders/shared/media.glsl"
#include "shaders/shared/sky_view.glsl"
#include "shaders/shared/transmittance.glsl"
#include "shaders/shared/view_ray.glsl"
#pragma GCC diagnostic pop

}  // namespace
}  // namespace atmosphere::shader
