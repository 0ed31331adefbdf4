// Internal: the grids, mappings and tables behind ScatteringOrders
// (scattering_orders.h). Everything here is double precision.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"
#include "atmosphere/scattering_orders.h"

namespace atmosphere::sos {

// Gauss-Legendre nodes and weights on [a, b] (n >= 1), by Newton's method on the
// Legendre polynomial from Chebyshev guesses, to ~1e-15.
void gauss_legendre(int n, double a, double b, std::vector<double>& nodes,
                    std::vector<double>& weights);

// Runs fn(i) for i in [0, count) on `threads` threads (0: every hardware
// thread). Work is handed out by an atomic counter; fn must write only outputs
// of its own index, which makes the result independent of the thread count.
void parallel_for(int count, int threads, const std::function<void(int)>& fn);

// A position on a grid axis: the lower node and the weight of the upper one.
struct AxisWeight {
  int index;      // in [0, size - 2]
  double weight;  // in [0, 1]
};
// x in [0, 1] (clamped) on an axis of `size` nodes at i / (size - 1).
AxisWeight axis_weight(double x, int size);

// The shell's geometry and the grid mappings. Radii: rho = sqrt(r^2 - bottom^2)
// (Bruneton's), uniform in [0, H], H = sqrt(top^2 - bottom^2): dense near the
// ground, where the aerosols are.
struct Shell {
  double bottom_m;
  double top_m;
  double horizon_m;  // H

  double rho(double r) const;
  double r_of_x(double x) const;  // x = rho / H in [0, 1]
  double x_of_r(double r) const;
  // The cosine of the horizon (the ground's tangent) seen from r: -rho / r.
  double horizon_mu(double r) const;
};

// Sun cosines: mu_s = m0 + a (x + c x^3), x uniform over [x_min, 1], densest at
// mu_s = m0 (the sun 4.6 degrees down): the twilight band, where the lit part
// of the shell shrinks fast as the sun sets, changes the scattering density
// much faster than a high sun does (at 16 nodes uniform in (x + x^3) / 2, the
// twilight zenith's order 2 moved by 2x between 16 and 32 nodes). With c = 4
// the spacing at m0 is 1/13 of that at the zenith; a makes mu_s(1) = 1 and
// x_min puts mu_s(x_min) at min_sun_cosine. Measured (earth, 550 nm, order 2,
// the other dimensions at their defaults), the change from 64 to 96 nodes:
// twilight zenith 0.26%, sunset horizon 0.18%, noon zenith 0.005%; from 32 to
// 64: 3.3%, 1.0%, 0.01%.
struct SunAxis {
  static constexpr double kCentre = -0.08;
  static constexpr double kCubic = 4.0;
  double scale;
  double x_min;
  explicit SunAxis(double min_sun_cosine);
  double mu_s_of_u(double u) const;  // u in [0, 1]
  double u_of_mu_s(double mu_s) const;
};

// The column densities (Rayleigh, Mie, ozone) from (r, mu) to the top of the
// atmosphere, for rays that do not meet the ground, on Bruneton's 2017 (r, mu)
// mapping: x_r = rho / H, x_mu = (d - d_min) / (d_max - d_min) with d the
// distance to the top, d_min = top - r, d_max = rho + H, nodes on both edges.
// Bilinear in (x_r, x_mu): the column is nearly linear in d along an x_r line,
// which is what keeps the horizon accurate. Measured at the default 128 x 512
// with 256 nodes per entry (earth, 550 nm, 2000 rays where T > 1e-4, against a
// 4096-node march; tests/test_scattering_orders.cpp): max |d tau| 6.5e-4, mean
// 1.5e-5, i.e. T within 0.065%; 64 x 256 gives 4.0e-3 (second order).
class ColumnTable {
 public:
  ColumnTable(const AtmosphereParams& params, const Shell& shell, int r_size, int mu_size,
              int samples, int threads);
  // The columns toward (r, mu); the caller checks that the ray misses the ground.
  ColumnDensity lookup(double r, double mu) const;

 private:
  Shell shell_;
  int r_size_, mu_size_;
  std::vector<std::array<double, 3>> columns_;  // [ir * mu_size + imu]
};

// The coefficients at the sampled wavelengths, per metre at density 1.
struct Coefficients {
  std::vector<double> rayleigh_scattering, mie_scattering, mie_extinction, ozone_absorption;
  std::vector<double> ground_albedo, solar_irradiance;
  // Optical depth at wavelength i of a column.
  double tau(size_t i, const ColumnDensity& c) const {
    return rayleigh_scattering[i] * c.rayleigh_m + mie_extinction[i] * c.mie_m +
           ozone_absorption[i] * c.ozone_m;
  }
};

}  // namespace atmosphere::sos

namespace atmosphere {

struct ScatteringOrders::Tables {
  AtmosphereParams params;
  ScatteringOrdersOptions options;
  ScatteringOrdersCost cost;
  sos::Shell shell;
  sos::SunAxis sun_axis{-0.2};
  sos::Coefficients coefficients;
  std::unique_ptr<sos::ColumnTable> columns;
  size_t wavelengths = 0;
  // J_k / (sigma_s,c rho_c(r)) for k = 2..N: density[k - 2], each laid out as
  // [((((ir * mu + imu) * mu_s + imus) * azimuth + iaz) * 2 + c) * wavelengths + i]
  // with c = 0 Rayleigh, 1 Mie: the integral over the sphere of p_c L_{k-1},
  // W m^-2 sr^-1 nm^-1 (a radiance: phase in sr^-1 times solid angle).
  std::vector<std::vector<double>> density;
  // E_k at the ground for k = 2..N: irradiance[k - 2][imus * wavelengths + i],
  // W m^-2 nm^-1.
  std::vector<std::vector<double>> irradiance;
  // density_index(b0, b1, b2, b3) for the 16 corners of a grid cell, bit d of
  // the corner set for axis d (r, mu, mu_s, azimuth).
  std::array<size_t, 16> corner_offset{};

  size_t density_index(int ir, int imu, int imus, int iaz) const {
    const ScatteringOrdersOptions& o = options;
    return static_cast<size_t>(
               (((ir * o.mu_size + imu) * o.mu_s_size + imus) * o.azimuth_size + iaz) * 2) *
           wavelengths;
  }
};

}  // namespace atmosphere
