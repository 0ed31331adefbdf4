#include "cli_common.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>

#include "atmosphere/spectrum.h"
#include "atmosphere/text_input.h"

namespace atmosphere_render {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;

namespace {

bool all_digits(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

// The comma-separated items of `text`, each trimmed (empty items kept, so that
// "1,,2" is caught as a missing number).
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    items.push_back(
        trim(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

// A finite decimal number filling the whole item, or nothing.
std::optional<double> parse_number(const std::string& item) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(item.c_str(), &end);
  if (item.empty() || *end != '\0' || errno != 0 || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

void add_atmosphere_options(CLI::App& app, AtmosphereChoice& choice) {
  CLI::Option* preset = app.add_option("--preset", choice.preset,
                                       "Atmosphere preset: " + join(atmosphere::preset_names()))
                            ->capture_default_str();
  app.add_option("--params", choice.params_file,
                 "Atmosphere parameter file (JSON, SI units; see README.md)")
      ->excludes(preset);
}

Result<atmosphere::AtmosphereParams> load_atmosphere(const AtmosphereChoice& choice) {
  if (!choice.params_file.empty()) {
    auto params = atmosphere::load_params_file(choice.params_file);
    if (!params) return Error{"invalid parameter file: " + params.message()};
    return params;
  }
  const std::vector<std::string> names = atmosphere::preset_names();
  bool known = false;
  for (const std::string& name : names) known = known || name == choice.preset;
  if (!known) {
    return Error{"unknown preset '" + atmosphere::excerpt(choice.preset) +
                 "'; valid presets: " + join(names)};
  }
  auto params = atmosphere::preset(choice.preset);
  if (!params) return Error{params.message()};
  const Status valid = atmosphere::validate(*params);
  if (!valid)
    return Error{"preset '" + atmosphere::excerpt(choice.preset) +
                 "' is invalid: " + valid.message()};
  return params;
}

Result<Size> parse_size(const std::string& text, const std::string& flag) {
  const std::string expected = "; expected WxH with positive integers, e.g. 512x256";
  const size_t x = text.find('x');
  if (x == std::string::npos || text.find('x', x + 1) != std::string::npos) {
    return Error{flag + ": '" + atmosphere::excerpt(text) + "' is not a size" + expected};
  }
  const std::string w = text.substr(0, x), h = text.substr(x + 1);
  if (!all_digits(w) || !all_digits(h) || w.size() > 9 || h.size() > 9) {
    return Error{flag + ": '" + atmosphere::excerpt(text) + "' is not a size" + expected};
  }
  const long width = std::strtol(w.c_str(), nullptr, 10);
  const long height = std::strtol(h.c_str(), nullptr, 10);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return Error{flag + ": '" + atmosphere::excerpt(text) +
                 "': width and height must each be in 1.." + std::to_string(kMaxImageSide)};
  }
  return Size{static_cast<int>(width), static_cast<int>(height)};
}

Result<ScatteringChoice> parse_scattering_choice(const std::string* orders,
                                                 const std::string* samples,
                                                 const std::string* seed) {
  ScatteringChoice choice;
  // Decimal digits only, at most 19 of them (below 2^63).
  const auto integer = [](const std::string& text) -> std::optional<unsigned long long> {
    if (!all_digits(text) || text.size() > 19) return std::nullopt;
    return std::strtoull(text.c_str(), nullptr, 10);
  };
  if (orders) {
    const auto n = integer(*orders);
    if (*orders == "all") {
      choice.max_orders = 0;
    } else if (!n || *n < 1 || *n > 1000000) {
      return Error{"--scattering-orders: '" + atmosphere::excerpt(*orders) +
                   "' is not valid; valid: 1 (single scattering, the reference integrator), "
                   "N in 2..1000000 (the path tracer, orders 1..N) or all (the path tracer, "
                   "every order)"};
    } else {
      choice.max_orders = static_cast<int>(*n);
    }
  }
  if (!choice.path_traced()) {
    for (const auto& [flag, given] : {std::pair{"--samples", samples}, {"--seed", seed}}) {
      if (given) {
        return Error{std::string(flag) +
                     " is for the path tracer: it needs --scattering-orders N (N >= 2) or "
                     "all; with --scattering-orders 1 the reference integrator is exact "
                     "(no samples, no seed)"};
      }
    }
  }
  if (samples) {
    const auto n = integer(*samples);
    if (!n || *n < 2 || *n > static_cast<unsigned long long>(kMaxPathSamples)) {
      return Error{"--samples: '" + *samples + "' is not valid; valid: an integer in 2.." +
                   std::to_string(kMaxPathSamples) +
                   " (paths per wavelength per view ray; 2 at least for the standard error)"};
    }
    choice.samples = static_cast<int>(*n);
  }
  if (seed) {
    const auto n = integer(*seed);
    if (!n) {
      return Error{"--seed: '" + *seed +
                   "' is not valid; valid: a non-negative decimal integer below 10^19"};
    }
    choice.seed = *n;
  }
  return choice;
}

Result<std::vector<double>> parse_wavelength_list(const std::string& text,
                                                  const std::string& flag) {
  const std::string valid =
      "; expected comma-separated wavelengths in nm, strictly increasing, "
      "each in [" +
      format_number(atmosphere::kMinWavelengthNm) + ", " +
      format_number(atmosphere::kMaxWavelengthNm) + "], e.g. 400,550,700";
  std::vector<double> out;
  for (const std::string& item : split_list(text)) {
    const std::optional<double> value = parse_number(item);
    if (!value) return Error{flag + ": '" + item + "' in '" + text + "' is not a number" + valid};
    if (*value < atmosphere::kMinWavelengthNm || *value > atmosphere::kMaxWavelengthNm) {
      return Error{flag + ": " + format_number(*value) + " nm is out of range" + valid};
    }
    if (!out.empty() && *value <= out.back()) {
      return Error{flag + ": " + format_number(*value) + " nm does not follow " +
                   format_number(out.back()) + " nm" + valid};
    }
    out.push_back(*value);
  }
  return out;
}

Result<glm::dvec3> parse_linear_srgb(const std::string& text, const std::string& flag) {
  const std::string valid =
      "; expected R,G,B: three comma-separated finite numbers >= 0 (linear sRGB, cd m^-2), "
      "e.g. 100,80,60";
  std::vector<double> values;
  for (const std::string& item : split_list(text)) {
    const std::optional<double> value = parse_number(item);
    if (!value) return Error{flag + ": '" + item + "' in '" + text + "' is not a number" + valid};
    if (*value < 0.0) return Error{flag + ": " + format_number(*value) + " is negative" + valid};
    values.push_back(*value + 0.0);  // -0 as +0
  }
  if (values.size() != 3) {
    return Error{flag + ": '" + text + "' has " + std::to_string(values.size()) + " values" +
                 valid};
  }
  return glm::dvec3(values[0], values[1], values[2]);
}

namespace {

// A rejected value as the user gave it: the shortest text that reads back to
// the same double, in format_number's style, so that 1.0000001e9 is not shown
// as the 1e+09 it was compared with.
std::string rejected_number(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general);
  return std::string(text, end.ptr);
}

}  // namespace

Status check_range(const std::string& flag, double value, double lo, double hi,
                   const std::string& unit) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return Error{flag + ": " + rejected_number(value) + " is out of range; valid: [" +
                 format_number(lo) + ", " + format_number(hi) + "] " + unit};
  }
  return Status::ok_status();
}

Status check_positive(const std::string& flag, double value, const std::string& unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    return Error{flag + ": " + rejected_number(value) + " is out of range; valid: a finite " +
                 unit + " > 0"};
  }
  return Status::ok_status();
}

Status check_int_range(const std::string& flag, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    return Error{flag + ": " + std::to_string(value) +
                 " is out of range; valid: " + std::to_string(lo) + ".." + std::to_string(hi)};
  }
  return Status::ok_status();
}

int usage_error(const std::string& command, const std::string& message) {
  std::cerr << "atmosphere-render " << command << ": error: " << message << "\n"
            << "Run 'atmosphere-render " << command << " --help' for the options.\n";
  return kExitUsage;
}

int runtime_error(const std::string& command, const std::string& message) {
  std::cerr << "atmosphere-render " << command << ": error: " << message << "\n";
  return kExitFailure;
}

}  // namespace atmosphere_render
