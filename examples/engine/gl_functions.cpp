#include "gl_functions.h"

#include <cstdio>
#include <cstring>

namespace example_engine {

namespace {

bool has_extension(const Gl& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* extension =
        reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
  }
  return false;
}

}  // namespace

bool load_gl(const atmosphere::GlProcLoader& loader, Gl& gl, std::string& error) {
#define EXAMPLE_ENGINE_GL_LOAD(type, name)                                                 \
  gl.name = reinterpret_cast<type>(loader("gl" #name));                                    \
  if (gl.name == nullptr) {                                                                \
    error = "the context does not provide gl" #name " (the engine needs OpenGL 3.3 core)"; \
    return false;                                                                          \
  }
  EXAMPLE_ENGINE_GL_FUNCTIONS(EXAMPLE_ENGINE_GL_LOAD)
#undef EXAMPLE_ENGINE_GL_LOAD
  // A getProcAddress may return an address for any name it knows, supported by
  // this context or not: the version or the extension list decides.
  GLint major = 0;
  GLint minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major > 4 || (major == 4 && minor >= 5) || has_extension(gl, "GL_ARB_clip_control")) {
    gl.ClipControl = reinterpret_cast<PFNGLCLIPCONTROLPROC>(loader("glClipControl"));
  }
  return true;
}

std::string gl_hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

}  // namespace example_engine
