// The reference integrator: double precision, full spectrum, brute force, no
// tables. Single scattering with shadow marching (Nishita): along the view ray,
// at each sample the sunlight that reaches it is the solar irradiance times the
// transmittance of a shadow ray marched toward the sun (zero where that ray meets
// the planet), times sigma_s * phase; the result is attenuated back to the camera.
// The sun disk (transmitted solar radiance within its angular radius) and the
// ground (Lambertian, lit by the transmitted sun) are included. Every fast path is
// measured against it, so it shares no code with them beyond the physics layer.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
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

struct ReferenceCost {
  std::uint64_t view_samples = 0;    // view-ray nodes evaluated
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

  // Renders a view to linear sRGB (cd m^-2 scale: Y is luminance). `progress`, if
  // given, is called with the fraction done (from the calling thread).
  Image render(const SkyView& view, ReferenceCost* cost = nullptr,
               const std::function<void(double)>& progress = {}) const;

  const AtmosphereParams& params() const { return params_; }
  const ReferenceOptions& options() const { return options_; }
  const SampledAtmosphere& sampled() const { return sampled_; }
  const std::vector<glm::dvec3>& xyz_weights() const { return xyz_weights_; }

 private:
  AtmosphereParams params_;
  ReferenceOptions options_;
  SampledAtmosphere sampled_;
  std::vector<glm::dvec3> xyz_weights_;
};

}  // namespace atmosphere
