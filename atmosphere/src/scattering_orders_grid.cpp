// The grids, mappings and the column-density table of scattering_orders.h.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "atmosphere/geometry.h"
#include "atmosphere/units.h"
#include "scattering_orders_tables.h"

namespace atmosphere::sos {

void gauss_legendre(int n, double a, double b, std::vector<double>& nodes,
                    std::vector<double>& weights) {
  nodes.assign(static_cast<size_t>(n), 0.0);
  weights.assign(static_cast<size_t>(n), 0.0);
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // P_n(x) by the three-term recurrence, and its derivative.
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      // p1 = P_n(x), p0 = P_{n-1}(x) (n = 1 included: the loop does not run).
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    const size_t lo = static_cast<size_t>(i), hi = static_cast<size_t>(n - 1 - i);
    nodes[lo] = mid - half * x;
    nodes[hi] = mid + half * x;
    weights[lo] = weights[hi] = half * w;
  }
}

void parallel_for(int count, int threads, const std::function<void(int)>& fn) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, count));
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) fn(i);
  };
  if (threads == 1) {
    work();
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
}

AxisWeight axis_weight(double x, int size) {
  const double s = std::clamp(x, 0.0, 1.0) * (size - 1);
  const int i = std::min(static_cast<int>(s), size - 2);
  return {i, s - i};
}

double Shell::rho(double r) const { return safe_sqrt((r - bottom_m) * (r + bottom_m)); }
double Shell::r_of_x(double x) const {
  const double rho = x * horizon_m;
  return std::sqrt(rho * rho + bottom_m * bottom_m);
}
double Shell::x_of_r(double r) const { return rho(std::clamp(r, bottom_m, top_m)) / horizon_m; }
double Shell::horizon_mu(double r) const { return -rho(std::max(r, bottom_m)) / r; }

namespace {

// The real root of x + c x^3 = y (one: the left side is increasing), by
// Cardano's formula for x^3 + p x + q = 0 with p = 1 / c, q = -y / c.
double solve_cubic(double c, double y) {
  const double p = 1.0 / c, q = -y / c;
  const double s = std::sqrt(q * q / 4.0 + p * p * p / 27.0);
  return std::cbrt(-q / 2.0 + s) + std::cbrt(-q / 2.0 - s);
}

}  // namespace

SunAxis::SunAxis(double min_sun_cosine)
    : scale((1.0 - kCentre) / (1.0 + kCubic)),
      x_min(solve_cubic(kCubic, (min_sun_cosine - kCentre) / scale)) {}
double SunAxis::mu_s_of_u(double u) const {
  const double x = x_min + (1.0 - x_min) * u;
  return kCentre + scale * (x + kCubic * x * x * x);
}
double SunAxis::u_of_mu_s(double mu_s) const {
  return (solve_cubic(kCubic, (mu_s - kCentre) / scale) - x_min) / (1.0 - x_min);
}

ColumnTable::ColumnTable(const AtmosphereParams& params, const Shell& shell, int r_size,
                         int mu_size, int samples, int threads)
    : shell_(shell), r_size_(r_size), mu_size_(mu_size) {
  columns_.assign(static_cast<size_t>(r_size) * static_cast<size_t>(mu_size), {});
  parallel_for(r_size, threads, [&](int ir) {
    const double r = shell_.r_of_x(static_cast<double>(ir) / (r_size_ - 1));
    const double rho = shell_.rho(r);
    const double d_min = shell_.top_m - r, d_max = rho + shell_.horizon_m;
    for (int imu = 0; imu < mu_size_; ++imu) {
      const double d = d_min + (d_max - d_min) * imu / (mu_size_ - 1);
      // The law of cosines for the ray of length d ending on the top sphere;
      // top^2 - r^2 is formed as a product (never a difference of squares).
      const double mu =
          d <= 0.0
              ? 1.0
              : clamp_cosine(((shell_.top_m - r) * (shell_.top_m + r) - d * d) / (2.0 * r * d));
      const ColumnDensity c = column_density(params, r, mu, d, samples);
      columns_[static_cast<size_t>(ir * mu_size_ + imu)] = {c.rayleigh_m, c.mie_m, c.ozone_m};
    }
  });
}

ColumnDensity ColumnTable::lookup(double r, double mu) const {
  r = std::clamp(r, shell_.bottom_m, shell_.top_m);
  const double rho = shell_.rho(r);
  const double d = distance_to_top(r, mu, shell_.top_m);
  const double d_min = shell_.top_m - r, d_max = rho + shell_.horizon_m;
  const AxisWeight wr = axis_weight(rho / shell_.horizon_m, r_size_);
  const AxisWeight wm = axis_weight((d - d_min) / (d_max - d_min), mu_size_);
  std::array<double, 3> c{};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const double w = (a ? wr.weight : 1.0 - wr.weight) * (b ? wm.weight : 1.0 - wm.weight);
      const auto& node = columns_[static_cast<size_t>((wr.index + a) * mu_size_ + wm.index + b)];
      for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] += w * node[static_cast<size_t>(k)];
    }
  }
  ColumnDensity result;
  result.rayleigh_m = c[0];
  result.mie_m = c[1];
  result.ozone_m = c[2];
  return result;
}

}  // namespace atmosphere::sos
