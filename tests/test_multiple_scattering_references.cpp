// The two multiple-scattering references against each other, order by order:
// the Monte Carlo path tracer (path_tracer.h) and the successive orders of
// scattering on a grid (scattering_orders.h), which share nothing but the
// physics layer. For the earth preset at 440, 550 and 680 nm, orders 1 to 3,
// on the zenith at noon from the ground and the nadir from 100 km, each order
// must agree within 4 of the path tracer's standard errors plus twice the
// orders' change from their half-resolution grid (an estimate of their
// discretisation error that bounds it for any method converging at first
// order or better).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "atmosphere/camera.h"
#include "atmosphere/params.h"
#include "atmosphere/path_tracer.h"
#include "atmosphere/scattering_orders.h"
#include "atmosphere/units.h"
#include "support/scattering_orders_grid.h"

namespace atmosphere {
namespace {

constexpr int kOrders = 3;

TEST(MultipleScatteringReferences, PathTracerAndSuccessiveOrdersAgreeOrderByOrder) {
  const AtmosphereParams params = earth_preset();
  ScatteringOrdersOptions fine;
  fine.max_orders = kOrders;
  const ScatteringOrdersOptions coarse = testing::halved(fine);
  Result<ScatteringOrders> sos = ScatteringOrders::create(params, fine);
  Result<ScatteringOrders> sos_coarse = ScatteringOrders::create(params, coarse);
  ASSERT_TRUE(sos.ok() && sos_coarse.ok()) << sos.message() << sos_coarse.message();
  PathTracerOptions tracer_options;
  tracer_options.wavelengths_nm = fine.wavelengths_nm;
  tracer_options.samples = 32768;
  tracer_options.recorded_orders = kOrders;
  const PathTracer tracer(params, tracer_options);
  const glm::dvec3 sun = direction_from_angles(radians(60.0), 0.0);
  struct View {
    const char* name;
    double altitude_m;
    glm::dvec3 direction;
  };
  for (const View& v : {View{"zenith at noon, 1 m", 1.0, {0.0, 0.0, 1.0}},
                        View{"nadir from 100 km", 100e3, {0.0, 0.0, -1.0}}}) {
    const glm::dvec3 position(0.0, 0.0, params.bottom_radius_m + v.altitude_m);
    const OrdersRadiance a = sos->trace(position, v.direction, sun);
    const OrdersRadiance b = sos_coarse->trace(position, v.direction, sun);
    const PathTracedRay p = tracer.trace(position, v.direction, sun);
    for (int k = 0; k < kOrders; ++k) {
      for (size_t i = 0; i < fine.wavelengths_nm.size(); ++i) {
        const double sos_value = a.orders[k][i];
        const double grid = 2.0 * std::abs(a.orders[k][i] - b.orders[k][i]);
        const double se = p.standard_error_by_order[k][i];
        const double traced = p.radiance_by_order[k][i];
        std::printf(
            "%-20s order %d %3.0f nm: SOS %.5e, path tracer %.5e +- %.1e (%+.2f%%), "
            "allowed %.2f%%\n",
            v.name, k + 1, fine.wavelengths_nm[i], sos_value, traced, se,
            100 * (sos_value - traced) / traced, 100 * (4.0 * se + grid) / traced);
        EXPECT_NEAR(sos_value, traced, 4.0 * se + grid)
            << v.name << ", order " << k + 1 << ", " << fine.wavelengths_nm[i] << " nm";
      }
    }
  }
}

}  // namespace
}  // namespace atmosphere
