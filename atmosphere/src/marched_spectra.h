// Colours of view rays from the passes' own march (shaders/shared/march.glsl
// and view_ray.glsl compiled as C++): what the RGB mode's colour fit
// (rgb_weights.h) trains on, so that the renderer never runs the reference
// integrator at run time. The march is the GPU's, in float, with a small
// transmittance table of its own for the sunlight. This is the CPU twin of the
// renderer's GPU training pass (gl/passes/colour_fit_pass.h), and the fit's
// reference in the tests.
//
// A march sums its bands' radiance through the bands' colour weights into
// three channels. So each output is a group of wavelengths with a weight
// (three channels) per wavelength, computed by one march over the group's
// bands: a group of three wavelengths weighted (1, 0, 0), (0, 1, 0), (0, 0, 1)
// gives their radiance; the full spectrum weighted by its CIE XYZ weights
// gives its XYZ in one march.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/params.h"
#include "shader_types.h"
#include "transmittance_table.h"

namespace atmosphere {

struct MarchedSpectraOptions {
  int view_samples = 16;  // the march's intervals along each view ray
  // The table's size and quadrature (SkyColourFitOptions sets them): coarse
  // is enough, spectra's shapes matter here, not their last digit.
  int table_width = 64;
  int table_height = 32;
  int table_samples = 32;
};

// One output: sum_i weights[i] L(wavelengths_nm[i]).
struct MarchedGroup {
  std::vector<double> wavelengths_nm;  // in [360, 830] nm
  std::vector<glm::dvec3> weights;     // one per wavelength
};

// Groups of three wavelengths weighted by the unit vectors, in order: the
// radiance at each wavelength, three per group.
std::vector<MarchedGroup> radiance_groups(const std::vector<double>& wavelengths_nm);

class MarchedSpectra {
 public:
  // `params` must be valid. One table holds every group's bands.
  MarchedSpectra(const AtmosphereParams& params, const std::vector<MarchedGroup>& groups,
                 const MarchedSpectraOptions& options = {});

  // Each group's output for a camera at `altitude_m` above the ground looking
  // along the unit `direction`, the sun toward the unit `sun` (the camera's
  // frame, +z up): single scattering, the ground, and, with `sun_disk`, the
  // sun's disk (radiance in W m^-2 sr^-1 nm^-1 times the weights).
  std::vector<glm::dvec3> radiance(double altitude_m, const glm::dvec3& direction,
                                   const glm::dvec3& sun, bool sun_disk) const;

 private:
  double bottom_radius_m_;
  // One uniform block per group (its bands, band_count, colours from its
  // weights) and its first layer in the table.
  std::vector<shader::AtmosphereUniforms> groups_;
  std::vector<int> first_layers_;
  TransmittanceTable table_;
  shader::ViewParameters view_{};
};

}  // namespace atmosphere
