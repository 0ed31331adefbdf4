// What the renderer's full-screen passes share: their program (the full-screen
// triangle of fullscreen.vert.glsl and a fragment shader, with the uniform
// blocks bound to the renderer's binding points and their sizes checked
// against the C++ twins), the GL state they declare, and their draw.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "atmosphere/renderer.h"
#include "atmosphere/result.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/core/gl_state.h"

namespace atmosphere::gl {

// The renderer's texture unit and first uniform buffer binding point
// (RendererOptions::texture_unit, uniform_buffer_binding).
struct PassBindings {
  int texture_unit = 0;
  int uniform_binding = 0;
  // The unit of the multiple-scattering table, which every pass that marches
  // reads beside the transmittance table (renderer.h: the renderer's units).
  int multiple_scattering_unit() const { return texture_unit + 4; }
};

// What a pass's program is compiled for (the shared source's compile-time
// ATMOSPHERE_BANDS, ATMOSPHERE_RAYLEIGH, ATMOSPHERE_MIE, ATMOSPHERE_OZONE,
// ATMOSPHERE_FOG_MEDIUM, ATMOSPHERE_MULTIPLE_SCATTERING, ATMOSPHERE_AERIAL_PERSPECTIVE,
// ATMOSPHERE_AERIAL_VOLUME, ATMOSPHERE_SKY_VIEW_TABLE, ATMOSPHERE_CAMERA_MODEL and
// ATMOSPHERE_OUTPUT_MODE): the number of bands of wavelengths, which media are present, whether the
// fog medium is on, whether the march adds the multiple-scattering table, whether the composite has
// aerial perspective and whether it looks it up in the aerial-perspective volume (else marches),
// whether the sky pass looks the sky up in the sky-view table, the camera model and the output.
struct PassVariant {
  int bands = 1;
  bool rayleigh = true;
  bool mie = true;
  bool ozone = true;
  bool fog_medium = false;
  bool multiple_scattering = false;
  bool aerial_perspective = true;
  bool aerial_volume = false;
  bool sky_view_table = false;
  int camera_model = 0;  // a kCamera* code (ATMOSPHERE_CAMERA_MODEL, camera.glsl)
  int output_mode = 0;   // a kOutput* code (ATMOSPHERE_OUTPUT_MODE, colour.glsl)
  bool operator==(const PassVariant& o) const { return describe() == o.describe(); }
  bool operator!=(const PassVariant& o) const { return !(*this == o); }
  // The defines, one "NAME value" each, in a fixed order.
  std::vector<std::string> defines() const;
  // A one-line description for RenderReport ("bands 6, media rayleigh+mie+ozone,
  // fog medium, ...").
  std::string describe() const;
};

// Builds the program of the embedded shaders `vertex_name` and `fragment_name`
// with `defines`, its uniform blocks bound to the renderer's binding points
// (their sizes checked as below) and its sampler uniforms `samplers` set to
// their units.
Result<GlName> build_pass_program(const GlApi& gl, const std::string& vertex_name,
                                  const std::string& fragment_name,
                                  const std::vector<std::string>& defines,
                                  const PassBindings& bindings,
                                  const std::vector<std::pair<std::string, int>>& samplers);

// The same for the compute shader `compute_name` (the context must have
// GlApi::compute_shaders); `units` sets sampler or image uniforms.
Result<GlName> build_compute_pass_program(const GlApi& gl, const std::string& compute_name,
                                          const std::vector<std::string>& defines,
                                          const PassBindings& bindings,
                                          const std::vector<std::pair<std::string, int>>& units);

// Builds the program of `fragment_name` (an embedded shader) for `variant`;
// `samplers` names its sampler uniforms and the units they read, besides
// u_multiple_scattering, which reads bindings.multiple_scattering_unit(). An error carries the
// compiler's log, or names a uniform block whose size differs from its C++
// twin (shaders/shared/params.glsl's layout rule broken).
Result<GlName> build_full_screen_program(const GlApi& gl, const std::string& fragment_name,
                                         const PassVariant& variant, const PassBindings& bindings,
                                         const std::vector<std::pair<std::string, int>>& samplers);

// The state a full-screen pass changes: program, vertex array, framebuffers,
// viewport, the texture `units` and the multiple-scattering table's unit, the two uniform bindings,
// the raster state, the depth function and mask, and (`blend`) the blend functions.
GlStateDeclaration full_screen_pass_state(const PassBindings& bindings, std::vector<int> units,
                                          bool blend);

// Binds the draw framebuffer, the viewport, the program and the vertex array,
// and puts the raster state to plain (gl_state.h); the caller then sets its
// own depth test and blending and calls draw_full_screen_triangle.
void begin_full_screen_pass(const GlApi& gl, GLuint framebuffer, const Viewport& viewport,
                            GLuint program, GLuint vertex_array);
void draw_full_screen_triangle(const GlApi& gl);

}  // namespace atmosphere::gl
