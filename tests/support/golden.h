// Golden snapshots: an image rendered on OSMesa compared with <name>.pfm (linear
// sRGB, cd m^-2) and <name>.png (tone-mapped sRGB8 at the case's exposure) in a
// golden directory, or written there when ATMOSPHERE_REGENERATE_GOLDENS=1 (run
// tests/regenerate_goldens.sh after an intended change; review the PNGs).
//
// Tolerance, suited to llvmpipe: the renders are deterministic for a given Mesa /
// LLVM / CPU, but another LLVM or CPU may contract multiply-adds differently or use
// other approximations of exp and pow (the CPU-vs-GPU function test measures such
// differences at ~1e-6 relative, up to ~1e-3 near the planet's shadow). A pixel
// therefore passes if each channel is within `relative` (plus `absolute` cd m^-2)
// of the golden; at most `failing_fraction` of the pixels (a sun-disk edge, a
// shadow terminator) may exceed that, up to `hard_limit` relative, and at most
// `hard_limit_pixels` beyond it. The PNG must match to 1/255 per channel.
//
// On failure the actual image (<name>.actual.pfm/.png) and a diff image
// (<name>.diff.png: white where a pixel fails, grey ramp of the relative error
// elsewhere) are written to <output dir>/golden/.
#pragma once

#include <string>

#include "atmosphere/image.h"

namespace atmosphere::testing {

struct GoldenTolerance {
  double relative = 1e-3;
  double absolute = 1e-3;  // cd m^-2
  double failing_fraction = 0.005;
  double hard_limit = 5e-2;  // relative
  int hard_limit_pixels = 0;
};

// Whether ATMOSPHERE_REGENERATE_GOLDENS=1.
bool regenerate_goldens();

// Checks `actual` against golden_dir/<name>.{pfm,png} with gtest assertions (or
// regenerates them), writing the actual and diff images to output_dir/golden/ on
// failure.
void expect_matches_golden(const std::string& golden_dir, const std::string& output_dir,
                           const std::string& name, const Image& actual, double exposure,
                           const GoldenTolerance& tolerance = {});

}  // namespace atmosphere::testing
