// atmosphere-compare: renders a suite of views on the GPU (OSMesa) and with the
// double-precision reference, and prints their differences as a table: mean,
// p99 and max relative luminance error and CIEDE2000 (tone-mapped at an exposure
// that puts the reference's mean luminance at 1/2). The same comparison as
// tests/test_gpu_vs_reference.cpp, at any size.
//
//   atmosphere-compare [--size 128] [--equirect-size 256x128] [--gpu-wavelengths 16 24]
//                      [--mode spectral|rgb|both] [--shadow table|march]
//                      [--view-samples 16 32] [--reference-wavelengths 48]
//                      [--reference-view-samples 256] [--preset earth]
//                      [--transmittance 512x256x250 128x64x64]
// --gpu-wavelengths, --view-samples and --transmittance (the transmittance
// table's width x height x quadrature intervals) take one or more values:
// every combination is compared against the same reference render of each
// view (the expensive part), one row each.
//
// --scattering-orders all compares the GPU's multiple scattering (the
// multiple-scattering table) against the reference's single scattering plus
// the path tracer's orders 2 and up (path_tracer.h, --ms-samples paths per
// wavelength per pixel at --ms-wavelengths wavelengths): the deterministic
// first order keeps the Monte Carlo noise to the smaller part. Each row then
// also gives the multiple scattering's mean share of the luminance and the
// p99 of its standard error relative to the total (the noise floor of the
// errors beside it).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/headless.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/path_tracer.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "stdout_check.h"

namespace {

using namespace atmosphere;

bool parse_size(const std::string& text, int* w, int* h) {
  return std::sscanf(text.c_str(), "%dx%d", w, h) == 2 && *w > 0 && *h > 0;
}

bool parse_table(const std::string& text, int* w, int* h, int* samples) {
  return std::sscanf(text.c_str(), "%dx%dx%d", w, h, samples) == 3 && *w > 0 && *h > 0 &&
         *samples > 0;
}

int run(int argc, char** argv) {
  CLI::App app{"Compare the GPU sky with the reference integrator over a suite of views"};
  int fisheye_size = 64;
  std::string equirect_size = "128x64";
  std::vector<int> gpu_wavelengths = {ColourSettings::kDefaultSpectralWavelengths};
  std::string mode = "both";
  std::string shadow = "table";
  std::vector<int> view_samples = {DrawOptions{}.view_samples};
  int reference_wavelengths = 48;
  int reference_view_samples = ReferenceOptions{}.view_samples;
  int reference_shadow_samples = ReferenceOptions{}.shadow_samples;
  std::string preset_name = "earth";
  std::vector<double> elevations = {-4, 2, 10, 30, 60, 90};
  std::string sky = "table";
  std::string sky_view_size;
  int sky_view_samples = QualitySettings{}.sky_view_samples;
  std::string error_images;
  std::vector<double> altitudes = {0, 1000, 10000, 60000, 100000};
  std::vector<std::string> tables;
  std::string orders = "1";
  int ms_samples = 512;
  int ms_wavelengths = 16;
  std::vector<std::string> ms_tables;
  int ms_orders = 0;
  app.add_option("--size", fisheye_size, "Fisheye size (square), pixels")->capture_default_str();
  app.add_option("--equirect-size", equirect_size, "Equirect size WxH")->capture_default_str();
  app.add_option("--gpu-wavelengths", gpu_wavelengths, "Spectral mode wavelengths (one or more)")
      ->capture_default_str();
  app.add_option("--mode", mode, "spectral, rgb or both")
      ->check(CLI::IsMember({"spectral", "rgb", "both"}))
      ->capture_default_str();
  app.add_option("--shadow", shadow, "table or march")
      ->check(CLI::IsMember({"table", "march"}))
      ->capture_default_str();
  app.add_option("--view-samples", view_samples, "GPU view-ray samples (one or more)")
      ->capture_default_str();
  app.add_option("--reference-wavelengths", reference_wavelengths)->capture_default_str();
  app.add_option("--reference-view-samples", reference_view_samples)->capture_default_str();
  app.add_option("--reference-shadow-samples", reference_shadow_samples)->capture_default_str();
  app.add_option("--preset", preset_name)->capture_default_str();
  app.add_option("--scattering-orders", orders, "1 (single scattering) or all")
      ->check(CLI::IsMember({"1", "all"}))
      ->capture_default_str();
  app.add_option("--ms-samples", ms_samples, "Path tracer paths per wavelength per pixel")
      ->check(CLI::Range(2, 1 << 24))
      ->capture_default_str();
  app.add_option("--ms-table", ms_tables,
                 "Multiple-scattering tables WxHxZxAxS[xI] (size, zenith and azimuth "
                 "directions, samples, iterations), one or more");
  app.add_option("--ms-orders", ms_orders,
                 "Path tracer: the highest order, 0 (every order) or N >= 2 (orders 2..N)")
      ->check(CLI::IsMember({0}) | CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--ms-wavelengths", ms_wavelengths, "Path tracer wavelengths")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--elevations", elevations, "Sun elevations, degrees")->capture_default_str();
  app.add_option("--altitudes", altitudes, "Camera altitudes, m")->capture_default_str();
  app.add_option("--sky", sky, "table (the sky-view table) or march")
      ->check(CLI::IsMember({"table", "march"}))
      ->capture_default_str();
  app.add_option("--sky-view-size", sky_view_size, "Sky-view table WxH (default: the library's)");
  app.add_option("--sky-view-samples", sky_view_samples, "Sky-view table march intervals")
      ->capture_default_str();
  app.add_option("--transmittance", tables,
                 "Transmittance tables WxHxS (width, height, quadrature intervals; one or more; "
                 "default: the library's)");
  app.add_option(
      "--error-images", error_images,
      "Directory for a PNG of each view's relative luminance error (white = 10%; yellow: "
      "the GPU too bright, red: too dark) and PFMs of the GPU and reference images");
  CLI11_PARSE(app, argc, argv);
  QualitySettings quality;
  quality.sky = sky == "march" ? SkyMethod::kMarch : SkyMethod::kSkyViewTable;
  quality.sky_view_samples = sky_view_samples;
  if (!sky_view_size.empty() &&
      !parse_size(sky_view_size, &quality.sky_view_width, &quality.sky_view_height)) {
    std::fprintf(stderr, "atmosphere-compare: --sky-view-size must be WxH, got %s\n",
                 sky_view_size.c_str());
    return 2;
  }

  int eq_w = 0;
  int eq_h = 0;
  if (!parse_size(equirect_size, &eq_w, &eq_h)) {
    std::fprintf(stderr, "atmosphere-compare: --equirect-size must be WxH, got %s\n",
                 equirect_size.c_str());
    return 2;
  }
  Result<AtmosphereParams> params = preset(preset_name);
  if (!params) {
    std::fprintf(stderr, "atmosphere-compare: %s\n", params.message().c_str());
    return 2;
  }
  Result<HeadlessContext> context = HeadlessContext::create();
  if (!context) {
    std::fprintf(stderr, "atmosphere-compare: %s\n", context.message().c_str());
    return 1;
  }
  std::vector<std::pair<std::string, ColourSettings>> colours;
  if (mode != "rgb") {
    for (int n : gpu_wavelengths) {
      colours.emplace_back("spectral" + std::to_string(n), ColourSettings::spectral(n));
    }
  }
  if (mode != "spectral") colours.emplace_back("rgb", ColourSettings::rgb());
  // One renderer per (colour, transmittance table).
  std::vector<std::pair<std::string, QualitySettings>> qualities;
  for (const std::string& t : tables) {
    QualitySettings q = quality;
    if (!parse_table(t, &q.transmittance_width, &q.transmittance_height,
                     &q.transmittance_samples)) {
      std::fprintf(stderr, "atmosphere-compare: --transmittance must be WxHxS, got %s\n",
                   t.c_str());
      return 2;
    }
    qualities.emplace_back("/t" + t, q);
  }
  for (const std::string& t : ms_tables) {
    QualitySettings q = quality;
    const int fields = std::sscanf(
        t.c_str(), "%dx%dx%dx%dx%dx%d", &q.multiple_scattering_width, &q.multiple_scattering_height,
        &q.multiple_scattering_zenith_directions, &q.multiple_scattering_azimuth_directions,
        &q.multiple_scattering_samples, &q.multiple_scattering_iterations);
    if (fields < 5 || !validate(q)) {
      std::fprintf(stderr,
                   "atmosphere-compare: --ms-table must be WxHxZxAxS[xI] (quality.h's "
                   "multiple_scattering_* knobs), got %s\n",
                   t.c_str());
      return 2;
    }
    qualities.emplace_back("/ms" + t, q);
  }
  if (qualities.empty()) qualities.emplace_back("", quality);
  std::vector<std::string> modes;
  std::vector<SkyRenderer> renderers;
  for (const auto& c : colours) {
    for (const auto& q : qualities) {
      Result<SkyRenderer> r = SkyRenderer::create(context->loader());
      if (!r) {
        std::fprintf(stderr, "atmosphere-compare: %s\n", r.message().c_str());
        return 1;
      }
      (void)r.value().set_atmosphere(*params);
      if (Status s = r.value().set_quality(q.second); !s) {
        std::fprintf(stderr, "atmosphere-compare: %s\n", s.message().c_str());
        return 2;
      }
      if (Status s = r.value().set_colour(c.second); !s) {
        std::fprintf(stderr, "atmosphere-compare: %s\n", s.message().c_str());
        return 2;
      }
      modes.push_back(c.first + q.first);
      renderers.push_back(std::move(r).value());
    }
  }
  ReferenceOptions reference_options;
  reference_options.wavelengths_nm = uniform_wavelengths(reference_wavelengths);
  reference_options.view_samples = reference_view_samples;
  reference_options.shadow_samples = reference_shadow_samples;
  const ReferenceIntegrator reference(*params, reference_options);
  const bool multiple = orders == "all";
  PathTracerOptions tracer_options;
  tracer_options.wavelengths_nm = uniform_wavelengths(ms_wavelengths);
  tracer_options.samples = ms_samples;
  tracer_options.min_order = 2;
  tracer_options.max_orders = ms_orders;
  tracer_options.sun_disk = false;
  tracer_options.view_samples = reference_view_samples;
  tracer_options.shadow_samples = reference_shadow_samples;
  const PathTracer tracer(*params, tracer_options);
  // One row per (mode, view samples).
  struct Variant {
    size_t mode = 0;
    DrawOptions draw;
    std::string name;
  };
  std::vector<Variant> variants;
  std::string samples_text;
  for (int n : view_samples) samples_text += (samples_text.empty() ? "" : ",") + std::to_string(n);
  for (size_t m = 0; m < modes.size(); ++m) {
    for (int n : view_samples) {
      Variant v;
      v.mode = m;
      v.draw.view_samples = n;
      v.draw.multiple_scattering = multiple;
      v.draw.shadow =
          shadow == "march" ? ShadowMode::kShadowMarch : ShadowMode::kTransmittanceTable;
      v.name = modes[m] + (view_samples.size() > 1 ? "/v" + std::to_string(n) : "");
      variants.push_back(v);
    }
  }

  std::printf(
      "GPU (%s) vs reference (%d wavelengths, %d view / %d shadow samples), preset %s, "
      "GPU view samples %s, shadow %s\n",
      context->description().c_str(), reference_wavelengths, reference_view_samples,
      reference_shadow_samples, preset_name.c_str(), samples_text.c_str(), shadow.c_str());
  std::printf("%-9s %9s %6s %-24s %9s %9s %9s %8s %8s %8s%s\n", "camera", "alt_m", "sun", "mode",
              "mean_dL", "p99_dL", "max_dL", "mean_dE", "p99_dE", "max_dE",
              multiple ? "  ms_share  p99_noise" : "");
  struct Worst {
    double mean = 0, p99 = 0, de_mean = 0, de_p99 = 0;
  };
  std::vector<Worst> worst(variants.size());
  const auto begin = std::chrono::steady_clock::now();
  for (CameraModel model : {CameraModel::kFisheye, CameraModel::kEquirect}) {
    for (double altitude : altitudes) {
      for (double elevation : elevations) {
        SkyView view;
        view.camera.model = model;
        view.camera.width = model == CameraModel::kFisheye ? fisheye_size : eq_w;
        view.camera.height = model == CameraModel::kFisheye ? fisheye_size : eq_h;
        view.altitude_m = altitude;
        view.sun_elevation_rad = radians(elevation);
        view.sun_azimuth_rad = radians(30.0);
        Image ref = reference.render(view);
        double ms_share = 0.0;
        double ms_noise_p99 = 0.0;
        if (multiple) {
          const PathTracer::Rendered ms = tracer.render(view);
          std::vector<double> noise;
          double total = 0.0, part = 0.0;
          for (int y = 0; y < ref.height; ++y) {
            for (int x = 0; x < ref.width; ++x) {
              const double l_ms = luminance_of_linear_srgb(glm::dvec3(ms.image.at(x, y)));
              const double l = luminance_of_linear_srgb(glm::dvec3(ref.at(x, y))) + l_ms;
              const double se = luminance_of_linear_srgb(glm::dvec3(ms.standard_error.at(x, y)));
              ref.at(x, y) += glm::vec4(glm::vec3(ms.image.at(x, y)), 0.0f);
              if (l > 0.0) noise.push_back(se / l);
              total += l;
              part += l_ms;
            }
          }
          ms_share = total > 0.0 ? part / total : 0.0;
          if (!noise.empty()) {
            std::sort(noise.begin(), noise.end());
            ms_noise_p99 = noise[static_cast<size_t>(0.99 * static_cast<double>(noise.size() - 1))];
          }
        }
        Result<OffscreenTarget> target =
            OffscreenTarget::create(context->loader(), view.camera.width, view.camera.height);
        if (!target) {
          std::fprintf(stderr, "atmosphere-compare: %s\n", target.message().c_str());
          return 1;
        }
        for (size_t m = 0; m < variants.size(); ++m) {
          target->clear(0.0f);
          if (Status s =
                  renderers[variants[m].mode].draw(view, target->draw_target(), variants[m].draw);
              !s) {
            std::fprintf(stderr, "atmosphere-compare: %s\n", s.message().c_str());
            return 1;
          }
          Result<Image> gpu = target->read();
          if (!gpu) {
            std::fprintf(stderr, "atmosphere-compare: %s\n", gpu.message().c_str());
            return 1;
          }
          const ImageDifference d = compare_images(*gpu, ref);
          if (!error_images.empty()) {
            Srgb8Image errors(gpu->width, gpu->height, 3);
            for (int y = 0; y < gpu->height; ++y) {
              for (int x = 0; x < gpu->width; ++x) {
                const double a = luminance_of_linear_srgb(glm::dvec3(gpu->at(x, y)));
                const double e = luminance_of_linear_srgb(glm::dvec3(ref.at(x, y)));
                const double rel = e > 0.0 ? std::abs(a - e) / e : 0.0;
                const auto v =
                    static_cast<std::uint8_t>(std::lround(255.0 * std::min(rel / 0.1, 1.0)));
                std::uint8_t* p = errors.at(x, y);
                p[0] = v;
                p[1] = a > e ? v : 0;  // yellow: too bright; red: too dark
                p[2] = 0;
              }
            }
            std::string variant_name = variants[m].name;
            std::replace(variant_name.begin(), variant_name.end(), '/', '_');
            char name[200];
            std::snprintf(name, sizeof name, "%s/%s_%.0fm_sun%.0f_%s.png", error_images.c_str(),
                          model == CameraModel::kFisheye ? "fisheye" : "equirect", altitude,
                          elevation, variant_name.c_str());
            // The two images themselves, linear, for a closer look.
            const std::string stem(name, std::strlen(name) - 4);
            for (const Status& s : {write_png(name, errors), write_pfm(stem + "_gpu.pfm", *gpu),
                                    write_pfm(stem + "_reference.pfm", ref)}) {
              if (!s) {
                std::fprintf(stderr, "atmosphere-compare: %s\n", s.message().c_str());
                return 1;
              }
            }
          }
          std::printf("%-9s %9.0f %6.1f %-24s %8.3f%% %8.3f%% %8.2f%% %8.3f %8.3f %8.3f",
                      model == CameraModel::kFisheye ? "fisheye" : "equirect", altitude, elevation,
                      variants[m].name.c_str(), 100 * d.mean_relative_luminance_error,
                      100 * d.p99_relative_luminance_error, 100 * d.max_relative_luminance_error,
                      d.mean_delta_e2000, d.p99_delta_e2000, d.max_delta_e2000);
          if (multiple) std::printf("  %7.2f%%  %8.3f%%", 100 * ms_share, 100 * ms_noise_p99);
          std::printf("\n");
          Worst& w = worst[m];
          w.mean = std::max(w.mean, d.mean_relative_luminance_error);
          w.p99 = std::max(w.p99, d.p99_relative_luminance_error);
          w.de_mean = std::max(w.de_mean, d.mean_delta_e2000);
          w.de_p99 = std::max(w.de_p99, d.p99_delta_e2000);
        }
        atmosphere_render::flush_c_stdout();
      }
    }
  }
  for (size_t m = 0; m < variants.size(); ++m) {
    std::printf("worst %-24s mean_dL %.3f%%  p99_dL %.3f%%  mean_dE %.3f  p99_dE %.3f\n",
                variants[m].name.c_str(), 100 * worst[m].mean, 100 * worst[m].p99, worst[m].de_mean,
                worst[m].de_p99);
  }
  std::printf("total %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  atmosphere_render::watch_stdout();
  return atmosphere_render::exit_checking_stdout("atmosphere-compare", run(argc, argv));
}
