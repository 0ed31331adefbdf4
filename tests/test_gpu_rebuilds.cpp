// What the renderer rebuilds from frame to frame (RenderReport): each table
// only when something it depends on changes, and then once. The transmittance
// table depends on the atmosphere; the sky-view table also on the sun and the
// camera's altitude; the aerial-perspective volume also on the whole view. A
// frame here is an engine's: draw() then composite() of the same view.
#include <gtest/gtest.h>

#include <string>

#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::composite_distance_scene;
using testing::make_view;
using testing::render_view;
using testing::shared_context;

// What one frame rebuilt, from the draw's and the composite's reports.
struct Frame {
  bool transmittance = false;
  bool sky_view = false;
  bool volume = false;
  bool program = false;
  RenderReport draw;
  RenderReport composite;
  std::string what() const {
    return "draw: " + draw.summary() + "\ncomposite: " + composite.summary();
  }
};

class GpuRebuilds : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
    ASSERT_TRUE(created.ok()) << created.message();
    renderer_.emplace(std::move(created).value());
    ASSERT_TRUE(renderer_->set_colour(ColourSettings::rgb()).ok());
    // The fast paths, whatever the defaults are, small.
    QualitySettings q;
    q.sky = SkyMethod::kSkyViewTable;
    q.sky_view_width = 32;
    q.sky_view_height = 32;
    q.aerial = AerialMethod::kVolume;
    q.aerial_volume_width = 8;
    q.aerial_volume_height = 8;
    q.aerial_volume_depth = 8;
    q.transmittance_width = 64;
    q.transmittance_height = 32;
    ASSERT_TRUE(renderer_->set_quality(q).ok());
    params_ = earth_preset();
    FogParams fog;
    fog.mode = FogMode::kExp;
    fog.density_per_m = 1e-4;
    fog.colour = glm::dvec3(500.0);
    params_.fog = fog;
    ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
    view_ = make_view(CameraModel::kPerspective, 16, 16, 100.0, 10.0, 30.0);
    frame();  // everything built once
  }

  Frame frame() {
    Frame f;
    EXPECT_TRUE(render_view(*renderer_, view_).ok());
    f.draw = renderer_->last_report();
    EXPECT_TRUE(composite_distance_scene(*renderer_, view_, 2000.0, glm::dvec3(1000.0)).ok());
    f.composite = renderer_->last_report();
    f.transmittance = f.draw.table_built || f.composite.table_built;
    f.sky_view = f.draw.sky_view_built || f.composite.sky_view_built;
    f.volume = f.draw.aerial_volume_built || f.composite.aerial_volume_built;
    f.program = f.draw.program_built || f.composite.program_built;
    EXPECT_TRUE(f.draw.sky_view_used) << f.what();
    EXPECT_TRUE(f.composite.aerial_volume_used) << f.what();
    return f;
  }

  std::optional<SkyRenderer> renderer_;
  AtmosphereParams params_;
  SkyView view_;
};

TEST_F(GpuRebuilds, TheSameFrameAgainRebuildsNothing) {
  const Frame f = frame();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.volume || f.program) << f.what();
  EXPECT_FALSE(f.draw.uniforms_uploaded || f.composite.uniforms_uploaded) << f.what();
}

TEST_F(GpuRebuilds, TurningTheCameraRebuildsOnlyTheVolume) {
  view_.camera.yaw_rad += radians(20.0);
  view_.camera.pitch_rad += radians(5.0);
  const Frame f = frame();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.program) << f.what();
  EXPECT_TRUE(f.volume) << f.what();
}

TEST_F(GpuRebuilds, MovingTheSunRebuildsTheSkyViewTableNotTheTransmittanceTable) {
  view_.sun_elevation_rad += radians(1.0);
  const Frame f = frame();
  EXPECT_FALSE(f.transmittance || f.program) << f.what();
  EXPECT_TRUE(f.sky_view && f.volume) << f.what();
  // The sun's azimuth alone moves nothing in the sky-view table (it is stored
  // relative to the sun), but the volume's view rays see the sun elsewhere.
  view_.sun_azimuth_rad += radians(40.0);
  const Frame g = frame();
  EXPECT_FALSE(g.transmittance || g.sky_view || g.program) << g.what();
  EXPECT_TRUE(g.volume) << g.what();
}

TEST_F(GpuRebuilds, ClimbingRebuildsTheSkyViewTable) {
  view_.altitude_m += 50.0;
  const Frame f = frame();
  EXPECT_FALSE(f.transmittance || f.program) << f.what();
  EXPECT_TRUE(f.sky_view && f.volume) << f.what();
}

TEST_F(GpuRebuilds, ChangingTheGlFogRebuildsNothing) {
  params_.fog->colour = glm::dvec3(200.0, 300.0, 400.0);
  ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
  Frame f = frame();
  EXPECT_TRUE(f.draw.uniforms_uploaded) << "the change did not reach the GPU\n" << f.what();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.volume || f.program) << f.what();
  params_.fog->density_per_m = 3e-4;
  ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
  f = frame();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.volume || f.program) << f.what();
}

TEST_F(GpuRebuilds, ChangingAnAtmosphereFieldRebuildsEachDependentTableOnce) {
  // The aerosols' asymmetry parameter: the phase function only, not the
  // transmittance.
  params_.mie->g = 0.7;
  ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
  Frame f = frame();
  EXPECT_FALSE(f.transmittance || f.program) << f.what();
  EXPECT_TRUE(f.sky_view && f.volume) << f.what();
  f = frame();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.volume) << f.what();

  // The air's density profile: every table.
  params_.rayleigh->density = DensityProfile::exponential(8500.0);
  ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
  f = frame();
  EXPECT_TRUE(f.transmittance && f.sky_view && f.volume) << f.what();
  EXPECT_FALSE(f.composite.table_built) << "the composite rebuilt the table again\n" << f.what();
  f = frame();
  EXPECT_FALSE(f.transmittance || f.sky_view || f.volume) << f.what();
}

TEST_F(GpuRebuilds, ACompositeWithoutEffectIsSkippedAndTheVariantsAreReported) {
  const Frame f = frame();
  EXPECT_NE(f.draw.sky_variant.find("sky-view table"), std::string::npos) << f.what();
  EXPECT_NE(f.composite.composite_variant.find("aerial-perspective volume"), std::string::npos)
      << f.what();
  params_.fog.reset();
  ASSERT_TRUE(renderer_->set_atmosphere(params_).ok());
  CompositeOptions none;
  none.aerial_perspective = false;
  ASSERT_TRUE(composite_distance_scene(*renderer_, view_, 2000.0, glm::dvec3(1000.0), none).ok());
  const RenderReport& r = renderer_->last_report();
  EXPECT_TRUE(r.composite_skipped && !r.composited) << r.summary();
}

}  // namespace
}  // namespace atmosphere
