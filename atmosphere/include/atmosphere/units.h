// Physical constants and unit conventions. The API is SI throughout: metres,
// radians, W m^-2 nm^-1 (irradiance) and W m^-2 sr^-1 nm^-1 (radiance);
// wavelengths are the one exception, in nanometres, as every table gives them.
#pragma once

namespace atmosphere {

constexpr double kPi = 3.14159265358979323846;
// Luminous efficacy of 555 nm light that turns the CIE y_bar integral of a
// radiance in W m^-2 sr^-1 into a luminance in cd m^-2 (lm W^-1).
constexpr double kMaxLuminousEfficacy = 683.0;
// 1 Dobson unit = 2.6867e20 molecules per m^2 of column.
constexpr double kDobsonUnitPerM2 = 2.6867e20;

constexpr double degrees(double radians) { return radians * 180.0 / kPi; }
constexpr double radians(double degrees) { return degrees * kPi / 180.0; }

}  // namespace atmosphere
