// atmosphere-demo's settings and keys (demo/atmosphere_demo/demo_settings.h,
// controls.h), without a window: the fog menu is the fog preset files, the
// density factor acts on each fog mode as documented, every key keeps the
// settings inside their ranges, the choices cycle through every value, the
// drag turns the view by the angle under the pointer, and a bad value is
// reported with the flag's name.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "atmosphere/fog.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/units.h"
#include "controls.h"
#include "demo_settings.h"

namespace {

namespace fs = std::filesystem;
using namespace atmosphere_demo;  // NOLINT

const std::string kFogDir = std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog";

std::vector<std::string> fog_files() {
  std::vector<std::string> stems;
  for (const auto& e : fs::directory_iterator(kFogDir)) {
    if (e.path().extension() == ".json") stems.push_back(e.path().stem().string());
  }
  std::sort(stems.begin(), stems.end());
  return stems;
}

atmosphere::FogParams fog(const std::string& name, double scale) {
  auto f = fog_for(name, scale, std::nullopt);
  EXPECT_TRUE(f.ok()) << name << ": " << (f.ok() ? "" : f.message());
  EXPECT_TRUE(f.ok() && f->has_value()) << name;
  return f.ok() && f->has_value() ? **f : atmosphere::FogParams{};
}

TEST(DemoSettings, FogMenuIsNoneAtmosphereAndThePresetFiles) {
  std::vector<std::string> expected{kNoFog, kAtmosphereFog};
  for (const std::string& stem : fog_files()) expected.push_back(stem);
  EXPECT_EQ(fog_choice_names(), expected);
  EXPECT_GE(expected.size(), 7u);  // exp, exp2, height-fog, homogeneous-fog, linear
  // Each embedded preset is the file as load_fog_file reads it.
  for (const std::string& stem : fog_files()) {
    const auto file = atmosphere::load_fog_file(kFogDir + "/" + stem + ".json");
    ASSERT_TRUE(file.ok()) << file.message();
    const atmosphere::FogParams embedded = fog(stem, 1.0);
    EXPECT_EQ(embedded.mode, file->mode) << stem;
    EXPECT_EQ(embedded.density_per_m, file->density_per_m) << stem;
    EXPECT_EQ(embedded.start_m, file->start_m) << stem;
    EXPECT_EQ(embedded.end_m, file->end_m) << stem;
    EXPECT_EQ(embedded.colour, file->colour) << stem;
    EXPECT_EQ(atmosphere::fog_max_extinction_per_m(embedded),
              atmosphere::fog_max_extinction_per_m(*file))
        << stem;
    EXPECT_EQ(embedded.g, file->g) << stem;
  }
}

TEST(DemoSettings, DensityFactorActsOnEachFogMode) {
  const double k = 3.0;
  for (const char* name : {"exp", "exp2"}) {
    EXPECT_DOUBLE_EQ(fog(name, k).density_per_m, k * fog(name, 1.0).density_per_m) << name;
  }
  // A denser linear fog: the same ramp over distances k times shorter.
  EXPECT_DOUBLE_EQ(fog("linear", k).start_m, fog("linear", 1.0).start_m / k);
  EXPECT_DOUBLE_EQ(fog("linear", k).end_m, fog("linear", 1.0).end_m / k);
  for (const char* name : {"height-fog", "homogeneous-fog"}) {
    const atmosphere::FogParams one = fog(name, 1.0);
    ASSERT_EQ(one.mode, atmosphere::FogMode::kMedium) << name;
    EXPECT_DOUBLE_EQ(atmosphere::fog_max_extinction_per_m(fog(name, k)),
                     k * atmosphere::fog_max_extinction_per_m(one))
        << name;
  }
}

TEST(DemoSettings, NoneRemovesTheFogAndAtmosphereKeepsTheFilesOwn) {
  const atmosphere::FogParams own = fog("exp", 1.0);
  auto none = fog_for(kNoFog, 2.0, own);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  auto kept = fog_for(kAtmosphereFog, 2.0, own);
  ASSERT_TRUE(kept.ok() && kept->has_value());
  EXPECT_DOUBLE_EQ((*kept)->density_per_m, 2.0 * own.density_per_m);
  auto absent = fog_for(kAtmosphereFog, 2.0, std::nullopt);
  ASSERT_TRUE(absent.ok());
  EXPECT_FALSE(absent->has_value());
  auto unknown = fog_for("smog", 1.0, std::nullopt);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("'smog'"), std::string::npos) << unknown.message();
  EXPECT_NE(unknown.message().find("height-fog"), std::string::npos) << unknown.message();
}

TEST(DemoSettings, AtmosphereIsThePresetWithTheChosenFog) {
  DemoSettings s;
  s.fog = "exp2";
  s.fog_density_scale = 0.5;
  const AtmosphereEntry entry{"earth-hazy", atmosphere::earth_hazy_preset()};
  const auto params = atmosphere_for(s, entry);
  ASSERT_TRUE(params.ok()) << params.message();
  ASSERT_TRUE(params->fog.has_value());
  EXPECT_EQ(params->fog->mode, atmosphere::FogMode::kExp2);
  EXPECT_DOUBLE_EQ(params->fog->density_per_m, 0.5 * fog("exp2", 1.0).density_per_m);
  EXPECT_EQ(params->mie->scattering_per_m.value, entry.params.mie->scattering_per_m.value);
  EXPECT_EQ(params->bottom_radius_m, entry.params.bottom_radius_m);
}

TEST(DemoSettings, ViewIsThePerspectiveCameraOfTheSettings) {
  DemoSettings s;
  s.fov_deg = 60;
  s.yaw_deg = 90;
  s.pitch_deg = -10;
  s.sun_elevation_deg = 45;
  s.sun_azimuth_deg = 270;
  s.altitude_m = 500;
  const atmosphere::SkyView v = sky_view_for(s, 320, 180);
  EXPECT_EQ(v.camera.model, atmosphere::CameraModel::kPerspective);
  EXPECT_EQ(v.camera.width, 320);
  EXPECT_EQ(v.camera.height, 180);
  EXPECT_DOUBLE_EQ(v.camera.fov_rad, atmosphere::radians(60));
  EXPECT_DOUBLE_EQ(v.camera.yaw_rad, atmosphere::radians(90));
  EXPECT_DOUBLE_EQ(v.camera.pitch_rad, atmosphere::radians(-10));
  EXPECT_DOUBLE_EQ(v.sun_elevation_rad, atmosphere::radians(45));
  EXPECT_DOUBLE_EQ(v.sun_azimuth_rad, atmosphere::radians(270));
  EXPECT_EQ(v.altitude_m, 500);
}

TEST(DemoSettings, BadValuesNameTheirFlag) {
  struct Case {
    void (*set)(DemoSettings&);
    const char* flag;
  };
  const Case cases[] = {
      {[](DemoSettings& s) { s.sun_elevation_deg = 91; }, "--sun-elevation"},
      {[](DemoSettings& s) { s.sun_azimuth_deg = NAN; }, "--sun-azimuth"},
      {[](DemoSettings& s) { s.pitch_deg = -90; }, "--pitch"},
      {[](DemoSettings& s) { s.fov_deg = 170; }, "--fov"},
      {[](DemoSettings& s) { s.altitude_m = 0; }, "--altitude"},
      {[](DemoSettings& s) { s.altitude_m = 2e6; }, "--altitude"},
      {[](DemoSettings& s) { s.fog_density_scale = 0; }, "--fog-density"},
      {[](DemoSettings& s) { s.exposure = -1; }, "--exposure"},
      {[](DemoSettings& s) { s.fog = "smog"; }, "--fog"},
      {[](DemoSettings& s) { s.quality = "best"; }, "--quality"},
  };
  EXPECT_TRUE(check_settings(DemoSettings{}).ok());
  for (const Case& c : cases) {
    DemoSettings s;
    c.set(s);
    const atmosphere::Status status = check_settings(s);
    ASSERT_FALSE(status.ok()) << c.flag;
    EXPECT_EQ(status.message().rfind(std::string(c.flag) + ": ", 0), 0u) << status.message();
    EXPECT_NE(status.message().find("valid"), std::string::npos) << status.message();
  }
}

constexpr int kAtmospheres = 3;

DemoAction press(DemoSettings& s, int key, int mods = 0) {
  return apply_key(key, mods, s, kAtmospheres);
}

TEST(DemoControls, KeysKeepEverySettingInItsRange) {
  DemoSettings s;
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_PAGE_UP);
  EXPECT_EQ(s.altitude_m, kMaxAltitudeM);
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_PAGE_DOWN);
  EXPECT_EQ(s.altitude_m, kMinAltitudeM);
  press(s, GLFW_KEY_HOME);
  EXPECT_EQ(s.altitude_m, DemoSettings{}.altitude_m);
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_UP);
  EXPECT_EQ(s.sun_elevation_deg, 90.0);
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_DOWN);
  EXPECT_EQ(s.sun_elevation_deg, -90.0);
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_RIGHT_BRACKET);
  EXPECT_EQ(s.fog_density_scale, kMaxFogDensityScale);
  for (int i = 0; i < 100; ++i) press(s, GLFW_KEY_MINUS);
  EXPECT_EQ(s.exposure, kMinExposure);
  for (int i = 0; i < 200; ++i) press(s, GLFW_KEY_KP_ADD);
  EXPECT_EQ(s.exposure, kMaxExposure);
  EXPECT_TRUE(check_settings(s).ok());
}

TEST(DemoControls, SunKeysStepAndWrap) {
  DemoSettings s;
  s.sun_azimuth_deg = 0;
  s.sun_elevation_deg = 30;
  press(s, GLFW_KEY_LEFT);
  EXPECT_DOUBLE_EQ(s.sun_azimuth_deg, 355.0);
  press(s, GLFW_KEY_RIGHT, GLFW_MOD_SHIFT);
  EXPECT_DOUBLE_EQ(s.sun_azimuth_deg, 356.0);
  for (int i = 0; i < 4; ++i) press(s, GLFW_KEY_RIGHT, GLFW_MOD_SHIFT);
  EXPECT_DOUBLE_EQ(s.sun_azimuth_deg, 0.0);
  press(s, GLFW_KEY_UP, GLFW_MOD_SHIFT);
  EXPECT_DOUBLE_EQ(s.sun_elevation_deg, 31.0);
  press(s, GLFW_KEY_DOWN);
  EXPECT_DOUBLE_EQ(s.sun_elevation_deg, 26.0);
}

TEST(DemoControls, ChoiceKeysCycleThroughEveryValue) {
  DemoSettings s;
  const std::vector<std::string> fogs = fog_choice_names();
  std::set<std::string> seen;
  for (size_t i = 0; i < fogs.size(); ++i) {
    seen.insert(s.fog);
    press(s, GLFW_KEY_F);
  }
  EXPECT_EQ(s.fog, DemoSettings{}.fog);
  EXPECT_EQ(seen.size(), fogs.size());
  press(s, GLFW_KEY_F, GLFW_MOD_SHIFT);
  EXPECT_EQ(s.fog, fogs.back());

  const std::vector<std::string> qualities = atmosphere::quality_preset_names();
  seen.clear();
  for (size_t i = 0; i < qualities.size(); ++i) {
    seen.insert(s.quality);
    press(s, GLFW_KEY_Q);
  }
  EXPECT_EQ(s.quality, DemoSettings{}.quality);
  EXPECT_EQ(seen.size(), qualities.size());

  std::set<int> atmospheres;
  for (int i = 0; i < kAtmospheres; ++i) {
    atmospheres.insert(s.atmosphere);
    press(s, GLFW_KEY_A);
  }
  EXPECT_EQ(s.atmosphere, 0);
  EXPECT_EQ(atmospheres.size(), static_cast<size_t>(kAtmospheres));
  press(s, GLFW_KEY_A, GLFW_MOD_SHIFT);
  EXPECT_EQ(s.atmosphere, kAtmospheres - 1);

  const bool ms = s.multiple_scattering;
  press(s, GLFW_KEY_M);
  EXPECT_EQ(s.multiple_scattering, !ms);
  const bool ui = s.ui;
  press(s, GLFW_KEY_H);
  EXPECT_EQ(s.ui, !ui);
  press(s, GLFW_KEY_F1);
  EXPECT_EQ(s.ui, ui);
}

TEST(DemoControls, ActionKeys) {
  DemoSettings s;
  EXPECT_EQ(press(s, GLFW_KEY_F12), DemoAction::kScreenshot);
  EXPECT_EQ(press(s, GLFW_KEY_P), DemoAction::kScreenshot);
  EXPECT_EQ(press(s, GLFW_KEY_F12, GLFW_MOD_SHIFT), DemoAction::kScreenshotWithUi);
  EXPECT_EQ(press(s, GLFW_KEY_R), DemoAction::kReset);
  EXPECT_EQ(press(s, GLFW_KEY_ESCAPE), DemoAction::kQuit);
  // A key without a binding changes nothing.
  const DemoSettings before = s;
  EXPECT_EQ(press(s, GLFW_KEY_Z), DemoAction::kNone);
  EXPECT_EQ(s.altitude_m, before.altitude_m);
  EXPECT_EQ(s.fog, before.fog);
  EXPECT_EQ(s.exposure, before.exposure);
}

TEST(DemoControls, HelpLineNamesTheControls) {
  const std::string help = help_line();
  for (const char* part : {"drag", "wheel", "arrows: sun", "altitude", "F: fog", "fog density",
                           "exposure", "Q: quality", "M: multiple scattering", "A: atmosphere",
                           "H: panel", "F12/P: screenshot", "R: reset", "Esc: quit"}) {
    EXPECT_NE(help.find(part), std::string::npos) << part << " not in: " << help;
  }
}

TEST(DemoControls, DragTurnsTheViewByTheAngleUnderThePointer) {
  DemoSettings s;
  s.fov_deg = 90;
  s.yaw_deg = 10;
  s.pitch_deg = 0;
  const int width = 640;
  const double focal_px = 0.5 * width / std::tan(atmosphere::radians(45));  // 320 px
  // The scene follows the pointer: a drag to the right turns the view left
  // (yaw grows counter-clockwise), a drag down turns it up.
  apply_drag(focal_px * std::tan(atmosphere::radians(20)), 0.0, width, s);
  EXPECT_NEAR(s.yaw_deg, 30.0, 1e-9);
  apply_drag(0.0, focal_px * std::tan(atmosphere::radians(15)), width, s);
  EXPECT_NEAR(s.pitch_deg, 15.0, 1e-9);
  apply_drag(0.0, 1e6, width, s);
  EXPECT_EQ(s.pitch_deg, kMaxPitchDeg);
  apply_drag(-focal_px * std::tan(atmosphere::radians(40)), 0.0, width, s);
  EXPECT_NEAR(s.yaw_deg, 350.0, 1e-9);  // wrapped to [0, 360)
}

TEST(DemoControls, WheelZoomsWithinTheFieldOfViewRange) {
  DemoSettings s;
  s.fov_deg = 90;
  apply_scroll(1.0, s);
  EXPECT_DOUBLE_EQ(s.fov_deg, 81.0);
  apply_scroll(-1.0, s);
  EXPECT_DOUBLE_EQ(s.fov_deg, 90.0);
  apply_scroll(100.0, s);
  EXPECT_EQ(s.fov_deg, kMinFovDeg);
  apply_scroll(-100.0, s);
  EXPECT_EQ(s.fov_deg, kMaxFovDeg);
}

}  // namespace
