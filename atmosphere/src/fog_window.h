// Where a view ray sees the fog medium (AtmosphereParams::fog, FogMode::kMedium):
// no fog before the fog's start_distance_m, none beyond the point where its
// column density from there reaches fog_cutoff_column_m. The reference
// integrator and the path tracer apply this one window to their view (camera)
// rays; shadow rays and a path's later segments see the fog's plain density.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "atmosphere/geometry.h"
#include "atmosphere/params.h"

namespace atmosphere::detail {

// The fog medium of `params`, or nullptr (no fog, or a GL fog mode).
const FogParams* fog_medium(const AtmosphereParams& params);

// The view ray's fog window: [begin_m, end_m] along it (m from the camera),
// empty unless end_m > begin_m.
struct FogWindow {
  double begin_m = 0.0;
  double end_m = 0.0;
};

// The fog window of the view ray from planet-centred `position` along unit `dir`
// over the atmosphere segment `segment`, needed only up to `needed_m` (a shorter
// scene segment skips the root-find when it ends before the fog begins;
// otherwise the cutoff is that of the whole ray, so that a scene segment sees
// exactly the fog that the sky ray sees). The cutoff's root-find evaluates fog
// columns with `samples` nodes each; `view_nodes` counts them.
FogWindow fog_window(const AtmosphereParams& params, const glm::dvec3& position,
                     const glm::dvec3& dir, const AtmosphereSegment& segment, double needed_m,
                     int samples, std::uint64_t& view_nodes);

}  // namespace atmosphere::detail
