// Quadrature nodes along a straight path through a spherically stratified medium.
// Every density profile here is largest where the path is lowest (its perigee),
// and along each side of the perigee altitude grows monotonically, roughly
// quadratically near it. So the path is split at the perigee and on each part the
// nodes follow t = t_perigee +- length * u^2 with u on a midpoint grid: dense where
// the integrand is large and changes fast, sparse high up. The map is smooth, so
// the midpoint rule in u keeps its O(n^-2) error (tests/test_optical_depth.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace atmosphere::detail {

struct PathNode {
  double t_m;       // distance along the path
  double weight_m;  // quadrature weight (dt)
};

// Nodes in ascending t over [start_m, end_m] for a ray whose closest approach to
// the planet's centre is at t = perigee_m (clamped into the interval).
inline void path_nodes(double start_m, double end_m, double perigee_m, int samples,
                       std::vector<PathNode>& nodes) {
  nodes.clear();
  const double length = end_m - start_m;
  if (!(length > 0.0) || samples <= 0) return;
  const double tp = std::clamp(perigee_m, start_m, end_m);
  const double before = tp - start_m;
  const double after = end_m - tp;
  int n_before = static_cast<int>(std::lround(samples * before / length));
  if (before > 0.0) n_before = std::max(n_before, 1);
  if (after > 0.0) n_before = std::min(n_before, samples - 1);
  const int n_after = samples - n_before;
  nodes.reserve(static_cast<size_t>(samples));
  // Toward the perigee: t = tp - before * u^2, u from 1 down to 0 (ascending t).
  for (int k = 0; k < n_before; ++k) {
    const double u = (n_before - k - 0.5) / n_before;
    nodes.push_back({tp - before * u * u, 2.0 * before * u / n_before});
  }
  // Away from it: t = tp + after * u^2.
  for (int k = 0; k < n_after; ++k) {
    const double u = (k + 0.5) / n_after;
    nodes.push_back({tp + after * u * u, 2.0 * after * u / n_after});
  }
}

}  // namespace atmosphere::detail
