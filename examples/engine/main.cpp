// atmosphere-example-engine: how an engine integrates the atmosphere module.
//
// The engine owns the GL context (a GLFW window, or an OSMesa context with
// --headless), loads its own GL entry points, draws its own terrain and towers
// with its own camera into its own framebuffers, and tone-maps the result. The
// module is one object, atmosphere::SkyRenderer, made once per context with
// the context's getProcAddress, given the atmosphere once (and again when it
// changes), and called twice per frame (frame.h: draw, then composite).
//
// The SceneView (atmosphere/scene_view.h) is how the engine describes its
// frame to the module: its view and projection matrices exactly as its own
// shaders use them, its depth convention, its up axis and world units, where
// the planet is, and the sun's direction.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "atmosphere/camera.h"
#include "atmosphere/headless.h"
#include "atmosphere/image_io.h"
#include "atmosphere/lighting.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/scene_view.h"
#include "controls.h"
#include "engine_camera.h"
#include "frame.h"
#include "frame_probes.h"
#include "gl_functions.h"
#include "options.h"
#include "scene.h"

namespace example_engine {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Seconds on a monotonic clock (GLFW's timer needs GLFW, which --headless
// never initialises).
double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "atmosphere-example-engine: %s\n", message.c_str());
  return code;
}

// The atmosphere: a preset, with the fog the command line asks for.
atmosphere::AtmosphereParams make_atmosphere(const Options& options) {
  atmosphere::AtmosphereParams params = atmosphere::preset(options.preset).value();
  if (options.fog == FogChoice::kExp) {
    // GL's EXP fog, f = exp(-density d) over the radial distance d, toward a
    // pale grey-blue about as bright as the horizon sky (linear sRGB, cd m^-2).
    atmosphere::FogParams fog;
    fog.mode = atmosphere::FogMode::kExp;
    fog.density_per_m = 1.0 / 15000.0;
    fog.colour = {5000.0, 5600.0, 6500.0};
    fog.distance = atmosphere::FogDistance::kRadial;
    params.fog = fog;
  } else if (options.fog == FogChoice::kHeight) {
    // A physical fog medium, lit by the sun through the atmosphere and by an
    // ambient stand-in for skylight: extinction 0.5 km^-1 at sea level (about
    // 8 km visibility), falling exponentially with a 300 m scale height, grey
    // (albedo 0.9).
    atmosphere::FogParams fog;
    fog.mode = atmosphere::FogMode::kMedium;
    fog.extinction_per_m = atmosphere::SpectrumSpec::constant(5e-4);
    fog.albedo = atmosphere::SpectrumSpec::constant(0.9);
    fog.g = 0.3;
    fog.density = atmosphere::DensityProfile::exponential(300.0);
    // W m^-2 sr^-1 nm^-1: a flat spectrum of about 2000 cd m^-2.
    fog.ambient_radiance = atmosphere::SpectrumSpec::constant(0.03);
    params.fog = fog;
  }
  return params;
}

// The engine's frames, with the context current. Everything GL made here is
// destroyed when this returns, the renderer included, while the context is
// still current (the renderer's destructor deletes its GL objects).
int run(const Options& options, const atmosphere::GlProcLoader& loader, GLFWwindow* window,
        int width, int height) {
  // The engine's own GL table, through the context's getProcAddress.
  Gl gl;
  std::string error;
  if (!load_gl(loader, gl, error)) return fail(error, kExitFailure);
  const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  const char* gl_renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  const std::string gl_version = version != nullptr ? version : "?";

  // Reversed Z needs glClipControl (OpenGL 4.5 or ARB_clip_control): NDC z in
  // [0, 1] instead of [-1, 1]. The engine sets it once for all its rendering;
  // the module neither sets nor reads it, and is told in the SceneView.
  bool reversed_z = gl.ClipControl != nullptr;
  if (options.depth == DepthChoice::kStandard) reversed_z = false;
  if (options.depth == DepthChoice::kReversedZ && gl.ClipControl == nullptr) {
    return fail("--depth reversed-z: this context (OpenGL " + gl_version +
                    ") has no glClipControl (OpenGL 4.5 or GL_ARB_clip_control)",
                kExitFailure);
  }
  if (reversed_z) gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);

  // The module: created once per context, with the same getProcAddress (it
  // loads its own entry points; the two tables never meet). It compiles
  // nothing yet: its programs and tables are built on the first draw. Every
  // call, its destructor included, is made on a thread where this context is
  // current, like the engine's own GL calls.
  atmosphere::Result<atmosphere::SkyRenderer> renderer = atmosphere::SkyRenderer::create(loader);
  if (!renderer) return fail(renderer.message(), kExitFailure);
  // The atmosphere, validated and stored; set it again whenever it changes
  // (a new preset, fog, weather): only the tables that depend on what changed
  // are rebuilt, on the next draw.
  const atmosphere::AtmosphereParams params = make_atmosphere(options);
  if (atmosphere::Status s = renderer->set_atmosphere(params); !s) {
    return fail("the atmosphere: " + s.message(), kExitFailure);
  }

  const Scene scene = make_scene(params.bottom_radius_m);
  atmosphere::Result<Frame> frame =
      Frame::create(gl, scene, width, height, reversed_z, window == nullptr);
  if (!frame) return fail(frame.message(), kExitFailure);

  // The engine's camera: 150 m above sea level, looking level along -z, 90
  // degrees wide; and the sun.
  ViewState state;
  state.camera.aspect = static_cast<double>(width) / height;
  state.camera.fov_y_rad = 2.0 * std::atan(std::tan(45.0 * kDegree) / state.camera.aspect);
  state.sun_elevation_deg = options.sun_elevation_deg;
  state.sun_azimuth_deg = options.sun_azimuth_deg;

  FrameInputs inputs;
  // The engine's exposure for its tone mapper. The module's output is linear
  // sRGB radiance in cd m^-2 (Y is the luminance) and the engine lights its
  // geometry in the same unit (lighting.h), so the whole frame is scaled
  // alike: a camera at exposure value EV100 maps the luminance 1.2 * 2^EV100
  // cd m^-2 to the top of its range (the saturation-based convention of
  // Lagarde and de Rousiers, "Moving Frostbite to PBR", 2014). A daylight sky
  // is 2e3-1e4 cd m^-2; EV100 14 maps 2e4 to 1.
  inputs.exposure = 1.0 / (1.2 * std::exp2(options.ev100));

  // The sky's light for the engine's ambient term: its tables are built once
  // per atmosphere (about 1 s on the CPU), then each query is a few marches.
  atmosphere::Result<atmosphere::SkyLight> sky_light = atmosphere::SkyLight::create(params);
  if (!sky_light) return fail("the sky's light: " + sky_light.message(), kExitFailure);

  atmosphere::DrawOptions sky_options;  // linear output, sun disk, ground, multiple scattering
  atmosphere::CompositeOptions composite_options;
  composite_options.aerial_perspective = options.aerial_perspective;

  std::printf("atmosphere-example-engine: %s, %s; %dx%d, %s depth\n", gl_version.c_str(),
              gl_renderer != nullptr ? gl_renderer : "?", width, height,
              reversed_z ? "reversed-Z" : "standard");
  FrameCapture capture;
  const bool wants_capture = !options.screenshot.empty() || !options.probes.empty();
  double last_time = seconds_now();
  double last_printed = -1.0;
  bool sun_moved = true;
  for (int n = 1; options.frames == 0 || n <= options.frames; ++n) {
    bool moved = false;
    if (window != nullptr) {
      glfwPollEvents();
      if (glfwWindowShouldClose(window)) break;
      const double now = seconds_now();
      const double elevation = state.sun_elevation_deg;
      moved = apply_keys(window, now - last_time, &terrain_height_m, params.bottom_radius_m, state);
      sun_moved = sun_moved || elevation != state.sun_elevation_deg;
      last_time = now;
    }
    const double sun_elevation = state.sun_elevation_deg * kDegree;
    if (sun_moved || moved) {
      // The engine's own sun and sky light follow the sun and the camera's
      // altitude, from the module's lighting calls (lighting.h: CPU only, any
      // thread; about 0.1 ms for the sun and 12 ms for the sky). They work in
      // the module's frame, +z up, where the sun's direction is its elevation
      // (the azimuth does not change a horizontal surface's light). The module
      // itself notices the new sun direction in the SceneView and rebuilds its
      // sky-view table.
      const glm::dvec3 sun_direction = atmosphere::direction_from_angles(sun_elevation, 0.0);
      const double altitude_m =
          std::clamp(state.camera.position.y, 0.0, params.top_radius_m - params.bottom_radius_m);
      atmosphere::Result<atmosphere::SunLight> sun =
          atmosphere::sun_light(params, altitude_m, sun_direction);
      if (!sun) return fail("the sun's light: " + sun.message(), kExitFailure);
      inputs.sun = *sun;
      atmosphere::Result<atmosphere::SkyIrradiance> sky =
          sky_light->irradiance(altitude_m, sun_direction);
      if (!sky) return fail("the sky's light: " + sky.message(), kExitFailure);
      inputs.sky_lux_up = sky->horizontal_lux;
      if (n == 1) {
        const auto luminance = [](const glm::dvec3& c) {
          return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;  // Y of linear sRGB
        };
        std::printf("sun %.1f deg: sun %.0f lx (facing it), sky %.0f lx (horizontal)\n",
                    state.sun_elevation_deg, luminance(inputs.sun.illuminance_lux),
                    luminance(inputs.sky_lux_up));
      }
      sun_moved = false;
    }

    // The SceneView of this frame: what the engine draws with, described.
    atmosphere::SceneView& view = inputs.view;
    view.view = view_matrix(state.camera);
    view.projection = projection_matrix(state.camera, reversed_z);
    view.depth = reversed_z ? atmosphere::DepthConvention::kReversedZ
                            : atmosphere::DepthConvention::kStandard;
    view.up = atmosphere::UpAxis::kPositiveY;
    view.metres_per_unit = 1.0;  // the engine's world unit is the metre
    // The planet is fixed in the world, its centre below the origin, so that
    // the camera's altitude follows from where it is (a flying camera climbs
    // out of the haze). Without it the atmosphere moves with the camera, at
    // camera_altitude_m.
    view.planet_centre = glm::dvec3(0.0, -params.bottom_radius_m, 0.0);
    view.sun_direction = direction_from_angles(state.sun_azimuth_deg * kDegree, sun_elevation);

    const bool last = options.frames != 0 && n == options.frames;
    atmosphere::Result<FrameReport> report =
        frame->render(renderer.value(), inputs, sky_options, composite_options,
                      last && wants_capture ? &capture : nullptr);
    if (!report) return fail("frame " + std::to_string(n) + ": " + report.message(), kExitFailure);
    // What the module did: the first frame builds its programs and tables,
    // later ones reuse them unless the atmosphere, the sun or the camera
    // changed (printed at most once a second while the keys move things).
    const double now = seconds_now();
    if (n <= 2 || last || (moved && now - last_printed >= 1.0)) {
      std::printf("frame %d sky: %s\nframe %d composite: %s\n", n, report->sky.summary().c_str(), n,
                  report->composite.summary().c_str());
      last_printed = now;
    }
    if (window != nullptr) glfwSwapBuffers(window);
  }

  if (!options.screenshot.empty()) {
    // The display bytes, bottom-up from GL, as a top-down RGB image.
    atmosphere::Srgb8Image image(width, height, 3);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::uint8_t* p =
            &capture.display[4 * (static_cast<size_t>(height - 1 - y) * width + x)];
        std::uint8_t* q = image.at(x, y);
        q[0] = p[0];
        q[1] = p[1];
        q[2] = p[2];
      }
    }
    if (atmosphere::Status s = atmosphere::write_png(options.screenshot, image); !s) {
      return fail(s.message(), kExitFailure);
    }
    std::printf("wrote %s\n", options.screenshot.c_str());
  }
  if (!options.probes.empty()) {
    const ProbeContext context{reversed_z ? "reversed-z" : "standard", gl_version, inputs.exposure};
    if (atmosphere::Status s =
            write_frame_probes(options.probes, scene, inputs.view, capture, width, height, context);
        !s) {
      return fail(s.message(), kExitFailure);
    }
    std::printf("wrote %s\n", options.probes.c_str());
  }
  return kExitOk;
}

int run_headless(const Options& options) {
  // The engine's offscreen context: OSMesa through the library's headless
  // part. It only provides a current context and its getProcAddress; the
  // engine renders into its own framebuffers.
  atmosphere::Result<atmosphere::HeadlessContext> context =
      atmosphere::HeadlessContext::create(3, 3);
  if (!context) return fail(context.message(), kExitFailure);
  return run(options, context->loader(), nullptr, options.width, options.height);
}

int run_windowed(const Options& options) {
  if (glfwInit() != GLFW_TRUE) {
    return fail("GLFW cannot initialise (no display? try --headless)", kExitFailure);
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "atmosphere example engine",
                                        nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return fail("GLFW cannot create a window with an OpenGL 3.3 core context", kExitFailure);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  // The frame matches the window's framebuffer, which a high-DPI screen makes
  // larger than the window.
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  const atmosphere::GlProcLoader loader = [](const char* name) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
  };
  const int code = run(options, loader, window, width, height);
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace
}  // namespace example_engine

int main(int argc, char** argv) {
  using namespace example_engine;
  atmosphere::Result<Options> options = parse_options(argc, argv);
  if (!options) return fail(options.message(), kExitUsage);
  if (options->help) {
    std::fputs(usage_text(), stdout);
    return kExitOk;
  }
  if (!options->headless && options->frames == 0 &&
      (!options->screenshot.empty() || !options->probes.empty())) {
    return fail("--screenshot and --probes capture the last of --frames N: give --frames",
                kExitUsage);
  }
  return options->headless ? run_headless(*options) : run_windowed(*options);
}
