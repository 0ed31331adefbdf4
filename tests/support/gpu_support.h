// Helpers for the GPU tests: an OSMesa context per test binary, rendering a view
// into an offscreen float target and reading it back.
#pragma once

#include <glm/vec3.hpp>
#include <string>

#include "atmosphere/headless.h"
#include "atmosphere/image.h"
#include "atmosphere/quality.h"
#include "atmosphere/renderer.h"
#include "atmosphere/result.h"

namespace atmosphere::testing {

// A lazily created OSMesa context shared by the tests of one binary (made current
// on every call). Aborts the test binary with the error if there is none.
HeadlessContext& shared_context();

// Draws `view` with `renderer` into a fresh target of the camera's size (cleared
// to `clear_value`), reads it back.
Result<Image> render_view(SkyRenderer& renderer, const SkyView& view,
                          const DrawOptions& options = {}, float clear_value = 0.0f);

// The test scene through the public API, as an engine would composite it: the
// camera's image cleared to `colour` (linear sRGB, cd m^-2; alpha 1), every
// pixel's scene point at `distance_m` along its view ray (a GL_R32F distance
// texture), then renderer.composite(); read back: T colour + S per pixel.
Result<Image> composite_distance_scene(SkyRenderer& renderer, const SkyView& view,
                                       double distance_m, const glm::dvec3& colour,
                                       const CompositeOptions& options = {});
// The same in `context` (made current), with a renderer of that context.
Result<Image> composite_distance_scene(HeadlessContext& context, SkyRenderer& renderer,
                                       const SkyView& view, double distance_m,
                                       const glm::dvec3& colour,
                                       const CompositeOptions& options = {});

// The options of a draw and a composite with single scattering only: what the
// reference integrator computes (reference.h), for the tests that measure the
// renderer against it.
DrawOptions single_scattering_draw();
CompositeOptions single_scattering_composite();

// Small tables (sky view 32x16, transmittance 32x16, aerial volume 8^3,
// multiple scattering 8x4 iterated once), so that the tests that build every
// table many times stay fast; not for accuracy.
QualitySettings small_tables_quality();

// A view with the given camera model and size.
SkyView make_view(CameraModel model, int width, int height, double altitude_m,
                  double sun_elevation_deg, double sun_azimuth_deg = 0.0);

// Directory for test artefacts: the environment variable ATMOSPHERE_TEST_OUTPUT_DIR
// if set, else `fallback` (pass the ATMOSPHERE_TEST_OUTPUT_DIR compile definition);
// created on demand.
std::string test_output_dir(const std::string& fallback);

}  // namespace atmosphere::testing
