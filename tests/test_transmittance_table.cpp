// The transmittance table: its lookup error against the double-precision optical
// depth (optical_depth.h) over a dense (r, mu) grid with grazing rays and the
// horizon, the rebuild-only-on-change cache, and the band layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "support/transmittance_error.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

// The bound of the issue: max relative error of T <= 1e-3 where T > 1e-4. It is
// met with margin by the default size: linear interpolation of tau errs by
// h^2 / 8 |tau''| per axis; the sweep in bench_transmittance_table shows the max
// falling with the size down to 512 x 256 (5.7e-4), where the quadrature (250
// intervals, 1/n^2) and the float rounding of the inputs take over.
constexpr double kMaxRelativeError = 1e-3;
constexpr double kMinTransmittance = 1e-4;

void report(const char* name, const testing::TableErrorStats& s) {
  std::printf(
      "%-28s max %.3e  mean %.3e  beyond-conditioning max %.3e  (%ld points, %ld on the "
      "horizon skipped; worst at h %.1f m, mu %.9f, %.0f nm, T %.3e)\n",
      name, s.max_relative, s.mean_relative, s.max_beyond_conditioning, s.count, s.skipped,
      s.worst_altitude_m, s.worst_mu, s.worst_wavelength_nm, s.worst_transmittance);
}

testing::TableErrorGrid grid(bool ground_rays) {
  testing::TableErrorGrid g;
  g.altitudes = 40;
  g.directions = 200;
  g.reference_samples = 2048;  // its own error is < 1e-6 in tau (1/n^2 from 512)
  g.min_transmittance = kMinTransmittance;
  g.ground_rays = ground_rays;
  g.sky_rays = !ground_rays;
  return g;
}

// `raw_bound`: whether the raw max of the rays to the top is bounded too (the
// earth preset); otherwise the bound applies beyond the float conditioning of the
// inputs (see transmittance_error.h), as for the rays to the ground.
void check_error(const AtmosphereParams& params, const std::vector<double>& wavelengths,
                 const char* name, bool raw_bound) {
  const Result<TransmittanceTable> table = build_transmittance_table(params, wavelengths);
  ASSERT_TRUE(table.ok()) << table.message();
  std::printf("%s: %d x %d x %d layers built in %.3f s\n", name, table->width, table->height,
              table->layers, table->build_seconds);
  // Rays that do not meet the ground: one lookup. Bounded directly.
  const testing::TableErrorStats sky = testing::measure_table_error(params, *table, grid(false));
  report("  rays to the top", sky);
  EXPECT_GT(sky.count, 5000);
  EXPECT_LE(sky.max_beyond_conditioning, kMaxRelativeError);
  if (raw_bound) {
    EXPECT_LE(sky.max_relative, kMaxRelativeError);
  }
  EXPECT_LE(sky.mean_relative, 1e-4);
  // Rays that meet the ground: the difference of two lookups of the reversed ray.
  // Just below the horizon T changes by ~0.5% per float ulp of mu (the ground
  // point's zenith cosine is sqrt of a cancelling difference), more than any
  // table can resolve from float inputs: there the bound applies beyond the
  // reference's own spread over the neighbouring floats.
  const testing::TableErrorStats ground = testing::measure_table_error(params, *table, grid(true));
  report("  rays to the ground", ground);
  EXPECT_GT(ground.count, 5000);
  EXPECT_LE(ground.max_beyond_conditioning, kMaxRelativeError);
  EXPECT_LE(ground.mean_relative, 1e-4);
}

TEST(TransmittanceTable, RgbLookupErrorIsBounded) {
  check_error(earth_preset(), rgb_wavelengths_nm(), "earth, RGB", true);
}

TEST(TransmittanceTable, SpectralLookupErrorIsBounded) {
  check_error(earth_preset(), uniform_wavelengths(48), "earth, 48 wavelengths", true);
}

TEST(TransmittanceTable, HazyLookupErrorIsBounded) {
  // 10x the aerosols: near the horizon T changes faster with mu than the float
  // inputs resolve (raw max 1.4e-3 at 940 m, 0.3 degrees above the horizon).
  check_error(earth_hazy_preset(), rgb_wavelengths_nm(), "earth-hazy, RGB", false);
}

TEST(TransmittanceTable, RgbLayout) {
  TransmittanceTableOptions o;
  o.width = 32;
  o.height = 8;
  const auto t = build_transmittance_table(earth_preset(), rgb_wavelengths_nm(), o);
  ASSERT_TRUE(t.ok()) << t.message();
  EXPECT_EQ(t->layers, 1);
  EXPECT_EQ(t->data.size(), 32u * 8u * 4u);
  for (size_t texel = 0; texel < 32 * 8; ++texel) {
    const float* p = t->data.data() + 4 * texel;
    EXPECT_EQ(p[3], 0.0f);  // lane 3 unused: tau 0, T 1
    // Rayleigh makes blue thicker than red (green carries the ozone Chappuis band).
    EXPECT_GE(p[2], p[0]);
    EXPECT_GE(p[0], 0.0f);
  }
}

TEST(TransmittanceTable, SpectralLayoutPacksFourWavelengthsPerLayer) {
  TransmittanceTableOptions o;
  o.width = 16;
  o.height = 8;
  const std::vector<double> wl = {400, 450, 500, 550, 600, 650};
  const auto t = build_transmittance_table(earth_preset(), wl, o);
  ASSERT_TRUE(t.ok()) << t.message();
  EXPECT_EQ(t->layers, 2);
  EXPECT_EQ(t->data.size(), 2u * 16u * 8u * 4u);
  // Wavelength i is channel i % 4 of layer i / 4: the same as a table of it alone.
  for (size_t i = 0; i < wl.size(); ++i) {
    const auto single = build_transmittance_table(earth_preset(), {wl[i]}, o);
    ASSERT_TRUE(single.ok());
    const float* layer = t->layer_data(static_cast<int>(i / 4));
    for (size_t texel = 0; texel < 16 * 8; ++texel) {
      ASSERT_EQ(layer[4 * texel + i % 4], single->data[4 * texel]) << i << " " << texel;
    }
  }
  // Unused lanes of the last layer: zero.
  for (size_t texel = 0; texel < 16 * 8; ++texel) {
    EXPECT_EQ(t->layer_data(1)[4 * texel + 2], 0.0f);
    EXPECT_EQ(t->layer_data(1)[4 * texel + 3], 0.0f);
  }
}

TEST(TransmittanceTable, ThreadCountDoesNotChangeTheTable) {
  TransmittanceTableOptions o;
  o.width = 64;
  o.height = 16;
  o.threads = 1;
  const auto one = build_transmittance_table(earth_preset(), rgb_wavelengths_nm(), o);
  o.threads = 3;
  const auto three = build_transmittance_table(earth_preset(), rgb_wavelengths_nm(), o);
  ASSERT_TRUE(one.ok() && three.ok());
  EXPECT_EQ(one->data, three->data);
}

TEST(TransmittanceTable, ReportsBadInput) {
  AtmosphereParams bad = earth_preset();
  bad.top_radius_m = bad.bottom_radius_m - 1.0;
  EXPECT_FALSE(build_transmittance_table(bad, rgb_wavelengths_nm()).ok());
  const auto empty = build_transmittance_table(earth_preset(), {});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.message().find("wavelengths_nm"), std::string::npos) << empty.message();
  TransmittanceTableOptions o;
  o.width = 1;
  const auto tiny = build_transmittance_table(earth_preset(), rgb_wavelengths_nm(), o);
  ASSERT_FALSE(tiny.ok());
  EXPECT_NE(tiny.message().find("width"), std::string::npos) << tiny.message();
}

TEST(TransmittanceTableCache, RebuildsOnlyWhenItsInputsChange) {
  TransmittanceTableCache cache;
  TransmittanceTableOptions o;
  o.width = 32;
  o.height = 8;
  AtmosphereParams p = earth_preset();
  std::vector<double> wl = rgb_wavelengths_nm();
  auto expect = [&](bool rebuilt, const char* what) {
    const auto got = cache.get(p, wl, o);
    ASSERT_TRUE(got.ok()) << got.message();
    EXPECT_EQ(got->rebuilt, rebuilt) << what;
    ASSERT_NE(got->table, nullptr);
  };
  expect(true, "first use");
  expect(false, "same parameters");
  // What the table does not depend on.
  p.solar_irradiance = p.solar_irradiance.scaled(2.0);
  expect(false, "solar irradiance");
  p.ground_albedo = SpectrumSpec::constant(0.3);
  expect(false, "ground albedo");
  p.mie->g = 0.7;
  expect(false, "Mie g");
  p.mie->phase_model = MiePhaseModel::kCornetteShanks;
  expect(false, "Mie phase model");
  p.sun_angular_radius_rad *= 2.0;
  expect(false, "sun size");
  p.mie->scattering_per_m = p.mie->scattering_per_m.scaled(0.9);  // same extinction
  expect(false, "Mie albedo");
  // What it does.
  p.rayleigh->density.scale_height_m = 8500.0;
  expect(true, "Rayleigh scale height");
  p.mie->extinction_per_m = p.mie->extinction_per_m.scaled(1.5);
  expect(true, "Mie extinction");
  p.ozone.reset();
  expect(true, "ozone removed");
  p.top_radius_m += 1000.0;
  expect(true, "top radius");
  wl = uniform_wavelengths(8);
  expect(true, "wavelengths");
  expect(false, "same again");
  o.width = 64;
  expect(true, "size");
  EXPECT_EQ(cache.builds(), 7);
  // An invalid atmosphere is an error, and the cached table is kept.
  AtmosphereParams bad = p;
  bad.bottom_radius_m = -1.0;
  EXPECT_FALSE(cache.get(bad, wl, o).ok());
  expect(false, "valid again");
}

}  // namespace
}  // namespace atmosphere
