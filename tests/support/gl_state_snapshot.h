// A snapshot of the GL context state a caller can set and a library could
// change behind its back: texture units, buffer and framebuffer bindings,
// the fixed-function raster, blend, depth and stencil state, pixel store,
// clear values. The GL state contract tests (renderer.h, "GL state") take one
// before a call and one after, and print the difference.
#pragma once

#include <string>
#include <vector>

#include "gl/core/gl_api.h"

namespace atmosphere::testing {

struct GlStateSnapshot {
  // One queried value (or a few, e.g. the viewport's four), named as the
  // query that read it: "GL_VIEWPORT", "unit 3 GL_TEXTURE_BINDING_3D",
  // "GL_UNIFORM_BUFFER_BINDING[1]".
  struct Entry {
    std::string name;
    std::vector<double> values;  // integers, enums and booleans exactly; floats as floats
  };
  std::vector<Entry> entries;

  // Reads the state of the current context (and leaves it as it was: the
  // per-unit queries switch the active texture unit and switch it back).
  // Texture units, uniform buffer bindings and image units are read up to
  // the context's limits, at most 16, 16 and 8.
  static GlStateSnapshot capture(const gl::GlApi& gl);

  // Empty when `now` equals this snapshot; else one line per difference,
  // "GL_BLEND_SRC_RGB: 0x302 -> 0x1".
  std::string diff(const GlStateSnapshot& now) const;
};

}  // namespace atmosphere::testing
