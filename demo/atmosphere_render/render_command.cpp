// `atmosphere-render render`: renders a view of the sky, and optionally a scene
// seen through the air and fog (--scene demo, --scene-distance), with a backend
// and writes it as an image file chosen by extension (image_io.h), or as a cubemap
// environment map and its spherical-harmonic irradiance (environment_output.h).
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/units.h"
#include "backend.h"
#include "cli_common.h"
#include "commands.h"
#include "demo_scene.h"
#include "environment_output.h"
#include "progress_bar.h"
#include "render_setup.h"

namespace atmosphere_render {
namespace {

using atmosphere::CameraModel;

struct RenderArgs {
  AtmosphereChoice atmosphere;
  double sun_elevation_deg = 10.0;
  double sun_azimuth_deg = 0.0;
  double altitude_m = 1.0;
  std::string camera = "fisheye";
  std::string size;  // empty: the camera's default
  double fov_deg = 90.0;
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double exposure = atmosphere::kDefaultExposure;
  std::string backend;
  int wavelengths = 0;
  std::string output = "sky.png";
  std::string scene = "none";
  double scene_distance_m = 0.0;
  std::string scene_colour;  // "R,G,B", linear sRGB in cd m^-2 (default black)
  std::string fog_file;
  std::string quality;       // --quality: a preset's name or a configuration's text
  std::string error_budget;  // --error-budget
  std::string scattering_orders;
  EnvironmentArgs environment;  // --cubemap-faces, --sh-irradiance
  bool no_sun_disk = false;

  struct Entry {
    BackendInfo info;
    std::unique_ptr<Backend> backend;
  };
  std::vector<Entry> backends;
};

constexpr const char* kSceneNames[] = {"none", "demo"};
// The farthest test scene point, m, as probe --distance: past the top of the
// atmosphere (60 km up) a farther point changes nothing.
constexpr double kMaxSceneDistanceM = 1e9;

std::string scene_names() {
  std::vector<std::string> names(std::begin(kSceneNames), std::end(kSceneNames));
  return join(names);
}

std::string fog_mode_name(atmosphere::FogMode mode) {
  switch (mode) {
    case atmosphere::FogMode::kLinear:
      return "linear";
    case atmosphere::FogMode::kExp:
      return "exp";
    case atmosphere::FogMode::kExp2:
      return "exp2";
    case atmosphere::FogMode::kMedium:
      return "medium";
  }
  return "?";
}

// The summary line's words for the scene (nothing for the sky alone).
std::string describe(const RenderScene& scene) {
  switch (scene.kind) {
    case RenderScene::Kind::kNone:
      return "";
    case RenderScene::Kind::kDistance:
      return "scene at " + format_number(scene.distance_m) + " m (colour " +
             format_number(scene.colour.r) + "," + format_number(scene.colour.g) + "," +
             format_number(scene.colour.b) + " cd m^-2)";
    case RenderScene::Kind::kDemo:
      return "scene demo (" + std::to_string(scene.demo->objects.size()) + " objects, " +
             std::to_string(scene.demo->triangles.size()) + " triangles)";
  }
  return "";
}

std::string directory_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

int run_render(CLI::App& app, RenderArgs& args) {
  const std::string cmd = "render";
  auto usage = [&](const std::string& message) { return usage_error(cmd, message); };

  // The scene: its flags first, since --scene demo changes the default camera.
  RenderScene scene;
  bool known_scene = false;
  for (const char* name : kSceneNames) known_scene = known_scene || args.scene == name;
  if (!known_scene) {
    return usage("--scene: unknown scene '" + args.scene + "'; valid: " + scene_names() +
                 " (or --scene-distance M for a scene point at M metres on every ray)");
  }
  const bool demo = args.scene == "demo";
  if (app.count("--scene-distance") > 0) {
    if (app.count("--scene") > 0) {
      return usage("--scene-distance and --scene " + args.scene +
                   " are mutually exclusive: --scene-distance M is a scene of its own (a "
                   "scene point M metres along every view ray); valid: --scene " +
                   scene_names() + ", or --scene-distance M [--scene-colour R,G,B]");
    }
    if (!std::isfinite(args.scene_distance_m) || args.scene_distance_m <= 0.0 ||
        args.scene_distance_m > kMaxSceneDistanceM) {
      return usage("--scene-distance: " + format_number(args.scene_distance_m) +
                   " is out of range; valid: (0, " + format_number(kMaxSceneDistanceM) + "] m");
    }
    scene.kind = RenderScene::Kind::kDistance;
    scene.distance_m = args.scene_distance_m;
  }
  if (app.count("--scene-colour") > 0) {
    if (scene.kind != RenderScene::Kind::kDistance) {
      return usage(
          "--scene-colour needs --scene-distance M (it is the colour of that test scene; "
          "--scene demo has its own colours)");
    }
    auto colour = parse_linear_srgb(args.scene_colour, "--scene-colour");
    if (!colour) return usage(colour.message());
    scene.colour = *colour;
  }

  // The view, the exposure, the wavelengths and the quality level: checked and
  // built as a sweep's points are (render_setup.h).
  RenderSettings settings;
  if (app.count("--camera") > 0) settings.camera = args.camera;
  if (!args.size.empty()) {
    auto parsed = parse_size(args.size, "--size");
    if (!parsed) return usage(parsed.message());
    settings.size = *parsed;
  }
  settings.fov_deg = args.fov_deg;
  settings.yaw_deg = args.yaw_deg;
  settings.pitch_deg = args.pitch_deg;
  settings.altitude_m = args.altitude_m;
  settings.sun_elevation_deg = args.sun_elevation_deg;
  settings.sun_azimuth_deg = args.sun_azimuth_deg;
  settings.exposure = args.exposure;
  settings.sun_disk = !args.no_sun_disk;
  settings.scene = scene;
  if (demo) settings.scene.kind = RenderScene::Kind::kDemo;
  if (app.count("--scattering-orders") > 0) settings.scattering_orders = args.scattering_orders;
  if (app.count("--wavelengths") > 0) settings.wavelengths = args.wavelengths;

  // The quality level: a preset or a configuration (--quality), or the cheapest
  // measured one within an error budget (--error-budget).
  std::optional<atmosphere::RenderQuality> budget_quality;
  std::string budget_note;
  if (app.count("--quality") > 0 || app.count("--error-budget") > 0) {
    if (app.count("--quality") > 0 && app.count("--error-budget") > 0) {
      return usage(
          "--quality and --error-budget are mutually exclusive: each chooses the whole "
          "quality level; valid: --quality " +
          join(atmosphere::quality_preset_names()) + ", or --error-budget mean=1%,p99_de=2");
    }
    const char* flag = app.count("--quality") > 0 ? "--quality" : "--error-budget";
    for (const char* knob : {"--colour", "--wavelengths", "--gpu-view-samples"}) {
      if (app.count(knob) > 0) {
        return usage(std::string(flag) +
                     " sets the colour, the wavelengths and the view samples; " + knob +
                     " cannot be combined with it (drop one of them)");
      }
    }
    if (app.count("--quality") > 0) {
      settings.quality = args.quality;
    } else {
      auto budget = atmosphere::parse_error_budget(args.error_budget);
      if (!budget) return usage("--error-budget: " + budget.message());
      auto choice = atmosphere::pick_quality(*budget);
      if (!choice) return usage("--error-budget: " + choice.message());
      budget_quality = choice->quality;
      budget_note = "quality for " + atmosphere::to_string(*budget) + ": " +
                    (choice->measured.preset ? *choice->measured.preset + " = " : "") +
                    choice->measured.config;
    }
  }
  // The backend (its limits are part of checking the settings).
  Backend* backend = nullptr;
  std::vector<std::string> backend_names;
  for (RenderArgs::Entry& entry : args.backends) {
    backend_names.push_back(entry.info.name);
    if (entry.info.name == args.backend) backend = entry.backend.get();
  }
  if (backend == nullptr) {
    return usage("--backend: unknown backend '" + args.backend +
                 "'; valid: " + join(backend_names));
  }
  auto prepared = prepare_render(settings, SettingNames::kFlags, *backend);
  if (!prepared) return usage(prepared.message());
  RenderOptions& options = prepared->options;
  if (budget_quality) options.quality = budget_quality;
  const std::string quality_note = budget_quality ? budget_note : prepared->quality_note;
  const atmosphere::SkyView& view = prepared->view;
  const CameraModel camera_model = view.camera.model;
  if (const atmosphere::Status s = check_environment_options(
          args.environment, camera_model, Size{view.camera.width, view.camera.height});
      !s) {
    return usage(s.message());
  }

  if (const atmosphere::Status s = backend->check_options(options); !s) {
    return usage(s.message());
  }

  // The output name, then the atmosphere.
  if (!atmosphere::has_image_file_extension(args.output)) {
    return usage("-o: '" + args.output + "' has an unknown image file extension; valid: " +
                 join(atmosphere::image_file_extensions()) + " (PNG: tone-mapped sRGB; " +
                 "PFM, EXR, HDR: linear sRGB floats)");
  }
  auto params = load_atmosphere(args.atmosphere);
  if (!params) return usage(params.message());
  if (app.count("--fog-params") > 0) {
    auto fog = atmosphere::load_fog_file(args.fog_file);
    if (!fog) return usage("--fog-params: invalid fog file: " + fog.message());
    params->fog = *fog;
    if (const atmosphere::Status s = atmosphere::validate(*params); !s) {
      return usage("--fog-params: the fog of '" + args.fog_file +
                   "' does not suit the atmosphere: " + s.message());
    }
    if (scene.kind == RenderScene::Kind::kNone && fog->mode != atmosphere::FogMode::kMedium) {
      std::cerr << "note: --fog-params: a " << fog_mode_name(fog->mode)
                << " fog acts on scene points only (not on the sky); add --scene demo or "
                   "--scene-distance M to see it\n";
    }
  }

  // Fail before a long render if the outputs cannot be written at all.
  for (const std::string& output : {args.output, args.environment.sh_file}) {
    if (output.empty()) continue;
    const std::string directory = directory_of(output);
    struct stat info {};
    if (::stat(directory.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
      return runtime_error(
          cmd, "cannot write '" + output + "': the directory '" + directory + "' does not exist");
    }
  }

  if (camera_model == CameraModel::kFisheye || camera_model == CameraModel::kCubemap) {
    for (const char* flag : {"--fov", "--yaw", "--pitch"}) {
      if (app.count(flag) > 0)
        std::cerr << "note: " << flag << " is ignored by the " << prepared->camera_name
                  << " camera\n";
    }
  } else if (camera_model == CameraModel::kEquirect) {
    for (const char* flag : {"--fov", "--pitch"}) {
      if (app.count(flag) > 0)
        std::cerr << "note: " << flag << " is ignored by the equirect camera\n";
    }
  }

  ProgressBar bar;
  options.progress = [&bar](double fraction) { bar.update(fraction); };
  const auto start = std::chrono::steady_clock::now();
  auto rendered = backend->render(*params, view, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  if (!rendered) return runtime_error(cmd, "backend '" + args.backend + "': " + rendered.message());

  const RenderOutput& out = *rendered;
  const bool png = ends_with_png(args.output);
  const atmosphere::Status written =
      args.environment.cubemap_faces ? write_cubemap_faces(args.output, out.image, args.exposure)
      : png && out.srgb8             ? atmosphere::write_png(args.output, *out.srgb8)
                         : atmosphere::write_image(args.output, out.image, args.exposure);
  if (!written) return runtime_error(cmd, written.message());
  if (!args.environment.sh_file.empty()) {
    const atmosphere::Status sh =
        write_sh_irradiance(args.environment.sh_file, out.image, view,
                            params->sun_angular_radius_rad, options.sun_disk);
    if (!sh) return runtime_error(cmd, sh.message());
  }

  char timing[64];
  std::snprintf(timing, sizeof timing, "%.2f s", seconds);
  std::cout << (args.environment.cubemap_faces ? describe_face_paths(args.output) : args.output)
            << ": " << view.camera.width << "x" << view.camera.height << " "
            << prepared->camera_name;
  if (const std::string words = describe(options.scene); !words.empty()) std::cout << ", " << words;
  if (params->fog) std::cout << ", fog " << fog_mode_name(params->fog->mode);
  if (args.no_sun_disk) std::cout << ", no sun disk";
  std::cout << ", backend " << args.backend;
  if (!out.summary.empty()) std::cout << " (" << out.summary << ")";
  if (!quality_note.empty()) std::cout << ", " << quality_note;
  if (!args.environment.sh_file.empty()) std::cout << ", SH in " << args.environment.sh_file;
  std::cout << ", " << timing << "\n";
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& parent) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* app = parent.add_subcommand("render", "Render a view of the sky to an image file");

  add_atmosphere_options(*app, args->atmosphere);
  app->add_option("--sun-elevation", args->sun_elevation_deg,
                  "Sun elevation above the horizon, degrees [-90, 90]")
      ->capture_default_str();
  app->add_option("--sun-azimuth", args->sun_azimuth_deg,
                  "Sun azimuth, degrees (from +x toward +y)")
      ->capture_default_str();
  app->add_option("--altitude", args->altitude_m, "Camera altitude above the ground, m")
      ->capture_default_str();
  app->add_option(
      "--camera", args->camera,
      "Camera: " + camera_names() + " (default: fisheye; perspective with --scene demo)");
  app->add_option("--size", args->size,
                  "Image size WxH in pixels (default: 512x512 fisheye, 640x360 perspective, "
                  "512x256 equirect, 1024x768 cubemap: a cross 4N x 3N of N-pixel faces)");
  app->add_option("--fov", args->fov_deg, "Horizontal field of view, degrees (perspective)")
      ->capture_default_str();
  app->add_option("--yaw", args->yaw_deg,
                  "Azimuth of the view's centre, degrees (perspective, equirect)")
      ->capture_default_str();
  app->add_option("--pitch", args->pitch_deg,
                  "Elevation of the view's centre, degrees "
                  "(perspective)")
      ->capture_default_str();
  app->add_option("--exposure", args->exposure,
                  "Exposure for the PNG tone map 1 - exp(-exposure * L), cd^-1 m^2")
      ->capture_default_str();

  args->backend = default_backend_name();
  std::string backend_help = "Render backend:";
  for (const BackendInfo& info : registered_backends()) {
    backend_help += "\n  " + info.name + ": " + info.description;
    args->backends.push_back({info, info.create()});
  }
  app->add_option("--backend", args->backend, backend_help)->capture_default_str();
  std::string wavelength_ranges;  // each backend's valid counts, e.g. "1..64 for gpu"
  for (const RenderArgs::Entry& entry : args->backends) {
    wavelength_ranges += (wavelength_ranges.empty() ? "" : ", ") + std::string("1..") +
                         std::to_string(entry.backend->max_wavelengths()) + " for " +
                         entry.info.name;
  }
  app->add_option("--wavelengths", args->wavelengths,
                  "Number of wavelengths, uniform over 360-830 nm (spectral backends; " +
                      wavelength_ranges +
                      "; default: the backend's, 48 for the reference, 16 for its path tracer)");
  app->add_option("-o,--output", args->output,
                  "Output file: .png (tone-mapped sRGB, 8-bit), or linear sRGB in cd m^-2: "
                  ".pfm or .exr (32-bit float), .hdr (Radiance RGBE)")
      ->capture_default_str();
  const std::string environment_group = "Environment maps (docs/environment_maps.md)";
  app->add_flag("--cubemap-faces", args->environment.cubemap_faces,
                "With --camera cubemap: write the six faces as separate files named after -o "
                "with _px, _nx, _py, _ny, _pz, _nz before the extension (GL face order) instead "
                "of the cross")
      ->group(environment_group);
  app->add_option("--sh-irradiance", args->environment.sh_file,
                  "With --camera equirect or cubemap: also write FILE.json, the sky's irradiance "
                  "(and radiance) as 9 spherical-harmonic coefficients per linear sRGB channel")
      ->group(environment_group);
  app->add_flag("--no-sun-disk", args->no_sun_disk,
                "Leave the sun disk out (the sky alone: an environment map for an engine that "
                "lights with its own sun)")
      ->group(environment_group);
  const std::string scene_group = "Scene and fog";
  app->add_option("--scene", args->scene,
                  "Scene in front of the sky: none, or demo (a ground out to 60 km and towers "
                  "and balls from 100 m to 50 km, lit by the sun; perspective camera only)")
      ->group(scene_group)
      ->capture_default_str();
  app->add_option("--scene-distance", args->scene_distance_m,
                  "Test scene: a scene point this far along every view ray, m (0, 1e9] "
                  "(clipped to the ground and the top of the atmosphere; any camera; not with "
                  "--scene)")
      ->group(scene_group);
  app->add_option("--scene-colour", args->scene_colour,
                  "The test scene's colour R,G,B: linear sRGB, cd m^-2, each >= 0 (default "
                  "0,0,0: the image is then the air's and fog's own light; needs "
                  "--scene-distance)")
      ->group(scene_group);
  app->add_option("--fog-params", args->fog_file,
                  "Fog file: one fog object (the \"fog\" section of a parameter file, e.g. "
                  "presets/fog/exp.json) that replaces the atmosphere's fog")
      ->group(scene_group);
  const std::string quality_group = "Quality (GPU backend)";
  app->add_option("--quality", args->quality,
                  "Quality preset: " + join(atmosphere::quality_preset_names()) +
                      " (the tables, view samples and colour, from the measured table of "
                      "`atmosphere-render bench`), or a configuration as bench names it, "
                      "e.g. \"colour=rgb view=16 sky=table96x64/16 transmittance=128x64/64 "
                      "aerial=volume16x16x16/8\"")
      ->group(quality_group);
  app->add_option("--error-budget", args->error_budget,
                  "The cheapest measured quality within an error budget, key=value[,...]: "
                  "mean, p99 (relative luminance error, a fraction or N%), mean_de, p99_de "
                  "(CIEDE2000); e.g. mean=1%,p99_de=2")
      ->group(quality_group);
  app->add_option("--scattering-orders", args->scattering_orders,
                  "gpu: 1 (single scattering) or all (the multiple-scattering table, the "
                  "default); reference: 1 (the reference integrator, the default), N >= 2 or "
                  "all (the path tracer, orders 1..N or every order; sky only, no scene)");
  for (RenderArgs::Entry& entry : args->backends) entry.backend->add_options(*app);

  return Command{app, [app, args] { return run_render(*app, *args); }};
}

}  // namespace atmosphere_render
