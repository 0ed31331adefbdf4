// The transmittance table's lookup error against the double-precision optical
// depth (optical_depth.h), over a dense (r, mu) grid that includes the ground,
// grazing rays on both sides of the horizon and the top. Shared by
// tests/test_transmittance_table.cpp and the error-vs-size benchmark.
#pragma once

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "atmosphere/geometry.h"
#include "atmosphere/optical_depth.h"
#include "transmittance_table.h"

namespace atmosphere::testing {

struct TableErrorStats {
  double max_relative = 0.0;   // max |T_table - T| / T over the counted points
  double mean_relative = 0.0;  // mean of the same
  long count = 0;              // (r, mu, wavelength) points with T > min_transmittance
  long skipped = 0;            // (r, mu) on the horizon itself (see below)
  // Max relative error beyond what the float inputs determine: where T changes
  // quickly with (r, mu) (a ray that meets the ground at a grazing angle changes T
  // by 0.5% per float ulp of mu next to the horizon), the error is reduced by the
  // spread of the reference over the neighbouring float inputs (mu +- 1, 2 ulps,
  // r +- 1 ulp, on the same side of the horizon). Equal to max_relative where T is
  // well conditioned.
  double max_beyond_conditioning = 0.0;
  // Where the maximum is.
  double worst_altitude_m = 0.0;
  double worst_mu = 0.0;
  double worst_wavelength_nm = 0.0;
  double worst_transmittance = 0.0;
};

struct TableErrorGrid {
  int altitudes = 48;       // from 0 to the top, crowded toward the ground
  int directions = 240;     // zenith cosines, crowded toward each altitude's horizon
  bool ground_rays = true;  // also rays that meet the ground (two lookups)
  bool sky_rays = true;     // rays that do not (one lookup)
  double min_transmittance = 1e-4;
  int reference_samples = 4096;          // quadrature nodes of the double-precision reference
  double conditioning_threshold = 1e-4;  // errors above this get the conditioning check
};

// The grid's altitudes: 0, 1 mm, 1 m, then quadratically spaced to the top
// (altitude ~ rho^2, as the table's own rows are).
inline std::vector<double> grid_altitudes(const AtmosphereParams& p, int n) {
  std::vector<double> h = {0.0, 1e-3, 1.0};
  const double top = p.top_radius_m - p.bottom_radius_m;
  for (int i = 1; i <= n; ++i) {
    const double x = static_cast<double>(i) / n;
    h.push_back(top * x * x);
  }
  return h;
}

// Zenith cosines at radius r: uniform over [-1, 1], plus offsets above and below
// the horizon's cosine from 1e-6 to 0.3 (relative to its sine), where the table
// and the geometry are hardest.
inline std::vector<double> grid_cosines(const AtmosphereParams& p, double r, int n) {
  std::vector<double> mu;
  for (int i = 0; i <= n / 2; ++i) mu.push_back(-1.0 + 2.0 * i / (n / 2));
  const double rho = std::sqrt((r - p.bottom_radius_m) * (r + p.bottom_radius_m));
  const double mu_h = -rho / r;
  const int offsets = n - n / 2;
  for (int i = 0; i < offsets / 2; ++i) {
    const double e = 1e-6 * std::pow(3e5, static_cast<double>(i) / (offsets / 2 - 1));
    mu.push_back(std::clamp(mu_h + e, -1.0, 1.0));
    mu.push_back(std::clamp(mu_h - e, -1.0, 1.0));
  }
  mu.push_back(mu_h);
  return mu;
}

// The largest change of the reference T at each wavelength over the float
// neighbours of (r, mu) that lie on the same side of the horizon.
inline std::vector<double> reference_spread(const AtmosphereParams& params,
                                            const SampledAtmosphere& sampled, double r, double mu,
                                            bool ground, const TableErrorGrid& grid) {
  const std::vector<double> tau0 =
      optical_depth(sampled, column_density_to_boundary(params, r, mu, grid.reference_samples));
  std::vector<double> spread(tau0.size(), 0.0);
  auto neighbour = [](float x, int ulps) {
    for (int k = 0; k < std::abs(ulps); ++k)
      x = std::nextafter(x, ulps > 0 ? 2.0f * x + 1.0f : -2.0f * std::abs(x) - 1.0f);
    return static_cast<double>(x);
  };
  const float rf = static_cast<float>(r);
  const float muf = static_cast<float>(mu);
  const std::pair<double, double> inputs[] = {{r, neighbour(muf, 1)}, {r, neighbour(muf, -1)},
                                              {r, neighbour(muf, 2)}, {r, neighbour(muf, -2)},
                                              {neighbour(rf, 1), mu}, {neighbour(rf, -1), mu}};
  for (const auto& [rn, mun] : inputs) {
    if (rn < params.bottom_radius_m || rn > params.top_radius_m || std::abs(mun) > 1.0) continue;
    if (ray_meets_ground(rn, mun, params.bottom_radius_m) != ground) continue;
    const std::vector<double> tau =
        optical_depth(sampled, column_density_to_boundary(params, rn, mun, grid.reference_samples));
    for (size_t i = 0; i < tau.size(); ++i) {
      spread[i] = std::max(spread[i], std::abs(std::exp(-tau[i]) - std::exp(-tau0[i])));
    }
  }
  return spread;
}

inline TableErrorStats measure_table_error(const AtmosphereParams& params,
                                           const TransmittanceTable& table,
                                           const TableErrorGrid& grid = {}) {
  const SampledAtmosphere sampled = sample_atmosphere(params, table.wavelengths_nm);
  const std::vector<double> altitudes = grid_altitudes(params, grid.altitudes);
  const int threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<TableErrorStats> partial(static_cast<size_t>(threads));
  std::vector<double> sums(static_cast<size_t>(threads), 0.0);
  auto work = [&](int t) {
    TableErrorStats& s = partial[static_cast<size_t>(t)];
    for (size_t a = static_cast<size_t>(t); a < altitudes.size();
         a += static_cast<size_t>(threads)) {
      // Inputs rounded to float first: the shaders take floats, and the error
      // measured is the table's, not the rounding of r (0.5 m at 6360 km).
      const double r = static_cast<float>(params.bottom_radius_m + altitudes[a]);
      for (double mu_in : grid_cosines(params, r, grid.directions)) {
        const double mu = static_cast<float>(mu_in);
        const bool ground = ray_meets_ground(r, mu, params.bottom_radius_m);
        if (ground ? !grid.ground_rays : !grid.sky_rays) continue;
        // At the horizon itself T jumps (a ray that just misses the ground goes on
        // through the whole atmosphere); where float and double disagree on which
        // side an input lies, neither answer is wrong.
        if (ground != table.meets_ground(r, mu)) {
          ++s.skipped;
          continue;
        }
        const std::vector<double> tau = optical_depth(
            sampled, column_density_to_boundary(params, r, mu, grid.reference_samples));
        std::vector<double> spread;
        for (size_t i = 0; i < tau.size(); ++i) {
          const double expected = std::exp(-tau[i]);
          if (!(expected > grid.min_transmittance)) continue;
          const double actual = table.transmittance_to_boundary(static_cast<int>(i), r, mu);
          const double e = std::abs(actual - expected) / expected;
          double net = e;
          if (e > grid.conditioning_threshold) {
            if (spread.empty()) spread = reference_spread(params, sampled, r, mu, ground, grid);
            net = std::max(0.0, std::abs(actual - expected) - spread[i]) / expected;
          }
          s.max_beyond_conditioning = std::max(s.max_beyond_conditioning, net);
          sums[static_cast<size_t>(t)] += e;
          ++s.count;
          if (e > s.max_relative) {
            s.max_relative = e;
            s.worst_altitude_m = r - params.bottom_radius_m;
            s.worst_mu = mu;
            s.worst_wavelength_nm = table.wavelengths_nm[i];
            s.worst_transmittance = expected;
          }
        }
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) workers.emplace_back(work, t);
  for (auto& w : workers) w.join();
  TableErrorStats total;
  double sum = 0.0;
  for (size_t t = 0; t < partial.size(); ++t) {
    sum += sums[t];
    total.count += partial[t].count;
    total.skipped += partial[t].skipped;
    total.max_beyond_conditioning =
        std::max(total.max_beyond_conditioning, partial[t].max_beyond_conditioning);
    if (partial[t].max_relative >= total.max_relative) {
      const long count = total.count;
      const long skipped = total.skipped;
      const double beyond = total.max_beyond_conditioning;
      total = partial[t];
      total.count = count;
      total.skipped = skipped;
      total.max_beyond_conditioning = beyond;
    }
  }
  total.mean_relative = total.count > 0 ? sum / static_cast<double>(total.count) : 0.0;
  return total;
}

}  // namespace atmosphere::testing
