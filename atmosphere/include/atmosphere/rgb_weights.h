// Colour weights fitted to an atmosphere's own sky spectra: per-wavelength CIE XYZ
// weights for a few radiance samples (the RGB mode's 680, 550 and 440 nm) that
// reproduce, as closely as a linear map can, the XYZ of the full spectrum.
//
// spectrum_to_xyz_weights (colour.h) reconstructs L(lambda) piecewise-linearly
// between the samples. With three samples 110-130 nm apart that misses most of the
// spectrum's shape: the solar spectrum's structure, the lambda^-4 of Rayleigh
// scattering, ozone's Chappuis band around 600 nm. But a sky does not show
// arbitrary spectra: every one is the solar spectrum times a smooth factor made of
// the atmosphere's own scattering and extinction spectra, so a linear map fitted
// to the spectra the atmosphere produces does much better. The fit: over a set of
// training spectra L_t (sky, ground and the sun disk, from the renderer's own
// march run on the CPU at the full spectrum's wavelengths, marched_spectra.h, over
// altitudes, sun elevations and view directions; not the reference integrator,
// which the renderer never runs) it minimises
//
//   sum_t | (sum_i w_i L_t(lambda_i) - XYZ_t) / Y_t |
//
// with XYZ_t the full spectrum's XYZ (spectrum_to_xyz_weights at the reference's
// 48 wavelengths) and Y_t its luminance, so that every spectrum counts by its
// relative error whatever its brightness (a twilight sky as much as the noon sun).
// The sum of magnitudes (by iteratively reweighted least squares) rather than of
// squares: no linear map of three samples fits the few spectra whose shape lies
// between the samples (grazing sunlight reddened, or filtered by ozone's Chappuis
// band, at twilight), and squares let those few pull the map away from the rest.
// Measured (tests/test_rgb_weights.cpp prints both), plain least squares has a
// 1.3-1.7x larger mean daytime CIEDE2000 and depends more on where exactly the
// training views fall; it is ~20% better in mean twilight colour. A tiny ridge
// term toward the hat weights keeps the fit defined where the training spectra do
// not span every direction (an atmosphere without media shows only the solar
// spectrum's shape).
// It is computed from the parameters, so it follows any atmosphere, and costs
// tens of milliseconds per atmosphere (training spectra included).
//
// One map serves every sun elevation, so it is a compromise between daytime
// spectra (the solar spectrum times about lambda^-4) and twilight ones. A map
// fitted per sun elevation does better at twilight (measured in a first
// experiment: mean CIEDE2000 at sun -4..1 deg from 3-7 down to 1-3 for earth), but
// needs the renderer to choose the weights per draw.
//
// Measured against the 48-wavelength reference (tests/test_rgb_weights.cpp, on
// views, altitudes and sun elevations that are not the training ones), earth
// preset, fitted (hat weights in brackets): sun 10..90 deg, relative luminance
// error mean 0.28% (2.1%), p99 0.74% (4.9%), CIEDE2000 mean 1.4 (2.3); sun
// -4..7 deg, 0.78% (6.2%), 4.2% (61%), 3.8 (7.0). The renderer's RGB mode uses
// these weights. Its spectral mode keeps spectrum_to_xyz_weights, though the same
// fit at 12 wavelengths beats the hat weights at 24 (the test prints it).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/spectrum.h"

namespace atmosphere {

struct SkyColourFitOptions {
  // The full spectrum whose XYZ the weights reproduce (sorted): the reference
  // integrator's default 48 wavelengths (10 nm, the resolution of the embedded
  // solar and ozone tables).
  std::vector<double> reference_wavelengths_nm = uniform_wavelengths(48);
  // Training views: the camera at each altitude (m above the ground), the sun at
  // each elevation (deg; at azimuth 0), views at `view_elevations` elevations
  // spread over [-90, 90] deg times `view_azimuths` azimuths over [0, 180] deg (the
  // sky is symmetric about the sun's vertical), plus the sun disk where the sun is
  // above the camera's horizon. Half the sun elevations are below 6 deg: twilight
  // spectra change fastest with elevation. Two azimuths (45 and 135 deg from
  // the sun) rather than four halve the training (~670 spectra) and move each
  // statistic of tests/test_rgb_weights.cpp by at most 3.5% (earth, day, max
  // luminance error), most of them down (rayleigh-only by 8-9%): the sky's
  // spectra change slowly with azimuth, with elevation and sun elevation fast.
  std::vector<double> altitudes_m = {0.0, 2000.0, 15000.0, 100000.0};
  std::vector<double> sun_elevations_deg = {-5.0, -3.0, -1.0, 1.0,  3.0, 6.0,
                                            12.0, 25.0, 45.0, 70.0, 90.0};
  int view_elevations = 9;
  int view_azimuths = 2;
  // Intervals of the march along each training ray: the spectra's shapes
  // matter, not their last digit. Measured (tests/test_rgb_weights.cpp's
  // statistics, all three presets, day and twilight): 16 moves every mean,
  // p99 and max luminance and CIEDE2000 error by at most 4% from 32's (most
  // by under 1%, as many down as up), at half the training's cost; 8 (one
  // interval per march segment, no Simpson) moves them by up to 13%.
  int view_samples = 16;
  // The training march's own transmittance table (its size and quadrature
  // intervals, as QualitySettings' transmittance knobs): coarse is enough, the
  // spectra's shapes matter here, not their last digit. Measured as above:
  // 64 x 32 x 32 moves the statistics by at most 0.3% from 128 x 64 x 64's,
  // at an eighth of the cost.
  int table_width = 64;
  int table_height = 32;
  int table_samples = 32;
  // Spectra darker than this fraction of the brightest training sky spectrum
  // (deep in the planet's shadow) are left out.
  double min_relative_luminance = 1e-7;
  // Ridge (Tikhonov) weight toward spectrum_to_xyz_weights, relative to the mean
  // diagonal of the normal equations.
  double ridge = 1e-6;
  // Reweighting passes that turn the sum of squared residuals into the sum of
  // their magnitudes (0: plain least squares), and the residual below which a
  // spectrum's weight stops growing. See the file comment.
  int robust_iterations = 10;
  double robust_floor = 1e-3;
};

struct SkyColourFit {
  // Per wavelength, in the order given: XYZ = sum_i xyz_weights[i] L(lambda_i), for
  // L in W m^-2 sr^-1 nm^-1 and XYZ in cd m^-2 (Y is luminance).
  std::vector<glm::dvec3> xyz_weights;
  int training_spectra = 0;
  // Mean and root mean square over the training spectra of |XYZ_fit - XYZ| / Y.
  double mean_relative_error = 0.0;
  double rms_relative_error = 0.0;
  double seconds = 0.0;  // wall time of the fit, training spectra included
};

// Fits XYZ weights for radiance samples at `wavelengths_nm` (distinct, any order,
// in [360, 830]) to the sky spectra of `params` (which must be valid).
SkyColourFit fit_sky_xyz_weights(const AtmosphereParams& params,
                                 const std::vector<double>& wavelengths_nm,
                                 const SkyColourFitOptions& options = {});

// `params` with every field the fit does not read reset to its default: the
// GL fog modes (linear, exp, exp2) act on scene points only, in the
// composite, never on the sky spectra the fit trains on, so a fog in one of
// them is dropped, and a fog medium keeps only its medium fields. Two
// atmospheres with equal inputs (compare their params_to_json) get the same
// fit; the renderer refits only when they differ.
AtmosphereParams sky_colour_fit_inputs(const AtmosphereParams& params);

// The fitted weights times the XYZ -> linear sRGB matrix (linear, so it folds into
// the weights): linear sRGB = sum_i weights[i] L(lambda_i), in cd m^-2.
std::vector<glm::dvec3> fitted_linear_srgb_weights(const AtmosphereParams& params,
                                                   const std::vector<double>& wavelengths_nm,
                                                   const SkyColourFitOptions& options = {});

}  // namespace atmosphere
