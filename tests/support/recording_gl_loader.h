// A GL loader that wraps another and records the object names made and
// deleted through it: every glGen*/glCreate* (textures, buffers, framebuffers,
// renderbuffers, vertex arrays, samplers, queries, transform feedbacks,
// program pipelines, programs, shaders, syncs) and its glDelete*. Given to
// SkyRenderer::create, it sees every GL object the renderer makes, since the
// renderer loads every entry point through its caller's loader.
#pragma once

#include <GL/glcorearb.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "atmosphere/gl_loader.h"

namespace atmosphere::testing {

enum class GlObjectKind {
  kTexture,
  kBuffer,
  kFramebuffer,
  kRenderbuffer,
  kVertexArray,
  kSampler,
  kQuery,
  kTransformFeedback,
  kProgramPipeline,
  kProgram,
  kShader,
  kCount
};
const char* to_string(GlObjectKind kind);

class RecordingGlLoader {
 public:
  // Records until destroyed; one at a time (the wrappers are plain functions,
  // so they reach the recorder through a pointer that this sets).
  explicit RecordingGlLoader(GlProcLoader wrapped);
  ~RecordingGlLoader();
  RecordingGlLoader(const RecordingGlLoader&) = delete;
  RecordingGlLoader& operator=(const RecordingGlLoader&) = delete;

  // The loader to pass on: the wrapped one's functions, the above recorded.
  GlProcLoader loader() const;

  // Every name made through the loader, by kind (a name GL reused after a
  // delete appears once).
  const std::set<GLuint>& created(GlObjectKind kind) const;
  // Those not deleted through it since.
  const std::set<GLuint>& live(GlObjectKind kind) const;
  std::size_t live_syncs() const { return live_syncs_.size(); }
  std::size_t created_syncs() const { return created_syncs_; }
  // One line per glDelete* of a name not live through this loader (a double
  // delete, or a delete of someone else's object), e.g. "glDeleteTextures(7)".
  const std::vector<std::string>& foreign_deletes() const { return foreign_deletes_; }

  // For the wrappers.
  void* real(const char* name) const;
  void record_created(GlObjectKind kind, GLsizei n, const GLuint* names);
  void record_deleted(GlObjectKind kind, const char* function, GLsizei n, const GLuint* names);
  void record_sync_created(GLsync sync);
  void record_sync_deleted(GLsync sync);

 private:
  GlProcLoader wrapped_;
  std::array<std::set<GLuint>, static_cast<std::size_t>(GlObjectKind::kCount)> created_;
  std::array<std::set<GLuint>, static_cast<std::size_t>(GlObjectKind::kCount)> live_;
  std::set<GLsync> live_syncs_;
  std::size_t created_syncs_ = 0;
  std::vector<std::string> foreign_deletes_;
};

}  // namespace atmosphere::testing
