// The structs and constants the shaders receive (shaders/shared/params.glsl),
// compiled as C++ in namespace atmosphere::shader. They are defined once, in
// that file: the library fills these C++ twins and uploads them byte for byte
// as std140 uniform buffers (the file explains why the layouts agree).
//
// Unlike the functions (shader_functions.h), the types live in a named
// namespace, so that one translation unit can fill a block that another
// uploads; params.glsl holds only types and internal-linkage constants, so
// including it everywhere is safe.
#pragma once

#include "glsl_cpp.h"

namespace atmosphere::shader {

#include "shaders/shared/params.glsl"

// Rows of 16 bytes (params.glsl): a size that is not a multiple of 16 means a
// struct has a row that std140 would pad differently.
static_assert(sizeof(DensityProfile) % 16 == 0);
static_assert(sizeof(AtmosphereParameters) % 16 == 0);
static_assert(sizeof(FogParameters) % 16 == 0);
static_assert(sizeof(AtmosphereBand) % 16 == 0);
static_assert(sizeof(BandColour) % 16 == 0);
static_assert(sizeof(AtmosphereUniforms) % 16 == 0);
static_assert(sizeof(ViewParameters) % 16 == 0);

}  // namespace atmosphere::shader
