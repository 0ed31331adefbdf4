// GL object names that delete themselves, and the engine's small GL helpers:
// textures, framebuffers, programs. All with the engine's own function table.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere/result.h"
#include "gl_functions.h"

namespace example_engine {

class GlName {
 public:
  GlName() = default;
  GlName(GLuint name, std::function<void(GLuint)> deleter)
      : name_(name), deleter_(std::move(deleter)) {}
  GlName(GlName&& other) noexcept { *this = std::move(other); }
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0u);
      deleter_ = std::move(other.deleter_);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  ~GlName() { reset(); }
  GLuint get() const { return name_; }

 private:
  void reset() {
    if (name_ != 0 && deleter_) deleter_(name_);
    name_ = 0;
  }
  GLuint name_ = 0;
  std::function<void(GLuint)> deleter_;
};

// A width x height 2D texture with nearest filtering (the passes read it with
// texelFetch), e.g. GL_RGBA32F / GL_RGBA, GL_DEPTH_COMPONENT32F /
// GL_DEPTH_COMPONENT, GL_RGBA8 / GL_RGBA.
atmosphere::Result<GlName> make_texture(const Gl& gl, GLenum internal_format, GLenum format,
                                        GLenum type, int width, int height);
// A framebuffer with `colour` as colour attachment 0 and `depth` (0: none) as
// its depth attachment, checked complete.
atmosphere::Result<GlName> make_framebuffer(const Gl& gl, GLuint colour, GLuint depth);
// A linked program; the attributes get their locations before linking.
atmosphere::Result<GlName> make_program(
    const Gl& gl, const std::string& what, const char* vertex_source, const char* fragment_source,
    const std::vector<std::pair<GLuint, const char*>>& attributes);

}  // namespace example_engine
