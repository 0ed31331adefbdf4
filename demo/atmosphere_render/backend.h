// Render backends of atmosphere-render: each turns an atmosphere and a view into
// an image. A backend lives in its own backend_<name>.cpp and registers itself
// with a static BackendRegistration, so adding one needs no edit elsewhere:
//
//   namespace {
//   class GpuBackend final : public Backend { ... };
//   const BackendRegistration kGpu{"gpu", "OpenGL 3.3 sky shader on OSMesa", 100,
//                                  [] { return std::make_unique<GpuBackend>(); }};
//   }  // namespace
//
// The registered backend with the highest priority is the default of
// `render --backend` (the reference registers with priority 0).
#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/image.h"
#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/result.h"
#include "demo_scene.h"

namespace CLI {
class App;
}

namespace atmosphere_render {

// What stands in front of the sky (render --scene, --scene-distance). Every
// backend renders each kind, the same geometry with the same colours.
struct RenderScene {
  enum class Kind {
    kNone,      // the sky only
    kDistance,  // every pixel's scene point at distance_m along its view ray (any camera)
    kDemo,      // the demo scene (demo_scene.h); a perspective camera only
  };
  Kind kind = Kind::kNone;
  double distance_m = 0.0;  // kDistance: m, > 0
  glm::dvec3 colour{0.0};   // kDistance: linear sRGB, cd m^-2, each >= 0
  // kDemo: built for the view's sun (its shading depends on it).
  std::shared_ptr<const DemoScene> demo;
};

// Options of `render` that every backend receives.
struct RenderOptions {
  RenderScene scene;
  // Number of wavelengths (uniform over 360-830 nm) for a spectral backend;
  // nothing: the backend's default.
  std::optional<int> wavelengths;
  // A whole quality level (render --quality, --error-budget: its tables, view
  // samples and colour) for a backend with quality knobs; nothing: the backend's
  // defaults and its own flags. A backend without such knobs refuses it in
  // check_options().
  std::optional<atmosphere::RenderQuality> quality;
  // --scattering-orders as given ("1", "N", "all"); nothing: the backend's
  // default (gpu: every order, through its multiple-scattering table;
  // reference: 1, the reference integrator). Each backend checks what it takes.
  std::optional<std::string> scattering_orders;
  // Whether the sun disk is drawn (render --no-sun-disk: the sky alone, as an
  // environment map for an engine that lights with its own sun wants it).
  bool sun_disk = true;
  // Exposure (cd^-1 m^2) for a backend that also produces tone-mapped 8-bit output.
  double exposure = atmosphere::kDefaultExposure;
  // Called now and then with the fraction done, in [0, 1], from the calling
  // thread; may be empty.
  std::function<void(double)> progress;
};

// What a render rebuilt of a GPU renderer's cached work (the renderer's
// RenderReport over every call of one render): a backend that keeps its
// renderer between renders (the GPU backend) rebuilds only what the change
// since its previous render needs.
struct Rebuilds {
  bool transmittance = false;        // the transmittance table
  bool multiple_scattering = false;  // the multiple-scattering table
  bool colour_fit = false;           // the RGB mode's colour weights
  bool sky_view = false;             // the sky-view table
  bool aerial_volume = false;        // the aerial-perspective volume
  bool programs = false;             // a pass's program compiled and linked
};

// What a backend produced.
struct RenderOutput {
  // Linear sRGB in cd m^-2 (alpha 0 where there is no ray). Always filled.
  atmosphere::Image image;
  // An already tone-mapped and sRGB-encoded version (as read back from a GPU's
  // sRGB8 target, made with RenderOptions::exposure); when present it is what a
  // .png output gets, otherwise the PNG is encoded from `image`.
  std::optional<atmosphere::Srgb8Image> srgb8;
  // A short backend-specific note for the summary line, e.g. "48 wavelengths,
  // 3.1e+07 samples/s".
  std::string summary;
  // What this render rebuilt; nothing for a backend without cached tables (the
  // reference).
  std::optional<Rebuilds> rebuilds;
};

// The most wavelengths a spectral backend takes (the reference's limit; a
// backend may take fewer: Backend::max_wavelengths).
constexpr int kMaxWavelengthCount = 1000;

class Backend {
 public:
  virtual ~Backend() = default;

  // Adds backend-specific options to the `render` subcommand (put them in an
  // option group named after the backend). Called once for every registered
  // backend before parsing, so option names must not clash between backends.
  virtual void add_options(CLI::App& render) { (void)render; }

  // Checks the values of this backend's own options and `options` after parsing
  // (only for the selected backend); an error is a usage error (exit code 2).
  virtual atmosphere::Status check_options(const RenderOptions& options) const {
    (void)options;
    return atmosphere::Status::ok_status();
  }

  // The largest RenderOptions::wavelengths this backend takes: prepare_render
  // checks the count against it, so that one message states the valid range.
  virtual int max_wavelengths() const { return kMaxWavelengthCount; }

  // Renders. `params` has been validated; `view` has the size and camera. An
  // error is a failure at run time (exit code 1). A backend may keep state
  // between calls on one object (the GPU backend keeps its GL context and
  // renderer, so a sweep's renders rebuild only what changed); each call's
  // output is the same as a fresh backend's.
  virtual atmosphere::Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                                                  const atmosphere::SkyView& view,
                                                  const RenderOptions& options) = 0;
};

struct BackendInfo {
  std::string name;         // as given to --backend
  std::string description;  // one line, for --help
  int priority = 0;         // the highest is the default
  std::function<std::unique_ptr<Backend>()> create;
};

// Registers a backend at static-initialisation time.
struct BackendRegistration {
  BackendRegistration(std::string name, std::string description, int priority,
                      std::function<std::unique_ptr<Backend>()> create);
};

// The registered backends, highest priority first (ties by name).
std::vector<BackendInfo> registered_backends();
// The name of the default backend (highest priority).
std::string default_backend_name();

}  // namespace atmosphere_render
