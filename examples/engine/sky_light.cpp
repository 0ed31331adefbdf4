#include "sky_light.h"

#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/spherical_harmonics.h"
#include "gl_objects.h"

namespace example_engine {

using atmosphere::Error;
using atmosphere::Result;

namespace {

// Bands 0-2 of spherical harmonics need only a coarse map: 64x32 texels of
// 5.6 degrees.
constexpr int kMapWidth = 64;
constexpr int kMapHeight = 32;

}  // namespace

Result<glm::dvec3> sky_irradiance_up(const Gl& gl, atmosphere::SkyRenderer& renderer,
                                     double altitude_m, double sun_elevation_rad) {
  Result<GlName> texture = make_texture(gl, GL_RGBA32F, GL_RGBA, GL_FLOAT, kMapWidth, kMapHeight);
  if (!texture) return Error{"the sky's environment map: " + texture.message()};
  Result<GlName> framebuffer = make_framebuffer(gl, texture->get(), 0);
  if (!framebuffer) return Error{"the sky's environment map: " + framebuffer.message()};

  // The module's own camera models (camera.h) draw whole-sky views; its world
  // frame is +z up, so only the sun's elevation matters for a horizontal
  // surface.
  atmosphere::SkyView view;
  view.camera.model = atmosphere::CameraModel::kEquirect;
  view.camera.width = kMapWidth;
  view.camera.height = kMapHeight;
  view.altitude_m = altitude_m;
  view.sun_elevation_rad = sun_elevation_rad;
  atmosphere::DrawOptions options;
  options.sun_disk = false;
  if (atmosphere::Status s =
          renderer.draw(view, {framebuffer->get(), {0, 0, kMapWidth, kMapHeight}}, options);
      !s) {
    return Error{"drawing the sky's environment map: " + s.message()};
  }

  std::vector<glm::vec4> rows(static_cast<size_t>(kMapWidth) * kMapHeight);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer->get());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, kMapWidth, kMapHeight, GL_RGBA, GL_FLOAT, rows.data());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  atmosphere::Image image(kMapWidth, kMapHeight);  // rows from the top; GL's from the bottom
  for (int y = 0; y < kMapHeight; ++y) {
    for (int x = 0; x < kMapWidth; ++x) {
      image.at(x, y) = rows[static_cast<size_t>(kMapHeight - 1 - y) * kMapWidth + x];
    }
  }
  Result<atmosphere::ShCoefficients> radiance =
      atmosphere::project_environment_map(image, view.camera, atmosphere::ShFrame::kWorld);
  if (!radiance) return Error{"projecting the sky's environment map: " + radiance.message()};
  return atmosphere::evaluate_sh(atmosphere::sh_irradiance_from_radiance(*radiance),
                                 glm::dvec3(0.0, 0.0, 1.0));
}

}  // namespace example_engine
