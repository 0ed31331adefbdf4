// Comparing a rendered image with a reference: relative luminance error per
// pixel, and the CIEDE2000 colour difference (Sharma, Wu and Dalal 2005) of the
// images as a display shows them (tone-mapped at a common exposure).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/image.h"

namespace atmosphere {

// CIE L*a*b* from XYZ, relative to the white `white_xyz` (same units).
glm::dvec3 xyz_to_lab(const glm::dvec3& xyz, const glm::dvec3& white_xyz);
// The D65 white of linear sRGB (Y = 1).
glm::dvec3 d65_white_xyz();
// CIEDE2000 colour difference of two L*a*b* colours (kL = kC = kH = 1).
double ciede2000(const glm::dvec3& lab1, const glm::dvec3& lab2);

struct CompareOptions {
  // Pixels whose reference luminance is below this (cd m^-2) are compared with
  // this as the denominator of the relative error (a sky is never this dark where
  // it matters; the planet's shadow is exactly 0 in both).
  double luminance_floor = 1e-2;
  // Exposure for the colour difference (cd^-1 m^2); 0: chosen from the reference
  // so that its mean luminance maps to 1/2 (exposure = ln 2 / mean Y).
  double exposure = 0.0;
  // The images hold display values (linear in [0, 1], after the tone map: a
  // decoded PNG) rather than radiance: the colour difference takes them as they
  // are, with no exposure or tone map (ImageDifference::exposure is then 0), and
  // the luminance floor is in the same display units.
  bool display_values = false;
};

// One pixel's relative luminance error, |Y_test - Y_ref| / max(Y_ref, floor), of
// linear sRGB colours; 1e30 where the test's luminance is not finite.
double relative_luminance_error(const glm::dvec3& test, const glm::dvec3& reference,
                                double luminance_floor);

struct ImageDifference {
  int pixels = 0;  // compared (alpha > 0 in both images)
  double mean_relative_luminance_error = 0.0;
  double p99_relative_luminance_error = 0.0;
  double max_relative_luminance_error = 0.0;
  double mean_delta_e2000 = 0.0;
  double p99_delta_e2000 = 0.0;
  double max_delta_e2000 = 0.0;
  double exposure = 0.0;        // used for the colour difference (0 for display values)
  double mean_luminance = 0.0;  // of the reference, cd m^-2
  int alpha_mismatches = 0;     // pixels where one image has a ray and the other not
};

// Compares `test` with `reference` (same size; linear sRGB, cd m^-2). Only pixels
// with alpha > 0 in both images are compared; a pixel with a ray in one image and
// not the other is counted in alpha_mismatches only (its colour is no measure of
// anything: black, or whatever the image holds outside its camera).
ImageDifference compare_images(const Image& test, const Image& reference,
                               const CompareOptions& options = {});

// The p-quantile (p in [0, 1]) of `values` (nearest rank); 0 for none.
double quantile(std::vector<double> values, double p);

}  // namespace atmosphere
