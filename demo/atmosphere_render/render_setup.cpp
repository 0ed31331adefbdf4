#include "render_setup.h"

#include <cmath>
#include <iterator>
#include <memory>

#include "atmosphere/envelope.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/text_input.h"
#include "atmosphere/units.h"
#include "demo_scene.h"
#include "environment_output.h"

namespace atmosphere_render {
namespace {

using atmosphere::CameraModel;
using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;

struct CameraChoice {
  const char* name;
  CameraModel model;
  Size default_size;
};
constexpr CameraChoice kCameras[] = {
    {"fisheye", CameraModel::kFisheye, {512, 512}},
    {"perspective", CameraModel::kPerspective, {640, 360}},
    {"equirect", CameraModel::kEquirect, {512, 256}},
    {"cubemap", CameraModel::kCubemap, kCubemapDefaultSize},
};

const CameraChoice* find_camera(const std::string& name) {
  for (const CameraChoice& c : kCameras) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

// A setting's name in messages: render's flag or the spec's field.
struct Name {
  const char* flag;
  const char* field;
};
constexpr Name kCamera{"--camera", "camera"};
constexpr Name kSize{"--size", "size"};
constexpr Name kFov{"--fov", "fov_deg"};
constexpr Name kYaw{"--yaw", "yaw_deg"};
constexpr Name kPitch{"--pitch", "pitch_deg"};
constexpr Name kAltitude{"--altitude", "altitude_m"};
constexpr Name kSunElevation{"--sun-elevation", "sun_elevation_deg"};
constexpr Name kSunAzimuth{"--sun-azimuth", "sun_azimuth_deg"};
constexpr Name kExposure{"--exposure", "exposure"};
constexpr Name kWavelengths{"--wavelengths", "wavelengths"};
constexpr Name kQuality{"--quality", "quality"};

}  // namespace

std::string camera_names() {
  std::vector<std::string> names;
  for (const CameraChoice& c : kCameras) names.emplace_back(c.name);
  return join(names);
}

bool camera_default_size(const std::string& camera, Size* size) {
  const CameraChoice* c = find_camera(camera);
  if (c != nullptr) *size = c->default_size;
  return c != nullptr;
}

Result<PreparedRender> prepare_render(const RenderSettings& s, SettingNames names,
                                      const Backend& backend, bool build_scene) {
  const auto name = [names](const Name& n) {
    return std::string(names == SettingNames::kFlags ? n.flag : n.field);
  };
  const bool demo = s.scene.kind == RenderScene::Kind::kDemo;

  // The camera. The demo scene is drawn through a projection matrix, which only
  // the perspective camera has: it is the demo's default.
  const std::string camera_name = !s.camera.empty() ? s.camera : demo ? "perspective" : "fisheye";
  const CameraChoice* camera = find_camera(camera_name);
  if (camera == nullptr) {
    return Error{name(kCamera) + ": unknown camera '" + atmosphere::excerpt(camera_name) +
                 "'; valid: " + camera_names()};
  }
  if (demo && camera->model != CameraModel::kPerspective) {
    const bool flags = names == SettingNames::kFlags;
    return Error{std::string(flags ? "--scene demo" : "scene \"demo\"") + " needs " +
                 (flags ? "--camera perspective" : "camera \"perspective\"") +
                 " (the scene is rasterised through a projection matrix, which the " + camera_name +
                 " camera has not)" + (flags ? "; --scene-distance M works with any camera" : "")};
  }

  const Size size = s.size ? *s.size : camera->default_size;
  if (camera->model == CameraModel::kCubemap &&
      !atmosphere::is_cross_size(size.width, size.height)) {
    return Error{
        name(kSize) + ": " + std::to_string(size.width) + "x" + std::to_string(size.height) +
        " is not a cubemap cross; valid: 4N x 3N for faces of N pixels, e.g. 1024x768 (N = "
        "256) or 64x48 (N = 16)"};
  }

  for (const Status& st : {
           check_range(name(kSunElevation), s.sun_elevation_deg, -90.0, 90.0, "degrees"),
           check_range(name(kSunAzimuth), s.sun_azimuth_deg, -360.0, 360.0, "degrees"),
           check_range(name(kAltitude), s.altitude_m, atmosphere::envelope::kMinCameraAltitudeM,
                       atmosphere::envelope::kMaxCameraAltitudeM, "m"),
           check_range(name(kYaw), s.yaw_deg, -360.0, 360.0, "degrees"),
           check_range(name(kPitch), s.pitch_deg, -90.0, 90.0, "degrees"),
           check_positive(name(kExposure), s.exposure, "exposure in cd^-1 m^2"),
       }) {
    if (!st) return Error{st.message()};
  }
  if (!std::isfinite(s.fov_deg) || s.fov_deg <= 0.0 || s.fov_deg >= 180.0) {
    return Error{name(kFov) + ": " + format_number(s.fov_deg) +
                 " is out of range; valid: (0, 180) degrees"};
  }

  PreparedRender out;
  out.camera_name = camera_name;
  RenderOptions& options = out.options;
  options.exposure = s.exposure;
  options.sun_disk = s.sun_disk;
  options.scattering_orders = s.scattering_orders;
  if (s.wavelengths) {
    const Status st =
        check_int_range(name(kWavelengths), *s.wavelengths, 1, backend.max_wavelengths());
    if (!st) return Error{st.message()};
    options.wavelengths = static_cast<int>(*s.wavelengths);
  }
  if (s.quality) {
    // A preset's name, or a configuration as `bench` names it (key=value ...).
    const bool configuration = s.quality->find('=') != std::string::npos;
    auto quality = configuration ? atmosphere::parse_render_quality(*s.quality)
                                 : atmosphere::quality_preset(*s.quality);
    if (!quality) {
      return Error{name(kQuality) + ": " + quality.message() +
                   " (or a configuration as `bench` names it, e.g. \"" +
                   atmosphere::to_string(atmosphere::RenderQuality{}) + "\")"};
    }
    options.quality = *quality;
    out.quality_note = "quality " + (configuration ? atmosphere::to_string(*quality) : *s.quality);
  }

  out.view = sky_view_in_degrees(s, camera->model, size.width, size.height);
  const atmosphere::SkyView& view = out.view;
  options.scene = s.scene;
  if (demo && build_scene) {
    // The demo's shading depends on the sun.
    options.scene.demo =
        std::make_shared<const DemoScene>(make_demo_scene(atmosphere::sun_direction(view)));
  }
  return out;
}

}  // namespace atmosphere_render
