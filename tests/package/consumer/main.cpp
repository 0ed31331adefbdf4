// A consumer of the installed package: prints the library's version (and fails
// when it differs from the headers'), validates the earth preset and traces one
// reference ray, which reads the embedded spectral tables (solar irradiance, CIE
// colour matching functions). With CONSUMER_HEADLESS it also creates an OSMesa
// context and writes and reads an EXR file (OpenEXR), in its working directory.
// Exit status: 0 pass, 1 a failed check (named on stderr).
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "atmosphere/colour.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/version.h"

#ifdef CONSUMER_HEADLESS
#include "atmosphere/headless.h"
#include "atmosphere/image_io.h"
#endif

namespace {

int fail(const char* what) {
  std::fprintf(stderr, "atmosphere_consumer: %s\n", what);
  return 1;
}

}  // namespace

int main() {
  const atmosphere::Version library = atmosphere::version();
  std::printf("atmosphere %s (headers %s)\n", library.string, ATMOSPHERE_VERSION_STRING);
  if (library.major != ATMOSPHERE_VERSION_MAJOR || library.minor != ATMOSPHERE_VERSION_MINOR ||
      library.patch != ATMOSPHERE_VERSION_PATCH) {
    return fail("the library's version differs from its headers'");
  }

  const atmosphere::AtmosphereParams earth = atmosphere::earth_preset();
  const atmosphere::Status valid = atmosphere::validate(earth);
  if (!valid.ok()) return fail(valid.message().c_str());

  // The zenith from 1 m above the ground, the sun 45 degrees up: a few
  // wavelengths and nodes are enough for a clear sky's colour.
  atmosphere::ReferenceOptions options;
  options.wavelengths_nm = atmosphere::uniform_wavelengths(8);
  options.view_samples = 32;
  options.shadow_samples = 16;
  options.threads = 1;
  const atmosphere::ReferenceIntegrator reference(earth, options);
  const glm::dvec3 camera(0.0, 0.0, earth.bottom_radius_m + 1.0);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(1.0, 0.0, 1.0));
  const atmosphere::RayResult ray = reference.trace(camera, glm::dvec3(0.0, 0.0, 1.0), sun);
  const glm::dvec3 srgb = atmosphere::xyz_to_linear_srgb(
      atmosphere::spectrum_to_xyz(reference.xyz_weights(), ray.radiance));
  std::printf("zenith sky, sun 45 degrees up: linear sRGB %.1f %.1f %.1f cd m^-2\n", srgb.r, srgb.g,
              srgb.b);
  if (!(std::isfinite(srgb.r) && std::isfinite(srgb.g) && std::isfinite(srgb.b))) {
    return fail("the zenith radiance is not finite");
  }
  // Rayleigh scattering (~ lambda^-4) makes a clear zenith sky blue.
  if (!(srgb.b > srgb.g && srgb.g > srgb.r && srgb.r > 0.0)) {
    return fail("the zenith sky is not blue (expected b > g > r > 0)");
  }
  for (double t : ray.transmittance) {
    if (!(t > 0.0 && t < 1.0)) return fail("a zenith transmittance is outside (0, 1)");
  }

#ifdef CONSUMER_HEADLESS
  atmosphere::Result<atmosphere::HeadlessContext> context = atmosphere::HeadlessContext::create();
  if (!context) return fail(context.message().c_str());
  std::printf("headless: %s\n", context.value().description().c_str());
  atmosphere::Image image(2, 1);
  image.at(0, 0) = glm::vec4(srgb.r, srgb.g, srgb.b, 1.0);
  image.at(1, 0) = glm::vec4(0.5f, 0.25f, 0.125f, 1.0f);
  const atmosphere::Status written = atmosphere::write_exr("consumer.exr", image);
  if (!written.ok()) return fail(written.message().c_str());
  const atmosphere::Result<atmosphere::Image> read = atmosphere::read_exr("consumer.exr");
  if (!read) return fail(read.message().c_str());
  if (read.value().pixels != image.pixels)
    return fail("consumer.exr does not read back as written");
#endif
  std::printf("atmosphere_consumer: ok\n");
  return 0;
}
