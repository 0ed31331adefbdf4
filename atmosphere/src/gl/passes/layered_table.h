// What the atmosphere's table passes share (the transmittance table's fragment
// path, the multiple-scattering table): a GL_TEXTURE_2D_ARRAY of RGBA32F
// texels, one layer per band, filled by full-screen triangles of a fragment
// shader that writes up to GL_MAX_DRAW_BUFFERS (at least 8) layers per draw,
// its layers attached as draw buffers, and read back for tests.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere/result.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/passes/full_screen_pass.h"

namespace atmosphere::gl {

struct TableSize {
  int width = 0;
  int height = 0;
  int layers = 0;
};

// A texture of `size` (storage only, linear filtering, clamped), created
// through texture unit `unit` (its binding restored). `what` names the table
// in messages.
Result<GlName> make_table_texture(const GlApi& gl, int unit, const TableSize& size,
                                  const std::string& what);

class LayeredTableDraws {
 public:
  // The programs of `fragment_name` (table.vert.glsl's triangle) with
  // `defines` plus ATMOSPHERE_TABLE_FIRST_BAND and ATMOSPHERE_TABLE_OUTPUTS
  // (the draw's first band and its count), and their framebuffers on
  // `texture`'s layers. With `groups` > 1, each band has a layer in each of
  // `groups` groups of size.layers / groups layers: a draw's output
  // g * count + k is layer g * (size.layers / groups) + first + k.
  static Result<LayeredTableDraws> create(const GlApi& gl, const PassBindings& bindings,
                                          GLuint texture, const TableSize& size,
                                          const std::string& fragment_name,
                                          const std::vector<std::string>& defines,
                                          const std::vector<std::pair<std::string, int>>& samplers,
                                          const std::string& what, int groups = 1);

  // Every draw, over the whole table; `bind` binds what the programs read (the
  // caller declares it in `declared`, which this adds its own state to). The
  // caller's GL state is restored.
  void run(GlStateDeclaration declared, const std::function<void()>& bind) const;

 private:
  LayeredTableDraws() = default;
  struct Draw {
    int first = 0;
    int count = 0;
    GlName program;
    GlName framebuffer;
  };
  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  TableSize size_;
  GlName vertex_array_;
  std::vector<Draw> draws_;
};

// The texture's level 0 (it waits for the GPU), layer by layer, row by row,
// 4 floats per texel, through texture unit `unit` (its binding restored).
std::vector<float> read_table_texture(const GlApi& gl, int unit, GLuint texture,
                                      const TableSize& size);

}  // namespace atmosphere::gl
