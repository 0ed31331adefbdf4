// Headless rendering (target atmosphere::headless): an OSMesa OpenGL core-profile
// context, an offscreen float framebuffer, float readback into an Image, and a
// one-call sky render. Needs Mesa's OSMesa (llvmpipe on Debian 12); the core
// library does not.
#pragma once

#include <memory>
#include <string>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/result.h"

namespace atmosphere {

// An OSMesa context with an OpenGL core profile of at least the requested version.
// Several may exist in one process; make_current() selects one for the calling
// thread (OSMesa's current context is per thread).
class HeadlessContext {
 public:
  // Creates the context and makes it current. A clear error when OSMesa cannot
  // create a core context of that version.
  static Result<HeadlessContext> create(int major_version = 3, int minor_version = 3);

  // Movable, not copyable; the destructor destroys the OSMesa context (and its
  // frame buffer), so destroy every renderer and target made in it first.
  HeadlessContext(HeadlessContext&&) noexcept;
  HeadlessContext& operator=(HeadlessContext&&) noexcept;
  ~HeadlessContext();

  // Makes this context current on the calling thread (an error if OSMesa
  // refuses).
  Status make_current();
  // OSMesaGetProcAddress, as a loader for SkyRenderer::create and friends.
  GlProcLoader loader() const;
  // GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe ...".
  std::string description() const;

  struct Impl;

 private:
  explicit HeadlessContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// An offscreen framebuffer object in the current context with one colour
// attachment: GL_RGBA32F (linear output) or GL_RGBA8 (tone-mapped sRGB output).
// Create, use and destroy it with its context current.
class OffscreenTarget {
 public:
  enum class Format { kRgba32f, kRgba8 };
  // width x height pixels (each in [1, GL_MAX_RENDERBUFFER_SIZE]) in the
  // current context, through `loader`; an error names the size or GL's
  // complaint.
  static Result<OffscreenTarget> create(const GlProcLoader& loader, int width, int height,
                                        Format format = Format::kRgba32f);

  // Movable, not copyable; the destructor deletes the GL objects (its context
  // must be current).
  OffscreenTarget(OffscreenTarget&&) noexcept;
  OffscreenTarget& operator=(OffscreenTarget&&) noexcept;
  ~OffscreenTarget();

  // The GL names (owned by the target: do not delete them) and the size.
  unsigned framebuffer() const;
  unsigned colour_texture() const;
  int width() const;
  int height() const;
  Format format() const;
  // The whole target as a DrawTarget.
  DrawTarget draw_target() const;

  // Clears the colour attachment to `value` (all four channels).
  void clear(float value = 0.0f);
  // Reads the colour attachment back as floats (an RGBA8 target as values / 255),
  // rows from the top. Restores the read framebuffer binding and pack state.
  Result<Image> read() const;

  struct Impl;

 private:
  explicit OffscreenTarget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A one-call render: a fresh OSMesa context, a renderer, a float target of the
// camera's size, readback. Output kLinear gives linear sRGB in cd m^-2 (what the
// reference renders); kToneMappedSrgb the encoded values in [0, 1] as floats.
Result<Image> render_sky_headless(const AtmosphereParams& params, const SkyView& view,
                                  const DrawOptions& options = {},
                                  const ColourSettings& colour = ColourSettings::spectral());

}  // namespace atmosphere
