// Successive orders of scattering (scattering_orders.h): the precomputation
// (L_k at the directional quadrature's nodes, then J_{k+1} and E_{k+1} from it)
// and the final gather along a view ray.
#include "atmosphere/scattering_orders.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>

#include "atmosphere/geometry.h"
#include "atmosphere/phase.h"
#include "atmosphere/units.h"
#include "path_quadrature.h"
#include "scattering_orders_tables.h"

namespace atmosphere {

double OrdersRadiance::multiple_share(size_t i) const {
  if (orders.empty() || !(total[i] > 0.0)) return 0.0;
  return (total[i] - orders[0][i]) / total[i];
}

double OrdersRadiance::order_share(int k, size_t i) const {
  if (k < 1 || k > static_cast<int>(orders.size()) || !(total[i] > 0.0)) return 0.0;
  return orders[static_cast<size_t>(k - 1)][i] / total[i];
}

Status validate(const ScatteringOrdersOptions& o) {
  std::ostringstream errors;
  const auto check = [&](bool ok, const char* field, double value, const char* range) {
    if (!ok)
      errors << "scattering orders option " << field << " = " << value << ": must be " << range
             << "\n";
  };
  check(!o.wavelengths_nm.empty() && o.wavelengths_nm.size() <= 64, "wavelengths_nm (count)",
        static_cast<double>(o.wavelengths_nm.size()), "1..64");
  for (double nm : o.wavelengths_nm) {
    check(nm >= kMinWavelengthNm && nm <= kMaxWavelengthNm, "wavelengths_nm", nm, "in [360, 830]");
  }
  check(o.max_orders >= 1 && o.max_orders <= 32, "max_orders", o.max_orders, "in [1, 32]");
  check(o.r_size >= 2, "r_size", o.r_size, ">= 2");
  check(o.mu_size >= 2, "mu_size", o.mu_size, ">= 2");
  check(o.mu_s_size >= 2, "mu_s_size", o.mu_s_size, ">= 2");
  check(o.azimuth_size >= 2, "azimuth_size", o.azimuth_size, ">= 2");
  check(o.sphere_mu_size >= 4 && o.sphere_mu_size % 2 == 0, "sphere_mu_size", o.sphere_mu_size,
        "even and >= 4");
  check(o.sphere_azimuth_size >= 4 && o.sphere_azimuth_size % 2 == 0, "sphere_azimuth_size",
        o.sphere_azimuth_size, "even and >= 4");
  check(o.ray_samples >= 4, "ray_samples", o.ray_samples, ">= 4");
  check(o.trace_samples >= 4, "trace_samples", o.trace_samples, ">= 4");
  check(o.min_sun_cosine >= -1.0 && o.min_sun_cosine <= -0.1, "min_sun_cosine", o.min_sun_cosine,
        "in [-1, -0.1]");
  check(o.transmittance_r_size >= 2, "transmittance_r_size", o.transmittance_r_size, ">= 2");
  check(o.transmittance_mu_size >= 2, "transmittance_mu_size", o.transmittance_mu_size, ">= 2");
  check(o.transmittance_samples >= 4, "transmittance_samples", o.transmittance_samples, ">= 4");
  check(o.threads >= 0, "threads", o.threads, ">= 0");
  const std::string message = errors.str();
  if (message.empty()) return Status::ok_status();
  return Error{message.substr(0, message.size() - 1)};
}

namespace {

using Tables = ScatteringOrders::Tables;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point begin) {
  return std::chrono::duration<double>(Clock::now() - begin).count();
}

double mie_phase(const AtmosphereParams& params, double nu) {
  if (!params.mie) return 0.0;
  return params.mie->phase_model == MiePhaseModel::kCornetteShanks
             ? cornette_shanks_phase(params.mie->g, nu)
             : henyey_greenstein_phase(params.mie->g, nu);
}

// The azimuth in [0, pi] between unit directions w and s about the local zenith
// z, from the parts of w and s normal to z (atan2 of the sine and cosine: no
// cancellation near the poles); 0 where either is along z.
double azimuth_between(const glm::dvec3& z, const glm::dvec3& w, const glm::dvec3& s) {
  const glm::dvec3 w_perp = w - glm::dot(w, z) * z;
  const glm::dvec3 s_perp = s - glm::dot(s, z) * z;
  const double sine = glm::length(glm::cross(w_perp, s_perp));
  const double cosine = glm::dot(w_perp, s_perp);
  return sine == 0.0 && cosine == 0.0 ? 0.0 : std::atan2(sine, cosine);
}

// T_sun at wavelength i from (r, mu_s): 0 where the sun ray meets the ground.
struct SunTransmittance {
  bool lit = false;
  ColumnDensity column;
};
SunTransmittance sun_column(const Tables& t, double r, double mu_s) {
  if (ray_meets_ground(r, mu_s, t.shell.bottom_m)) return {};
  return {true, t.columns->lookup(r, mu_s)};
}

// The multilinear weights of a point of the J grid: 16 corners.
struct DensityCorners {
  std::array<size_t, 16> index;
  std::array<double, 16> weight;
};
DensityCorners density_corners(const Tables& t, double r, double mu, double mu_s, double azimuth) {
  const ScatteringOrdersOptions& o = t.options;
  const sos::AxisWeight a[4] = {
      sos::axis_weight(t.shell.x_of_r(r), o.r_size),
      sos::axis_weight(0.5 * (mu + 1.0), o.mu_size),
      sos::axis_weight(t.sun_axis.u_of_mu_s(mu_s), o.mu_s_size),
      sos::axis_weight(azimuth / kPi, o.azimuth_size),
  };
  // Separable: the (r, mu) pair's 4 weights times the (mu_s, azimuth) pair's 4;
  // a corner's index is the lower corner's plus a fixed offset.
  double w_low[4], w_high[4];
  for (int b = 0; b < 4; ++b) {
    w_low[b] =
        ((b & 1) ? a[0].weight : 1.0 - a[0].weight) * ((b & 2) ? a[1].weight : 1.0 - a[1].weight);
    w_high[b] =
        ((b & 1) ? a[2].weight : 1.0 - a[2].weight) * ((b & 2) ? a[3].weight : 1.0 - a[3].weight);
  }
  const size_t base = t.density_index(a[0].index, a[1].index, a[2].index, a[3].index);
  DensityCorners c{};
  for (size_t corner = 0; corner < 16; ++corner) {
    c.weight[corner] = w_low[corner & 3] * w_high[corner >> 2];
    c.index[corner] = base + t.corner_offset[corner];
  }
  return c;
}

// The values at a point of the J grid (2 media x wavelengths) into `out`.
void interpolate_density(const std::vector<double>& table, const DensityCorners& c, size_t count,
                         double* out) {
  for (size_t j = 0; j < count; ++j) out[j] = 0.0;
  for (size_t corner = 0; corner < 16; ++corner) {
    const double cw = c.weight[corner];
    if (cw == 0.0) continue;
    const double* values = table.data() + c.index[corner];
    for (size_t j = 0; j < count; ++j) out[j] += cw * values[j];
  }
}

// E_k (k >= 2) at the ground for sun cosine mu_s at wavelength i: linear in the
// sun axis's u.
double ground_irradiance(const Tables& t, int k, double mu_s, size_t i) {
  const sos::AxisWeight a = sos::axis_weight(t.sun_axis.u_of_mu_s(mu_s), t.options.mu_s_size);
  const std::vector<double>& e = t.irradiance[static_cast<size_t>(k - 2)];
  const size_t n = t.wavelengths;
  return (1.0 - a.weight) * e[static_cast<size_t>(a.index) * n + i] +
         a.weight * e[static_cast<size_t>(a.index + 1) * n + i];
}

// A straight ray through the shell: the parts of [start, end] split where it
// enters and leaves the planet's shadow (a step in J_1 that nodes must not
// straddle), each with its own `samples` nodes, as the reference does.
struct RayPieces {
  std::array<std::pair<double, double>, 3> piece;
  int count = 0;
};
RayPieces split_at_shadow(const glm::dvec3& x, const glm::dvec3& w, const glm::dvec3& s,
                          double bottom_m, double start, double end, bool split) {
  RayPieces p;
  if (!(end > start)) return p;
  const auto shadow = split ? intersect_planet_shadow(x, w, s, bottom_m) : std::nullopt;
  double from = start;
  if (shadow) {
    for (const double cut : {shadow->near_m, shadow->far_m}) {
      if (cut > from && cut < end) {
        p.piece[static_cast<size_t>(p.count++)] = {from, cut};
        from = cut;
      }
    }
  }
  p.piece[static_cast<size_t>(p.count++)] = {from, end};
  return p;
}

// What a node of a ray sees: where it is and the transmittance back to the
// ray's start.
struct Node {
  double weight_m;
  double r;
  ColumnDensity density;  // relative densities at the node
  double mu, mu_s;        // the view's and the sun's zenith cosines at the node
  glm::dvec3 position;
};

// Marches [start, end] of the ray x + t w, calling node_fn(node, T) with T the
// per-wavelength transmittance from x to the node, and returns the column from
// the start to the end. The column up to a node adds the part of its own
// interval before it, as the reference does (exact for constant density).
template <class NodeFn>
ColumnDensity march(const Tables& t, const glm::dvec3& x, const glm::dvec3& w, const glm::dvec3& s,
                    const RayPieces& pieces, int samples, std::vector<double>& transmittance,
                    NodeFn&& node_fn) {
  thread_local std::vector<detail::PathNode> nodes;
  const size_t n = t.wavelengths;
  transmittance.resize(n);
  ColumnDensity to_start;
  const double perigee = -glm::dot(x, w);
  for (int p = 0; p < pieces.count; ++p) {
    const auto [from, to] = pieces.piece[static_cast<size_t>(p)];
    detail::path_nodes(from, to, perigee, samples, nodes);
    double interval_start = from;
    for (const auto& node : nodes) {
      Node v;
      v.weight_m = node.weight_m;
      v.position = x + node.t_m * w;
      v.r = glm::length(v.position);
      v.density = densities_at(t.params, v.r - t.shell.bottom_m);
      const glm::dvec3 z = v.position / v.r;
      v.mu = clamp_cosine(glm::dot(z, w));
      v.mu_s = clamp_cosine(glm::dot(z, s));
      const ColumnDensity at_node = to_start + v.density * (node.t_m - interval_start);
      interval_start += node.weight_m;
      to_start += v.density * node.weight_m;
      for (size_t i = 0; i < n; ++i) transmittance[i] = std::exp(-t.coefficients.tau(i, at_node));
      node_fn(v, transmittance);
    }
  }
  return to_start;
}

// The directional quadrature at radius r: Gauss-Legendre in mu' on [-1, mu_h]
// and [mu_h, 1] (the radiance jumps at the horizon mu_h, between the ground
// and the sky), midpoint in azimuth.
struct Sphere {
  std::vector<double> mu, weight;  // weight includes the azimuth's 2 pi / n
  int azimuths = 0;
  double azimuth(int n) const { return (n + 0.5) * 2.0 * kPi / azimuths; }
};
Sphere sphere_at(const Tables& t, double r) {
  const ScatteringOrdersOptions& o = t.options;
  Sphere q;
  q.azimuths = o.sphere_azimuth_size;
  const double mu_h = t.shell.horizon_mu(r);
  std::vector<double> nodes, weights;
  for (int half = 0; half < 2; ++half) {
    sos::gauss_legendre(o.sphere_mu_size / 2, half ? mu_h : -1.0, half ? 1.0 : mu_h, nodes,
                        weights);
    for (size_t m = 0; m < nodes.size(); ++m) {
      q.mu.push_back(nodes[m]);
      q.weight.push_back(weights[m] * 2.0 * kPi / q.azimuths);
    }
  }
  return q;
}

glm::dvec3 direction(double mu, double azimuth) {
  const double sine = safe_sqrt(1.0 - mu * mu);
  return {sine * std::cos(azimuth), sine * std::sin(azimuth), mu};
}

// L_k at the sphere's nodes for every grid radius and sun cosine, laid out as
// [((((ir * mu_s + imus) * sphere_mu + m) * half_azimuths + n) * channels + c) * wavelengths + i]
// with half_azimuths = sphere_azimuth_size / 2 (L is symmetric about the sun's
// vertical plane, so azimuth n and sphere_azimuth_size - 1 - n are equal).
// Order 1 has 3 channels: the Rayleigh and Mie in-scattering without their
// phase functions (the phase is constant along a straight ray, so it factors
// out exactly, and J_2's sphere integral applies it at each node: the Mie
// forward peak is never interpolated) and the directly lit ground. Orders >= 2
// have one.
struct SphereRadiance {
  int channels = 1;
  std::vector<double> values;
};

SphereRadiance sphere_radiance(const Tables& t, int k) {
  const ScatteringOrdersOptions& o = t.options;
  const size_t n = t.wavelengths;
  const sos::Coefficients& coefficients = t.coefficients;
  const int half_azimuths = o.sphere_azimuth_size / 2;
  SphereRadiance out;
  out.channels = k == 1 ? 3 : 1;
  const size_t per_ray = static_cast<size_t>(out.channels) * n;
  const size_t rays_per_item = static_cast<size_t>(o.sphere_mu_size * half_azimuths);
  out.values.assign(static_cast<size_t>(o.r_size * o.mu_s_size) * rays_per_item * per_ray, 0.0);
  sos::parallel_for(o.r_size * o.mu_s_size, o.threads, [&](int item) {
    const int ir = item / o.mu_s_size, imus = item % o.mu_s_size;
    const double r = t.shell.r_of_x(static_cast<double>(ir) / (o.r_size - 1));
    const double mu_s = t.sun_axis.mu_s_of_u(static_cast<double>(imus) / (o.mu_s_size - 1));
    const glm::dvec3 x(0.0, 0.0, r);
    const glm::dvec3 s = direction(mu_s, 0.0);
    const Sphere q = sphere_at(t, r);
    std::vector<double> transmittance;
    std::vector<double> density_value(2 * n);
    double* item_out = out.values.data() + static_cast<size_t>(item) * rays_per_item * per_ray;
    for (size_t m = 0; m < q.mu.size(); ++m) {
      for (int a = 0; a < half_azimuths; ++a) {
        double* L =
            item_out + (m * static_cast<size_t>(half_azimuths) + static_cast<size_t>(a)) * per_ray;
        const glm::dvec3 w = direction(q.mu[m], q.azimuth(a));
        const bool ground = ray_meets_ground(r, q.mu[m], t.shell.bottom_m);
        const double length = ground ? distance_to_ground(r, q.mu[m], t.shell.bottom_m)
                                     : distance_to_top(r, q.mu[m], t.shell.top_m);
        const RayPieces pieces =
            split_at_shadow(x, w, s, t.shell.bottom_m, 0.0, length, /*split=*/k == 1);
        const ColumnDensity column = march(
            t, x, w, s, pieces, o.ray_samples, transmittance,
            [&](const Node& v, const std::vector<double>& T) {
              if (k == 1) {
                const SunTransmittance sun = sun_column(t, v.r, v.mu_s);
                if (!sun.lit) return;
                for (size_t i = 0; i < n; ++i) {
                  const double lit = v.weight_m * T[i] * coefficients.solar_irradiance[i] *
                                     std::exp(-coefficients.tau(i, sun.column));
                  L[i] += lit * v.density.rayleigh_m * coefficients.rayleigh_scattering[i];
                  L[n + i] += lit * v.density.mie_m * coefficients.mie_scattering[i];
                }
                return;
              }
              const DensityCorners c =
                  density_corners(t, v.r, v.mu, v.mu_s, azimuth_between(v.position / v.r, w, s));
              interpolate_density(t.density[static_cast<size_t>(k - 2)], c, 2 * n,
                                  density_value.data());
              for (size_t i = 0; i < n; ++i) {
                L[i] +=
                    v.weight_m * T[i] *
                    (v.density.rayleigh_m * coefficients.rayleigh_scattering[i] * density_value[i] +
                     v.density.mie_m * coefficients.mie_scattering[i] * density_value[n + i]);
              }
            });
        if (ground) {
          // The Lambertian ground at g, lit by E_k, seen through the ray.
          const glm::dvec3 g = x + length * w;
          const double mu_s_g = clamp_cosine(glm::dot(glm::normalize(g), s));
          const size_t channel = k == 1 ? 2 * n : 0;
          const SunTransmittance sun =
              k == 1 ? sun_column(t, t.shell.bottom_m, mu_s_g) : SunTransmittance{};
          for (size_t i = 0; i < n; ++i) {
            double e = 0.0;
            if (k == 1) {
              e = sun.lit && mu_s_g > 0.0 ? coefficients.solar_irradiance[i] * mu_s_g *
                                                std::exp(-coefficients.tau(i, sun.column))
                                          : 0.0;
            } else {
              e = ground_irradiance(t, k, mu_s_g, i);
            }
            L[channel + i] +=
                std::exp(-coefficients.tau(i, column)) * coefficients.ground_albedo[i] / kPi * e;
          }
        }
      }
    }
  });
  return out;
}

// sum a[j] b[j], j < count, with four partial sums (the order is fixed, so the
// result is the same on every run).
double dot(const double* a, const double* b, size_t count) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  size_t j = 0;
  for (; j + 4 <= count; j += 4) {
    for (size_t l = 0; l < 4; ++l) s[l] += a[j + l] * b[j + l];
  }
  for (; j < count; ++j) s[0] += a[j] * b[j];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// J_{k+1} on its grid and E_{k+1} at the ground from L_k at the sphere's nodes.
// Per radius, the phase functions between every grid direction and every
// sphere node (times the node's weight) form two matrices, shared by every sun
// cosine and wavelength: the directions are taken relative to the sun's
// azimuth, so w . w' does not depend on mu_s.
void scattering_density(Tables& t, const SphereRadiance& L, int k) {
  const ScatteringOrdersOptions& o = t.options;
  const size_t n = t.wavelengths;
  const int half_azimuths = o.sphere_azimuth_size / 2;
  const size_t sphere_nodes = static_cast<size_t>(o.sphere_mu_size * o.sphere_azimuth_size);
  const size_t grid_dirs = static_cast<size_t>(o.mu_size * o.azimuth_size);
  std::vector<double>& density = t.density[static_cast<size_t>(k - 1)];
  density.assign(
      static_cast<size_t>(o.r_size) * static_cast<size_t>(o.mu_s_size) * grid_dirs * 2 * n, 0.0);
  std::vector<double>& irradiance = t.irradiance[static_cast<size_t>(k - 1)];
  irradiance.assign(static_cast<size_t>(o.mu_s_size) * n, 0.0);
  sos::parallel_for(o.r_size, o.threads, [&](int ir) {
    const double r = t.shell.r_of_x(static_cast<double>(ir) / (o.r_size - 1));
    const Sphere q = sphere_at(t, r);
    std::vector<glm::dvec3> sphere_dir(sphere_nodes);
    for (size_t m = 0; m < q.mu.size(); ++m) {
      for (int a = 0; a < q.azimuths; ++a) {
        sphere_dir[m * static_cast<size_t>(q.azimuths) + static_cast<size_t>(a)] =
            direction(q.mu[m], q.azimuth(a));
      }
    }
    // phase[c][dir * sphere_nodes + node]
    std::vector<double> phase[2];
    for (auto& p : phase) p.assign(grid_dirs * sphere_nodes, 0.0);
    for (int imu = 0; imu < o.mu_size; ++imu) {
      const double mu = -1.0 + 2.0 * imu / (o.mu_size - 1);
      for (int iaz = 0; iaz < o.azimuth_size; ++iaz) {
        const glm::dvec3 w = direction(mu, kPi * iaz / (o.azimuth_size - 1));
        const size_t dir = static_cast<size_t>(imu * o.azimuth_size + iaz);
        for (size_t node = 0; node < sphere_nodes; ++node) {
          const double cosine = clamp_cosine(glm::dot(w, sphere_dir[node]));
          const double weight = q.weight[node / static_cast<size_t>(q.azimuths)];
          phase[0][dir * sphere_nodes + node] = weight * rayleigh_phase(cosine);
          phase[1][dir * sphere_nodes + node] = weight * mie_phase(t.params, cosine);
        }
      }
    }
    std::vector<double> incident(sphere_nodes * n);  // [i * sphere_nodes + node]
    for (int imus = 0; imus < o.mu_s_size; ++imus) {
      const double mu_s = t.sun_axis.mu_s_of_u(static_cast<double>(imus) / (o.mu_s_size - 1));
      const glm::dvec3 s = direction(mu_s, 0.0);
      const size_t item = static_cast<size_t>(ir * o.mu_s_size + imus);
      const size_t per_ray = static_cast<size_t>(L.channels) * n;
      const double* item_L =
          L.values.data() + item * static_cast<size_t>(o.sphere_mu_size * half_azimuths) * per_ray;
      for (size_t m = 0; m < q.mu.size(); ++m) {
        for (int a = 0; a < q.azimuths; ++a) {
          const int mirrored = a < half_azimuths ? a : q.azimuths - 1 - a;
          const double* l =
              item_L +
              (m * static_cast<size_t>(half_azimuths) + static_cast<size_t>(mirrored)) * per_ray;
          const size_t node = m * static_cast<size_t>(q.azimuths) + static_cast<size_t>(a);
          double* in = incident.data() + node;
          if (L.channels == 3) {
            const double nu = clamp_cosine(glm::dot(sphere_dir[node], s));
            const double p_r = rayleigh_phase(nu), p_m = mie_phase(t.params, nu);
            for (size_t i = 0; i < n; ++i) {
              in[i * sphere_nodes] = p_r * l[i] + p_m * l[n + i] + l[2 * n + i];
            }
          } else {
            for (size_t i = 0; i < n; ++i) in[i * sphere_nodes] = l[i];
          }
        }
      }
      for (size_t dir = 0; dir < grid_dirs; ++dir) {
        const int imu = static_cast<int>(dir) / o.azimuth_size;
        const int iaz = static_cast<int>(dir) % o.azimuth_size;
        double* out = density.data() + t.density_index(ir, imu, imus, iaz);
        for (int c = 0; c < 2; ++c) {
          const double* p = phase[c].data() + dir * sphere_nodes;
          for (size_t i = 0; i < n; ++i) {
            out[static_cast<size_t>(c) * n + i] =
                dot(p, incident.data() + i * sphere_nodes, sphere_nodes);
          }
        }
      }
      if (ir == 0) {
        // At the ground the horizon is mu' = 0: the upper half of the nodes is
        // exactly the sky's hemisphere.
        for (size_t m = q.mu.size() / 2; m < q.mu.size(); ++m) {
          for (int a = 0; a < q.azimuths; ++a) {
            const size_t node = m * static_cast<size_t>(q.azimuths) + static_cast<size_t>(a);
            for (size_t i = 0; i < n; ++i) {
              irradiance[static_cast<size_t>(imus) * n + i] +=
                  q.weight[m] * q.mu[m] * incident[i * sphere_nodes + node];
            }
          }
        }
      }
    }
  });
}

}  // namespace

ScatteringOrders::ScatteringOrders(std::shared_ptr<const Tables> tables)
    : tables_(std::move(tables)) {}

const AtmosphereParams& ScatteringOrders::params() const { return tables_->params; }
const ScatteringOrdersOptions& ScatteringOrders::options() const { return tables_->options; }
const ScatteringOrdersCost& ScatteringOrders::cost() const { return tables_->cost; }

Result<ScatteringOrders> ScatteringOrders::create(const AtmosphereParams& params,
                                                  ScatteringOrdersOptions options) {
  if (const Status status = validate(params); !status.ok()) return Error{status.message()};
  if (params.fog && params.fog->mode == FogMode::kMedium) {
    return Error{
        "scattering orders: a fog medium (fog.mode = medium) is not supported; remove it or "
        "use a GL fog mode"};
  }
  if (const Status status = validate(options); !status.ok()) return Error{status.message()};
  const auto begin = Clock::now();
  auto t = std::make_shared<Tables>();
  t->params = params;
  t->options = std::move(options);
  const ScatteringOrdersOptions& o = t->options;
  t->shell = {params.bottom_radius_m, params.top_radius_m,
              std::sqrt((params.top_radius_m - params.bottom_radius_m) *
                        (params.top_radius_m + params.bottom_radius_m))};
  t->sun_axis = sos::SunAxis(o.min_sun_cosine);
  t->wavelengths = o.wavelengths_nm.size();
  for (size_t corner = 0; corner < 16; ++corner) {
    t->corner_offset[corner] = t->density_index((corner & 1) ? 1 : 0, (corner & 2) ? 1 : 0,
                                                (corner & 4) ? 1 : 0, (corner & 8) ? 1 : 0);
  }
  const SampledAtmosphere a = sample_atmosphere(params, o.wavelengths_nm);
  t->coefficients = {a.rayleigh_scattering_per_m, a.mie_scattering_per_m, a.mie_extinction_per_m,
                     a.ozone_absorption_per_m,    a.ground_albedo,        a.solar_irradiance};
  t->columns = std::make_unique<sos::ColumnTable>(params, t->shell, o.transmittance_r_size,
                                                  o.transmittance_mu_size, o.transmittance_samples,
                                                  o.threads);
  t->cost.transmittance_seconds = seconds_since(begin);
  t->density.resize(static_cast<size_t>(o.max_orders - 1));
  t->irradiance.resize(static_cast<size_t>(o.max_orders - 1));
  for (int k = 1; k < o.max_orders; ++k) {
    const auto order_begin = Clock::now();
    const SphereRadiance L = sphere_radiance(*t, k);
    scattering_density(*t, L, k);
    t->cost.order_seconds.push_back(seconds_since(order_begin));
  }
  t->cost.total_seconds = seconds_since(begin);
  t->cost.table_bytes =
      static_cast<size_t>(o.transmittance_r_size * o.transmittance_mu_size) * 3 * sizeof(double);
  for (size_t k = 0; k < t->density.size(); ++k) {
    t->cost.table_bytes += (t->density[k].size() + t->irradiance[k].size()) * sizeof(double);
  }
  return ScatteringOrders(std::move(t));
}

OrdersRadiance ScatteringOrders::trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                                       const glm::dvec3& sun) const {
  const Tables& t = *tables_;
  const size_t n = t.wavelengths;
  const int orders = t.options.max_orders;
  const sos::Coefficients& coefficients = t.coefficients;
  OrdersRadiance result;
  result.orders.assign(static_cast<size_t>(orders), std::vector<double>(n, 0.0));
  result.total.assign(n, 0.0);
  result.transmittance.assign(n, 1.0);
  const auto segment = atmosphere_segment(position_m, direction, t.shell.bottom_m, t.shell.top_m);
  if (segment) {
    result.meets_ground = segment->meets_ground;
    const double nu = clamp_cosine(glm::dot(direction, sun));
    const double p_r = rayleigh_phase(nu), p_m = mie_phase(t.params, nu);
    const RayPieces pieces = split_at_shadow(position_m, direction, sun, t.shell.bottom_m,
                                             segment->start_m, segment->end_m, true);
    std::vector<double> transmittance;
    std::vector<double> density_value(2 * n);
    const ColumnDensity column = march(
        t, position_m, direction, sun, pieces, t.options.trace_samples, transmittance,
        [&](const Node& v, const std::vector<double>& T) {
          const SunTransmittance sun_t = sun_column(t, v.r, v.mu_s);
          if (sun_t.lit) {
            for (size_t i = 0; i < n; ++i) {
              result.orders[0][i] +=
                  v.weight_m * T[i] * coefficients.solar_irradiance[i] *
                  std::exp(-coefficients.tau(i, sun_t.column)) *
                  (v.density.rayleigh_m * coefficients.rayleigh_scattering[i] * p_r +
                   v.density.mie_m * coefficients.mie_scattering[i] * p_m);
            }
          }
          if (orders < 2) return;
          const DensityCorners c = density_corners(
              t, v.r, v.mu, v.mu_s, azimuth_between(v.position / v.r, direction, sun));
          for (int k = 2; k <= orders; ++k) {
            interpolate_density(t.density[static_cast<size_t>(k - 2)], c, 2 * n,
                                density_value.data());
            std::vector<double>& out = result.orders[static_cast<size_t>(k - 1)];
            for (size_t i = 0; i < n; ++i) {
              out[i] +=
                  v.weight_m * T[i] *
                  (v.density.rayleigh_m * coefficients.rayleigh_scattering[i] * density_value[i] +
                   v.density.mie_m * coefficients.mie_scattering[i] * density_value[n + i]);
            }
          }
        });
    for (size_t i = 0; i < n; ++i) result.transmittance[i] = std::exp(-coefficients.tau(i, column));
    if (segment->meets_ground) {
      const glm::dvec3 g = position_m + segment->end_m * direction;
      const double mu_s_g = clamp_cosine(glm::dot(glm::normalize(g), sun));
      const SunTransmittance sun_t = sun_column(t, t.shell.bottom_m, mu_s_g);
      for (size_t i = 0; i < n; ++i) {
        const double seen = result.transmittance[i] * coefficients.ground_albedo[i] / kPi;
        if (sun_t.lit && mu_s_g > 0.0) {
          result.orders[0][i] += seen * coefficients.solar_irradiance[i] * mu_s_g *
                                 std::exp(-coefficients.tau(i, sun_t.column));
        }
        for (int k = 2; k <= orders; ++k) {
          result.orders[static_cast<size_t>(k - 1)][i] += seen * ground_irradiance(t, k, mu_s_g, i);
        }
      }
    }
  }
  for (const auto& order : result.orders) {
    for (size_t i = 0; i < n; ++i) result.total[i] += order[i];
  }
  return result;
}

}  // namespace atmosphere
