#include "atmosphere/spectrum.h"

#include <algorithm>
#include <cmath>

namespace atmosphere {

std::vector<double> uniform_wavelengths(int count) {
  if (count <= 0) return {};
  if (count == 1) return {550.0};
  std::vector<double> nm(static_cast<size_t>(count));
  const double step = (kMaxWavelengthNm - kMinWavelengthNm) / (count - 1);
  for (int i = 0; i < count; ++i) nm[static_cast<size_t>(i)] = kMinWavelengthNm + step * i;
  return nm;
}

SpectrumSpec SpectrumSpec::constant(double value) {
  SpectrumSpec spec;
  spec.kind = Kind::kConstant;
  spec.value = value;
  return spec;
}

SpectrumSpec SpectrumSpec::power_law(double value_at, double at_nm, double exponent) {
  SpectrumSpec spec;
  spec.kind = Kind::kPowerLaw;
  spec.value = value_at;
  spec.at_nm = at_nm;
  spec.exponent = exponent;
  return spec;
}

SpectrumSpec SpectrumSpec::table(std::vector<double> nm, std::vector<double> values) {
  SpectrumSpec spec;
  spec.kind = Kind::kTable;
  spec.nm = std::move(nm);
  spec.values = std::move(values);
  return spec;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  const size_t i = static_cast<size_t>(upper - x.begin());
  const double f = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

double SpectrumSpec::at(double lambda_nm) const {
  switch (kind) {
    case Kind::kConstant:
      return value;
    case Kind::kPowerLaw:
      return value * std::pow(lambda_nm / at_nm, -exponent);
    case Kind::kTable:
      return interpolate(nm, values, lambda_nm);
  }
  return 0.0;
}

std::vector<double> SpectrumSpec::sample(const std::vector<double>& wavelengths_nm) const {
  std::vector<double> out;
  out.reserve(wavelengths_nm.size());
  for (double lambda : wavelengths_nm) out.push_back(at(lambda));
  return out;
}

double SpectrumSpec::max_value() const {
  double m = std::max(at(kMinWavelengthNm), at(kMaxWavelengthNm));
  if (kind == Kind::kTable) {
    for (size_t i = 0; i < nm.size() && i < values.size(); ++i) {
      if (nm[i] > kMinWavelengthNm && nm[i] < kMaxWavelengthNm) m = std::max(m, values[i]);
    }
  }
  return m;
}

SpectrumSpec SpectrumSpec::scaled(double factor) const {
  SpectrumSpec spec = *this;
  spec.value *= factor;
  for (double& v : spec.values) v *= factor;
  return spec;
}

}  // namespace atmosphere
