// The GPU renderer: the sky (single scattering along every view ray, with the
// sun's transmittance looked up in a precomputed transmittance table or
// marched, the planet's shadow, the ground and the sun disk) and, over an
// engine's scene, the aerial perspective and fog between the camera and every
// pixel of its depth buffer. Both are full-screen passes into the caller's
// framebuffer, in the caller's GL context, through the caller's GL loader.
//
// Integration (see also atmosphere/headless.h for an offscreen context):
//
//   auto renderer = atmosphere::SkyRenderer::create(
//       [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
//   if (!renderer) { log(renderer.message()); ... }
//   renderer->set_atmosphere(params);  // AtmosphereParams, with its fog section if any
//   ...every frame, with the renderer's context current, after the opaque pass:
//   renderer->draw(scene_view, {framebuffer, viewport});           // the sky, at the far plane
//   renderer->composite(scene_view, {colour_only_framebuffer, viewport, depth_texture});
//
// Context. The renderer belongs to the GL context (or share group) that was
// current when it was created; every call, and its destructor, must be made with
// that context current. It keeps no global state: two renderers, in one context
// or in two, are independent.
//
// Work skipped. The transmittance table is built on the GPU (from the shared
// GLSL/C++ maths: compute shaders where the context has them, else
// fragment-shader passes; RendererOptions::table_build) only when the
// parameters it depends on, the wavelengths or its quality knobs change (a fog
// or a colour change does not rebuild it); the RGB mode's colour weights are
// refitted (their training spectra marched on the GPU) only when the
// parameters they depend on or the wavelengths change (not a GL fog mode);
// the atmosphere's uniform buffer is re-sent only when the atmosphere, its fog
// or the colour change; the programs are built once. A change of any
// atmosphere parameter, everything rebuilt (the multiple-scattering table
// included), costs 153 ms (spectral, 24 wavelengths) or 39.8 ms (RGB, its
// colour fit included) on llvmpipe on one thread at the default quality
// (README, bench_gpu_tables). last_report()
// says what the last call rebuilt and what it skipped.
//
// GL state. Each call changes, and restores before it returns, exactly the
// state listed for the passes it runs (and nothing else); T is
// RendererOptions::texture_unit and B RendererOptions::uniform_buffer_binding.
//  - Atmosphere tables (prepare(), draw(), composite(), when the transmittance
//    table is rebuilt or the RGB colour fit rerun): the current program, the
//    vertex array binding and GL_ARRAY_BUFFER; the draw and read framebuffer
//    bindings and the viewport; the active texture unit and units T's,
//    T + 1's and T + 4's GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_3D and
//    sampler bindings (T + 4: the multiple-scattering table, when a draw with
//    multiple scattering builds it); the generic GL_UNIFORM_BUFFER binding and the indexed bindings
//    B and B + 1; the pixel unpack parameters (GL_UNPACK_ALIGNMENT,
//    _ROW_LENGTH, _IMAGE_HEIGHT, _SKIP_ROWS, _SKIP_PIXELS, _SKIP_IMAGES,
//    _SWAP_BYTES, _LSB_FIRST) and the GL_PIXEL_UNPACK_BUFFER binding; the
//    pixel pack parameters (GL_PACK_ALIGNMENT, _ROW_LENGTH, _IMAGE_HEIGHT,
//    _SKIP_ROWS, _SKIP_PIXELS, _SKIP_IMAGES, _SWAP_BYTES, _LSB_FIRST) and the
//    GL_PIXEL_PACK_BUFFER binding (the colour fit reads
//    its training spectra back, which waits for the GPU); the enables, colour
//    mask, polygon mode and provoking vertex of the sky pass (below) and glDepthFunc /
//    glDepthMask; with compute shaders, image unit 0's binding.
//  - Uniform upload (every draw() and composite(); prepare() after a change):
//    the generic GL_UNIFORM_BUFFER binding and the indexed GL_UNIFORM_BUFFER
//    bindings B and B + 1 (buffer, offset and size).
//  - Sky pass (draw()): the current program and vertex array binding,
//    GL_ARRAY_BUFFER; the draw and read framebuffer bindings and the viewport;
//    the active texture unit, units T's, T + 1's and T + 4's GL_TEXTURE_2D,
//    GL_TEXTURE_2D_ARRAY, GL_TEXTURE_3D and sampler bindings (T + 1: the
//    sky-view table; T + 4: the multiple-scattering table); uniform bindings B, B + 1; the enables
//    GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_FRAMEBUFFER_SRGB,
//    GL_RASTERIZER_DISCARD, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_COLOR_LOGIC_OP, GL_MULTISAMPLE,
//    GL_POLYGON_OFFSET_FILL, GL_CLIP_DISTANCE0..7 (all disabled while the sky is drawn, so the
//    values written are exactly those the output mode defines, whatever the caller's state,
//    except GL_DEPTH_TEST for a SceneView), the colour write mask, the polygon mode, the
//    provoking vertex (set to the last) and glDepthFunc / glDepthMask. With a SceneView the sky is
//    drawn at the far plane with the depth test on (GL_LEQUAL, or GL_GEQUAL for reversed Z) and
//    depth writes off: where the framebuffer's depth buffer holds geometry, the
//    sky is not drawn (and costs nothing); a framebuffer without a depth buffer
//    gets the sky everywhere. The far plane's depth comes from the caller's
//    clip control: DepthConvention::kReversedZ needs the context's
//    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), as the engine's own reversed-Z
//    rendering does (the renderer neither sets nor reads it).
//  - Table builds (draw() and composite(), when the sky-view table or the
//    aerial-perspective volume is rebuilt): as the sky pass, into the
//    renderer's own framebuffer, plus units T + 2's and T + 3's bindings and,
//    when a table's storage is first allocated, the unpack state of the table
//    upload.
//  - Composite pass (composite()): as the sky pass (T + 1: the scene texture,
//    read with its own sampler: the caller's texture parameters are
//    untouched), plus units T + 2's and T + 3's bindings (the
//    aerial-perspective volume) and the blend
//    functions and equations (glBlendFuncSeparate / glBlendEquationSeparate).
//    GL_BLEND is enabled with dual-source blending and GL_DEPTH_TEST disabled.
// A draw writes the colour buffer of the caller's framebuffer (its draw buffer
// 0) inside the viewport, and nothing else: no depth or stencil writes.
// glGetError is consulted (and so drained) only where the renderer uploads a
// texture.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/gl_loader.h"
#include "atmosphere/params.h"
#include "atmosphere/quality.h"
#include "atmosphere/result.h"
#include "atmosphere/scene_view.h"

namespace atmosphere {

enum class ColourMode {
  kRgb,       // the fast path: 3 wavelengths (680, 550, 440 nm), one band
  kSpectral,  // N wavelengths, uniform over 360-830 nm, in bands of 4
};

// The wavelengths the renderer integrates and how they become colour: radiance at
// each wavelength is weighted into CIE XYZ (cd m^-2), then converted to linear
// sRGB. The spectral mode's weights are spectrum_to_xyz_weights(wavelengths); the
// RGB mode's are fitted to the atmosphere's own spectra when the atmosphere
// changes (rgb_weights.h), which cuts its relative luminance error against the
// 48-wavelength reference about fivefold (tests/test_gpu_vs_reference.cpp).
struct ColourSettings {
  ColourMode mode = ColourMode::kSpectral;
  std::vector<double> wavelengths_nm;  // distinct, any order, in [360, 830], 1..kMaxWavelengths

  static ColourSettings rgb();  // kRgb at rgb_wavelengths_nm()
  // kSpectral at uniform_wavelengths(count), count in [1, kMaxWavelengths].
  static ColourSettings spectral(int count = kDefaultSpectralWavelengths);

  // The default of spectral(): the fewest uniform wavelengths that meet mean <= 1%
  // and p99 <= 3% relative luminance error and p99 CIEDE2000 <= 1 against the
  // 48-wavelength reference over the view suite of tests/test_gpu_vs_reference.cpp
  // (measured worst cases over the views, default DrawOptions, atmosphere-compare
  // --size 48 --equirect-size 64x32 --gpu-wavelengths 16 20 24: mean / p99 / p99
  // dE00 16 -> 1.35% / 2.9% / 0.89, 20 -> 0.43% / 1.4% / 1.06, 24 -> 0.21% /
  // 1.3% / 0.63).
  static constexpr int kDefaultSpectralWavelengths = 24;
  static constexpr int kMaxWavelengths = 64;
};

// The RGB mode's wavelengths, nm: red, green, blue (680, 550, 440).
std::vector<double> rgb_wavelengths_nm();

// Where draw() writes: a framebuffer object name of the caller (0: the default
// framebuffer) and the viewport in it, in pixels from its bottom-left corner. The
// camera's image (Camera::width x height) is stretched over the viewport, so
// pixel centres coincide when the two sizes are equal.
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};
struct DrawTarget {
  unsigned framebuffer = 0;
  Viewport viewport;
};

// What composite() reads the scene's geometry from: a GL_TEXTURE_2D of the
// framebuffer's size, read with texelFetch at each pixel's window position.
enum class SceneDepth {
  // The engine's depth buffer (any depth format), decoded with the SceneView's
  // projection and depth convention. Pixels at the far plane are the sky.
  kDepthTexture,
  // Distances in metres along each pixel's view ray (a float red channel, e.g.
  // GL_R32F); pixels with a value <= 0 or infinity are the sky. The only form a
  // SkyView camera (fisheye, equirect) can be composited with.
  kDistanceTexture,
};

// Where composite() writes and what it reads. The scene texture must not be
// attached to `framebuffer` (sampling an attached texture is a feedback loop,
// undefined in OpenGL): composite into a framebuffer that has only the scene's
// colour attached, with one draw buffer (dual-source blending writes one). The
// colour must be linear radiance, cd m^-2 (the renderer's output unit), for
// the result to be physically right.
struct CompositeTarget {
  unsigned framebuffer = 0;
  Viewport viewport;
  unsigned scene_texture = 0;
  SceneDepth scene = SceneDepth::kDepthTexture;
};

enum class OutputMode {
  // Linear sRGB in cd m^-2 (Y is luminance), alpha 1 where there is a view ray
  // and 0 outside a fisheye's circle: for a float target (GL_RGBA32F/RGBA16F).
  kLinear,
  // tone_map(rgb, exposure) (1 - exp(-exposure x)), then the sRGB transfer curve:
  // for an 8-bit (GL_RGBA8) target, matching colour.h's to_srgb8 up to rounding.
  kToneMappedSrgb,
  // The unit view direction (world frame of camera.h) in rgb, alpha as kLinear:
  // for tests of the camera mapping.
  kViewDirection,
};

enum class ShadowMode {
  kTransmittanceTable,  // the sun's transmittance from the table (the fast path)
  kShadowMarch,         // a shadow ray marched at every view sample (for comparison)
};

struct DrawOptions {
  double exposure = kDefaultExposure;  // cd^-1 m^2, for kToneMappedSrgb
  OutputMode output = OutputMode::kLinear;
  ShadowMode shadow = ShadowMode::kTransmittanceTable;
  // Quadrature intervals along each view ray, [1, 1024], in 8 segments crowded
  // around the ray's lowest point (Simpson's rule when each segment gets an even
  // number). The fewest that meet the spectral targets above with 24 wavelengths
  // (measured as above: 16 -> p99 5.7%, 24 (3 per segment, trapezoid rule) ->
  // p99 2.0% but p99 dE00 1.06, 32 -> p99 1.3%, dE00 0.63).
  int view_samples = 32;
  int shadow_samples = 32;  // nodes along each shadow ray (kShadowMarch), [1, 1024]
  bool sun_disk = true;
  bool ground = true;
  // Light scattered more than once (the multiple-scattering table, quality.h),
  // or single scattering only (as the reference integrator computes it). The
  // programs are built for one setting: changing it rebuilds them.
  bool multiple_scattering = true;
};

// What the composite does, and the quadrature of its march from the camera to
// each scene point.
struct CompositeOptions {
  // true: the aerial perspective, the atmosphere (and a fog medium) between the
  // camera and each scene point; false: no march, only a GL fog mode acts (the
  // cheap pass of an engine that wants GL fog alone). The composite's program is
  // built for one setting: changing it rebuilds the program.
  bool aerial_perspective = true;
  ShadowMode shadow = ShadowMode::kTransmittanceTable;
  // Intervals along each view ray, [1, 1024], placed as DrawOptions::view_samples.
  int view_samples = 32;
  int shadow_samples = 32;          // nodes along each shadow ray (kShadowMarch), [1, 1024]
  bool multiple_scattering = true;  // as DrawOptions::multiple_scattering
};

// How the renderer builds its tables on the GPU. The two paths compute the
// same texels from the same shared maths.
enum class TableBuild {
  kAuto,            // compute shaders where the context has them, else fragment shaders
  kComputeShader,   // compute shaders (OpenGL 4.3); create() fails on an older context
  kFragmentShader,  // full-screen passes (render to texture), on every OpenGL 3.3 context
};

struct RendererOptions {
  // The texture units (0-based) the renderer binds its tables on while
  // drawing: texture_unit (the transmittance table), texture_unit + 1 (the
  // sky-view table, or the composite's scene texture), texture_unit + 2 and + 3
  // (the aerial-perspective volume), texture_unit + 4 (the multiple-scattering
  // table).
  int texture_unit = 0;
  // The uniform buffer binding points the renderer binds its atmosphere and
  // view blocks to (this and the next).
  int uniform_buffer_binding = 0;
  // How the atmosphere's tables are built; kComputeShader is an error at
  // create() on a context without compute shaders.
  TableBuild table_build = TableBuild::kAuto;
};

// What the last set_*(), prepare() or draw() call rebuilt and what it skipped.
struct RenderReport {
  bool params_changed = false;        // set_atmosphere/set_colour saw a change
  bool program_built = false;         // a pass's program was compiled and linked
  bool table_built = false;           // the transmittance table was rebuilt (on the GPU)
  bool table_compute_shader = false;  // ... by compute shaders (else by fragment-shader passes)
  // The multiple-scattering table was rebuilt (the atmosphere changed, and a
  // draw asked for multiple scattering).
  bool multiple_scattering_built = false;
  bool colour_fit_built = false;   // the RGB mode's colour weights were refitted (rgb_weights.h)
  bool uniforms_uploaded = false;  // the atmosphere's uniform buffer was re-sent
  bool drawn = false;              // the sky pass ran
  bool composited = false;         // the composite pass ran
  bool sky_view_built = false;     // the sky-view table was rebuilt (the sun or the altitude moved)
  bool sky_view_used = false;      // the sky pass looked the sky up in it (else it marched)
  bool aerial_volume_built = false;  // the aerial-perspective volume was rebuilt (the view moved)
  bool aerial_volume_used = false;   // the composite looked it up (else it marched per pixel)
  // composite() drew nothing: without aerial perspective and without a GL fog
  // mode it has no effect on the scene.
  bool composite_skipped = false;
  // The programs that ran: what they were compiled for (bands, media, camera,
  // output, lookups), e.g. "bands 1, media rayleigh+mie+ozone, camera
  // perspective, output linear, sky-view table".
  std::string sky_variant;
  std::string composite_variant;
  // CPU time of the last table build: issuing its passes (the GPU runs them
  // asynchronously, 3.7-4.4 ms to completion on llvmpipe on one thread at the
  // default size: bench_gpu_tables).
  double table_build_ms = 0.0;
  double colour_fit_ms = 0.0;  // wall time of the last colour fit
  // CPU time of the last multiple-scattering table build (issuing its passes).
  double multiple_scattering_build_ms = 0.0;
  int table_mu_size = 0;
  int table_r_size = 0;
  int bands = 0;  // texture layers (4 wavelengths each)
  int wavelengths = 0;
  // One line, e.g. "table: skipped (unchanged); program: skipped; uniforms:
  // skipped; sky pass: drawn; composite: not drawn".
  std::string summary() const;
};

class SkyRenderer {
 public:
  // Loads the GL entry points through `loader` and checks the current context
  // (OpenGL 3.3 or newer, GLSL 3.30). Compiles nothing yet: programs and tables
  // are made on the first prepare() or draw(). The atmosphere starts as
  // earth_preset() and the colour as ColourSettings::spectral().
  static Result<SkyRenderer> create(const GlProcLoader& loader,
                                    const RendererOptions& options = {});

  // Movable (the GL objects move with it), not copyable. Not thread-safe: one
  // thread at a time, the one where its context is current for the calls
  // that draw or build (set_*() need no context).
  SkyRenderer(SkyRenderer&&) noexcept;
  SkyRenderer& operator=(SkyRenderer&&) noexcept;
  ~SkyRenderer();  // deletes its GL objects: its context must be current

  // Validates and stores; the table is rebuilt on the next prepare()/draw() only
  // if the parameters differ from the current ones. Needs no current context.
  // A call that fails changes nothing (the renderer keeps what it had); so do
  // set_colour() and set_quality().
  Status set_atmosphere(const AtmosphereParams& params);
  // The wavelengths and colour mode (ColourSettings above: an error for an
  // empty, out-of-range or repeated wavelength list, or more than
  // kMaxWavelengths); a change rebuilds what depends on it (tables, the
  // uniforms, a program whose band count changed) on the next draw.
  Status set_colour(const ColourSettings& colour);
  // The tables' methods, sizes and sample counts (quality.h); what changes is
  // rebuilt on the next draw.
  Status set_quality(const QualitySettings& quality);

  // Builds whatever is out of date (program, table, uniforms) without drawing.
  Status prepare();

  // Draws the sky for `view` into `target`. The camera's model and angles come
  // from view.camera; its width and height define the image that is stretched
  // over target.viewport.
  Status draw(const SkyView& view, const DrawTarget& target, const DrawOptions& options = {});
  // Draws the sky for an engine's view into `target`, at the far plane: over
  // the whole viewport, but where the framebuffer's depth buffer holds geometry
  // (see "GL state" above).
  Status draw(const SceneView& view, const DrawTarget& target, const DrawOptions& options = {});

  // Applies the aerial perspective and fog between the camera and every scene
  // point of `target.scene_texture` to the colour in `target.framebuffer`:
  // C <- T C + S (atmosphere and medium fog integrated together), then the GL
  // fog modes f C + (1 - f) C_fog (fog.h). Sky pixels are left untouched.
  Status composite(const SceneView& view, const CompositeTarget& target,
                   const CompositeOptions& options = {});
  // The same for a SkyView camera, from a distance texture (SceneDepth::
  // kDistanceTexture; its eye-plane fog depth is along camera_forward()).
  Status composite(const SkyView& view, const CompositeTarget& target,
                   const CompositeOptions& options = {});

  // What the last call rebuilt and skipped (valid until the next call).
  const RenderReport& last_report() const;
  // The settings in effect (the last accepted set_*() values).
  const AtmosphereParams& atmosphere() const;
  const ColourSettings& colour() const;
  const QualitySettings& quality() const;
  // The GL_VERSION and GL_RENDERER strings of the context.
  std::string gl_description() const;

  struct Impl;

 private:
  explicit SkyRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace atmosphere
