// Atmosphere parameters: a plain struct with SI units, presets, validation and a
// JSON file format (documented in README.md). Coefficients are per metre at
// density 1; each medium's density profile scales them with altitude.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atmosphere/fog.h"
#include "atmosphere/profile.h"
#include "atmosphere/result.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/text_input.h"  // the limits on files and messages

namespace atmosphere {

// Air molecules: scattering only, Rayleigh phase function.
struct RayleighMedium {
  SpectrumSpec scattering_per_m;  // m^-1, >= 0
  DensityProfile density;
};

// The aerosols' phase function (phase.h): Henyey-Greenstein, or Cornette-Shanks
// (its Rayleigh-like correction), both with the asymmetry g.
enum class MiePhaseModel { kHenyeyGreenstein, kCornetteShanks };

// Aerosols: scattering and absorption (extinction - scattering).
struct MieMedium {
  SpectrumSpec scattering_per_m;  // m^-1, >= 0 and <= extinction
  SpectrumSpec extinction_per_m;  // m^-1, >= 0
  DensityProfile density;
  MiePhaseModel phase_model = MiePhaseModel::kHenyeyGreenstein;
  double g = 0.8;  // asymmetry parameter, |g| < 1
};

// Ozone: absorption only.
struct OzoneMedium {
  SpectrumSpec absorption_per_m;  // m^-1, >= 0
  DensityProfile density;
};

struct AtmosphereParams {
  double bottom_radius_m = 6360e3;         // planet radius, > 0
  double top_radius_m = 6420e3;            // top of the atmosphere, > bottom_radius_m
  std::optional<RayleighMedium> rayleigh;  // absent: no such medium
  std::optional<MieMedium> mie;
  std::optional<OzoneMedium> ozone;
  SpectrumSpec ground_albedo = SpectrumSpec::constant(0.0);  // Lambertian, [0, 1]
  SpectrumSpec solar_irradiance;             // W m^-2 nm^-1 at the top, >= 0; default ASTM G-173
  double sun_angular_radius_rad = 0.004675;  // (0, pi/2)
  std::optional<FogParams> fog;              // absent: no fog (fog.h)

  AtmosphereParams();  // an empty atmosphere (no media) around an Earth-sized planet
};

// Presets. `earth`: Bruneton 2017's clear sky (Rayleigh 8 km, Mie 1.2 km with
// albedo 0.9 and g 0.8, 300 DU of ozone in a 10-40 km tent, ground albedo 0.1).
AtmosphereParams earth_preset();
AtmosphereParams earth_hazy_preset();           // about 10x the aerosols, H = 1.6 km
AtmosphereParams earth_rayleigh_only_preset();  // earth without aerosols and ozone
std::vector<std::string> preset_names();        // "earth", "earth-hazy", ...
Result<AtmosphereParams> preset(std::string_view name);

// Checks every field; the message names each bad field (as its JSON path), its
// value and the valid range, one per line.
Status validate(const AtmosphereParams& params);

// JSON: parse (strict: unknown keys and wrong types are errors, malformed text
// reports line and column, arrays and objects nest at most kMaxJsonNestingDepth
// deep), then validate. `source` names the text in messages, which quote at
// most kMaxExcerptChars of any key or value (text_input.h).
Result<AtmosphereParams> params_from_json(std::string_view text,
                                          std::string_view source = "parameters");
// The same for a file's contents (an error names the path if it cannot be read),
// read with read_text_file: at most kMaxParameterFileBytes (text_input.h).
Result<AtmosphereParams> load_params_file(const std::string& path);
// The parameters as JSON text in the file format, every field written, which
// params_from_json reads back to the same parameters (tests/test_params_json.cpp:
// the round trip).
std::string params_to_json(const AtmosphereParams& params);

// A fog section on its own (the value of the "fog" key of a parameter file, as
// atmosphere-render --fog-params takes it), parsed strictly and validated. Paths
// in messages start with "fog.".
Result<FogParams> fog_from_json(std::string_view text, std::string_view source = "fog");
Result<FogParams> load_fog_file(const std::string& path);  // a file's contents, as above

// The JSON syntax check the parameter files get, for the tools' own JSON files
// (e.g. a sweep's spec): `text` is one well-formed document (else the line and
// column of the problem) with no key twice in one object (else each duplicate's
// path), nested at most kMaxJsonNestingDepth deep (else the line and column
// where it goes deeper), every line of the message prefixed by `source`.
Status check_json_syntax(std::string_view text, std::string_view source);

}  // namespace atmosphere
