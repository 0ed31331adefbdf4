// Parses the CSV tables embedded from atmosphere/data/ once, on first use. They
// are immutable after that (function-local statics, thread-safe initialisation),
// so this is constant data, not global state.
#include "atmosphere/spectral_data.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>

namespace atmosphere {
namespace embedded {
extern const char kCie19312deg5nmCsv[];
extern const char kOzoneCrossSection233K10nmCsv[];
extern const char kSolarIrradianceAstmG17310nmCsv[];
}  // namespace embedded

namespace {

// Rows of numbers from a CSV text: '#' comment lines and the header are skipped.
std::vector<std::vector<double>> parse_csv(const char* text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !(std::isdigit(static_cast<unsigned char>(line[0]))))
      continue;
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

// The 10 nm tables hold averages over the bins [lambda, lambda + 10 nm); the best
// point estimate of a bin average is at its centre, so the samples are placed there.
SpectrumSpec binned_table(const char* text) {
  std::vector<double> nm, values;
  for (const auto& row : parse_csv(text)) {
    nm.push_back(row[0] + 5.0);
    values.push_back(row[1]);
  }
  return SpectrumSpec::table(std::move(nm), std::move(values));
}

}  // namespace

const CmfTable& cie1931_table() {
  static const CmfTable table = [] {
    CmfTable t;
    for (const auto& row : parse_csv(embedded::kCie19312deg5nmCsv)) {
      t.nm.push_back(row[0]);
      t.xyz_bar.emplace_back(row[1], row[2], row[3]);
    }
    return t;
  }();
  return table;
}

glm::dvec3 cie1931_cmf(double lambda_nm) {
  const CmfTable& t = cie1931_table();
  if (lambda_nm < t.nm.front() || lambda_nm > t.nm.back()) return glm::dvec3(0.0);
  const double step = t.nm[1] - t.nm[0];
  const double index = (lambda_nm - t.nm.front()) / step;
  const size_t i = std::min(static_cast<size_t>(index), t.nm.size() - 2);
  const double f = index - static_cast<double>(i);
  return t.xyz_bar[i] * (1.0 - f) + t.xyz_bar[i + 1] * f;
}

const SpectrumSpec& astm_g173_solar_irradiance() {
  static const SpectrumSpec spec = binned_table(embedded::kSolarIrradianceAstmG17310nmCsv);
  return spec;
}

const SpectrumSpec& ozone_cross_section_m2() {
  static const SpectrumSpec spec = binned_table(embedded::kOzoneCrossSection233K10nmCsv);
  return spec;
}

}  // namespace atmosphere
