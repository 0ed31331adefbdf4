// Spectra: a wavelength-dependent quantity given as a constant, a power law
// (Angstrom / Rayleigh) or a piecewise-linear table, evaluated at any
// wavelength, and sampled onto the wavelengths a renderer uses.
#pragma once

#include <vector>

namespace atmosphere {

// The visible range every spectrum in this module covers, in nm.
constexpr double kMinWavelengthNm = 360.0;
constexpr double kMaxWavelengthNm = 830.0;

// `count` evenly spaced wavelengths in nm over [360, 830], both ends included:
// 48 gives 360, 370, ..., 830 (10 nm steps), the reference's default; 1 gives 550;
// 0 or less gives none.
std::vector<double> uniform_wavelengths(int count);

// A spectrum as the parameters give it (a coefficient in m^-1, an albedo, an
// irradiance in W m^-2 nm^-1: the unit is the field's that holds it). A plain
// value; validate(params) checks the specs it holds.
struct SpectrumSpec {
  enum class Kind { kConstant, kPowerLaw, kTable };
  Kind kind = Kind::kConstant;
  // kConstant: the value; kPowerLaw: the value at `at_nm`.
  double value = 0.0;
  // kPowerLaw: value * (lambda / at_nm)^-exponent.
  double at_nm = 550.0;
  double exponent = 0.0;
  // kTable: piecewise linear in nm, clamped to the end values outside.
  std::vector<double> nm;
  std::vector<double> values;

  // The three kinds (fields as above); table() takes nm strictly increasing and
  // one value per nm (validate() checks).
  static SpectrumSpec constant(double value);
  static SpectrumSpec power_law(double value_at, double at_nm, double exponent);
  static SpectrumSpec table(std::vector<double> nm, std::vector<double> values);

  // The value at `lambda_nm`. Defined for valid specs (see validate()).
  double at(double lambda_nm) const;
  // The values at each of `wavelengths_nm`.
  std::vector<double> sample(const std::vector<double>& wavelengths_nm) const;
  // The largest value over 360-830 nm (exact: a power law is monotonic and a
  // table piecewise linear, so the extremes are at the ends or the nodes).
  double max_value() const;
  // Multiplies every value by `factor`.
  SpectrumSpec scaled(double factor) const;
};

// Linear interpolation in a sorted table, clamped to the end values.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace atmosphere
