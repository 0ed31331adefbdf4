#include "support/recording_gl_loader.h"

#include <cstdlib>
#include <cstring>
#include <utility>

namespace atmosphere::testing {
namespace {

RecordingGlLoader* g_recorder = nullptr;

template <typename Function>
Function real(const char* name) {
  return reinterpret_cast<Function>(g_recorder->real(name));
}

using GenProc = void(APIENTRYP)(GLsizei n, GLuint* names);
using CreateWithTargetProc = void(APIENTRYP)(GLenum target, GLsizei n, GLuint* names);
using DeleteProc = void(APIENTRYP)(GLsizei n, const GLuint* names);

// glGen* and the glCreate* of the same shape, then their glDelete*.
#define ATMOSPHERE_RECORD_GEN(function, kind)                 \
  void APIENTRY record_##function(GLsizei n, GLuint* names) { \
    real<GenProc>(#function)(n, names);                       \
    g_recorder->record_created(kind, n, names);               \
  }
#define ATMOSPHERE_RECORD_CREATE_WITH_TARGET(function, kind)                 \
  void APIENTRY record_##function(GLenum target, GLsizei n, GLuint* names) { \
    real<CreateWithTargetProc>(#function)(target, n, names);                 \
    g_recorder->record_created(kind, n, names);                              \
  }
#define ATMOSPHERE_RECORD_DELETE(function, kind)                    \
  void APIENTRY record_##function(GLsizei n, const GLuint* names) { \
    g_recorder->record_deleted(kind, #function, n, names);          \
    real<DeleteProc>(#function)(n, names);                          \
  }

#define ATMOSPHERE_GEN_FUNCTIONS(X)                               \
  X(glGenTextures, GlObjectKind::kTexture)                        \
  X(glGenBuffers, GlObjectKind::kBuffer)                          \
  X(glCreateBuffers, GlObjectKind::kBuffer)                       \
  X(glGenFramebuffers, GlObjectKind::kFramebuffer)                \
  X(glCreateFramebuffers, GlObjectKind::kFramebuffer)             \
  X(glGenRenderbuffers, GlObjectKind::kRenderbuffer)              \
  X(glCreateRenderbuffers, GlObjectKind::kRenderbuffer)           \
  X(glGenVertexArrays, GlObjectKind::kVertexArray)                \
  X(glCreateVertexArrays, GlObjectKind::kVertexArray)             \
  X(glGenSamplers, GlObjectKind::kSampler)                        \
  X(glCreateSamplers, GlObjectKind::kSampler)                     \
  X(glGenQueries, GlObjectKind::kQuery)                           \
  X(glGenTransformFeedbacks, GlObjectKind::kTransformFeedback)    \
  X(glCreateTransformFeedbacks, GlObjectKind::kTransformFeedback) \
  X(glGenProgramPipelines, GlObjectKind::kProgramPipeline)        \
  X(glCreateProgramPipelines, GlObjectKind::kProgramPipeline)
#define ATMOSPHERE_CREATE_WITH_TARGET_FUNCTIONS(X) \
  X(glCreateTextures, GlObjectKind::kTexture)      \
  X(glCreateQueries, GlObjectKind::kQuery)
#define ATMOSPHERE_DELETE_FUNCTIONS(X)                            \
  X(glDeleteTextures, GlObjectKind::kTexture)                     \
  X(glDeleteBuffers, GlObjectKind::kBuffer)                       \
  X(glDeleteFramebuffers, GlObjectKind::kFramebuffer)             \
  X(glDeleteRenderbuffers, GlObjectKind::kRenderbuffer)           \
  X(glDeleteVertexArrays, GlObjectKind::kVertexArray)             \
  X(glDeleteSamplers, GlObjectKind::kSampler)                     \
  X(glDeleteQueries, GlObjectKind::kQuery)                        \
  X(glDeleteTransformFeedbacks, GlObjectKind::kTransformFeedback) \
  X(glDeleteProgramPipelines, GlObjectKind::kProgramPipeline)

ATMOSPHERE_GEN_FUNCTIONS(ATMOSPHERE_RECORD_GEN)
ATMOSPHERE_CREATE_WITH_TARGET_FUNCTIONS(ATMOSPHERE_RECORD_CREATE_WITH_TARGET)
ATMOSPHERE_DELETE_FUNCTIONS(ATMOSPHERE_RECORD_DELETE)

GLuint APIENTRY record_glCreateProgram() {
  const GLuint name = real<PFNGLCREATEPROGRAMPROC>("glCreateProgram")();
  g_recorder->record_created(GlObjectKind::kProgram, 1, &name);
  return name;
}
GLuint APIENTRY record_glCreateShaderProgramv(GLenum type, GLsizei count,
                                              const GLchar* const* strings) {
  const GLuint name =
      real<PFNGLCREATESHADERPROGRAMVPROC>("glCreateShaderProgramv")(type, count, strings);
  g_recorder->record_created(GlObjectKind::kProgram, 1, &name);
  return name;
}
GLuint APIENTRY record_glCreateShader(GLenum type) {
  const GLuint name = real<PFNGLCREATESHADERPROC>("glCreateShader")(type);
  g_recorder->record_created(GlObjectKind::kShader, 1, &name);
  return name;
}
void APIENTRY record_glDeleteProgram(GLuint name) {
  g_recorder->record_deleted(GlObjectKind::kProgram, "glDeleteProgram", 1, &name);
  real<PFNGLDELETEPROGRAMPROC>("glDeleteProgram")(name);
}
void APIENTRY record_glDeleteShader(GLuint name) {
  g_recorder->record_deleted(GlObjectKind::kShader, "glDeleteShader", 1, &name);
  real<PFNGLDELETESHADERPROC>("glDeleteShader")(name);
}
GLsync APIENTRY record_glFenceSync(GLenum condition, GLbitfield flags) {
  GLsync sync = real<PFNGLFENCESYNCPROC>("glFenceSync")(condition, flags);
  g_recorder->record_sync_created(sync);
  return sync;
}
void APIENTRY record_glDeleteSync(GLsync sync) {
  g_recorder->record_sync_deleted(sync);
  real<PFNGLDELETESYNCPROC>("glDeleteSync")(sync);
}

struct Wrapper {
  const char* name;
  void* function;
};
#define ATMOSPHERE_WRAPPER(function, kind) \
  Wrapper{#function, reinterpret_cast<void*>(&record_##function)},
const Wrapper kWrappers[] = {
    ATMOSPHERE_GEN_FUNCTIONS(ATMOSPHERE_WRAPPER)
        ATMOSPHERE_CREATE_WITH_TARGET_FUNCTIONS(ATMOSPHERE_WRAPPER)
            ATMOSPHERE_DELETE_FUNCTIONS(ATMOSPHERE_WRAPPER) ATMOSPHERE_WRAPPER(glCreateProgram, 0)
                ATMOSPHERE_WRAPPER(glCreateShaderProgramv, 0) ATMOSPHERE_WRAPPER(glCreateShader, 0)
                    ATMOSPHERE_WRAPPER(glDeleteProgram, 0) ATMOSPHERE_WRAPPER(glDeleteShader, 0)
                        ATMOSPHERE_WRAPPER(glFenceSync, 0) ATMOSPHERE_WRAPPER(glDeleteSync, 0)};
#undef ATMOSPHERE_WRAPPER

std::size_t index(GlObjectKind kind) { return static_cast<std::size_t>(kind); }

}  // namespace

const char* to_string(GlObjectKind kind) {
  static const char* const kNames[] = {
      "texture",          "buffer",  "framebuffer", "renderbuffer",
      "vertex array",     "sampler", "query",       "transform feedback",
      "program pipeline", "program", "shader"};
  return kind < GlObjectKind::kCount ? kNames[index(kind)] : "?";
}

RecordingGlLoader::RecordingGlLoader(GlProcLoader wrapped) : wrapped_(std::move(wrapped)) {
  if (g_recorder != nullptr) std::abort();  // one at a time
  g_recorder = this;
}

RecordingGlLoader::~RecordingGlLoader() { g_recorder = nullptr; }

GlProcLoader RecordingGlLoader::loader() const {
  return [this](const char* name) -> void* {
    void* real_function = real(name);
    if (real_function == nullptr) return nullptr;  // absent stays absent
    for (const Wrapper& w : kWrappers) {
      if (std::strcmp(w.name, name) == 0) return w.function;
    }
    return real_function;
  };
}

void* RecordingGlLoader::real(const char* name) const { return wrapped_(name); }

const std::set<GLuint>& RecordingGlLoader::created(GlObjectKind kind) const {
  return created_[index(kind)];
}

const std::set<GLuint>& RecordingGlLoader::live(GlObjectKind kind) const {
  return live_[index(kind)];
}

void RecordingGlLoader::record_created(GlObjectKind kind, GLsizei n, const GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    if (names[i] == 0) continue;  // a failed glCreateProgram/glCreateShader
    created_[index(kind)].insert(names[i]);
    live_[index(kind)].insert(names[i]);
  }
}

void RecordingGlLoader::record_deleted(GlObjectKind kind, const char* function, GLsizei n,
                                       const GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    if (names[i] == 0) continue;  // deleting 0 is silently ignored by GL
    if (live_[index(kind)].erase(names[i]) == 0) {
      foreign_deletes_.push_back(std::string(function) + "(" + std::to_string(names[i]) + ")");
    }
  }
}

void RecordingGlLoader::record_sync_created(GLsync sync) {
  if (sync == nullptr) return;
  live_syncs_.insert(sync);
  ++created_syncs_;
}

void RecordingGlLoader::record_sync_deleted(GLsync sync) {
  if (sync == nullptr) return;
  if (live_syncs_.erase(sync) == 0) foreign_deletes_.push_back("glDeleteSync(a foreign sync)");
}

}  // namespace atmosphere::testing
