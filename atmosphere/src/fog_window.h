// Where a view ray sees the fog medium (AtmosphereParams::fog, FogMode::kMedium):
// no fog before the fog's start_distance_m, none beyond the point where its
// column density from there reaches fog_cutoff_column_m. The reference
// integrator and the path tracer apply this one window to their view (camera)
// rays; shadow rays and a path's later segments see the fog's plain density.
// Both cut their view rays into the same pieces (view_pieces).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>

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

// A part of a view ray, [start_m, end_m] from the camera, inside or outside the
// fog window and inside or outside the planet's shadow: the integrand of a
// view ray is smooth on each part.
struct ViewPiece {
  double start_m;
  double end_m;
  bool fog;
};

// Up to 5 pieces: the fog window cuts [start_m, end_m] into up to 3, and each
// of the shadow's edges adds one.
struct ViewPieces {
  std::array<ViewPiece, 5> pieces{};
  size_t count = 0;
};

// The view ray's [start_m, end_m] cut at the fog window's ends and where it
// enters and leaves the planet's shadow (`shadow`: its interval along the ray,
// if any), in order.
ViewPieces view_pieces(double start_m, double end_m, const FogWindow& window,
                       const std::optional<Interval>& shadow);

}  // namespace atmosphere::detail
