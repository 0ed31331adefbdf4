// The reference integrator: double precision, full spectrum, brute force, no
// tables. Single scattering with shadow marching (Nishita): along the view ray,
// at each sample the sunlight that reaches it is the solar irradiance times the
// transmittance of a shadow ray marched toward the sun (zero where that ray meets
// the planet: a point sun), times sigma_s * phase; the result is attenuated back
// to the camera. The view ray's quadrature is split where it enters and leaves
// the planet's shadow (intersect_planet_shadow), where that zero starts and ends.
// The sun disk (transmitted solar radiance within its angular radius) and the
// ground (Lambertian, lit by the transmitted sun) are included. Every fast path is
// measured against it, so it shares no code with them beyond the physics layer.
//
// A fog medium (AtmosphereParams::fog, FogMode::kMedium) is a fourth medium, as
// fog.h defines it. Along a view ray its density is zero before the fog's
// start_distance_m and beyond the point where its column density from there
// reaches fog_cutoff_column_m (found by a root-find on a brute-force column
// integral); the view ray's quadrature is split at both points, so each piece is
// smooth. Shadow rays see its plain density. It scatters sunlight (its
// Henyey-Greenstein phase) and its isotropic ambient radiance, and its extinction
// joins the atmosphere's in every transmittance (view, sun, ground, sun disk).
// The GL fog modes leave trace() and trace_segment() alone; composite() applies
// them to scene points.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"

namespace atmosphere {

struct ReferenceOptions {
  std::vector<double> wavelengths_nm = uniform_wavelengths(48);
  int view_samples = 256;    // quadrature nodes along each view ray
  int shadow_samples = 128;  // quadrature nodes along each shadow ray
  int threads = 0;           // 0: every hardware thread
  bool sun_disk = true;
  bool ground = true;
};

// One view ray's result, per wavelength.
struct RayResult {
  std::vector<double> radiance;       // W m^-2 sr^-1 nm^-1, single scattering + ground
  std::vector<double> sun_radiance;   // the sun disk's transmitted radiance (0 off the disk)
  std::vector<double> optical_depth;  // along the view ray to the boundary or the ground
  std::vector<double> transmittance;
  bool meets_ground = false;
};

// A scene point seen along a view ray: what a depth buffer and a colour buffer
// hold for one pixel.
struct ScenePoint {
  double distance_m = 0.0;  // from the camera along the (unit) view ray, m, >= 0
  glm::dvec3 colour{0.0};   // the point's own radiance as linear sRGB, cd m^-2, each >= 0
};
// The scene point that the ray from planet-centred `position_m` along unit
// `direction` meets, or nothing (the sky). render() calls it from several
// threads at once, so it must be safe to call concurrently, and it must not
// throw (an exception on a worker thread ends the program).
using Scene = std::function<std::optional<ScenePoint>(const glm::dvec3& position_m,
                                                      const glm::dvec3& direction)>;

// A scene point seen through a segment's air and fog, in linear sRGB (cd m^-2).
struct CompositedPoint {
  glm::dvec3 transmittance_srgb{1.0};  // T: the segment's transmittance as it acts on sRGB, [0, 1]
  glm::dvec3 inscatter_srgb{0.0};      // S: the segment's in-scattered radiance, cd m^-2
  double fog_factor = 1.0;             // f of a GL fog mode, [0, 1]; 1 without one
  glm::dvec3 srgb{0.0};                // f (T C + S) + (1 - f) C_fog, cd m^-2
};

struct ReferenceCost {
  std::uint64_t view_samples = 0;    // view-ray nodes evaluated (with the fog cutoff's root-find)
  std::uint64_t shadow_samples = 0;  // shadow-ray nodes evaluated
  double seconds = 0.0;              // wall time
  double samples_per_second() const;
};

class ReferenceIntegrator {
 public:
  // `params` must be valid (see validate()).
  ReferenceIntegrator(const AtmosphereParams& params, ReferenceOptions options = {});

  // The ray from planet-centred `position_m` along unit `direction`, sunlight
  // arriving from unit direction `sun_direction` (pointing toward the sun).
  RayResult trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                  const glm::dvec3& sun_direction) const;

  // The same integral over the ray's first `distance_m` metres (aerial
  // perspective from the camera to a scene point), clipped to the atmosphere's
  // shell and to the ground: `radiance` is the in-scattering along the segment
  // only (no ground, no sun disk; `sun_radiance` is zero), `optical_depth` and
  // `transmittance` are the segment's (atmosphere and fog), `meets_ground` says
  // whether the ground clipped it. A distance that is not > 0 gives an empty
  // segment (transmittance 1). The fog's start and cutoff are those of the whole
  // view ray, so a segment sees exactly the fog that trace() sees up to its end.
  RayResult trace_segment(const glm::dvec3& position_m, const glm::dvec3& direction,
                          const glm::dvec3& sun_direction, double distance_m) const;

  // A scene point of colour `scene_colour` (linear sRGB, cd m^-2) seen through
  // `segment` (from trace_segment): T C + S, then a GL fog mode (kLinear, kExp,
  // kExp2) as the fixed-function stage applies it, with `fog_distance_m` its c
  // (m, >= 0: the radial distance or the eye-plane depth, the caller's choice).
  CompositedPoint composite(const RayResult& segment, const glm::dvec3& scene_colour,
                            double fog_distance_m) const;

  // Renders a view to linear sRGB (cd m^-2 scale: Y is luminance). `progress`, if
  // given, is called with the fraction done (from the calling thread). A pixel
  // whose ray meets `scene` is composite(trace_segment(...)) of its scene point,
  // with c the radial distance or the eye-plane depth (distance times the cosine
  // to camera_forward) as the fog's `distance` says; every other pixel is the sky.
  Image render(const SkyView& view, ReferenceCost* cost = nullptr,
               const std::function<void(double)>& progress = {}, const Scene& scene = {}) const;

  const AtmosphereParams& params() const { return params_; }
  const ReferenceOptions& options() const { return options_; }
  const SampledAtmosphere& sampled() const { return sampled_; }
  const std::vector<glm::dvec3>& xyz_weights() const { return xyz_weights_; }
  // How a spectral transmittance acts on linear sRGB at these wavelengths
  // (transmittance_to_linear_srgb_weights of xyz_weights()).
  const std::vector<glm::dvec3>& srgb_transmittance_weights() const {
    return srgb_transmittance_weights_;
  }

 private:
  AtmosphereParams params_;
  ReferenceOptions options_;
  SampledAtmosphere sampled_;
  std::vector<glm::dvec3> xyz_weights_;
  std::vector<glm::dvec3> srgb_transmittance_weights_;
};

}  // namespace atmosphere
