// The parameterised test over the atmosphere corners (stress_corners.h): one
// test per corner and check, named after the corner, so that ctest runs them
// in parallel and a failure names its corner. A corner with a known envelope
// gap is skipped with its reason.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "stress/stress_corners.h"

namespace atmosphere::stress {

class StressCorner : public ::testing::TestWithParam<const AtmosphereCorner*> {};

// Names the corner in ctest's listing (instead of the pointer's address).
inline void PrintTo(const AtmosphereCorner* corner, std::ostream* os) { *os << corner->name; }

inline std::string corner_test_name(const ::testing::TestParamInfo<const AtmosphereCorner*>& p) {
  return p.param->name;
}

// The corner of the running test.
#define ATMOSPHERE_STRESS_CORNER(corner) const AtmosphereCorner* corner = GetParam()

}  // namespace atmosphere::stress
