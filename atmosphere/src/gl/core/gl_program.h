// Shader assembly, compilation and linking with errors that carry the GL info
// log and the shader's name. Private header.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "atmosphere/result.h"
#include "gl/core/gl_api.h"

namespace atmosphere::gl {

// A shader's source before assembly: `text` begins with its `#version` line.
// `defines` ("NAME VALUE") are inserted right after that line; a line of the form
//   #include "file.glsl"
// is replaced by the text of that file from `includes` (GLSL has no #include of
// its own), recursively, each file once (a repeated include becomes an empty
// line; the files' include guards would skip it anyway). `#line` directives keep
// the compiler's line numbers pointing into the original files: source string 0
// is the shader itself, 1, 2, ... the included files in the order they are first
// included (the legend lists them, and is appended to every error).
struct ShaderSource {
  std::string name;  // e.g. "sky.frag.glsl"
  std::string text;
  std::vector<std::string> defines;
  std::map<std::string, std::string> includes;
};

struct AssembledShader {
  std::string name;
  std::string text;
  std::vector<std::string> legend;  // legend[i]: the file of source string i
};

Result<AssembledShader> assemble_shader(const ShaderSource& source);

// Compiles one stage; on failure the error names the shader and the stage and
// carries the info log and the source-string legend.
Result<GLuint> compile_shader(const GlApi& gl, GLenum stage, const AssembledShader& shader);

// Compiles and links a vertex + fragment program named `program_name`; on
// failure the error carries the failing shader's name (or the program's for a
// link error) and the info log. Nothing is left allocated on failure.
Result<GLuint> build_program(const GlApi& gl, const std::string& program_name,
                             const ShaderSource& vertex, const ShaderSource& fragment);

// Compiles and links a compute program (the context must have
// GlApi::compute_shaders; an error says so otherwise), with errors as above.
Result<GLuint> build_compute_program(const GlApi& gl, const std::string& program_name,
                                     const ShaderSource& compute);

}  // namespace atmosphere::gl
