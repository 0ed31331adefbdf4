#include "gl/gl_program.h"

#include <sstream>

namespace atmosphere::gl {
namespace {

std::string legend_text(const std::vector<std::string>& legend) {
  std::string text = "source strings:";
  for (size_t i = 0; i < legend.size(); ++i) {
    text += (i == 0 ? " " : ", ") + std::to_string(i) + " = " + legend[i];
  }
  return text;
}

std::string trim_right(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ' ||
                           text.back() == '\0')) {
    text.pop_back();
  }
  return text;
}

// Returns the quoted name if `line` is `#include "name"` (spaces allowed).
bool parse_include(const std::string& line, std::string* name) {
  size_t p = line.find_first_not_of(" \t");
  if (p == std::string::npos || line.compare(p, 8, "#include") != 0) return false;
  size_t open = line.find('"', p + 8);
  if (open == std::string::npos) return false;
  size_t close = line.find('"', open + 1);
  if (close == std::string::npos) return false;
  *name = line.substr(open + 1, close - open - 1);
  return true;
}

}  // namespace

Result<AssembledShader> assemble_shader(const ShaderSource& source) {
  AssembledShader out;
  out.name = source.name;
  out.legend.push_back(source.name);
  std::istringstream in(source.text);
  std::string line;
  int line_number = 0;
  std::ostringstream text;
  bool have_version = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!have_version) {
      size_t p = line.find_first_not_of(" \t\r");
      if (p == std::string::npos || line.compare(p, 2, "//") == 0) {
        text << "\n";
        continue;
      }
      if (line.compare(p, 8, "#version") != 0) {
        return Error{"atmosphere: shader " + source.name +
                     " must begin with a #version line (found \"" + line + "\")"};
      }
      have_version = true;
      text << line << "\n";
      for (const std::string& define : source.defines) text << "#define " << define << "\n";
      text << "#line " << line_number + 1 << " 0\n";
      continue;
    }
    std::string name;
    if (parse_include(line, &name)) {
      auto it = source.includes.find(name);
      if (it == source.includes.end()) {
        return Error{"atmosphere: shader " + source.name + " line " + std::to_string(line_number) +
                     " includes unknown file \"" + name + "\""};
      }
      const int index = static_cast<int>(out.legend.size());
      out.legend.push_back(name);
      text << "#line 1 " << index << "\n" << it->second << "\n";
      text << "#line " << line_number + 1 << " 0\n";
      continue;
    }
    text << line << "\n";
  }
  if (!have_version) {
    return Error{"atmosphere: shader " + source.name + " has no #version line"};
  }
  out.text = text.str();
  return out;
}

Result<GLuint> compile_shader(const GlApi& gl, GLenum stage, const AssembledShader& shader) {
  const char* stage_name = stage == GL_VERTEX_SHADER     ? "vertex"
                           : stage == GL_FRAGMENT_SHADER ? "fragment"
                                                         : "other";
  GLuint id = gl.CreateShader(stage);
  if (id == 0) {
    return Error{"atmosphere: glCreateShader failed for " + std::string(stage_name) + " shader " +
                 shader.name};
  }
  const char* text = shader.text.c_str();
  const auto length = static_cast<GLint>(shader.text.size());
  gl.ShaderSource(id, 1, &text, &length);
  gl.CompileShader(id);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint log_length = 0;
    gl.GetShaderiv(id, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<size_t>(log_length > 0 ? log_length : 1), '\0');
    gl.GetShaderInfoLog(id, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(id);
    return Error{"atmosphere: failed to compile " + std::string(stage_name) + " shader " +
                 shader.name + " (" + legend_text(shader.legend) + "):\n" + trim_right(log)};
  }
  return id;
}

Result<GLuint> build_program(const GlApi& gl, const std::string& program_name,
                             const ShaderSource& vertex, const ShaderSource& fragment) {
  Result<AssembledShader> vs_text = assemble_shader(vertex);
  if (!vs_text) return Error{vs_text.message()};
  Result<AssembledShader> fs_text = assemble_shader(fragment);
  if (!fs_text) return Error{fs_text.message()};
  Result<GLuint> vs = compile_shader(gl, GL_VERTEX_SHADER, *vs_text);
  if (!vs) return Error{vs.message()};
  Result<GLuint> fs = compile_shader(gl, GL_FRAGMENT_SHADER, *fs_text);
  if (!fs) {
    gl.DeleteShader(*vs);
    return Error{fs.message()};
  }
  GLuint program = gl.CreateProgram();
  gl.AttachShader(program, *vs);
  gl.AttachShader(program, *fs);
  gl.LinkProgram(program);
  gl.DetachShader(program, *vs);
  gl.DetachShader(program, *fs);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint log_length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<size_t>(log_length > 0 ? log_length : 1), '\0');
    gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(program);
    return Error{"atmosphere: failed to link program " + program_name + " (" + vertex.name + " + " +
                 fragment.name + "):\n" + trim_right(log)};
  }
  return program;
}

}  // namespace atmosphere::gl
