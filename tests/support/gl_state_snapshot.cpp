#include "support/gl_state_snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace atmosphere::testing {
namespace {

struct Query {
  GLenum name;
  const char* text;
  int count;  // values it returns
};
#define ATMOSPHERE_QUERY(name, count) \
  Query { name, #name, count }

// Integer state of the context (glGetIntegerv) that any GL 3.3 core context has.
const Query kIntegerState[] = {
    ATMOSPHERE_QUERY(GL_ACTIVE_TEXTURE, 1),
    ATMOSPHERE_QUERY(GL_CURRENT_PROGRAM, 1),
    ATMOSPHERE_QUERY(GL_VERTEX_ARRAY_BINDING, 1),
    ATMOSPHERE_QUERY(GL_ARRAY_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_UNIFORM_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_COPY_READ_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_COPY_WRITE_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_PIXEL_PACK_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_PIXEL_UNPACK_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BUFFER, 1),  // the generic GL_TEXTURE_BUFFER buffer binding
    ATMOSPHERE_QUERY(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_DRAW_FRAMEBUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_READ_FRAMEBUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_RENDERBUFFER_BINDING, 1),
    ATMOSPHERE_QUERY(GL_DRAW_BUFFER0, 1),  // of the bound draw framebuffer
    ATMOSPHERE_QUERY(GL_DRAW_BUFFER1, 1),
    ATMOSPHERE_QUERY(GL_READ_BUFFER, 1),  // of the bound read framebuffer
    ATMOSPHERE_QUERY(GL_VIEWPORT, 4),
    ATMOSPHERE_QUERY(GL_SCISSOR_BOX, 4),
    ATMOSPHERE_QUERY(GL_BLEND_SRC_RGB, 1),
    ATMOSPHERE_QUERY(GL_BLEND_DST_RGB, 1),
    ATMOSPHERE_QUERY(GL_BLEND_SRC_ALPHA, 1),
    ATMOSPHERE_QUERY(GL_BLEND_DST_ALPHA, 1),
    ATMOSPHERE_QUERY(GL_BLEND_EQUATION_RGB, 1),
    ATMOSPHERE_QUERY(GL_BLEND_EQUATION_ALPHA, 1),
    ATMOSPHERE_QUERY(GL_DEPTH_FUNC, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_FUNC, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_REF, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_VALUE_MASK, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_WRITEMASK, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_FAIL, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_PASS_DEPTH_FAIL, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_PASS_DEPTH_PASS, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_FUNC, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_REF, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_VALUE_MASK, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_WRITEMASK, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_FAIL, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_PASS_DEPTH_FAIL, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_BACK_PASS_DEPTH_PASS, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_CLEAR_VALUE, 1),
    ATMOSPHERE_QUERY(GL_CULL_FACE_MODE, 1),
    ATMOSPHERE_QUERY(GL_FRONT_FACE, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_MODE, 2),
    ATMOSPHERE_QUERY(GL_LOGIC_OP_MODE, 1),
    ATMOSPHERE_QUERY(GL_PROVOKING_VERTEX, 1),
    ATMOSPHERE_QUERY(GL_PRIMITIVE_RESTART_INDEX, 1),
    ATMOSPHERE_QUERY(GL_PACK_ALIGNMENT, 1),
    ATMOSPHERE_QUERY(GL_PACK_ROW_LENGTH, 1),
    ATMOSPHERE_QUERY(GL_PACK_IMAGE_HEIGHT, 1),
    ATMOSPHERE_QUERY(GL_PACK_SKIP_ROWS, 1),
    ATMOSPHERE_QUERY(GL_PACK_SKIP_PIXELS, 1),
    ATMOSPHERE_QUERY(GL_PACK_SKIP_IMAGES, 1),
    ATMOSPHERE_QUERY(GL_PACK_SWAP_BYTES, 1),
    ATMOSPHERE_QUERY(GL_PACK_LSB_FIRST, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_ALIGNMENT, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_ROW_LENGTH, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_IMAGE_HEIGHT, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_SKIP_ROWS, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_SKIP_PIXELS, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_SKIP_IMAGES, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_SWAP_BYTES, 1),
    ATMOSPHERE_QUERY(GL_UNPACK_LSB_FIRST, 1),
};

// The same, of OpenGL 4.x contexts, with the version that brought it.
struct VersionedQuery {
  Query query;
  int major;
  int minor;
};
const VersionedQuery kIntegerState4[] = {
    {ATMOSPHERE_QUERY(GL_DRAW_INDIRECT_BUFFER_BINDING, 1), 4, 0},
    {ATMOSPHERE_QUERY(GL_ATOMIC_COUNTER_BUFFER_BINDING, 1), 4, 2},
    {ATMOSPHERE_QUERY(GL_DISPATCH_INDIRECT_BUFFER_BINDING, 1), 4, 3},
    {ATMOSPHERE_QUERY(GL_SHADER_STORAGE_BUFFER_BINDING, 1), 4, 3},
};

const Query kBooleanState[] = {
    ATMOSPHERE_QUERY(GL_COLOR_WRITEMASK, 4),
    ATMOSPHERE_QUERY(GL_DEPTH_WRITEMASK, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_COVERAGE_INVERT, 1),
};

const Query kFloatState[] = {
    ATMOSPHERE_QUERY(GL_COLOR_CLEAR_VALUE, 4),
    ATMOSPHERE_QUERY(GL_BLEND_COLOR, 4),
    ATMOSPHERE_QUERY(GL_DEPTH_CLEAR_VALUE, 1),
    ATMOSPHERE_QUERY(GL_DEPTH_RANGE, 2),
    ATMOSPHERE_QUERY(GL_POLYGON_OFFSET_FACTOR, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_OFFSET_UNITS, 1),
    ATMOSPHERE_QUERY(GL_LINE_WIDTH, 1),
    ATMOSPHERE_QUERY(GL_POINT_SIZE, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_COVERAGE_VALUE, 1),
};

const Query kCapabilities[] = {
    ATMOSPHERE_QUERY(GL_BLEND, 1),
    ATMOSPHERE_QUERY(GL_CULL_FACE, 1),
    ATMOSPHERE_QUERY(GL_DEPTH_TEST, 1),
    ATMOSPHERE_QUERY(GL_STENCIL_TEST, 1),
    ATMOSPHERE_QUERY(GL_SCISSOR_TEST, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_OFFSET_FILL, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_OFFSET_LINE, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_OFFSET_POINT, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_ALPHA_TO_COVERAGE, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_ALPHA_TO_ONE, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_COVERAGE, 1),
    ATMOSPHERE_QUERY(GL_SAMPLE_MASK, 1),
    ATMOSPHERE_QUERY(GL_MULTISAMPLE, 1),
    ATMOSPHERE_QUERY(GL_FRAMEBUFFER_SRGB, 1),
    ATMOSPHERE_QUERY(GL_RASTERIZER_DISCARD, 1),
    ATMOSPHERE_QUERY(GL_COLOR_LOGIC_OP, 1),
    ATMOSPHERE_QUERY(GL_DITHER, 1),
    ATMOSPHERE_QUERY(GL_LINE_SMOOTH, 1),
    ATMOSPHERE_QUERY(GL_POLYGON_SMOOTH, 1),
    ATMOSPHERE_QUERY(GL_PRIMITIVE_RESTART, 1),
    ATMOSPHERE_QUERY(GL_PROGRAM_POINT_SIZE, 1),
    ATMOSPHERE_QUERY(GL_DEPTH_CLAMP, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_CUBE_MAP_SEAMLESS, 1),
    ATMOSPHERE_QUERY(GL_CLIP_DISTANCE0, 1),
    ATMOSPHERE_QUERY(GL_CLIP_DISTANCE1, 1),
};

// A texture unit's bindings: every target of a 3.3 core context, and the sampler.
const Query kUnitBindings[] = {
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_1D, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_1D_ARRAY, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_2D, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_2D_ARRAY, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_3D, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_RECTANGLE, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_CUBE_MAP, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_BUFFER, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_2D_MULTISAMPLE, 1),
    ATMOSPHERE_QUERY(GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY, 1),
    ATMOSPHERE_QUERY(GL_SAMPLER_BINDING, 1),
};

const Query kImageUnitBindings[] = {
    ATMOSPHERE_QUERY(GL_IMAGE_BINDING_NAME, 1),    ATMOSPHERE_QUERY(GL_IMAGE_BINDING_LEVEL, 1),
    ATMOSPHERE_QUERY(GL_IMAGE_BINDING_LAYERED, 1), ATMOSPHERE_QUERY(GL_IMAGE_BINDING_LAYER, 1),
    ATMOSPHERE_QUERY(GL_IMAGE_BINDING_ACCESS, 1),  ATMOSPHERE_QUERY(GL_IMAGE_BINDING_FORMAT, 1),
};
#undef ATMOSPHERE_QUERY

bool at_least(const gl::GlApi& gl, int major, int minor) {
  return gl.major_version > major || (gl.major_version == major && gl.minor_version >= minor);
}

GLint limit(const gl::GlApi& gl, GLenum name, GLint most) {
  GLint value = 0;
  gl.GetIntegerv(name, &value);
  return std::min(value, most);
}

std::string format_value(double v) {
  char text[64];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    const auto i = static_cast<long long>(v);
    // Enums read best in hex, small counts and names in decimal.
    if (i >= 0x100) {
      std::snprintf(text, sizeof text, "0x%llX", i);
    } else {
      std::snprintf(text, sizeof text, "%lld", i);
    }
  } else {
    std::snprintf(text, sizeof text, "%.9g", v);
  }
  return text;
}

std::string format_values(const std::vector<double>& values) {
  std::string text;
  for (size_t i = 0; i < values.size(); ++i) {
    text += (i == 0 ? "" : " ") + format_value(values[i]);
  }
  return values.size() > 1 ? "(" + text + ")" : text;
}

}  // namespace

GlStateSnapshot GlStateSnapshot::capture(const gl::GlApi& gl) {
  GlStateSnapshot s;
  auto integers = [&](const std::string& prefix, const Query& q) {
    GLint v[4] = {};
    gl.GetIntegerv(q.name, v);
    s.entries.push_back({prefix + q.text, std::vector<double>(v, v + q.count)});
  };
  for (const Query& q : kIntegerState) integers("", q);
  for (const VersionedQuery& q : kIntegerState4) {
    if (at_least(gl, q.major, q.minor)) integers("", q.query);
  }
  for (const Query& q : kBooleanState) {
    GLboolean v[4] = {};
    gl.GetBooleanv(q.name, v);
    s.entries.push_back({q.text, std::vector<double>(v, v + q.count)});
  }
  for (const Query& q : kFloatState) {
    GLfloat v[4] = {};
    gl.GetFloatv(q.name, v);
    s.entries.push_back({q.text, std::vector<double>(v, v + q.count)});
  }
  for (const Query& q : kCapabilities) {
    s.entries.push_back({q.text, {static_cast<double>(gl.IsEnabled(q.name))}});
  }

  GLint active = GL_TEXTURE0;
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  const GLint units = limit(gl, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, 16);
  for (GLint unit = 0; unit < units; ++unit) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    for (const Query& q : kUnitBindings) integers("unit " + std::to_string(unit) + " ", q);
  }
  gl.ActiveTexture(static_cast<GLenum>(active));

  auto indexed = [&](const Query& q, GLint index) {
    GLint64 v = 0;
    gl.GetInteger64i_v(q.name, static_cast<GLuint>(index), &v);
    s.entries.push_back(
        {std::string(q.text) + "[" + std::to_string(index) + "]", {static_cast<double>(v)}});
  };
  const GLint uniform_bindings = limit(gl, GL_MAX_UNIFORM_BUFFER_BINDINGS, 16);
  for (GLint i = 0; i < uniform_bindings; ++i) {
    for (GLenum name :
         {GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE}) {
      const char* text = name == GL_UNIFORM_BUFFER_BINDING ? "GL_UNIFORM_BUFFER_BINDING"
                         : name == GL_UNIFORM_BUFFER_START ? "GL_UNIFORM_BUFFER_START"
                                                           : "GL_UNIFORM_BUFFER_SIZE";
      indexed(Query{name, text, 1}, i);
    }
  }
  if (gl.compute_shaders) {
    const GLint image_units = limit(gl, GL_MAX_IMAGE_UNITS, 8);
    for (GLint i = 0; i < image_units; ++i) {
      for (const Query& q : kImageUnitBindings) indexed(q, i);
    }
  }
  return s;
}

std::string GlStateSnapshot::diff(const GlStateSnapshot& now) const {
  std::string text;
  const size_t n = std::max(entries.size(), now.entries.size());
  for (size_t i = 0; i < n; ++i) {
    if (i >= entries.size() || i >= now.entries.size() || entries[i].name != now.entries[i].name) {
      return text + "the snapshots hold different queries (from entry " + std::to_string(i) +
             "): take both of one context\n";
    }
    if (entries[i].values != now.entries[i].values) {
      text += entries[i].name + ": " + format_values(entries[i].values) + " -> " +
              format_values(now.entries[i].values) + "\n";
    }
  }
  return text;
}

}  // namespace atmosphere::testing
