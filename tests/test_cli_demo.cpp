// atmosphere-demo, run as a user runs it: a scripted run under Xvfb (xvfb-run, a
// real GLX window on Mesa's llvmpipe) writes a screenshot that is a plausible
// sky, not a black or uniform image: at a high sun brighter toward the horizon
// than near the zenith and bluer near the zenith, and the sun's disk where the
// demo's own camera matrices (scene_camera.h) put the sun. The panel is in a
// screenshot only when asked for. A bad flag exits 2 naming the flag and what
// is valid; no display exits 1 with a message that says how to run headless.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/units.h"
#include "demo_scene.h"
#include "scene_camera.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere::radians;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_DEMO_EXE;
// Small and quick on llvmpipe: a few frames at 320x180 with the fast preset.
constexpr int kWidth = 320;
constexpr int kHeight = 180;
const std::string kScripted = " --frames 3 --size 320x180 --quality fast --no-ui";

// The perspective camera of a run's flags, as the demo builds it
// (demo_settings.h: sky_view_for).
atmosphere::SkyView view_of(double fov_deg, double yaw_deg, double pitch_deg, double sun_el_deg,
                            double sun_az_deg) {
  atmosphere::SkyView v;
  v.camera.model = atmosphere::CameraModel::kPerspective;
  v.camera.width = kWidth;
  v.camera.height = kHeight;
  v.camera.fov_rad = radians(fov_deg);
  v.camera.yaw_rad = radians(yaw_deg);
  v.camera.pitch_rad = radians(pitch_deg);
  v.altitude_m = 1.7;
  v.sun_elevation_rad = radians(sun_el_deg);
  v.sun_azimuth_rad = radians(sun_az_deg);
  return v;
}

// An 8-bit PNG pixel back to linear radiance (cd m^-2) through the inverse of
// the sRGB curve and of the tone map 1 - exp(-exposure L); saturated values
// (the curve's last code) come back as the largest finite value they can mean.
glm::dvec3 radiance(const std::uint8_t* p, double exposure) {
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double v = std::min(p[c], std::uint8_t{254}) / 255.0;
    const double mapped = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    out[c] = -std::log(1.0 - mapped) / exposure;
  }
  return out;
}

class CliDemo : public atmosphere_test::CliTest {
 protected:
  CliDemo()
      : CliTest(kExe, "cli_demo", "atmosphere-demo is not built (needs GLFW and Dear ImGui)") {}

  // The demo in a fresh virtual X server of the window's size.
  CommandResult run_on_xvfb(const std::string& args) {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
      ADD_FAILURE() << "xvfb-run is not installed (Debian: xvfb xauth; scripts/setup.sh)";
      return {};
    }
    return run_tool(args, "xvfb-run -a -s '-screen 0 " + std::to_string(kWidth) + "x" +
                              std::to_string(kHeight) + "x24' ");
  }

  atmosphere::Srgb8Image screenshot(const std::string& args, const std::string& name) {
    const CommandResult r = run_on_xvfb(kScripted + args + " --screenshot " + out(name));
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
    auto image = atmosphere::read_png(out(name), 3);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.message());
    if (!image) return {};
    EXPECT_EQ(image->width, kWidth);
    EXPECT_EQ(image->height, kHeight);
    return *image;
  }
};

TEST_F(CliDemo, HighSunSkyIsBrighterAtTheHorizonAndBluerAtTheZenith) {
  // Facing away from the sun (70 degrees up behind the camera) and away from the
  // scene's objects (all within 45 degrees of yaw 0): a 120-degree view pitched
  // 45 degrees up sees the sky from just above the horizon to near the zenith.
  const double exposure = 1e-4;  // cd^-1 m^2: the noon sky far from saturating
  const atmosphere::Srgb8Image image =
      screenshot(" --fov 120 --yaw 180 --pitch 45 --sun-elevation 70 --sun-azimuth 0 --exposure " +
                     std::to_string(exposure),
                 "noon.png");
  ASSERT_EQ(image.width, kWidth);
  const atmosphere::SkyView view = view_of(120, 180, 45, 70, 0);
  glm::dvec3 horizon(0.0), zenith(0.0), all(0.0), all_squared(0.0);
  int horizon_n = 0, zenith_n = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::dvec3 d = *atmosphere::view_direction(view.camera, x + 0.5, y + 0.5);
      const double elevation_deg = atmosphere::degrees(std::asin(d.z));
      const glm::dvec3 l = radiance(image.at(x, y), exposure);
      all += l;
      all_squared += l * l;
      if (elevation_deg > 2.0 && elevation_deg < 10.0) {
        horizon += l;
        ++horizon_n;
      } else if (elevation_deg > 75.0) {
        zenith += l;
        ++zenith_n;
      }
    }
  }
  ASSERT_GT(horizon_n, 100);
  ASSERT_GT(zenith_n, 100);
  horizon /= horizon_n;
  zenith /= zenith_n;
  const double n = double(kWidth) * kHeight;
  const glm::dvec3 mean = all / n;
  const glm::dvec3 spread = glm::sqrt(glm::max(all_squared / n - mean * mean, glm::dvec3(0.0)));
  // Not black, not uniform: a daylight sky is thousands of cd m^-2 and varies.
  EXPECT_GT(mean.g, 1000.0) << "mean green " << mean.g << " cd m^-2";
  EXPECT_GT(spread.g, 0.05 * mean.g) << "the image is (nearly) uniform";
  const double horizon_y = atmosphere::luminance_of_linear_srgb(horizon);
  const double zenith_y = atmosphere::luminance_of_linear_srgb(zenith);
  EXPECT_GT(horizon_y, zenith_y) << "horizon " << horizon_y << " zenith " << zenith_y;
  const double horizon_blue = horizon.b / horizon.r;
  const double zenith_blue = zenith.b / zenith.r;
  EXPECT_GT(zenith_blue, horizon_blue)
      << "blue/red: zenith " << zenith_blue << " horizon " << horizon_blue;
}

TEST_F(CliDemo, SunDiskIsWhereTheCameraMatricesPutTheSun) {
  // The sun 16 degrees up, off the view's centre; at the lowest exposure only
  // the disk (~1e9 cd m^-2) saturates, the sky around it (< 1e7) does not.
  const double fov = 40, yaw = 180, pitch = 12, sun_el = 16, sun_az = 188;
  const atmosphere::Srgb8Image image = screenshot(
      " --fov 40 --yaw 180 --pitch 12 --sun-elevation 16 --sun-azimuth 188 --exposure 1e-7",
      "sun.png");
  ASSERT_EQ(image.width, kWidth);

  // The sun's direction through the demo's own view and projection matrices.
  const atmosphere::SkyView view = view_of(fov, yaw, pitch, sun_el, sun_az);
  const atmosphere::SceneView scene =
      atmosphere_render::perspective_scene_view(view, atmosphere::DepthConvention::kStandard);
  // A direction to its pixel position (x from the left, y from the top edge, px).
  auto project = [&](const glm::dvec3& d) {
    const glm::dvec4 clip = scene.projection * scene.view * glm::dvec4(d, 0.0);
    EXPECT_GT(clip.w, 0.0);
    return glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * kWidth,
                      (1.0 - clip.y / clip.w) * 0.5 * kHeight);
  };
  const glm::dvec3 sun = scene.sun_direction;
  const glm::dvec2 sun_px = project(sun);
  ASSERT_GT(sun_px.x, 0.0);
  ASSERT_LT(sun_px.x, kWidth);
  ASSERT_GT(sun_px.y, 0.0);
  ASSERT_LT(sun_px.y, kHeight);
  // The disk's radius in pixels where it is: the farthest projected point of
  // its rim (a pinhole stretches a disk away from the image's centre).
  const double angular_radius = atmosphere::earth_preset().sun_angular_radius_rad;
  const glm::dvec3 u = glm::normalize(glm::cross(sun, glm::dvec3(0.0, 0.0, 1.0)));
  const glm::dvec3 v = glm::cross(sun, u);
  double disk_px = 0.0;
  for (int k = 0; k < 360; ++k) {
    const double phi = radians(k);
    const glm::dvec3 rim = std::cos(angular_radius) * sun +
                           std::sin(angular_radius) * (std::cos(phi) * u + std::sin(phi) * v);
    disk_px = std::max(disk_px, glm::length(project(rim) - sun_px));
  }
  const double sun_x = sun_px.x;
  const double sun_y = sun_px.y;
  int brightest = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.at(x, y);
      brightest = std::max(brightest, p[0] + p[1] + p[2]);
    }
  }
  EXPECT_EQ(brightest, 3 * 255) << "the sun's disk does not saturate";
  int count = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (p[0] + p[1] + p[2] != brightest) continue;
      ++count;
      // A pixel shows the disk where its centre's ray is inside the disk.
      const double distance = std::hypot(x + 0.5 - sun_x, y + 0.5 - sun_y);
      EXPECT_LE(distance, disk_px) << "brightest pixel (" << x << ", " << y << ") is " << distance
                                   << " px from the sun at (" << sun_x << ", " << sun_y << ")";
    }
  }
  // Every pixel centre inside the disk: about its area.
  EXPECT_GE(count, 1);
  EXPECT_LE(count, static_cast<int>(std::ceil(M_PI * (disk_px + 1.0) * (disk_px + 1.0))));
}

TEST_F(CliDemo, GlFogActsOnTheSceneNotTheSkyAndAParameterFilesFogIsTheDefault) {
  // The default view (yaw 0, pitch 10, sun 30 degrees up) looks at the demo
  // scene; presets/fog/exp.json (radial, 0.001 per m) leaves f = exp(-5) of a
  // point 5 km away.
  const auto exp_fog =
      atmosphere::load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/exp.json");
  ASSERT_TRUE(exp_fog.ok()) << exp_fog.message();
  const atmosphere::Srgb8Image clear = screenshot("", "clear.png");
  const atmosphere::Srgb8Image fogged = screenshot(" --fog exp", "exp.png");
  // The same fog in a parameter file: the demo shows the file's own fog.
  atmosphere::AtmosphereParams with_fog = atmosphere::earth_preset();
  with_fog.fog = *exp_fog;
  const std::string json = atmosphere::params_to_json(with_fog);
  ASSERT_TRUE(atmosphere::write_file_atomically(out("earth-exp.json"),
                                                std::vector<std::uint8_t>(json.begin(), json.end()))
                  .ok());
  const atmosphere::Srgb8Image from_file =
      screenshot(" --params " + out("earth-exp.json"), "file.png");
  ASSERT_EQ(clear.width, kWidth);
  ASSERT_EQ(fogged.width, kWidth);
  ASSERT_EQ(from_file.width, kWidth);
  EXPECT_EQ(from_file.pixels, fogged.pixels) << "--params with a fog does not show the file's fog";

  const atmosphere::SkyView view = view_of(90, 0, 10, 30, 0);
  const atmosphere_render::DemoScene scene =
      atmosphere_render::make_demo_scene(atmosphere::sun_direction(view));
  const glm::dvec3 eye = atmosphere_render::camera_world_position(view);
  // The fog colour as the PNG encodes it (default exposure).
  atmosphere::Image fog_colour(1, 1);
  fog_colour.at(0, 0) = glm::vec4(glm::vec3(exp_fog->colour), 1.0f);
  const atmosphere::Srgb8Image fog_code = atmosphere::encode_srgb8(fog_colour);
  int sky = 0, far_scene = 0;
  for (int y = 1; y + 1 < kHeight; ++y) {
    for (int x = 1; x + 1 < kWidth; ++x) {
      // Pixels whose neighbours all see the same thing (no object edges).
      std::optional<atmosphere_render::SceneHit> hits[5];
      const int dx[5] = {0, -1, 1, 0, 0}, dy[5] = {0, 0, 0, -1, 1};
      bool uniform = true;
      for (int k = 0; k < 5; ++k) {
        const auto d = atmosphere::view_direction(view.camera, x + dx[k] + 0.5, y + dy[k] + 0.5);
        hits[k] = atmosphere_render::intersect(scene, eye, *d);
        uniform = uniform && hits[k].has_value() == hits[0].has_value() &&
                  (!hits[k] || hits[k]->object == hits[0]->object);
      }
      if (!uniform) continue;
      const std::uint8_t* a = clear.at(x, y);
      const std::uint8_t* b = fogged.at(x, y);
      if (!hits[0]) {
        // GL fog modes act on scene points only: the sky is the same image.
        ++sky;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]) << "sky at " << x << "," << y;
      } else if (hits[0]->distance_m > 5e3) {
        // C = f (T C + S) + (1 - f) C_fog with f <= exp(-5) = 0.0067: within
        // 0.0067 x ~1e4 cd m^-2 of the fog colour, under 2 codes after the tone
        // map and the sRGB curve, plus 1 for rounding.
        ++far_scene;
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(b[c], fog_code.at(0, 0)[c], 3) << "scene at " << x << "," << y;
        }
      }
    }
  }
  EXPECT_GT(sky, kWidth * kHeight / 4);
  EXPECT_GT(far_scene, 500);
}

TEST_F(CliDemo, ScreenshotHasThePanelOnlyWhenAskedFor) {
  const std::string view = " --sun-elevation 30 --pitch 10";
  const atmosphere::Srgb8Image frame = screenshot(view, "frame.png");
  const CommandResult r = run_on_xvfb(" --frames 3 --size 320x180 --quality fast" + view +
                                      " --screenshot-ui --screenshot " + out("window.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto window = atmosphere::read_png(out("window.png"), 3);
  ASSERT_TRUE(window.ok()) << window.message();
  ASSERT_EQ(window->width, kWidth);
  ASSERT_EQ(window->height, kHeight);
  ASSERT_EQ(frame.width, kWidth);
  // The panel sits at the top left, the help line along the bottom; the same
  // frame elsewhere. The window is the display pass's tone map of the frame
  // (the same curve in GLSL): within one 8-bit step where no panel covers it.
  int panel_differs = 0;
  int panel_pixels = 0;
  for (int y = 12; y < 40; ++y) {
    for (int x = 12; x < 100; ++x) {
      ++panel_pixels;
      const std::uint8_t* a = frame.at(x, y);
      const std::uint8_t* b = window->at(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 12) {
        ++panel_differs;
      }
    }
  }
  EXPECT_GT(panel_differs, panel_pixels / 2) << "no panel in the --screenshot-ui image";
  EXPECT_NE(r.out.find("wrote " + out("window.png")), std::string::npos) << r.out;
}

TEST_F(CliDemo, BadFlagsExit2NamingTheFlag) {
  struct Case {
    std::string args;
    std::vector<std::string> message;  // every part must appear
  };
  const std::vector<Case> cases = {
      {" --fog fogg", {"--fog", "'fogg'", "valid:", "exp2", "height-fog"}},
      {" --size 0x10", {"--size", "'0x10'"}},
      {" --altitude 0", {"--altitude", "valid:"}},
      {" --sun-elevation 95", {"--sun-elevation", "valid:"}},
      {" --quality best", {"--quality", "valid:", "fast", "high"}},
      {" --frames 0", {"--frames"}},
      {" --screenshot out.jpg --frames 1", {"--screenshot", ".png"}},
      {" --screenshot-ui", {"--screenshot-ui", "--screenshot"}},
      {" --preset mars", {"--preset", "mars", "earth-hazy"}},
      {" --no-such-flag", {"--no-such-flag"}},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_tool(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    for (const std::string& part : c.message) {
      EXPECT_NE(r.err.find(part), std::string::npos) << c.args << ": '" << part << "' not in\n"
                                                     << r.err;
    }
  }
  EXPECT_FALSE(fs::exists("out.jpg"));
}

TEST_F(CliDemo, NoDisplayExits1WithHowToRunHeadless) {
  const CommandResult r =
      run_tool(" --frames 1 --screenshot " + out("none.png"), "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("none.png")));
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
