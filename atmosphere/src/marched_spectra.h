// Spectra of view rays from the passes' own march (shaders/shared/march.glsl
// and view_ray.glsl compiled as C++), at any number of wavelengths: what the RGB
// mode's colour fit (rgb_weights.h) trains on, so that the renderer never runs
// the reference integrator at run time. The march is the GPU's, in float, with
// a small transmittance table of its own for the sunlight.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/params.h"
#include "shader_types.h"
#include "transmittance_table.h"

namespace atmosphere {

struct MarchedSpectraOptions {
  int view_samples = 32;  // the march's intervals along each view ray
  // The table's size and quadrature: coarse (1e-2 at worst in T) is enough,
  // spectra's shapes matter here, not their last digit.
  int table_width = 128;
  int table_height = 64;
  int table_samples = 64;
};

class MarchedSpectra {
 public:
  // `params` must be valid; `wavelengths_nm` in [360, 830] nm.
  MarchedSpectra(const AtmosphereParams& params, const std::vector<double>& wavelengths_nm,
                 const MarchedSpectraOptions& options = {});

  // The radiance at each wavelength (W m^-2 sr^-1 nm^-1) seen from a camera at
  // `altitude_m` above the ground along the unit `direction`, the sun toward the
  // unit `sun` (the camera's frame, +z up): single scattering, the ground, and,
  // with `sun_disk`, the sun's disk.
  std::vector<double> radiance(double altitude_m, const glm::dvec3& direction,
                               const glm::dvec3& sun, bool sun_disk) const;

 private:
  double bottom_radius_m_;
  std::size_t wavelengths_;
  // Wavelengths in groups of three (lanes 0-2 of a band, the fourth a copy of
  // the first), one uniform block per group with only that band, its lanes
  // summed into red, green and blue unweighted: the march's colour sum is then
  // the group's spectrum.
  std::vector<shader::AtmosphereUniforms> groups_;
  TransmittanceTable table_;  // one layer per group
  shader::ViewParameters view_{};
};

}  // namespace atmosphere
