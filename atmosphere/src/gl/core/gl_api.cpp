#include "gl/core/gl_api.h"

#include <cstdio>
#include <string>

namespace atmosphere::gl {
namespace {

// Parses "major.minor" at the start of a GL_VERSION string, skipping an
// "OpenGL ES " style prefix.
bool parse_version(const char* text, int* major, int* minor) {
  if (text == nullptr) return false;
  const char* p = text;
  while (*p != '\0' && (*p < '0' || *p > '9')) ++p;
  return std::sscanf(p, "%d.%d", major, minor) == 2;
}

}  // namespace

Result<GlApi> GlApi::load(const GlProcLoader& loader, const char* who) {
  if (!loader) return Error{std::string(who) + ": no GL function loader was given"};
  GlApi api;
#define ATMOSPHERE_GL_LOAD(type, name)                                                \
  api.name = reinterpret_cast<type>(loader("gl" #name));                              \
  if (api.name == nullptr) {                                                          \
    return Error{std::string(who) +                                                   \
                 ": the GL loader does not provide gl" #name                          \
                 " (an OpenGL 3.3 core context is required; is a context current?)"}; \
  }
  ATMOSPHERE_GL_FUNCTIONS(ATMOSPHERE_GL_LOAD)
#undef ATMOSPHERE_GL_LOAD
  bool optional_loaded = true;
#define ATMOSPHERE_GL_LOAD_OPTIONAL(type, name)          \
  api.name = reinterpret_cast<type>(loader("gl" #name)); \
  optional_loaded = optional_loaded && api.name != nullptr;
  ATMOSPHERE_GL_OPTIONAL_FUNCTIONS(ATMOSPHERE_GL_LOAD_OPTIONAL)
#undef ATMOSPHERE_GL_LOAD_OPTIONAL

  const auto* version = reinterpret_cast<const char*>(api.GetString(GL_VERSION));
  if (version == nullptr) {
    return Error{std::string(who) +
                 ": glGetString(GL_VERSION) returned nothing; is a GL context current?"};
  }
  api.version_string = version;
  const auto* renderer = reinterpret_cast<const char*>(api.GetString(GL_RENDERER));
  api.renderer_string = renderer != nullptr ? renderer : "";
  if (!parse_version(version, &api.major_version, &api.minor_version)) {
    return Error{std::string(who) + ": cannot parse the GL version \"" + version + "\""};
  }
  if (api.version_string.find("OpenGL ES") != std::string::npos) {
    return Error{std::string(who) + ": OpenGL ES contexts are not supported (\"" +
                 api.version_string + "\"); an OpenGL 3.3 core context is required"};
  }
  if (api.major_version < 3 || (api.major_version == 3 && api.minor_version < 3)) {
    return Error{std::string(who) + ": OpenGL 3.3 core or newer is required, but the context is " +
                 std::to_string(api.major_version) + "." + std::to_string(api.minor_version) +
                 " (\"" + api.version_string + "\", renderer \"" + api.renderer_string + "\")"};
  }
  api.compute_shaders = optional_loaded && (api.major_version > 4 ||
                                            (api.major_version == 4 && api.minor_version >= 3));
  GLint mask = 0;
  api.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  api.core_profile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  const auto* glsl = reinterpret_cast<const char*>(api.GetString(GL_SHADING_LANGUAGE_VERSION));
  int glsl_major = 0;
  int glsl_minor = 0;
  if (!parse_version(glsl, &glsl_major, &glsl_minor) || glsl_major * 100 + glsl_minor < 330) {
    return Error{std::string(who) + ": GLSL 3.30 or newer is required, but the context reports \"" +
                 (glsl != nullptr ? glsl : "nothing") + "\""};
  }
  // Drop errors left by the probes above (GL_CONTEXT_PROFILE_MASK is unknown to
  // some compatibility contexts), so that later checks see only their own.
  while (api.GetError() != GL_NO_ERROR) {
  }
  return api;
}

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

Status check_gl_errors(const GlApi& gl, const std::string& what) {
  GLenum first = gl.GetError();
  if (first == GL_NO_ERROR) return {};
  for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) {
  }
  return Error{"atmosphere: " + what + " raised " + gl_error_name(first)};
}

}  // namespace atmosphere::gl
