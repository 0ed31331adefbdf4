// What params.cpp (validate()) and params_json.cpp (the file format) share: the
// names the JSON file gives each enumeration, so that a message of validate()
// lists the same names a file uses, and the check of a fog on its own, which
// fog_from_json needs without an atmosphere around it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "atmosphere/fog.h"
#include "atmosphere/params.h"
#include "atmosphere/profile.h"
#include "atmosphere/result.h"

namespace atmosphere::detail {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

inline constexpr Named<DensityProfile::Type> kProfileTypeNames[] = {
    {"exponential", DensityProfile::Type::kExponential},
    {"tent", DensityProfile::Type::kTent},
    {"constant", DensityProfile::Type::kConstant},
};

inline constexpr Named<MiePhaseModel> kMiePhaseModelNames[] = {
    {"henyey-greenstein", MiePhaseModel::kHenyeyGreenstein},
    {"cornette-shanks", MiePhaseModel::kCornetteShanks},
};

inline constexpr Named<FogMode> kFogModeNames[] = {
    {"linear", FogMode::kLinear},
    {"exp", FogMode::kExp},
    {"exp2", FogMode::kExp2},
    {"medium", FogMode::kMedium},
};

inline constexpr Named<FogDistance> kFogDistanceNames[] = {
    {"radial", FogDistance::kRadial},
    {"eye-plane", FogDistance::kEyePlane},
};

// The one phase function a fog medium has (FogParams has no model field).
inline constexpr std::string_view kFogPhaseModelName = "henyey-greenstein";

// The name of `value`, or "" for a value outside the enumeration.
template <class E, size_t N>
std::string_view name_of(const Named<E> (&names)[N], E value) {
  for (const auto& n : names) {
    if (n.value == value) return n.name;
  }
  return {};
}

// The value named `name`; false if there is none.
template <class E, size_t N>
bool value_of(const Named<E> (&names)[N], std::string_view name, E* out) {
  for (const auto& n : names) {
    if (n.name == name) {
      *out = n.value;
      return true;
    }
  }
  return false;
}

// "exponential, tent, constant" (or quoted: "\"exponential\", \"tent\", ...").
template <class E, size_t N>
std::string name_list(const Named<E> (&names)[N], bool quoted = false) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += quoted ? "\"" + std::string(n.name) + "\"" : std::string(n.name);
  }
  return out;
}

// validate()'s check of a fog section, on its own: every message path starts
// with "fog.".
Status validate_fog(const FogParams& fog);

}  // namespace atmosphere::detail
