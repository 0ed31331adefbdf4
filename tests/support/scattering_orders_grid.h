// The successive orders' grid at half its resolution in every dimension: the
// tests estimate the orders' discretisation error as their change from it
// (test_scattering_orders, test_multiple_scattering_references).
#pragma once

#include "atmosphere/scattering_orders.h"

namespace atmosphere::testing {

inline ScatteringOrdersOptions halved(ScatteringOrdersOptions o) {
  o.r_size /= 2;
  o.mu_size /= 2;
  o.mu_s_size /= 2;
  o.azimuth_size = (o.azimuth_size + 1) / 2;
  o.sphere_mu_size /= 2;
  o.sphere_azimuth_size /= 2;
  o.ray_samples /= 2;
  o.trace_samples /= 2;
  o.transmittance_r_size /= 2;
  o.transmittance_mu_size /= 2;
  return o;
}

}  // namespace atmosphere::testing
