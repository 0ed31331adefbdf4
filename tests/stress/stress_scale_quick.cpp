// The quick subset: the corners marked quick, coarse direction grids (tests/run.sh).
#include "stress/stress_scale.h"

namespace atmosphere::stress {

const StressScale& stress_scale() {
  static const StressScale scale{};
  return scale;
}

}  // namespace atmosphere::stress
