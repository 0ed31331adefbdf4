// The shader files embedded in the library (shaders/shared/*.glsl and
// shaders/passes/*.glsl, by file name), so that an engine needs no files at run
// time, and the passes' sources with every embedded file available to
// #include.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "atmosphere/result.h"
#include "gl/core/gl_program.h"

namespace atmosphere::gl {

// Every embedded shader file, by name ("march.glsl").
const std::map<std::string, std::string>& embedded_shader_files();

// The embedded file `name` as a ShaderSource that may include any embedded
// file; an error names a file that is not embedded.
Result<ShaderSource> embedded_shader(const std::string& name,
                                     std::vector<std::string> defines = {});

}  // namespace atmosphere::gl
