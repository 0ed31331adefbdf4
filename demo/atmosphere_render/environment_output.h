// The environment-map outputs of `atmosphere-render render`: the cubemap camera's
// size rule, its six face files (--cubemap-faces) and the spherical-harmonic
// irradiance file (--sh-irradiance), with the checks of their flags. The
// conventions are documented in docs/environment_maps.md.
#pragma once

#include <array>
#include <string>

#include "atmosphere/camera.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/image.h"
#include "atmosphere/result.h"
#include "cli_common.h"

namespace atmosphere_render {

// The cubemap camera's default size: faces of 256 pixels (a common size for an
// engine's sky cube map, a power of two for its mip chain).
constexpr Size kCubemapDefaultSize = {1024, 768};

// The environment flags as given.
struct EnvironmentArgs {
  bool cubemap_faces = false;  // --cubemap-faces
  std::string sh_file;         // --sh-irradiance FILE (empty: not given)
};

// Checks the flags against the camera and the size (a usage error names the
// flag, the problem and what is valid): a cubemap is 4N x 3N; --cubemap-faces
// needs --camera cubemap; --sh-irradiance needs --camera equirect or cubemap.
atmosphere::Status check_environment_options(const EnvironmentArgs& args,
                                             atmosphere::CameraModel model, const Size& size);

// The six face file names for an output name: the stem + "_" + the face's name
// (px, nx, py, ny, pz, nz) + the extension, e.g. sky.exr -> sky_px.exr, ...
std::array<std::string, atmosphere::kCubeFaceCount> cubemap_face_paths(const std::string& output);

// The face paths for the summary line: stem_{px,nx,py,ny,pz,nz}.ext.
std::string describe_face_paths(const std::string& output);

// Writes the six faces of a cross image to cubemap_face_paths(output), each
// file atomically, by extension as write_image does (PNG tone-mapped with
// `exposure`).
atmosphere::Status write_cubemap_faces(const std::string& output, const atmosphere::Image& cross,
                                       double exposure);

// Writes the spherical-harmonic radiance and irradiance coefficients of the sky
// in an equirect or cubemap image of `view` as JSON (in GL cube axes;
// docs/environment_maps.md), atomically. The sun disk is left out: when it was
// drawn (`sun_disk`), the pixels whose centre ray falls on it (within
// `sun_angular_radius_rad`) are skipped: a texel that shows the disk would count
// it over its own solid angle rather than the disk's; the file gives the sun's
// direction for an engine's own sun light.
atmosphere::Status write_sh_irradiance(const std::string& path, const atmosphere::Image& image,
                                       const atmosphere::SkyView& view,
                                       double sun_angular_radius_rad, bool sun_disk);

}  // namespace atmosphere_render
