// The shared shader maths (shaders/atmosphere_functions.glsl) compiled as C++, in
// namespace atmosphere::shader. The repository root is on the include path of the
// library and of the tests.
//
// The GLSL file is written once for both languages and has no `inline`, so it is
// included into an unnamed namespace: every translation unit that includes this
// header gets its own internal-linkage copy (no ODR clash between the library and
// a test that both include it). A translation unit uses only some of the
// functions, so -Wunused-function is silenced around the include (the only
// warning switched off; -Wconversion stays on: the file writes float literals
// with an `f` suffix and converts explicitly).
#pragma once

#include "glsl_cpp.h"

namespace atmosphere::shader {
namespace {  // NOLINT(google-build-namespaces): see above

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-const-variable"
#include "shaders/atmosphere_functions.glsl"
#pragma GCC diagnostic pop

}  // namespace
}  // namespace atmosphere::shader
