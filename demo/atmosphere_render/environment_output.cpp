#include "environment_output.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/spherical_harmonics.h"

namespace atmosphere_render {
namespace {

using atmosphere::CameraModel;
using atmosphere::Status;

nlohmann::json rgb(const glm::dvec3& v) { return nlohmann::json::array({v.r, v.g, v.b}); }

nlohmann::json coefficients(const atmosphere::ShCoefficients& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const glm::dvec3& v : c) list.push_back(rgb(v));
  return list;
}

}  // namespace

Status check_environment_options(const EnvironmentArgs& args, CameraModel model, const Size& size) {
  if (model == CameraModel::kCubemap && !atmosphere::is_cross_size(size.width, size.height)) {
    return atmosphere::Error{
        "--size: " + std::to_string(size.width) + "x" + std::to_string(size.height) +
        " is not a cubemap cross; valid: 4N x 3N for faces of N pixels, e.g. 1024x768 (N = "
        "256) or 64x48 (N = 16)"};
  }
  if (args.cubemap_faces && model != CameraModel::kCubemap) {
    return atmosphere::Error{
        "--cubemap-faces needs --camera cubemap (it writes the cube's six faces as separate "
        "files instead of the cross)"};
  }
  if (!args.sh_file.empty() && model != CameraModel::kEquirect && model != CameraModel::kCubemap) {
    return atmosphere::Error{
        "--sh-irradiance needs an image of the whole sphere: --camera equirect or --camera "
        "cubemap"};
  }
  return Status::ok_status();
}

std::array<std::string, atmosphere::kCubeFaceCount> cubemap_face_paths(const std::string& output) {
  const size_t slash = output.find_last_of('/');
  const size_t dot = output.find_last_of('.');
  const bool has_extension =
      dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = has_extension ? output.substr(0, dot) : output;
  const std::string extension = has_extension ? output.substr(dot) : "";
  std::array<std::string, atmosphere::kCubeFaceCount> paths;
  for (int face = 0; face < atmosphere::kCubeFaceCount; ++face) {
    paths[static_cast<size_t>(face)] = stem + "_" + atmosphere::cube_face_name(face) + extension;
  }
  return paths;
}

std::string describe_face_paths(const std::string& output) {
  const std::string px = cubemap_face_paths(output)[0];
  const size_t at = px.rfind("_px");
  return px.substr(0, at) + "_{px,nx,py,ny,pz,nz}" + px.substr(at + 3);
}

Status write_cubemap_faces(const std::string& output, const atmosphere::Image& cross,
                           double exposure) {
  if (!atmosphere::is_cross_size(cross.width, cross.height)) {
    return atmosphere::Error{"cannot write the faces of '" + output +
                             "': the image is not a cross"};
  }
  const auto faces = atmosphere::split_cross(cross);
  const auto paths = cubemap_face_paths(output);
  for (size_t face = 0; face < faces.size(); ++face) {
    const Status written = atmosphere::write_image(paths[face], faces[face], exposure);
    if (!written) return written;
  }
  return Status::ok_status();
}

Status write_sh_irradiance(const std::string& path, const atmosphere::Image& image,
                           const atmosphere::SkyView& view, double sun_angular_radius_rad,
                           bool sun_disk) {
  const atmosphere::Camera& camera = view.camera;
  const glm::dvec3 sun = atmosphere::sun_direction(view);
  // The disk's pixels: their centre ray within its radius, with 2% to spare for
  // the GPU's float cosine (1 - cos(radius) is 1.1e-5, resolved to 0.5%).
  atmosphere::Image sky = image;
  int skipped = 0;
  if (sun_disk && sky.width == camera.width && sky.height == camera.height) {
    const double cos_radius = std::cos(1.02 * sun_angular_radius_rad);
    for (int y = 0; y < sky.height; ++y) {
      for (int x = 0; x < sky.width; ++x) {
        const auto d = atmosphere::view_direction(camera, x + 0.5, y + 0.5);
        if (d && glm::dot(*d, sun) >= cos_radius && sky.at(x, y).a > 0.0f) {
          sky.at(x, y).a = 0.0f;
          ++skipped;
        }
      }
    }
  }
  auto radiance = atmosphere::project_environment_map(sky, camera, atmosphere::ShFrame::kCubeAxes);
  if (!radiance) return atmosphere::Error{"cannot write '" + path + "': " + radiance.message()};
  const atmosphere::ShCoefficients irradiance = atmosphere::sh_irradiance_from_radiance(*radiance);
  nlohmann::json j;
  j["description"] =
      "Spherical-harmonic irradiance of the sky (bands 0-2), per linear sRGB channel "
      "(docs/environment_maps.md)";
  j["basis"] =
      "real orthonormal spherical harmonics, no Condon-Shortley phase, index l(l+1)+m: Y00, "
      "Y1-1 (y), Y10 (z), Y11 (x), Y2-2 (xy), Y2-1 (yz), Y20 (3z^2-1), Y21 (xz), Y22 (x^2-y^2)";
  j["axes"] =
      "GL cube map axes: +x azimuth 0 on the horizon, +y the zenith, +z azimuth -90 degrees "
      "(world (x, y, z) -> (x, z, -y))";
  j["irradiance_units"] = "cd m^-2 sr (lux per channel): E(n) = sum_k irradiance[k] Y_k(n)";
  j["radiance_units"] = "cd m^-2 sr: L(w) ~ sum_k radiance[k] Y_k(w), band-limited";
  j["cosine_factors"] =
      nlohmann::json::array({atmosphere::sh_cosine_factor(0), atmosphere::sh_cosine_factor(1),
                             atmosphere::sh_cosine_factor(2)});
  j["camera"] = camera.model == CameraModel::kCubemap ? "cubemap" : "equirect";
  j["width"] = camera.width;
  j["height"] = camera.height;
  j["irradiance"] = coefficients(irradiance);
  j["radiance"] = coefficients(*radiance);
  // The irradiance of a surface facing up (the zenith, cube +y) and down, as a
  // quick check of the numbers.
  j["irradiance_up"] = rgb(atmosphere::evaluate_sh(irradiance, {0.0, 1.0, 0.0}));
  j["irradiance_down"] = rgb(atmosphere::evaluate_sh(irradiance, {0.0, -1.0, 0.0}));
  // The sun is not in the coefficients: its direction (cube axes, toward the
  // sun) for the engine's directional light, and how many disk pixels were skipped.
  j["sun"] = {{"direction", rgb(atmosphere::world_to_cube_axes(sun))},
              {"angular_radius_rad", sun_angular_radius_rad},
              {"in_coefficients", false},
              {"disk_pixels_skipped", skipped}};
  const std::string text = j.dump(2) + "\n";
  return atmosphere::write_file_atomically(path,
                                           std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace atmosphere_render
