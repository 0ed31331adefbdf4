// RAII owners of GL object names (textures, buffers, vertex arrays, samplers,
// framebuffers, programs), so that a pass cannot leak or double-delete them.
// Each must be destroyed with its context current, like the renderer itself.
#pragma once

#include <utility>

#include "gl/core/gl_api.h"

namespace atmosphere::gl {

class GlName {
 public:
  using Deleter = void (*)(const GlApi& gl, GLuint name);

  GlName() = default;
  GlName(const GlApi& gl, GLuint name, Deleter deleter)
      : gl_(&gl), name_(name), deleter_(deleter) {}
  GlName(GlName&& other) noexcept { *this = std::move(other); }
  GlName& operator=(GlName&& other) noexcept;
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  ~GlName() { reset(); }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset();

 private:
  const GlApi* gl_ = nullptr;
  GLuint name_ = 0;
  Deleter deleter_ = nullptr;
};

GlName make_texture(const GlApi& gl);
GlName make_buffer(const GlApi& gl);
GlName make_vertex_array(const GlApi& gl);
GlName make_sampler(const GlApi& gl);
// A sampler that filters linearly and clamps every coordinate to the edge (the
// tables' lookups: their edges hold the first and last texel centres).
GlName make_linear_clamp_sampler(const GlApi& gl);
GlName make_framebuffer(const GlApi& gl);
// Takes ownership of a linked program.
GlName adopt_program(const GlApi& gl, GLuint program);

}  // namespace atmosphere::gl
