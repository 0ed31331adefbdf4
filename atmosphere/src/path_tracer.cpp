#include "atmosphere/path_tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "parallel_rows.h"
#include "path_tracer_paths.h"

namespace atmosphere {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The largest number of orders reported one by one (each costs a running mean
// per wavelength per sample chunk).
constexpr int kMaxRecordedOrders = 4096;

}  // namespace

Status validate(const PathTracerOptions& o) {
  std::string problems;
  const auto problem = [&](const std::string& line) {
    if (!problems.empty()) problems += '\n';
    problems += line;
  };
  if (o.wavelengths_nm.empty()) problem("wavelengths_nm is empty; valid: one or more wavelengths");
  for (size_t i = 0; i < o.wavelengths_nm.size(); ++i) {
    const double l = o.wavelengths_nm[i];
    if (!(l >= kMinWavelengthNm && l <= kMaxWavelengthNm)) {
      problem("wavelengths_nm[" + std::to_string(i) + "] is " + number(l) + "; valid: [" +
              number(kMinWavelengthNm) + ", " + number(kMaxWavelengthNm) + "] nm");
    }
    for (size_t j = 0; j < i; ++j) {
      if (o.wavelengths_nm[j] == l) {
        problem("wavelengths_nm[" + std::to_string(i) + "] is " + number(l) +
                ", as is wavelengths_nm[" + std::to_string(j) + "]; valid: distinct wavelengths");
      }
    }
  }
  if (o.samples < 2) {
    problem("samples is " + std::to_string(o.samples) +
            "; valid: 2 or more (paths per wavelength per view ray; the standard error needs 2)");
  }
  if (o.max_orders < 0) {
    problem("max_orders is " + std::to_string(o.max_orders) +
            "; valid: 0 (every order) or N >= 1 (orders 1..N)");
  }
  if (o.min_order < 1 || (o.max_orders > 0 && o.min_order > o.max_orders)) {
    problem("min_order is " + std::to_string(o.min_order) +
            "; valid: 1 .. max_orders (any N >= 1 when max_orders is 0)");
  }
  if (o.recorded_orders < 0 || o.recorded_orders > kMaxRecordedOrders) {
    problem("recorded_orders is " + std::to_string(o.recorded_orders) + "; valid: [0, " +
            std::to_string(kMaxRecordedOrders) + "]");
  }
  if (o.view_samples < 1) {
    problem("view_samples is " + std::to_string(o.view_samples) + "; valid: 1 or more");
  }
  if (o.shadow_samples < 1) {
    problem("shadow_samples is " + std::to_string(o.shadow_samples) + "; valid: 1 or more");
  }
  if (o.threads < 0) {
    problem("threads is " + std::to_string(o.threads) +
            "; valid: 0 (every hardware thread) or 1 or more");
  }
  if (!o.wavelengths_nm.empty()) {
    const std::vector<double> ambient = o.ambient_radiance.sample(o.wavelengths_nm);
    for (size_t i = 0; i < ambient.size(); ++i) {
      if (!(ambient[i] >= 0.0 && std::isfinite(ambient[i]))) {
        problem("ambient_radiance at " + number(o.wavelengths_nm[i]) + " nm is " +
                number(ambient[i]) + "; valid: [0, inf) W m^-2 sr^-1 nm^-1");
      }
    }
  }
  if (problems.empty()) return Status::ok_status();
  return Error{problems};
}

PathTracer::PathTracer(const AtmosphereParams& params, PathTracerOptions options)
    : params_(params),
      options_(std::move(options)),
      sampled_(sample_atmosphere(params_, options_.wavelengths_nm)),
      ambient_radiance_(options_.ambient_radiance.sample(options_.wavelengths_nm)) {
  for (const glm::dvec3& w : spectrum_to_xyz_weights(options_.wavelengths_nm)) {
    srgb_weights_.push_back(xyz_to_linear_srgb(w));
  }
}

Result<PathTracer> make_path_tracer(const AtmosphereParams& params, PathTracerOptions options) {
  const Status p = validate(params);
  const Status o = validate(options);
  if (!p.ok() || !o.ok()) {
    std::string message = p.message();
    if (!o.ok()) message += (message.empty() ? "" : "\n") + o.message();
    return Error{message};
  }
  return PathTracer(params, std::move(options));
}

namespace {

using detail::RunningMean;

// What trace() and render() share for one view ray: the primary segment, the
// work items (wavelength, chunk of samples) and their reduction in a fixed order.
class RayJob {
 public:
  RayJob(const detail::PathContext& context, const glm::dvec3& position, const glm::dvec3& dir,
         std::uint64_t ray_index)
      : context_(context),
        primary_(detail::build_primary(context, position, dir)),
        ray_index_(ray_index),
        wavelengths_(context.media.size()),
        chunks_((context.options->samples + kChunk - 1) / kChunk),
        orders_(static_cast<size_t>(context.options->recorded_orders) + 1),
        stats_(wavelengths_ * chunks_ * orders_) {}

  size_t items() const { return wavelengths_ * chunks_; }

  // Runs work item `item`: the samples of one chunk at one wavelength.
  void run(size_t item) {
    const size_t wavelength = item / chunks_;
    const size_t chunk = item % chunks_;
    const int first = static_cast<int>(chunk) * kChunk;
    const int last = std::min(context_.options->samples, first + kChunk);
    thread_local std::vector<double> values;  // [sample in chunk][order slot]
    values.assign(static_cast<size_t>(last - first) * orders_, 0.0);
    for (int s = first; s < last; ++s) {
      double* row = values.data() + static_cast<size_t>(s - first) * orders_;
      detail::trace_sample(context_, primary_, wavelength, ray_index_,
                           static_cast<std::uint64_t>(s), row, orders_ - 1);
    }
    RunningMean* out = &stats_[(wavelength * chunks_ + chunk) * orders_];
    for (size_t o = 0; o < orders_; ++o) {
      out[o] = RunningMean::of(values.data() + o, static_cast<size_t>(last - first), orders_);
    }
  }

  PathTracedRay result(const glm::dvec3& dir, const glm::dvec3& sun) const {
    PathTracedRay ray;
    const size_t n = wavelengths_;
    const size_t k = orders_ - 1;
    ray.radiance.assign(n, 0.0);
    ray.radiance_standard_error.assign(n, 0.0);
    ray.radiance_by_order.assign(k, std::vector<double>(n, 0.0));
    ray.standard_error_by_order.assign(k, std::vector<double>(n, 0.0));
    ray.sun_radiance.assign(n, 0.0);
    ray.meets_ground = primary_.meets_ground;
    for (size_t i = 0; i < n; ++i) {
      for (size_t o = 0; o < orders_; ++o) {
        RunningMean total;
        for (size_t c = 0; c < chunks_; ++c) total.merge(stats_[(i * chunks_ + c) * orders_ + o]);
        if (o == 0) {
          ray.radiance[i] = total.mean;
          ray.radiance_standard_error[i] = total.standard_error();
        } else {
          ray.radiance_by_order[o - 1][i] = total.mean;
          ray.standard_error_by_order[o - 1][i] = total.standard_error();
        }
      }
    }
    // The sun disk, as the reference: a uniform disk of solid angle
    // 2 pi (1 - cos alpha) whose radiance integrates to the solar irradiance,
    // seen through the primary segment.
    const AtmosphereParams& params = *context_.params;
    const double cos_alpha = std::cos(params.sun_angular_radius_rad);
    if (context_.options->sun && context_.options->sun_disk && !primary_.meets_ground &&
        glm::dot(dir, sun) >= cos_alpha) {
      const double solid_angle = 2.0 * kPi * (1.0 - cos_alpha);
      for (size_t i = 0; i < n; ++i) {
        ray.sun_radiance[i] = context_.media[i].solar_irradiance / solid_angle *
                              std::exp(-primary_.total_optical_depth(i));
      }
    }
    return ray;
  }

 private:
  // Samples per work item: the unit of the fixed-order reduction.
  static constexpr int kChunk = 16;
  const detail::PathContext& context_;
  detail::Primary primary_;
  std::uint64_t ray_index_;
  size_t wavelengths_, chunks_, orders_;
  std::vector<RunningMean> stats_;  // [wavelength][chunk][order slot: 0 total, k order k]
};

int thread_count(int requested, size_t work) {
  const int threads =
      requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(threads, 1, static_cast<int>(std::max<size_t>(1, work)));
}

}  // namespace

PathTracedRay PathTracer::trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                                const glm::dvec3& sun_direction, std::uint64_t ray_index) const {
  const detail::PathContext context =
      detail::make_context(params_, options_, sampled_, ambient_radiance_, sun_direction);
  RayJob job(context, position_m, direction, ray_index);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t item = next++; item < job.items(); item = next++) job.run(item);
  };
  const int threads = thread_count(options_.threads, job.items());
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  return job.result(direction, sun_direction);
}

PathTracer::Rendered PathTracer::render(const SkyView& view,
                                        const std::function<void(double)>& progress) const {
  Rendered out{Image(view.camera.width, view.camera.height),
               Image(view.camera.width, view.camera.height)};
  const glm::dvec3 position = camera_position(params_.bottom_radius_m, view);
  const glm::dvec3 sun = sun_direction(view);
  const detail::PathContext context =
      detail::make_context(params_, options_, sampled_, ambient_radiance_, sun);
  const int width = view.camera.width;
  const int height = view.camera.height;
  // A pixel is trace() of its ray with its index as the ray index, run on one
  // thread (parallel_rows), so the image is the same whatever the thread count.
  const auto rows = [&](const std::function<int()>& next) {
    for (int y = next(); y < height; y = next()) {
      for (int x = 0; x < width; ++x) {
        const auto dir = view_direction(view.camera, x + 0.5, y + 0.5);
        if (!dir) {
          out.image.at(x, y) = glm::vec4(0.0f);
          out.standard_error.at(x, y) = glm::vec4(0.0f);
          continue;
        }
        RayJob job(context, position, *dir,
                   static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) +
                       static_cast<std::uint64_t>(x));
        for (size_t item = 0; item < job.items(); ++item) job.run(item);
        const PathTracedRay ray = job.result(*dir, sun);
        glm::dvec3 rgb(0.0), variance(0.0);
        for (size_t i = 0; i < ray.radiance.size(); ++i) {
          const glm::dvec3& w = srgb_weights_[i];
          rgb += w * (ray.radiance[i] + ray.sun_radiance[i]);
          variance += w * w * (ray.radiance_standard_error[i] * ray.radiance_standard_error[i]);
        }
        out.image.at(x, y) = glm::vec4(glm::vec3(rgb), 1.0f);
        out.standard_error.at(x, y) = glm::vec4(glm::vec3(glm::sqrt(variance)), 1.0f);
      }
    }
  };
  detail::parallel_rows(height, thread_count(options_.threads, static_cast<size_t>(height)), rows,
                        progress);
  return out;
}

}  // namespace atmosphere
