// `atmosphere-render probe`: one view ray through the reference integrator,
// printed as one JSON object on stdout; with --distance, also the segment to a
// scene point on that ray (aerial perspective, fog) and the point composited.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/reference.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"
#include "commands.h"

namespace atmosphere_render {
namespace {

struct ProbeArgs {
  AtmosphereChoice atmosphere;
  double altitude_m = 1.0;
  double view_zenith_deg = 0.0;
  double view_azimuth_deg = 0.0;
  double sun_zenith_deg = 80.0;
  double sun_azimuth_deg = 0.0;
  std::string wavelengths;  // empty: the reference's 48
  int view_samples = atmosphere::ReferenceOptions{}.view_samples;
  int shadow_samples = atmosphere::ReferenceOptions{}.shadow_samples;
  double distance_m = 0.0;   // the scene point's distance along the view ray (with --distance)
  std::string scene_colour;  // "R,G,B", linear sRGB in cd m^-2 (default black)
};

// A GL fog mode (not the medium, which is part of every trace) is on.
bool gl_fog_on(const atmosphere::AtmosphereParams& params) {
  return params.fog && params.fog->mode != atmosphere::FogMode::kMedium;
}

int run_probe(CLI::App& app, ProbeArgs& args) {
  const std::string cmd = "probe";
  auto usage = [&](const std::string& message) { return usage_error(cmd, message); };

  for (const atmosphere::Status& s : {
           check_range("--altitude", args.altitude_m, 0.0, 1.0e9, "m"),
           check_range("--view-zenith", args.view_zenith_deg, 0.0, 180.0, "degrees"),
           check_range("--view-azimuth", args.view_azimuth_deg, -360.0, 360.0, "degrees"),
           check_range("--sun-zenith", args.sun_zenith_deg, 0.0, 180.0, "degrees"),
           check_range("--sun-azimuth", args.sun_azimuth_deg, -360.0, 360.0, "degrees"),
           check_int_range("--view-samples", args.view_samples, 1, 1 << 20),
           check_int_range("--shadow-samples", args.shadow_samples, 1, 1 << 20),
           check_range("--distance", args.distance_m, 0.0, 1.0e9, "m"),
       }) {
    if (!s) return usage(s.message());
  }
  const bool scene = app.count("--distance") > 0;
  glm::dvec3 scene_colour(0.0);
  if (app.count("--scene-colour") > 0) {
    if (!scene) {
      return usage(
          "--scene-colour needs --distance M (the scene point's distance along the "
          "view ray, m)");
    }
    auto colour = parse_linear_srgb(args.scene_colour, "--scene-colour");
    if (!colour) return usage(colour.message());
    scene_colour = *colour;
  }

  atmosphere::ReferenceOptions options;
  if (app.count("--wavelengths") > 0) {
    auto list = parse_wavelength_list(args.wavelengths, "--wavelengths");
    if (!list) return usage(list.message());
    options.wavelengths_nm = *list;
  }
  options.view_samples = args.view_samples;
  options.shadow_samples = args.shadow_samples;
  options.threads = 1;
  options.sun_disk = false;

  auto params = load_atmosphere(args.atmosphere);
  if (!params) return usage(params.message());

  atmosphere::SkyView view;
  view.altitude_m = args.altitude_m;
  view.sun_elevation_rad = atmosphere::radians(90.0 - args.sun_zenith_deg);
  view.sun_azimuth_rad = atmosphere::radians(args.sun_azimuth_deg);
  const glm::dvec3 position = atmosphere::camera_position(params->bottom_radius_m, view);
  const glm::dvec3 sun = atmosphere::sun_direction(view);
  const glm::dvec3 direction = atmosphere::direction_from_angles(
      atmosphere::radians(90.0 - args.view_zenith_deg), atmosphere::radians(args.view_azimuth_deg));

  const atmosphere::ReferenceIntegrator integrator(*params, options);
  const atmosphere::RayResult ray = integrator.trace(position, direction, sun);

  const glm::dvec3 xyz = atmosphere::spectrum_to_xyz(integrator.xyz_weights(), ray.radiance);
  const glm::dvec3 rgb = atmosphere::xyz_to_linear_srgb(xyz);
  nlohmann::ordered_json out;
  out["wavelengths_nm"] = options.wavelengths_nm;
  out["optical_depth"] = ray.optical_depth;
  out["transmittance"] = ray.transmittance;
  out["radiance"] = ray.radiance;
  out["luminance_cd_m2"] = xyz.y;
  out["xyz"] = {xyz.x, xyz.y, xyz.z};
  out["srgb_linear"] = {rgb.r, rgb.g, rgb.b};
  out["meets_ground"] = ray.meets_ground;
  if (scene) {
    // The probe looks along the camera's forward axis, so the eye-plane depth
    // of the scene point is its radial distance: c is the same for either.
    const atmosphere::RayResult segment =
        integrator.trace_segment(position, direction, sun, args.distance_m);
    const atmosphere::CompositedPoint point =
        integrator.composite(segment, scene_colour, args.distance_m);
    out["aerial_transmittance"] = segment.transmittance;
    out["aerial_inscatter"] = segment.radiance;
    out["composited_srgb_linear"] = {point.srgb.r, point.srgb.g, point.srgb.b};
    if (gl_fog_on(*params)) out["fog_factor"] = point.fog_factor;
  }
  std::cout << out.dump(2) << "\n";
  if (!std::cout) return runtime_error(cmd, "cannot write to stdout");
  return kExitOk;
}

}  // namespace

Command add_probe_command(CLI::App& parent) {
  auto args = std::make_shared<ProbeArgs>();
  CLI::App* app = parent.add_subcommand(
      "probe", "Trace one view ray with the reference integrator and print one JSON object");
  app->footer(
      "Output keys: wavelengths_nm; optical_depth and transmittance along the view ray until\n"
      "it leaves the atmosphere or meets the ground; radiance (single scattering + ground,\n"
      "W m^-2 sr^-1 nm^-1, sun disk excluded); luminance_cd_m2; xyz and srgb_linear (cd m^-2);\n"
      "meets_ground. With --distance, for the segment to that scene point:\n"
      "aerial_transmittance and aerial_inscatter (W m^-2 sr^-1 nm^-1, per wavelength),\n"
      "composited_srgb_linear (the --scene-colour seen through it, cd m^-2) and, when the\n"
      "parameters' fog is a GL mode (linear, exp, exp2), fog_factor. Colour integrates the\n"
      "radiance reconstructed piecewise-linearly between the given wavelengths: from only a\n"
      "few --wavelengths, xyz is a coarse reconstruction.");
  add_atmosphere_options(*app, args->atmosphere);
  app->add_option("--altitude", args->altitude_m, "Camera altitude above the ground, m")
      ->capture_default_str();
  app->add_option("--view-zenith", args->view_zenith_deg,
                  "View direction's angle from the zenith, degrees [0, 180]")
      ->capture_default_str();
  app->add_option("--view-azimuth", args->view_azimuth_deg,
                  "View direction's azimuth, degrees (from +x toward +y)")
      ->capture_default_str();
  app->add_option("--sun-zenith", args->sun_zenith_deg,
                  "Sun's angle from the zenith, degrees [0, 180]")
      ->capture_default_str();
  app->add_option("--sun-azimuth", args->sun_azimuth_deg, "Sun's azimuth, degrees")
      ->capture_default_str();
  app->add_option("--wavelengths", args->wavelengths,
                  "Comma-separated wavelengths in nm, strictly increasing, in [360, 830], "
                  "e.g. 400,550,700 (default: every 10 nm, 360-830; xyz from a few "
                  "wavelengths is a coarse reconstruction)");
  app->add_option("--view-samples", args->view_samples, "Quadrature nodes along the view ray")
      ->capture_default_str();
  app->add_option("--shadow-samples", args->shadow_samples,
                  "Quadrature nodes along each shadow ray")
      ->capture_default_str();
  app->add_option("--distance", args->distance_m,
                  "A scene point this far along the view ray, m [0, 1e9] (clipped to the "
                  "ground and the top of the atmosphere): also report the segment to it");
  app->add_option("--scene-colour", args->scene_colour,
                  "The scene point's colour R,G,B: linear sRGB, cd m^-2, each >= 0 "
                  "(default 0,0,0; needs --distance)");
  return Command{app, [app, args] { return run_probe(*app, *args); }};
}

}  // namespace atmosphere_render
