// Successive orders of scattering (SOS): a second, independent multiple-
// scattering reference, in double precision, on the CPU. It gives the radiance
// of a view ray per scattering order (1..N) and per wavelength, to cross-check a
// path tracer order by order and to give the multiple-scattering share of views.
//
// The method is Bruneton and Neyret's (2008, 2017), without the GPU and without
// single-precision tables. For a spherically symmetric atmosphere the radiance
// field is L(r, mu, mu_s, phi): radius, view zenith cosine, sun zenith cosine and
// the azimuth between the view and the sun about the local zenith. Per order k:
//
//   J_1(y, w) = sum_c sigma_s,c(y) p_c(w . s) E_sun T_sun(y)      (0 in the shadow)
//   E_1(mu_s) = E_sun mu_s T_sun(bottom, mu_s)                    (ground irradiance)
//   L_k(x, w) = integral_ray T(x, y) J_k(y, w) dt
//               + T(x, g) albedo / pi E_k(mu_s at g)              (if the ray meets
//                                                                  the ground at g)
//   J_k(y, w) = sum_c sigma_s,c(y) integral_sphere p_c(w . w') L_{k-1}(y, w') dw'
//   E_k(mu_s) = integral_hemisphere L_{k-1}(bottom, w') mu' dw'   (k >= 2)
//
// Order 1 is thus the reference's single scattering plus the directly lit ground
// (no sun disk). A ground reflection counts as a scattering event, as in
// Bruneton's model. sigma_s,c is medium c's scattering coefficient (Rayleigh, Mie)
// and every transmittance includes Rayleigh, Mie extinction and ozone.
//
// What is stored (scattering_orders.cpp explains each choice where it is made):
//   - the column densities from (r, mu) to the top, on a fine 2D table (for
//     T_sun), interpolated bilinearly in Bruneton's (r, mu) mapping;
//   - L_k (k = 1..N-1) only at the nodes of the directional quadrature used for
//     J_{k+1} (Gauss-Legendre in mu' split at the horizon, uniform in azimuth),
//     per radius and sun cosine of the grid: it is never interpolated;
//   - J_k / (sigma_s,c rho_c(r)) per medium (k = 2..N) on a 4D grid in
//     (r, mu, mu_s, azimuth), interpolated multilinearly; J_1 is never tabulated
//     (its phase function and shadow are evaluated exactly at each point);
//   - E_k (k = 2..N) over mu_s at the ground.
// The grid is over mu_s, so one precomputation per atmosphere serves every sun
// direction. trace() gathers every order exactly along the given view ray:
// the integral of T J_k along the actual ray, with J_k from the grid.
//
// Every result is deterministic whatever the thread count: each grid value is
// computed by one thread from inputs fixed before its pass.
//
// Accuracy (tests/test_scattering_orders.cpp, earth, 440/550/680 nm):
//   - order 1 matches ReferenceIntegrator::trace (single scattering + ground)
//     to 1e-4 relative, within the bound the column table's error gives;
//   - order 2 matches a brute-force integral over the reference (constant
//     Rayleigh shell, albedo 0.3) to 0.25%;
//   - the change of orders 2 and 3 from half the default nodes in every
//     dimension (which bounds the default's error): noon zenith < 1%, nadir
//     from 100 km < 1%, sunset horizon < 3.5%, twilight zenith (sun -4 deg)
//     < 11%; the sun-cosine axis dominates at low sun (32 -> 64 nodes moved the
//     twilight zenith 3.3%, 64 -> 96 0.26%).
// Cost (default grid, one core of a shared 2-core machine): the column table
// 0.4 s; order 1 (L_1, then J_2 and E_2) 3.8 s; each later order 6.3 s at one
// wavelength, plus 0.8 s per further wavelength (the geometry is shared).
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/result.h"

namespace atmosphere {

struct ScatteringOrdersOptions {
  std::vector<double> wavelengths_nm = {440.0, 550.0, 680.0};  // nm, in [360, 830], 1..64 of them
  int max_orders = 5;                                          // orders 1..max_orders, [1, 32]
  // The 4D grid of the scattering density J_k (k >= 2):
  int r_size = 32;        // radius, uniform in sqrt(r^2 - bottom^2) (Bruneton's rho), >= 2
  int mu_size = 32;       // view zenith cosine, uniform in [-1, 1] (J is smooth in w), >= 2
  int mu_s_size = 64;     // sun zenith cosine over [min_sun_cosine, 1], densest at twilight, >= 2
  int azimuth_size = 12;  // view-sun azimuth, uniform in [0, pi] (both ends), >= 2
  // The directional quadrature of J_k's sphere integral and E_k's hemisphere
  // integral: Gauss-Legendre in mu', half the nodes below the local horizon and
  // half above it; midpoint in azimuth over [0, 2 pi).
  int sphere_mu_size = 24;       // even, >= 4
  int sphere_azimuth_size = 24;  // even, >= 4
  // Quadrature nodes along each precomputed ray (L_k at the sphere's nodes) and
  // along trace()'s view ray (each part split by the planet's shadow gets them).
  int ray_samples = 64;     // >= 4
  int trace_samples = 256;  // >= 4
  // Below this sun cosine J_k and E_k take their value at it (grid clamping;
  // at -0.2, 101.5 degrees, the sun is > 11 degrees below every point's
  // horizon in a 60 km shell, and the light left is negligible). In [-1, -0.1].
  double min_sun_cosine = -0.2;
  // The column-density table behind T_sun (radius x zenith cosine).
  int transmittance_r_size = 128;   // >= 2
  int transmittance_mu_size = 512;  // >= 2
  int transmittance_samples = 256;  // quadrature nodes per table entry, >= 4
  int threads = 0;                  // 0: every hardware thread
};

// One view ray's radiance, split by scattering order.
struct OrdersRadiance {
  // orders[k - 1][i]: order k at wavelength i, W m^-2 sr^-1 nm^-1 (k = 1 includes
  // the directly lit ground, k >= 2 the ground lit by order k - 1).
  std::vector<std::vector<double>> orders;
  std::vector<double> total;          // the sum over the orders, per wavelength
  std::vector<double> transmittance;  // along the view ray to the boundary or the ground
  bool meets_ground = false;

  // Orders >= 2 over all orders at wavelength i (0 where the total is 0).
  double multiple_share(size_t i) const;
  // Order k over all orders at wavelength i (0 where the total is 0).
  double order_share(int k, size_t i) const;
};

// Seconds the precomputation took (wall time, all threads).
struct ScatteringOrdersCost {
  double transmittance_seconds = 0.0;  // the column-density table
  std::vector<double> order_seconds;   // [k - 1]: L_k on the sphere, then J_{k+1}, E_{k+1}
  double total_seconds = 0.0;
  // Bytes the kept tables hold: 8 x r x mu x mu_s x azimuth x 2 media x
  // wavelengths per order >= 2 (38 MB per order at the defaults and 3
  // wavelengths), plus the column table; the precomputation briefly needs
  // about as much again for L_k at the sphere's nodes.
  size_t table_bytes = 0;
};

class ScatteringOrders {
 public:
  // Precomputes every order for `params` (which must pass validate()). Fails
  // with a message for invalid params, a fog medium (FogMode::kMedium: not
  // supported; the GL fog modes are ignored, as the reference's trace() does) or
  // out-of-range options.
  static Result<ScatteringOrders> create(const AtmosphereParams& params,
                                         ScatteringOrdersOptions options = {});

  // The ray from planet-centred `position_m` along unit `direction`, sunlight
  // arriving from unit `sun_direction` (pointing toward the sun). A ray that
  // misses the atmosphere has zero radiance and transmittance 1.
  OrdersRadiance trace(const glm::dvec3& position_m, const glm::dvec3& direction,
                       const glm::dvec3& sun_direction) const;

  const AtmosphereParams& params() const;
  const ScatteringOrdersOptions& options() const;
  const ScatteringOrdersCost& cost() const;

  struct Tables;  // the precomputed tables (scattering_orders_tables.h)

 private:
  explicit ScatteringOrders(std::shared_ptr<const Tables> tables);
  std::shared_ptr<const Tables> tables_;
};

// Validates `options` alone (ranges as documented above); create() calls it.
Status validate(const ScatteringOrdersOptions& options);

}  // namespace atmosphere
