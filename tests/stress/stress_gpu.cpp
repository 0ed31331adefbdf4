// The stress suite on the GPU (OSMesa): full frames at every corner of
// stress_corners.h, an equirect camera (every view direction, the horizon row
// included) from every camera altitude with the sun at the zenith, the
// horizon and the nadir (and more in the full suite): the sky pass and the
// composite (aerial perspective over a distance buffer), with the per-frame
// tables (sky view, aerial-perspective volume) and with the per-pixel march,
// with multiple scattering on and off. Every value read back must be finite
// and every colour non-negative in CIE XYZ (the spectra are non-negative and
// the colour-matching functions too; linear sRGB itself may leave the gamut,
// issue 11 item 8).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/renderer.h"
#include "stress/stress_corners.h"
#include "stress/stress_findings.h"
#include "stress/stress_scale.h"
#include "support/gpu_support.h"

namespace atmosphere::stress {
namespace {

using testing::composite_distance_scene;
using testing::render_view;
using testing::shared_context;

// One renderer per combination of methods and multiple scattering (each keeps
// its programs: switching multiple scattering rebuilds them), shared by the
// corners' tests. Small tables (gpu_support.h) keep the table builds of 19
// atmospheres and the per-frame tables of hundreds of views fast; the checks
// here are of finiteness and sign, which do not depend on the tables' size.
struct StressRenderer {
  std::string name;
  bool tables;  // sky-view table and aerial volume (else the per-pixel march)
  bool multiple_scattering;
  std::unique_ptr<SkyRenderer> renderer;
};

std::vector<StressRenderer>& renderers() {
  static std::vector<StressRenderer> all = [] {
    std::vector<StressRenderer> out;
    for (bool tables : {true, false}) {
      for (bool ms : {true, false}) {
        Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
        if (!created) {
          ADD_FAILURE() << created.message();
          continue;
        }
        QualitySettings q = testing::small_tables_quality();
        q.sky = tables ? SkyMethod::kSkyViewTable : SkyMethod::kMarch;
        q.aerial = tables ? AerialMethod::kVolume : AerialMethod::kMarch;
        EXPECT_TRUE(created->set_quality(q).ok());
        // One band of four wavelengths: the spectral mode's XYZ weights
        // (non-negative), at a GPU cost of one band per pixel.
        EXPECT_TRUE(created->set_colour(ColourSettings::spectral(4)).ok());
        out.push_back({std::string(tables ? "tables" : "march") + (ms ? "+ms" : "+single"), tables,
                       ms, std::make_unique<SkyRenderer>(std::move(created).value())});
      }
    }
    return out;
  }();
  return all;
}

// The sun elevations of every corner (deg): the zenith, the horizon, the
// nadir; the full suite adds just above and below the horizon.
std::vector<double> sun_elevations_deg() {
  if (!stress_scale().every_gpu_corner) return {90.0, 0.0, -90.0};
  return {90.0, 30.0, 2.0, 0.0, -2.0, -90.0};
}

std::vector<AltitudeCorner> frame_altitudes(const AtmosphereCorner& corner) {
  std::vector<AltitudeCorner> all = altitude_corners(corner);
  if (stress_scale().every_gpu_corner) return all;
  // The quick subset: the ground, the top boundary and the highest camera.
  return {all[0], all[2], all[5]};
}

// Checks every pixel of a frame: finite, and its linear sRGB non-negative as
// XYZ. The tolerance is float rounding of the sums that form it (a few ulps
// of each band's weighted terms), amplified by the colour matrices' condition
// (sRGB <-> XYZ, about 5): 1e-5 of the pixel's |X| + |Y| + |Z|, a derived
// allowance of ~170 float ulps.
void check_frame(const Image& image, const std::string& what, Findings& f) {
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4 p = image.at(x, y);
      const glm::dvec3 xyz = linear_srgb_to_xyz(glm::dvec3(p.r, p.g, p.b));
      const double tol = 1e-5 * (std::abs(xyz.x) + std::abs(xyz.y) + std::abs(xyz.z));
      const bool finite =
          std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a);
      f.check(finite && xyz.x >= -tol && xyz.y >= -tol && xyz.z >= -tol, [&] {
        std::ostringstream out;
        out.precision(7);
        out << what << " pixel (" << x << ", " << y << "): rgba (" << p.r << ", " << p.g << ", "
            << p.b << ", " << p.a << "), XYZ (" << xyz.x << ", " << xyz.y << ", " << xyz.z << ")";
        return out.str();
      });
    }
  }
}

// The frames of one corner, every renderer.
void check_corner(const AtmosphereCorner& corner, Findings& f, int& frames) {
  const AtmosphereParams params = make_params(corner);
  const StressScale& scale = stress_scale();
  for (StressRenderer& sr : renderers()) {
    SkyRenderer& renderer = *sr.renderer;
    const Status set = renderer.set_atmosphere(params);
    f.check(set.ok(), [&] { return corner.name + ": set_atmosphere: " + set.message(); });
    if (!set.ok()) continue;
    DrawOptions draw;
    draw.multiple_scattering = sr.multiple_scattering;
    CompositeOptions composite;
    composite.multiple_scattering = sr.multiple_scattering;
    for (const AltitudeCorner& alt : frame_altitudes(corner)) {
      for (double sun : sun_elevations_deg()) {
        const SkyView view = testing::make_view(CameraModel::kEquirect, scale.frame_width,
                                                scale.frame_height, alt.altitude_m, sun, 30.0);
        std::ostringstream what;
        what << corner.name << " " << sr.name << " camera " << alt.name << " (" << alt.altitude_m
             << " m) sun " << sun << " deg";
        const Result<Image> sky = render_view(renderer, view, draw);
        f.check(sky.ok(), [&] { return what.str() + " sky: " + sky.message(); });
        if (sky.ok()) check_frame(*sky, what.str() + " sky", f);
        // Scene points inside the atmosphere from every camera: the camera's
        // altitude plus half the atmosphere's thickness away.
        const double distance = alt.altitude_m + 0.5 * corner.thickness_m;
        const Result<Image> scene =
            composite_distance_scene(renderer, view, distance, glm::dvec3(100.0), composite);
        f.check(scene.ok(), [&] { return what.str() + " composite: " + scene.message(); });
        if (scene.ok()) {
          check_frame(*scene, what.str() + " composite at " + std::to_string(distance) + " m", f);
        }
        frames += 2;
      }
    }
  }
}

// One test for all corners: a test process compiles the renderers' programs
// once (about 17 s on llvmpipe for the four renderers), and every corner's
// frames then take a fraction of a second.
TEST(StressGpu, FramesAtEveryCornerFiniteNonNegative) {
  const auto start = std::chrono::steady_clock::now();
  Findings f;
  int frames = 0;
  int corners = 0;
  for (const AtmosphereCorner* corner : selected_corners()) {
    check_corner(*corner, f, frames);
    ++corners;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d corners, %d frames of %dx%d (%llu checks), %.1f s\n", corners, frames,
              stress_scale().frame_width, stress_scale().frame_height,
              static_cast<unsigned long long>(f.checks()), seconds);
  EXPECT_EQ(f.failures(), 0u) << f.report();
}

}  // namespace
}  // namespace atmosphere::stress
