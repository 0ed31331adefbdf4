// The stress suite's corners: the one table of atmospheres, camera altitudes
// and view / sun directions at and around the edges of the documented stability
// envelope (docs/stability.md), shared by the CPU and GPU stress tests and by
// their quick and full variants.
#pragma once

#include <string>
#include <vector>

#include "atmosphere/envelope.h"
#include "atmosphere/params.h"

namespace atmosphere::stress {

// The envelope's edges (atmosphere/envelope.h, docs/stability.md): every value
// inside it must render finite; the corners below sit on its edges.
using envelope::kMaxAbsG;
using envelope::kMaxBottomRadiusM;
using envelope::kMaxCameraAltitudeM;
using envelope::kMaxThicknessM;
using envelope::kMinBottomRadiusM;
using envelope::kMinThicknessM;
// Earth's media scaled by these must be inside (the envelope's density bound,
// kMaxOpticalDepth, allows far more; docs/stability.md).
constexpr double kMinDensityScale = 1e-3;
constexpr double kMaxDensityScale = 1e3;

// An atmosphere: earth_preset()'s media (its profiles unchanged) around a planet
// of `bottom_radius_m`, `thickness_m` thick, every coefficient times
// `density_scale`, with the aerosols' asymmetry `mie_g`.
struct AtmosphereCorner {
  std::string name;
  double bottom_radius_m;
  double thickness_m;
  double density_scale;
  double mie_g;
  bool quick;  // also in the quick subset
};

const std::vector<AtmosphereCorner>& atmosphere_corners();
// The corners of the quick subset, or all of them in the full suite.
std::vector<const AtmosphereCorner*> selected_corners();

// The thinnest atmosphere the envelope accepts on a planet of `bottom_radius_m`:
// kMinThicknessM, or where the float radii cannot resolve that, three float
// spacings of the radius (validate() accepts a thickness within half of its
// float value; docs/stability.md). StressCorners.AreInsideTheEnvelope checks
// that every corner passes validate().
double thinnest_atmosphere_m(double bottom_radius_m);
AtmosphereParams make_params(const AtmosphereCorner& corner);

// Camera altitudes (m above the ground) for an atmosphere: exactly on the
// ground, inside, exactly at the top boundary, just above it, well above it
// and the envelope's highest.
struct AltitudeCorner {
  std::string name;
  double altitude_m;
};
std::vector<AltitudeCorner> altitude_corners(const AtmosphereCorner& corner);

// The zenith cosines a camera at radius r (m) is tested with, view or sun: the
// nadir (-1) and the zenith (1), exactly horizontal (0) and its float
// neighbours, tangent to the ground (the horizon) and tangent to the top
// boundary (from above it) with their float neighbours, and `grid` + 1
// uniformly spaced cosines over [-1, 1].
std::vector<float> corner_cosines(double bottom_radius_m, double top_radius_m, double r_m,
                                  int grid);

// The grazing ones of those only: the horizon and the top tangent (where the
// camera sees one) and their float neighbours, and 0 with its neighbours.
std::vector<float> grazing_cosines(double bottom_radius_m, double top_radius_m, double r_m);

// Azimuths of the sun from the view direction (rad): toward it, across, away,
// and `grid` more.
std::vector<float> corner_azimuths(int grid);

}  // namespace atmosphere::stress
