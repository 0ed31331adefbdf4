// Atmosphere parameters: the default constructor, the presets and validate().
//
// The presets follow Bruneton 2017 ("precomputed_atmospheric_scattering", its
// demo's clear-sky Earth): every coefficient is per metre at relative density 1
// and every length is in metres.
#include "atmosphere/params.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "atmosphere/envelope.h"
#include "atmosphere/spectral_data.h"
#include "atmosphere/units.h"
#include "params_internal.h"

namespace atmosphere {

AtmosphereParams::AtmosphereParams() : solar_irradiance(astm_g173_solar_irradiance()) {}

namespace {

// --- Preset values -------------------------------------------------------------

// Rayleigh scattering of air at sea level: 1.24062e-6 m^-1 at 1 um, falling as
// lambda^-4 (5.802e-6, 13.558e-6 and 33.1e-6 m^-1 at 680, 550 and 440 nm).
constexpr double kRayleighAt1umPerM = 1.24062e-6;  // m^-1
constexpr double kRayleighAtNm = 1000.0;           // nm
constexpr double kRayleighExponent = 4.0;
constexpr double kRayleighScaleHeightM = 8000.0;  // m

// Aerosols: an optical depth of 5.328e-3 over a 1200 m scale height gives an
// extinction of 5.328e-3 / 1200 m = 4.44e-6 m^-1 at the ground, the same at every
// wavelength (Angstrom exponent 0), with a single-scattering albedo of 0.9.
constexpr double kMieExtinctionPerM = 4.44e-6;   // m^-1
constexpr double kMieScatteringPerM = 3.996e-6;  // m^-1, 0.9 * extinction
constexpr double kMieScaleHeightM = 1200.0;      // m
constexpr double kMieG = 0.8;                    // Henyey-Greenstein asymmetry

// Hazy aerosols: ten times the clear-sky coefficients (a visibility of a few km
// instead of tens), mixed higher (scale height 1.6 km). Denser, more humid and
// more polluted continental aerosol has slightly smaller particles on average and
// a smaller asymmetry parameter, around 0.7 at 550 nm (OPAC's continental models
// give g of about 0.70 at moderate humidity); 0.7 also spreads the glow around the
// sun wider, as a hazy sky shows.
constexpr double kHazyMieFactor = 10.0;
constexpr double kHazyMieScaleHeightM = 1600.0;  // m
constexpr double kHazyMieG = 0.7;

// Ozone: a 300 Dobson unit column in a tent from 10 to 40 km peaking at 25 km.
// The tent's integral over altitude is its half width, so the peak number density
// is the column divided by the half width (molecules m^-3); the absorption
// coefficient at density 1 is that times the cross section (m^2 per molecule).
constexpr double kOzoneColumnDu = 300.0;           // Dobson units
constexpr double kOzoneCenterM = 25000.0;          // m
constexpr double kOzoneHalfWidthM = 15000.0;       // m
constexpr double kGroundAlbedo = 0.1;              // Lambertian
constexpr double kSunAngularRadiusRad = 0.004675;  // rad

AtmosphereParams earth_without_media() {
  AtmosphereParams p;
  p.bottom_radius_m = 6360e3;
  p.top_radius_m = 6420e3;
  p.ground_albedo = SpectrumSpec::constant(kGroundAlbedo);
  p.sun_angular_radius_rad = kSunAngularRadiusRad;
  return p;
}

RayleighMedium earth_rayleigh() {
  RayleighMedium r;
  r.scattering_per_m =
      SpectrumSpec::power_law(kRayleighAt1umPerM, kRayleighAtNm, kRayleighExponent);
  r.density = DensityProfile::exponential(kRayleighScaleHeightM);
  return r;
}

OzoneMedium earth_ozone() {
  OzoneMedium o;
  const double peak_number_density = kOzoneColumnDu * kDobsonUnitPerM2 / kOzoneHalfWidthM;  // m^-3
  o.absorption_per_m = ozone_cross_section_m2().scaled(peak_number_density);
  o.density = DensityProfile::tent(kOzoneCenterM, kOzoneHalfWidthM);
  return o;
}

MieMedium mie(double factor, double scale_height_m, double g) {
  MieMedium m;
  m.scattering_per_m = SpectrumSpec::constant(kMieScatteringPerM * factor);
  m.extinction_per_m = SpectrumSpec::constant(kMieExtinctionPerM * factor);
  m.density = DensityProfile::exponential(scale_height_m);
  m.phase_model = MiePhaseModel::kHenyeyGreenstein;
  m.g = g;
  return m;
}

// --- Validation ----------------------------------------------------------------

// The shortest text that reads back as the same double ("nan", "inf" included):
// fixed notation for everyday magnitudes (6360000, 0.004675), scientific for the
// very small or large (4.44e-06).
std::string number(double v) {
  char buffer[400];
  const double magnitude = std::abs(v);
  const bool scientific = std::isfinite(v) && v != 0.0 && (magnitude < 1e-4 || magnitude >= 1e15);
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), v,
                    scientific ? std::chars_format::scientific : std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

// An interval of valid values, with the text that describes it.
struct Range {
  double lo;
  bool lo_closed;
  double hi;
  bool hi_closed;
  std::string text;  // e.g. "(0, inf) m"

  bool contains(double v) const {
    const bool above = lo_closed ? v >= lo : v > lo;
    const bool below = hi_closed ? v <= hi : v < hi;
    return above && below;
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// A limit as people write it: 1e7, 1e-3, 0.99, 6360000 (six significant digits,
// no "+" or leading zeros in the exponent). Limits are round numbers; values in
// messages use number(), which reads back exactly.
std::string limit(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", v);
  std::string text = buffer;
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

Range positive(const std::string& unit) { return {0.0, false, kInf, false, "(0, inf) " + unit}; }
Range any_finite(const std::string& unit) {
  return {-kInf, false, kInf, false, "any finite number, " + unit};
}
Range closed(double lo, double hi, const std::string& unit) {
  return {lo, true, hi, true,
          "[" + limit(lo) + ", " + limit(hi) + "]" + (unit.empty() ? "" : " ") + unit};
}
Range unit_interval() { return {0.0, true, 1.0, true, "[0, 1]"}; }
// A Henyey-Greenstein (or Cornette-Shanks) asymmetry parameter: |g| = 1 is a
// delta function, and beyond 0.99 no quadrature over directions resolves the
// forward peak (envelope.h).
Range asymmetry() { return closed(-envelope::kMaxAbsG, envelope::kMaxAbsG, ""); }
// Coefficients (m^-1 at density 1), each value; validate() also bounds each
// medium's optical depth (check_optical_depth).
Range coefficient() { return closed(0.0, envelope::kMaxCoefficientPerM, "m^-1"); }
// Lengths of a density profile (scale heights, tent half widths), m.
Range profile_length() {
  return closed(envelope::kMinProfileLengthM, envelope::kMaxProfileLengthM, "m");
}

class Problems {
 public:
  void add(std::string line) { lines_.push_back(std::move(line)); }

  // Reports `path = value` when it is not finite or outside `range`; true if fine.
  bool number_in(const std::string& path, double v, const Range& range) {
    if (!std::isfinite(v)) {
      add(path + " = " + number(v) + ": not a finite number; valid range: " + range.text);
      return false;
    }
    if (!range.contains(v)) {
      add(path + " = " + number(v) + ": out of range; valid range: " + range.text);
      return false;
    }
    return true;
  }

  bool empty() const { return lines_.empty(); }
  size_t count() const { return lines_.size(); }
  Status status() const {
    if (lines_.empty()) return Status::ok_status();
    std::string message;
    for (const auto& line : lines_) {
      if (!message.empty()) message += '\n';
      message += line;
    }
    return Error{message};
  }

 private:
  std::vector<std::string> lines_;
};

// Checks a spectrum whose values must lie in `range` (at every wavelength of the
// 360-830 nm range for a power law). Returns whether it is valid, so that it can
// be evaluated.
bool check_spectrum(Problems& problems, const std::string& path, const SpectrumSpec& spec,
                    const Range& range) {
  switch (spec.kind) {
    case SpectrumSpec::Kind::kConstant:
      return problems.number_in(path, spec.value, range);

    case SpectrumSpec::Kind::kPowerLaw: {
      // value * (lambda / at_nm)^-exponent has the sign of `value` everywhere, so
      // the lower bound (0 here) holds everywhere if it holds for `value`.
      Range lower = range;
      lower.hi = kInf;
      lower.hi_closed = false;
      bool ok = problems.number_in(path + ".value", spec.value, lower);
      ok = problems.number_in(path + ".at_nm", spec.at_nm, positive("nm")) && ok;
      ok = problems.number_in(path + ".angstrom_exponent", spec.exponent, any_finite("unitless")) &&
           ok;
      if (!ok) return false;
      // A power law is monotonic, so its extremes over 360-830 nm (every
      // wavelength the integrators use) are at the ends. Its factor must be
      // finite there on its own: a value of 0 times an infinite factor is NaN.
      for (double lambda : {kMinWavelengthNm, kMaxWavelengthNm}) {
        const double factor = std::pow(lambda / spec.at_nm, -spec.exponent);
        if (!std::isfinite(factor)) {
          problems.add(path + ".angstrom_exponent = " + number(spec.exponent) + ": (" +
                       number(lambda) + " nm / at_nm = " + number(spec.at_nm) +
                       " nm)^-angstrom_exponent = " + number(factor) +
                       " overflows; valid: a power law whose factor (lambda / "
                       "at_nm)^-angstrom_exponent is finite at every wavelength in 360-830 nm");
          return false;
        }
        const double v = spec.value * factor;
        if (!range.contains(v)) {
          problems.add(path + " = " + number(v) + " at " + number(lambda) +
                       " nm (power law): out of range; valid range: " + range.text +
                       " at every wavelength in 360-830 nm");
          return false;
        }
      }
      return true;
    }

    case SpectrumSpec::Kind::kTable: {
      bool ok = true;
      if (spec.nm.empty() && spec.values.empty()) {
        problems.add(path + ": empty table (nm and value have 0 entries); valid: at least 1 entry");
        return false;
      }
      if (spec.nm.size() != spec.values.size()) {
        problems.add(path + ": nm has " + std::to_string(spec.nm.size()) +
                     " entries but value has " + std::to_string(spec.values.size()) +
                     "; valid: the same number of entries, at least 1");
        ok = false;
      }
      for (size_t i = 0; i < spec.nm.size(); ++i) {
        const std::string item = path + ".nm[" + std::to_string(i) + "]";
        if (!problems.number_in(item, spec.nm[i], positive("nm"))) {
          ok = false;
        } else if (i > 0 && std::isfinite(spec.nm[i - 1]) && spec.nm[i] <= spec.nm[i - 1]) {
          const bool duplicate = spec.nm[i] == spec.nm[i - 1];
          problems.add(item + " = " + number(spec.nm[i]) +
                       (duplicate ? ": duplicate wavelength" : ": unsorted") + " (nm[" +
                       std::to_string(i - 1) + "] = " + number(spec.nm[i - 1]) +
                       "); valid: strictly increasing wavelengths, > " + number(spec.nm[i - 1]) +
                       " nm");
          ok = false;
        }
      }
      for (size_t i = 0; i < spec.values.size(); ++i) {
        ok =
            problems.number_in(path + ".value[" + std::to_string(i) + "]", spec.values[i], range) &&
            ok;
      }
      return ok;
    }
  }
  problems.add(path + ": unknown spectrum kind " + std::to_string(static_cast<int>(spec.kind)) +
               "; valid: a constant, a power law or a table");
  return false;
}

// Checks a profile's parameters (within the envelope's lengths, so that each is
// a normal float and the float path's altitude / length stays finite). Returns
// whether it is valid, so that its largest density can be evaluated.
// `valid_types` lists the types the medium allows, for the message about an
// unknown one.
bool check_profile(Problems& problems, const std::string& path, const DensityProfile& profile,
                   const std::string& valid_types = detail::name_list(detail::kProfileTypeNames)) {
  switch (profile.type) {
    case DensityProfile::Type::kExponential:
      return problems.number_in(path + ".scale_height_m", profile.scale_height_m, profile_length());
    case DensityProfile::Type::kTent: {
      const bool centre_ok = problems.number_in(
          path + ".center_m", profile.center_m,
          closed(-envelope::kMaxProfileCentreM, envelope::kMaxProfileCentreM, "m"));
      return problems.number_in(path + ".half_width_m", profile.half_width_m, profile_length()) &&
             centre_ok;
    }
    case DensityProfile::Type::kConstant:
      return true;
  }
  problems.add(path + ".type = " + std::to_string(static_cast<int>(profile.type)) +
               ": unknown profile type; valid: " + valid_types);
  return false;
}

// The geometry the optical-depth bound needs: the atmosphere's thickness and
// the longest chord through its shell, 2 sqrt(top^2 - bottom^2) (written as a
// product: the difference of two large squares loses digits), m.
struct Shell {
  double thickness_m;
  double chord_m;
};

Shell shell_of(const AtmosphereParams& params) {
  const double thickness = params.top_radius_m - params.bottom_radius_m;
  return {thickness, 2.0 * std::sqrt(thickness * (params.top_radius_m + params.bottom_radius_m))};
}

// The largest value of a valid spectrum over 360-830 nm and a wavelength where
// it is taken (the ends or a table node: a power law is monotonic, a table
// piecewise linear).
std::pair<double, double> largest_value(const SpectrumSpec& spec) {
  std::pair<double, double> best{spec.at(kMinWavelengthNm), kMinWavelengthNm};
  auto consider = [&](double lambda) {
    const double v = spec.at(lambda);
    if (v > best.first) best = {v, lambda};
  };
  consider(kMaxWavelengthNm);
  if (spec.kind == SpectrumSpec::Kind::kTable) {
    for (double lambda : spec.nm) {
      if (lambda > kMinWavelengthNm && lambda < kMaxWavelengthNm) consider(lambda);
    }
  }
  return best;
}

// Bounds the optical depth a medium can give any path: its largest coefficient
// over 360-830 nm (`path`, a valid spectrum) times its profile's largest
// density over [0, thickness] (`profile_path`, a valid profile) times the
// longest chord through the atmosphere, at most envelope::kMaxOpticalDepth
// (envelope.h derives why that keeps every float the shaders form finite).
void check_optical_depth(Problems& problems, const std::string& path, const SpectrumSpec& spec,
                         const std::string& profile_path, const DensityProfile& profile,
                         const Shell& shell) {
  const auto [coefficient, lambda] = largest_value(spec);
  const double rho = max_density(profile, shell.thickness_m);
  const double tau = coefficient * rho * shell.chord_m;
  if (!(tau > envelope::kMaxOpticalDepth)) return;
  problems.add(path + " = " + number(coefficient) + " at " + number(lambda) +
               " nm: an optical depth of up to " + limit(tau) + " (x " + profile_path +
               "'s largest density " + limit(rho) + " x the longest path through the atmosphere, " +
               limit(shell.chord_m) + " m); valid range: [0, " +
               limit(envelope::kMaxOpticalDepth / (rho * shell.chord_m)) +
               "] m^-1 here (an optical depth of at most " + limit(envelope::kMaxOpticalDepth) +
               " per medium)");
}

// The wavelengths at which two valid spectra are compared: a 1 nm grid over
// 360-830 nm plus every table node inside that range. Between the nodes of the
// union, two tables or a table and a constant differ linearly, so their difference
// is extreme at the nodes; the 1 nm grid covers power laws.
std::vector<double> comparison_wavelengths(const SpectrumSpec& a, const SpectrumSpec& b) {
  std::set<double> nm;
  for (double lambda = kMinWavelengthNm; lambda <= kMaxWavelengthNm; lambda += 1.0)
    nm.insert(lambda);
  nm.insert(kMaxWavelengthNm);
  for (const SpectrumSpec* spec : {&a, &b}) {
    if (spec->kind != SpectrumSpec::Kind::kTable) continue;
    for (double lambda : spec->nm) {
      if (lambda >= kMinWavelengthNm && lambda <= kMaxWavelengthNm) nm.insert(lambda);
    }
  }
  return {nm.begin(), nm.end()};
}

// The fog section (fog.h). Only the fields of the selected mode are checked: the
// others keep their defaults and nothing reads them.
void check_fog(Problems& problems, const FogParams& fog) {
  using detail::name_of;
  if (name_of(detail::kFogModeNames, fog.mode).empty()) {
    problems.add("fog.mode = " + std::to_string(static_cast<int>(fog.mode)) +
                 ": unknown fog mode; valid: " + detail::name_list(detail::kFogModeNames));
    return;
  }

  if (fog.mode == FogMode::kMedium) {
    check_spectrum(problems, "fog.extinction_per_m", fog.extinction_per_m, coefficient());
    check_spectrum(problems, "fog.albedo", fog.albedo, unit_interval());
    problems.number_in("fog.phase.g", fog.g, asymmetry());
    // fog.h defines a fog medium's density as homogeneous or exponential height
    // fog only; every fog path integrates just those two.
    const std::string fog_types =
        std::string(name_of(detail::kProfileTypeNames, DensityProfile::Type::kConstant)) + ", " +
        std::string(name_of(detail::kProfileTypeNames, DensityProfile::Type::kExponential));
    if (fog.density.type == DensityProfile::Type::kTent) {
      problems.add("fog.density.type = " +
                   std::string(name_of(detail::kProfileTypeNames, DensityProfile::Type::kTent)) +
                   ": tent profiles are not supported for fog; valid: " + fog_types);
    } else {
      check_profile(problems, "fog.density", fog.density, fog_types);
    }
    check_spectrum(problems, "fog.ambient_radiance", fog.ambient_radiance,
                   closed(0.0, envelope::kMaxAmbientRadiance, "W m^-2 sr^-1 nm^-1"));
    problems.number_in("fog.start_distance_m", fog.start_distance_m,
                       closed(0.0, envelope::kMaxFogDistanceM, "m"));
    problems.number_in("fog.max_opacity", fog.max_opacity, unit_interval());
    return;
  }

  // The GL modes.
  if (fog.mode == FogMode::kLinear) {
    const Range distance = closed(-envelope::kMaxFogDistanceM, envelope::kMaxFogDistanceM, "m");
    const bool start_ok = problems.number_in("fog.start_m", fog.start_m, distance);
    const bool end_ok = problems.number_in("fog.end_m", fog.end_m, distance);
    // end < start is allowed (GL allows it: fog that thins with distance); equal
    // ends leave f = (end - c) / (end - start) undefined, and so do ends that
    // differ as doubles but not as the floats the GPU computes with.
    if (start_ok && end_ok && static_cast<float>(fog.end_m) == static_cast<float>(fog.start_m)) {
      problems.add("fog.end_m = " + number(fog.end_m) + ": equal to fog.start_m" +
                   (fog.end_m == fog.start_m ? std::string() : " in single precision (the GPU's)") +
                   " (a division by zero in the GL formula f = (end - c) / (end - start)); "
                   "valid range: " +
                   distance.text + ", other than fog.start_m = " + number(fog.start_m) +
                   " as a float");
    }
  } else {
    problems.number_in("fog.density_per_m", fog.density_per_m,
                       closed(0.0, envelope::kMaxGlFogDensityPerM, "m^-1"));
  }
  for (glm::length_t i = 0; i < 3; ++i) {
    problems.number_in("fog.colour[" + std::to_string(i) + "]", fog.colour[i],
                       closed(0.0, envelope::kMaxFogColour, "cd m^-2 (linear sRGB)"));
  }
  if (name_of(detail::kFogDistanceNames, fog.distance).empty()) {
    problems.add("fog.distance = " + std::to_string(static_cast<int>(fog.distance)) +
                 ": unknown fog distance; valid: " + detail::name_list(detail::kFogDistanceNames));
  }
}

}  // namespace

Status detail::validate_fog(const FogParams& fog) {
  Problems problems;
  check_fog(problems, fog);
  return problems.status();
}

AtmosphereParams earth_preset() {
  AtmosphereParams p = earth_without_media();
  p.rayleigh = earth_rayleigh();
  p.mie = mie(1.0, kMieScaleHeightM, kMieG);
  p.ozone = earth_ozone();
  return p;
}

AtmosphereParams earth_hazy_preset() {
  AtmosphereParams p = earth_preset();
  p.mie = mie(kHazyMieFactor, kHazyMieScaleHeightM, kHazyMieG);
  return p;
}

AtmosphereParams earth_rayleigh_only_preset() {
  AtmosphereParams p = earth_without_media();
  p.rayleigh = earth_rayleigh();
  return p;
}

std::vector<std::string> preset_names() { return {"earth", "earth-hazy", "earth-rayleigh-only"}; }

Result<AtmosphereParams> preset(std::string_view name) {
  if (name == "earth") return earth_preset();
  if (name == "earth-hazy") return earth_hazy_preset();
  if (name == "earth-rayleigh-only") return earth_rayleigh_only_preset();
  std::string valid;
  for (const auto& n : preset_names()) valid += (valid.empty() ? "" : ", ") + n;
  return Error{"unknown preset \"" + std::string(name) + "\"; valid presets: " + valid};
}

Status validate(const AtmosphereParams& params) {
  Problems problems;

  const bool bottom_ok =
      problems.number_in("bottom_radius_m", params.bottom_radius_m,
                         closed(envelope::kMinBottomRadiusM, envelope::kMaxBottomRadiusM, "m"));
  bool top_ok = false;
  if (bottom_ok) {
    const double bottom = params.bottom_radius_m;
    top_ok = problems.number_in(
        "top_radius_m", params.top_radius_m,
        {bottom + envelope::kMinThicknessM, true, bottom + envelope::kMaxThicknessM, true,
         "[bottom_radius_m + " + limit(envelope::kMinThicknessM) + ", bottom_radius_m + " +
             limit(envelope::kMaxThicknessM) + "] m = [" +
             number(bottom + envelope::kMinThicknessM) + ", " +
             number(bottom + envelope::kMaxThicknessM) + "] m (an atmosphere " +
             limit(envelope::kMinThicknessM) + " to " + limit(envelope::kMaxThicknessM) +
             " m thick)"});
    // The float path holds the radii as floats (24 bits: a spacing of 2^-23 of
    // the radius, 8 m at 1e8 m) and takes the thickness as their difference:
    // where it differs from the double one by more than half (0 where both
    // round to one float, and h / thickness is NaN), the GPU renders another
    // atmosphere. Three spacings are always enough (the top's spacing is at
    // most twice the bottom's); on Earth's radius 1 m is.
    const double thickness = params.top_radius_m - bottom;
    const double float_thickness = static_cast<double>(static_cast<float>(params.top_radius_m)) -
                                   static_cast<double>(static_cast<float>(bottom));
    if (top_ok && std::abs(float_thickness - thickness) > 0.5 * thickness) {
      const double spacing =
          std::ldexp(1.0, std::ilogb(static_cast<float>(bottom)) - (FLT_MANT_DIG - 1));
      problems.add("top_radius_m = " + number(params.top_radius_m) + ": an atmosphere " +
                   number(thickness) + " m thick is " + number(float_thickness) +
                   " m thick in single precision (the GPU's; a float's spacing at "
                   "bottom_radius_m = " +
                   number(bottom) + " is " + limit(spacing) +
                   " m); valid range: a thickness within half of its float value, e.g. at "
                   "least " +
                   limit(3.0 * spacing) + " m on this planet");
      top_ok = false;
    }
  } else {
    problems.number_in("top_radius_m", params.top_radius_m,
                       {0.0, false, kInf, false, "(bottom_radius_m, bottom_radius_m + 1e7] m"});
  }
  const bool geometry_ok = bottom_ok && top_ok;
  const Shell shell = geometry_ok ? shell_of(params) : Shell{0.0, 0.0};

  if (params.rayleigh) {
    const bool spectrum_ok = check_spectrum(problems, "rayleigh.scattering_per_m",
                                            params.rayleigh->scattering_per_m, coefficient());
    const bool profile_ok = check_profile(problems, "rayleigh.density", params.rayleigh->density);
    if (geometry_ok && spectrum_ok && profile_ok) {
      check_optical_depth(problems, "rayleigh.scattering_per_m", params.rayleigh->scattering_per_m,
                          "rayleigh.density", params.rayleigh->density, shell);
    }
  }

  if (params.mie) {
    const MieMedium& m = *params.mie;
    const bool scattering_ok =
        check_spectrum(problems, "mie.scattering_per_m", m.scattering_per_m, coefficient());
    const bool extinction_ok =
        check_spectrum(problems, "mie.extinction_per_m", m.extinction_per_m, coefficient());
    if (scattering_ok && extinction_ok) {
      // Scattering is part of extinction (absorption = extinction - scattering >= 0).
      // A relative slack of 1e-12 lets equal spectra written differently pass.
      for (double lambda : comparison_wavelengths(m.scattering_per_m, m.extinction_per_m)) {
        const double s = m.scattering_per_m.at(lambda);
        const double e = m.extinction_per_m.at(lambda);
        if (s > e * (1.0 + 1e-12)) {
          problems.add("mie.scattering_per_m = " + number(s) + " at " + number(lambda) +
                       " nm: above mie.extinction_per_m = " + number(e) +
                       "; valid range: [0, mie.extinction_per_m] m^-1 at every wavelength in "
                       "360-830 nm (single-scattering albedo <= 1)");
          break;
        }
      }
    }
    const bool profile_ok = check_profile(problems, "mie.density", m.density);
    // Scattering is at most extinction, so extinction's bound covers both.
    if (geometry_ok && extinction_ok && profile_ok) {
      check_optical_depth(problems, "mie.extinction_per_m", m.extinction_per_m, "mie.density",
                          m.density, shell);
    }
    if (detail::name_of(detail::kMiePhaseModelNames, m.phase_model).empty()) {
      problems.add(
          "mie.phase.model = " + std::to_string(static_cast<int>(m.phase_model)) +
          ": unknown phase model; valid: " + detail::name_list(detail::kMiePhaseModelNames));
    }
    problems.number_in("mie.phase.g", m.g, asymmetry());
  }

  if (params.ozone) {
    const bool spectrum_ok = check_spectrum(problems, "ozone.absorption_per_m",
                                            params.ozone->absorption_per_m, coefficient());
    const bool profile_ok = check_profile(problems, "ozone.density", params.ozone->density);
    if (geometry_ok && spectrum_ok && profile_ok) {
      check_optical_depth(problems, "ozone.absorption_per_m", params.ozone->absorption_per_m,
                          "ozone.density", params.ozone->density, shell);
    }
  }

  check_spectrum(problems, "ground_albedo", params.ground_albedo, unit_interval());
  check_spectrum(problems, "solar_irradiance", params.solar_irradiance,
                 closed(0.0, envelope::kMaxSolarIrradiance, "W m^-2 nm^-1"));
  problems.number_in("sun_angular_radius_rad", params.sun_angular_radius_rad,
                     {envelope::kMinSunAngularRadiusRad, true, kPi / 2.0, false,
                      "[" + limit(envelope::kMinSunAngularRadiusRad) + ", pi/2) rad"});
  if (params.fog) {
    const size_t before = problems.count();
    check_fog(problems, *params.fog);
    const FogParams& fog = *params.fog;
    // The fog medium's optical depth, once the fog itself is valid.
    if (geometry_ok && problems.count() == before && fog.mode == FogMode::kMedium) {
      check_optical_depth(problems, "fog.extinction_per_m", fog.extinction_per_m, "fog.density",
                          fog.density, shell);
    }
  }

  return problems.status();
}

}  // namespace atmosphere
