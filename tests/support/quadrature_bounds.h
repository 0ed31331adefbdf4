// Error bounds for the quadratures the tests check against closed forms, so that
// tolerances are derived from the method rather than guessed.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

namespace atmosphere::testing {

// Largest |f''| on [a, b], from central differences on a fine grid (the grid is
// far finer than any quadrature being bounded, and a 10% margin covers what the
// grid misses between its points).
inline double max_abs_second_derivative(const std::function<double(double)>& f, double a, double b,
                                        int points = 20000) {
  const double h = (b - a) / points;
  double m = 0.0;
  for (int i = 1; i < points; ++i) {
    const double x = a + i * h;
    m = std::max(m, std::abs(f(x - h) - 2.0 * f(x) + f(x + h)) / (h * h));
  }
  return 1.1 * m;
}

// The composite midpoint rule's error bound: (b - a) h^2 max|f''| / 24.
inline double midpoint_error_bound(const std::function<double(double)>& f, double a, double b,
                                   int n) {
  const double h = (b - a) / n;
  return (b - a) * h * h * max_abs_second_derivative(f, a, b) / 24.0;
}

inline double midpoint_rule(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += f(a + (i + 0.5) * h);
  return sum * h;
}

}  // namespace atmosphere::testing
