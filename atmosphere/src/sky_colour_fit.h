// Internal: the two halves of the RGB mode's colour fit (rgb_weights.h), so
// that the training spectra can come from the CPU march (fit_sky_xyz_weights)
// or from the renderer's GPU pass (gl/passes/colour_fit_pass.h), and the same
// fit follows: the training rays, and the fit to their marched outputs.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/rgb_weights.h"

namespace atmosphere {

// One training ray: a camera at `altitude_m` above the ground looking along the
// unit `direction` (the camera's frame, +z up), the sun toward the unit `sun`.
struct SkyColourTrainingRay {
  enum Kind {
    kSky,      // a training spectrum
    kSunSky,   // the sky along the sun's direction, without the disk: not a
               // training spectrum, only compared with the next ray's
    kSunDisk,  // the same ray with the sun disk: a training spectrum where it
               // differs from the kSunSky ray before it (the disk is visible)
  };
  double altitude_m = 0.0;
  glm::dvec3 direction{0.0, 0.0, 1.0};
  glm::dvec3 sun{0.0, 0.0, 1.0};
  Kind kind = kSky;
  bool sun_disk() const { return kind == kSunDisk; }
};

// The training rays of `options`, in a fixed order: per altitude, per sun
// elevation, the view directions, then the kSunSky, kSunDisk pair.
std::vector<SkyColourTrainingRay> sky_colour_training_rays(const SkyColourFitOptions& options);

// What the march gives for one training ray: the radiance at each of the fit's
// wavelengths (W m^-2 sr^-1 nm^-1) and the XYZ of the full spectrum
// (options.reference_wavelengths_nm, cd m^-2).
struct SkyColourTrainingSpectrum {
  std::vector<double> samples;
  glm::dvec3 xyz{0.0};
};

// The fit to `spectra` (one per ray of `rays`) for the fit's `wavelengths_nm`.
// `seconds` is left 0 for the caller to fill in.
SkyColourFit fit_sky_xyz_weights_to_spectra(const std::vector<SkyColourTrainingRay>& rays,
                                            const std::vector<SkyColourTrainingSpectrum>& spectra,
                                            const std::vector<double>& wavelengths_nm,
                                            const SkyColourFitOptions& options);

}  // namespace atmosphere
