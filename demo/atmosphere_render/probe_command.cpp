// `atmosphere-render probe`: one view ray through the reference integrator
// (or, with --scattering-orders N > 1 or all, the path tracer for its
// radiance), printed as one JSON object on stdout; with --distance, also the segment to a
// scene point on that ray (aerial perspective, fog) and the point composited.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/envelope.h"
#include "atmosphere/path_tracer.h"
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
  std::string scattering_orders = "1";
  std::string samples;
  std::string seed;
};

// A GL fog mode (not the medium, which is part of every trace) is on.
bool gl_fog_on(const atmosphere::AtmosphereParams& params) {
  return params.fog && params.fog->mode != atmosphere::FogMode::kMedium;
}

int run_probe(CLI::App& app, ProbeArgs& args) {
  const std::string cmd = "probe";
  auto usage = [&](const std::string& message) { return usage_error(cmd, message); };

  for (const atmosphere::Status& s : {
           check_range("--altitude", args.altitude_m, atmosphere::envelope::kMinCameraAltitudeM,
                       atmosphere::envelope::kMaxCameraAltitudeM, "m"),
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

  const auto given = [&](const char* flag, const std::string& value) {
    return app.count(flag) > 0 ? &value : nullptr;
  };
  const auto scattering =
      parse_scattering_choice(given("--scattering-orders", args.scattering_orders),
                              given("--samples", args.samples), given("--seed", args.seed));
  if (!scattering) return usage(scattering.message());
  if (scattering->path_traced() && scene) {
    return usage(
        "--distance is for --scattering-orders 1 (the reference integrator's aerial "
        "perspective); the path tracer traces whole view rays only");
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

  std::optional<atmosphere::PathTracedRay> traced;
  if (scattering->path_traced()) {
    atmosphere::PathTracerOptions pt;
    pt.wavelengths_nm = options.wavelengths_nm;
    pt.samples = scattering->samples;
    pt.seed = scattering->seed;
    pt.max_orders = scattering->max_orders;
    pt.recorded_orders = scattering->max_orders > 0 ? std::min(scattering->max_orders, 16) : 4;
    pt.view_samples = options.view_samples;
    pt.shadow_samples = options.shadow_samples;
    pt.sun_disk = false;
    auto tracer = atmosphere::make_path_tracer(*params, pt);
    if (!tracer) return usage(tracer.message());
    traced = tracer->trace(position, direction, sun);
  }
  const std::vector<double>& radiance = traced ? traced->radiance : ray.radiance;
  const glm::dvec3 xyz = atmosphere::spectrum_to_xyz(integrator.xyz_weights(), radiance);
  const glm::dvec3 rgb = atmosphere::xyz_to_linear_srgb(xyz);
  nlohmann::ordered_json out;
  out["wavelengths_nm"] = options.wavelengths_nm;
  out["optical_depth"] = ray.optical_depth;
  out["transmittance"] = ray.transmittance;
  out["radiance"] = radiance;
  if (traced) {
    out["radiance_standard_error"] = traced->radiance_standard_error;
    out["scattering_orders"] = scattering->max_orders == 0
                                   ? nlohmann::ordered_json("all")
                                   : nlohmann::ordered_json(scattering->max_orders);
    out["samples"] = scattering->samples;
    out["seed"] = scattering->seed;
    out["radiance_by_order"] = traced->radiance_by_order;
    out["standard_error_by_order"] = traced->standard_error_by_order;
  }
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
  std::cout << out.dump(2) << "\n";  // a failed write: main's exit_checking_stdout
  return kExitOk;
}

}  // namespace

Command add_probe_command(CLI::App& parent) {
  auto args = std::make_shared<ProbeArgs>();
  CLI::App* app =
      parent.add_subcommand("probe",
                            "Trace one view ray with the reference integrator (or the path tracer: "
                            "--scattering-orders) and print one JSON object");
  app->footer(
      "Output keys: wavelengths_nm; optical_depth and transmittance along the view ray until\n"
      "it leaves the atmosphere or meets the ground; radiance (single scattering + ground,\n"
      "W m^-2 sr^-1 nm^-1, sun disk excluded); luminance_cd_m2; xyz and srgb_linear (cd m^-2);\n"
      "meets_ground. With --scattering-orders N > 1 or all, radiance is path traced (every\n"
      "order up to N, the Monte Carlo mean over --samples paths per wavelength) and the\n"
      "output adds radiance_standard_error (per wavelength), scattering_orders, samples, seed,\n"
      "radiance_by_order and standard_error_by_order ([order - 1][wavelength], orders 1..N\n"
      "up to 16, or 1..4 for all). With --distance, for the segment to that scene point:\n"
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
  app->add_option("--scattering-orders", args->scattering_orders,
                  "1: single scattering by the reference integrator (exact quadrature); N >= 2 "
                  "or all: the path tracer, orders 1..N or every order (Monte Carlo, with "
                  "radiance_standard_error)")
      ->capture_default_str();
  app->add_option("--samples", args->samples,
                  "Path tracer: paths per wavelength, 2.." + std::to_string(kMaxPathSamples) +
                      " (default " + std::to_string(atmosphere::PathTracerOptions{}.samples) +
                      "; needs --scattering-orders N >= 2 or all)");
  app->add_option("--seed", args->seed,
                  "Path tracer: the random seed, a non-negative integer (default 1; needs "
                  "--scattering-orders N >= 2 or all)");
  return Command{app, [app, args] { return run_probe(*app, *args); }};
}

}  // namespace atmosphere_render
