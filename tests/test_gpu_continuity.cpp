// No band, seam or pop: the default quality's fast paths (the sky-view table)
// hand over to the march where they miss the error targets (renderer.cpp,
// uses_sky_view: the sun below the camera's horizon, the camera in the top third
// of the atmosphere), and the handover must not show. Three sequences of frames
// at the library's default quality, each also drawn with the sky marched (the
// path the table is built with and falls back to):
//  - a camera climbing from the ground to 200 km in 1 km steps, sun 20 deg;
//  - the sun crossing the horizon in 0.25 deg steps, from the ground, 1 km and
//    10 km;
//  - the horizon at sunset, row by row.
// Bounds (the targets): the fast path's frame mean luminance within 1 %
// of the march's on every frame (the mean error target), so the step it adds
// at a switch is below 1 %; and each frame's step in mean luminance from its
// predecessor within twice the larger of its neighbours' steps plus that 1 %:
// a pop is a step its neighbours do not share. Per pixel, the p99 target
// (3 %) bounds each frame's p99 difference from the march, and every pixel of
// the horizon at sunset (a band is a row).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/image_compare.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

constexpr double kMeanTarget = 0.01;
constexpr double kP99Target = 0.03;

double luminance(const glm::vec4& p) { return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b; }

double mean_luminance(const Image& image) {
  double sum = 0.0;
  for (const glm::vec4& p : image.pixels) sum += luminance(p);
  return sum / static_cast<double>(image.pixels.size());
}

// The library's defaults, and the same with the sky marched.
struct Renderers {
  std::optional<SkyRenderer> fast;
  std::optional<SkyRenderer> march;
};

Renderers make_renderers() {
  Renderers r;
  for (auto* slot : {&r.fast, &r.march}) {
    Result<SkyRenderer> created = SkyRenderer::create(shared_context().loader());
    EXPECT_TRUE(created.ok()) << created.message();
    if (!created) return r;
    slot->emplace(std::move(created).value());
    EXPECT_TRUE((*slot)->set_atmosphere(earth_preset()).ok());
  }
  QualitySettings marched;
  marched.sky = SkyMethod::kMarch;
  EXPECT_TRUE(r.march->set_quality(marched).ok());
  return r;
}

struct Frame {
  double fast = 0.0;   // mean luminance, cd m^-2
  double march = 0.0;  // the same, sky marched
  double p99 = 0.0;    // p99 relative luminance difference per pixel, fast vs march
  bool table = false;  // the fast renderer used the sky-view table
};

Frame draw(Renderers& r, const SkyView& view) {
  Frame f;
  Result<Image> fast = render_view(*r.fast, view);
  Result<Image> march = render_view(*r.march, view);
  EXPECT_TRUE(fast.ok() && march.ok());
  if (!fast || !march) return f;
  f.fast = mean_luminance(*fast);
  f.march = mean_luminance(*march);
  f.p99 = compare_images(*fast, *march).p99_relative_luminance_error;
  f.table = r.fast->last_report().sky_view_used;
  return f;
}

// Checks a sequence of frames (labels name them in messages); returns how
// often the fast renderer switched between the table and the march.
int check_sequence(const std::vector<Frame>& frames, const std::vector<double>& labels,
                   const char* what) {
  int switches = 0;
  double worst_ratio = 0.0;
  double worst_p99 = 0.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const double ratio = std::abs(frames[i].fast / frames[i].march - 1.0);
    worst_ratio = std::max(worst_ratio, ratio);
    EXPECT_LE(ratio, kMeanTarget) << what << " " << labels[i] << ": the fast path's mean "
                                  << frames[i].fast << " vs the march's " << frames[i].march;
    EXPECT_LE(frames[i].p99, kP99Target) << what << " " << labels[i];
    worst_p99 = std::max(worst_p99, frames[i].p99);
    if (i > 0 && frames[i].table != frames[i - 1].table) ++switches;
  }
  // Steps in log mean luminance (relative steps).
  std::vector<double> step(frames.size(), 0.0);
  for (size_t i = 1; i < frames.size(); ++i) {
    step[i] = std::log(frames[i].fast / frames[i - 1].fast);
  }
  for (size_t i = 2; i + 1 < frames.size(); ++i) {
    const double trend = std::max(std::abs(step[i - 1]), std::abs(step[i + 1]));
    EXPECT_LE(std::abs(step[i]), 2.0 * trend + kMeanTarget)
        << what << " " << labels[i] << ": a step of " << step[i] << " between neighbours' "
        << step[i - 1] << " and " << step[i + 1];
  }
  std::printf("%s: %d switches, worst |fast / march - 1| = %.3f%%, worst p99 per pixel %.3f%%\n",
              what, switches, 100.0 * worst_ratio, 100.0 * worst_p99);
  return switches;
}

TEST(GpuContinuity, CameraClimbingToSpaceHasNoPop) {
  Renderers r = make_renderers();
  ASSERT_TRUE(r.fast && r.march);
  std::vector<Frame> frames;
  std::vector<double> altitudes_km;
  for (int km = 0; km <= 200; ++km) {
    // From the ground the first step is 1 m, then 1 km steps.
    const double altitude = km == 0 ? 1.0 : 1000.0 * km;
    frames.push_back(draw(r, make_view(CameraModel::kEquirect, 48, 24, altitude, 20.0)));
    altitudes_km.push_back(altitude / 1000.0);
  }
  // The table up to 40 km, the march above: one switch on the way up.
  EXPECT_EQ(check_sequence(frames, altitudes_km, "climb, km"), 1);
  EXPECT_TRUE(frames.front().table);
  EXPECT_FALSE(frames.back().table);
}

TEST(GpuContinuity, SunCrossingTheHorizonHasNoPop) {
  Renderers r = make_renderers();
  ASSERT_TRUE(r.fast && r.march);
  for (double altitude : {1.0, 1000.0, 10000.0}) {
    std::vector<Frame> frames;
    std::vector<double> elevations;
    for (int k = 0; k <= 40; ++k) {
      const double elevation = 4.0 - 0.25 * k;  // 4 deg down to -6 deg
      frames.push_back(draw(r, make_view(CameraModel::kFisheye, 32, 32, altitude, elevation)));
      elevations.push_back(elevation);
    }
    char what[64];
    std::snprintf(what, sizeof what, "sunset from %.0f m, sun deg", altitude);
    EXPECT_EQ(check_sequence(frames, elevations, what), 1);
    EXPECT_TRUE(frames.front().table) << what;
    EXPECT_FALSE(frames.back().table) << what;
  }
}

TEST(GpuContinuity, HorizonAtSunsetHasNoBand) {
  Renderers r = make_renderers();
  ASSERT_TRUE(r.fast && r.march);
  for (double altitude : {1.0, 1000.0, 10000.0}) {
    // 0.5 deg rows from 10 deg below the horizon to 10 deg above, looking at
    // the sun 1 deg up and away from it.
    for (double yaw : {0.0, 180.0}) {
      SkyView view = make_view(CameraModel::kPerspective, 48, 40, altitude, 1.0);
      view.camera.yaw_rad = radians(yaw);
      view.camera.pitch_rad = 0.0;
      view.camera.fov_rad = radians(24.0);
      Result<Image> fast = render_view(*r.fast, view);
      Result<Image> march = render_view(*r.march, view);
      ASSERT_TRUE(fast.ok() && march.ok());
      ASSERT_TRUE(r.fast->last_report().sky_view_used);
      double worst = 0.0;
      for (int y = 0; y < fast->height; ++y) {
        for (int x = 0; x < fast->width; ++x) {
          const double m = luminance(march->at(x, y));
          if (m <= 0.0) continue;
          const double e = std::abs(luminance(fast->at(x, y)) / m - 1.0);
          worst = std::max(worst, e);
          EXPECT_LE(e, kP99Target)
              << "altitude " << altitude << " m, yaw " << yaw << ", row " << y << ", column " << x;
        }
      }
      std::printf("horizon at sunset from %.0f m, yaw %.0f: worst pixel %.3f%%\n", altitude, yaw,
                  100.0 * worst);
    }
  }
}

}  // namespace
}  // namespace atmosphere
