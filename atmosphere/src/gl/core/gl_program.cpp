#include "gl/core/gl_program.h"

#include <set>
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

namespace {

// Appends the lines of `text` (source string `index`, whose first line is line
// `first_line` of its file) to `stream`, splicing in its includes. An included
// file may not have a #version line.
Status splice_includes(const ShaderSource& source, const std::string& file, const std::string& text,
                       int index, int first_line, std::set<std::string>& included,
                       AssembledShader& out, std::ostringstream& stream) {
  std::istringstream in(text);
  std::string line;
  int line_number = first_line - 1;
  while (std::getline(in, line)) {
    ++line_number;
    std::string name;
    if (!parse_include(line, &name)) {
      const size_t p = line.find_first_not_of(" \t");
      if (p != std::string::npos && line.compare(p, 8, "#version") == 0) {
        return Error{"atmosphere: shader " + source.name + ": included file " + file + " line " +
                     std::to_string(line_number) + " has a #version line"};
      }
      stream << line << "\n";
      continue;
    }
    const auto it = source.includes.find(name);
    if (it == source.includes.end()) {
      return Error{"atmosphere: shader " + source.name + ": " + file + " line " +
                   std::to_string(line_number) + " includes unknown file \"" + name + "\""};
    }
    if (!included.insert(name).second) {
      stream << "\n";  // already spliced in
      continue;
    }
    const int child = static_cast<int>(out.legend.size());
    out.legend.push_back(name);
    stream << "#line 1 " << child << "\n";
    if (Status s = splice_includes(source, name, it->second, child, 1, included, out, stream); !s) {
      return s;
    }
    stream << "\n#line " << line_number + 1 << " " << index << "\n";
  }
  return {};
}

}  // namespace

Result<AssembledShader> assemble_shader(const ShaderSource& source) {
  AssembledShader out;
  out.name = source.name;
  out.legend.push_back(source.name);
  // The #version line (after blank lines and comments) comes first, then the
  // defines; the rest is spliced.
  std::istringstream in(source.text);
  std::ostringstream head;
  std::string line;
  int line_number = 0;
  bool have_version = false;
  while (!have_version && std::getline(in, line)) {
    ++line_number;
    const size_t p = line.find_first_not_of(" \t\r");
    if (p == std::string::npos || line.compare(p, 2, "//") == 0) {
      head << "\n";
      continue;
    }
    if (line.compare(p, 8, "#version") != 0) {
      return Error{"atmosphere: shader " + source.name +
                   " must begin with a #version line (found \"" + line + "\")"};
    }
    have_version = true;
    head << line << "\n";
    for (const std::string& define : source.defines) head << "#define " << define << "\n";
    head << "#line " << line_number + 1 << " 0\n";
  }
  if (!have_version) {
    return Error{"atmosphere: shader " + source.name + " has no #version line"};
  }
  std::string rest;
  for (std::string l; std::getline(in, l);) rest += l + "\n";
  std::set<std::string> included;
  std::ostringstream body;
  if (Status s =
          splice_includes(source, source.name, rest, 0, line_number + 1, included, out, body);
      !s) {
    return Error{s.message()};
  }
  out.text = head.str() + body.str();
  return out;
}

Result<GLuint> compile_shader(const GlApi& gl, GLenum stage, const AssembledShader& shader) {
  const char* stage_name = stage == GL_VERTEX_SHADER     ? "vertex"
                           : stage == GL_FRAGMENT_SHADER ? "fragment"
                           : stage == GL_COMPUTE_SHADER  ? "compute"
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

namespace {

// Links `program` (its shaders attached); on failure deletes it and returns the
// log, naming `program_name` and its `shaders`.
Status link_program(const GlApi& gl, GLuint program, const std::string& program_name,
                    const std::string& shaders) {
  gl.LinkProgram(program);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return {};
  GLint log_length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(static_cast<size_t>(log_length > 0 ? log_length : 1), '\0');
  gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  gl.DeleteProgram(program);
  return Error{"atmosphere: failed to link program " + program_name + " (" + shaders + "):\n" +
               trim_right(log)};
}

}  // namespace

Result<GLuint> build_compute_program(const GlApi& gl, const std::string& program_name,
                                     const ShaderSource& compute) {
  if (!gl.compute_shaders) {
    return Error{"atmosphere: program " + program_name +
                 " needs compute shaders (OpenGL 4.3), which this context lacks (\"" +
                 gl.version_string + "\")"};
  }
  Result<AssembledShader> text = assemble_shader(compute);
  if (!text) return Error{text.message()};
  Result<GLuint> cs = compile_shader(gl, GL_COMPUTE_SHADER, *text);
  if (!cs) return Error{cs.message()};
  GLuint program = gl.CreateProgram();
  gl.AttachShader(program, *cs);
  const Status linked = link_program(gl, program, program_name, compute.name);
  if (linked) gl.DetachShader(program, *cs);
  gl.DeleteShader(*cs);
  if (!linked) return Error{linked.message()};
  return program;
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
  const Status linked =
      link_program(gl, program, program_name, vertex.name + " + " + fragment.name);
  if (linked) {
    gl.DetachShader(program, *vs);
    gl.DetachShader(program, *fs);
  }
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  if (!linked) return Error{linked.message()};
  return program;
}

}  // namespace atmosphere::gl
