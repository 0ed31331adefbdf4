// atmosphere-demo: the sky, the demo scene, aerial perspective and fog in a
// window (GLFW, OpenGL 3.3 core), through the library's public API as an
// engine uses it. Exit codes: 0 success, 1 a failure at run time (no window,
// no GL context, a frame or a screenshot that fails), 2 a bad flag.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "cli_common.h"
#include "demo_app.h"
#include "demo_settings.h"
#include "stdout_check.h"

namespace {

using atmosphere_demo::DemoRun;
using atmosphere_render::join;

int usage_error(const std::string& message) {
  std::cerr << "atmosphere-demo: error: " << message << "\n"
            << "Run 'atmosphere-demo --help' for the options.\n";
  return atmosphere_render::kExitUsage;
}

int run_main(int argc, char** argv) {
  DemoRun run;
  atmosphere_demo::DemoSettings& s = run.settings;
  atmosphere_render::AtmosphereChoice atmosphere;
  std::string size = "1280x720";
  bool no_ui = false;
  bool no_vsync = false;
  bool single_scattering = false;
  long long frames = 0;

  CLI::App app{
      "atmosphere-demo: the sky, a scene, aerial perspective and fog in a window. Drag to look "
      "around; the keys and the panel move the sun, the altitude, the fog, the exposure and the "
      "quality (docs/demo.md)."};
  atmosphere_render::add_atmosphere_options(app, atmosphere);
  app.add_option("--size", size, "Window size WxH, screen coordinates")->capture_default_str();
  app.add_option("--sun-elevation", s.sun_elevation_deg, "Sun elevation, degrees [-90, 90]")
      ->capture_default_str();
  app.add_option("--sun-azimuth", s.sun_azimuth_deg, "Sun azimuth, degrees (from +x toward +y)")
      ->capture_default_str();
  app.add_option("--yaw", s.yaw_deg, "Azimuth of the view's centre, degrees")
      ->capture_default_str();
  app.add_option("--pitch", s.pitch_deg, "Elevation of the view's centre, degrees [-89, 89]")
      ->capture_default_str();
  app.add_option("--fov", s.fov_deg, "Horizontal field of view, degrees [5, 150]")
      ->capture_default_str();
  app.add_option("--altitude", s.altitude_m, "Camera altitude above the ground, m [1, 1e6]")
      ->capture_default_str();
  app.add_option(
         "--fog", s.fog,
         "Fog: " + join(atmosphere_demo::fog_choice_names()) +
             " (atmosphere: the parameter file's own fog, the default for a --params file with "
             "one; the others: presets/fog/)")
      ->capture_default_str();
  app.add_option("--fog-density", s.fog_density_scale,
                 "Fog density factor [0.001, 1000] (a linear fog's distances are divided by it)")
      ->capture_default_str();
  app.add_option("--exposure", s.exposure,
                 "Exposure of the tone map 1 - exp(-exposure * L), cd^-1 m^2 [1e-7, 1]")
      ->capture_default_str();
  app.add_option("--quality", s.quality,
                 "Quality preset: " + join(atmosphere::quality_preset_names()))
      ->capture_default_str();
  app.add_flag("--single-scattering", single_scattering,
               "Start with multiple scattering off (key M toggles it)");
  app.add_flag("--no-ui", no_ui, "Start with the panel and overlay hidden (key H shows them)");
  app.add_option("--frames", frames,
                 "Scripted run: draw this many frames, write --screenshot if given, and exit")
      ->check(CLI::Range(1LL, 1000000LL));
  app.add_option("--screenshot", run.screenshot,
                 "PNG written after the last frame of --frames, else by the screenshot key "
                 "(default: the next free atmosphere-demo-NNN.png); the frame without the panel "
                 "unless --screenshot-ui");
  app.add_flag("--screenshot-ui", run.screenshot_ui,
               "The scripted screenshot is the window as shown, panel and help line included");
  app.add_flag("--no-vsync", no_vsync, "Swap as fast as frames come (scripted runs always do)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return usage_error(e.what());
  }

  try {
    const atmosphere::Result<atmosphere_render::Size> parsed_size =
        atmosphere_render::parse_size(size, "--size");
    if (!parsed_size) return usage_error(parsed_size.message());
    run.width = parsed_size->width;
    run.height = parsed_size->height;
    if (atmosphere::Status st = atmosphere_demo::check_settings(s); !st) {
      return usage_error(st.message());
    }
    if (!run.screenshot.empty()) {
      const std::string ext = ".png";
      const std::string& p = run.screenshot;
      if (p.size() < ext.size() || p.compare(p.size() - ext.size(), ext.size(), ext) != 0) {
        return usage_error("--screenshot: '" + p + "' is not a .png file name; valid: FILE.png");
      }
    }
    if (run.screenshot_ui && run.screenshot.empty()) {
      return usage_error("--screenshot-ui needs --screenshot FILE.png");
    }
    // The presets, then the --params file (selected) if one is given.
    for (const std::string& name : atmosphere::preset_names()) {
      run.atmospheres.push_back({name, atmosphere::preset(name).value()});
    }
    const atmosphere::Result<atmosphere::AtmosphereParams> chosen =
        atmosphere_render::load_atmosphere(atmosphere);
    if (!chosen) {
      return usage_error((atmosphere.params_file.empty() ? "--preset: " : "--params: ") +
                         chosen.message());
    }
    if (!atmosphere.params_file.empty()) {
      run.atmospheres.push_back({atmosphere.params_file, *chosen});
      s.atmosphere = static_cast<int>(run.atmospheres.size()) - 1;
      // A parameter file's own fog shows unless --fog says otherwise.
      if (app.count("--fog") == 0 && chosen->fog) s.fog = atmosphere_demo::kAtmosphereFog;
    } else {
      for (size_t i = 0; i < run.atmospheres.size(); ++i) {
        if (run.atmospheres[i].name == atmosphere.preset) s.atmosphere = static_cast<int>(i);
      }
    }
    // The fog must be valid with this atmosphere at this density before a window opens.
    if (const auto params =
            atmosphere_demo::atmosphere_for(s, run.atmospheres[static_cast<size_t>(s.atmosphere)]);
        !params) {
      return usage_error("--fog / --fog-density: " + params.message());
    }
    s.multiple_scattering = !single_scattering;
    s.ui = !no_ui;
    s.sun_azimuth_deg = atmosphere_demo::wrap_degrees(s.sun_azimuth_deg);
    s.yaw_deg = atmosphere_demo::wrap_degrees(s.yaw_deg);
    run.frames = frames;
    run.vsync = !no_vsync && frames == 0;
    return atmosphere_demo::run_demo(run);
  } catch (const std::exception& e) {
    std::cerr << "atmosphere-demo: error: " << e.what() << "\n";
    return atmosphere_render::kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  atmosphere_render::watch_stdout();
  return atmosphere_render::exit_checking_stdout("atmosphere-demo", run_main(argc, argv));
}
