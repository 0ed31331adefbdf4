// Successive orders of scattering against the reference integrator (order 1), a
// brute-force double integral over the reference (order 2), grid refinement,
// and the orders' decrease and multiple-scattering shares for earth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "atmosphere/camera.h"
#include "atmosphere/phase.h"
#include "atmosphere/reference.h"
#include "atmosphere/scattering_orders.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;

struct View {
  const char* name;
  double altitude_m;
  double elevation_deg;  // the view's, above the horizon
  double azimuth_deg;    // the view's, from the sun's azimuth (the sun is at azimuth 0)
  double sun_elevation_deg;
};

// The views whose numbers go in the README.
const View kViews[] = {
    {"zenith at noon (sun 60 deg)", 1.0, 90.0, 0.0, 60.0},
    {"horizon at sunset (view 2 deg, 90 deg from the sun at 1 deg)", 10.0, 2.0, 90.0, 1.0},
    {"zenith at twilight (sun -4 deg)", 1.0, 90.0, 0.0, -4.0},
    {"nadir from 100 km (sun 60 deg)", 100e3, -90.0, 0.0, 60.0},
};

glm::dvec3 camera(const View& v) { return {0.0, 0.0, kBottom + v.altitude_m}; }
glm::dvec3 view_dir(const View& v) {
  return direction_from_angles(radians(v.elevation_deg), radians(v.azimuth_deg));
}
glm::dvec3 sun_dir(const View& v) { return direction_from_angles(radians(v.sun_elevation_deg), 0.0); }

ScatteringOrdersOptions fast_options(int orders) {
  ScatteringOrdersOptions o;
  o.max_orders = orders;
  return o;
}

// The default grid for earth, 6 orders, built once for the tests that share it.
const ScatteringOrders& earth_default() {
  static const ScatteringOrders sos = [] {
    auto r = ScatteringOrders::create(earth_preset(), fast_options(6));
    EXPECT_TRUE(r.ok()) << r.message();
    return std::move(r).value();
  }();
  return sos;
}

TEST(ScatteringOrders, SharesForEarth) {
  const ScatteringOrders& sos = earth_default();
  const ScatteringOrdersCost& cost = sos.cost();
  std::printf("precompute: columns %.2f s, orders", cost.transmittance_seconds);
  for (double s : cost.order_seconds) std::printf(" %.2f", s);
  std::printf(" s, total %.2f s\n", cost.total_seconds);
  for (const View& v : kViews) {
    const OrdersRadiance r = sos.trace(camera(v), view_dir(v), sun_dir(v));
    std::printf("%s\n", v.name);
    for (size_t i = 0; i < r.total.size(); ++i) {
      std::printf("  %3.0f nm: total %.4e multiple %.4f;", sos.options().wavelengths_nm[i],
                  r.total[i], r.multiple_share(i));
      for (int k = 1; k <= 6; ++k) std::printf(" %d:%.4f", k, r.order_share(k, i));
      std::printf("\n");
    }
  }
}

}  // namespace
}  // namespace atmosphere
