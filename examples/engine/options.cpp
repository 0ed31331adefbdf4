#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "atmosphere/params.h"

namespace example_engine {

using atmosphere::Error;
using atmosphere::Result;

namespace {

constexpr int kMaxSide = 8192;
constexpr int kMaxFrames = 1000000;

bool parse_int(const std::string& text, int lo, int hi, int& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 9) {
    return false;
  }
  const long value = std::strtol(text.c_str(), nullptr, 10);
  if (value < lo || value > hi) return false;
  out = static_cast<int>(value);
  return true;
}

bool parse_double(const std::string& text, double lo, double hi, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(value) || value < lo ||
      value > hi) {
    return false;
  }
  out = value;
  return true;
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

const char* usage_text() {
  return R"(usage: atmosphere-example-engine [options]

An example engine: its own window (or OSMesa context), GL loader, terrain and
towers, camera and framebuffers; the atmosphere module draws the sky and the
aerial perspective over them.

  --headless              render offscreen with OSMesa (no window)
  --size WxH              image size in pixels, 1..8192 each (default 1280x720)
  --frames N              draw N frames, then exit (default: until the window
                          closes; headless: 1), 1..1000000
  --screenshot FILE.png   write the last frame as displayed (tone-mapped sRGB)
  --probes FILE.json      write a few pixels of the last frame (sky, towers):
                          coverage, colour before and after the composite
  --preset NAME           the atmosphere preset (default earth)
  --sun-elevation DEG     the sun above the horizon, -10..90 (default 20)
  --sun-azimuth DEG       the sun's heading from the camera's, -180..180, +
                          to the right (default 135: behind, to the right)
  --ev100 EV              the camera's exposure value at ISO 100, -6..24
                          (default 14)
  --fog none|exp|height   no fog (default), GL-style exponential fog, or a
                          physical height fog (a medium of 300 m scale
                          height)
  --depth auto|standard|reversed-z
                          the engine's depth convention: reversed Z where the
                          context has glClipControl (auto, the default), else
                          OpenGL's standard depth
  --no-aerial-perspective composite GL fog only (no atmosphere over geometry)
  --help                  this text

Keys (window): left/right turn, up/down look, W/S walk, page up/down climb,
[ and ] lower and raise the sun, Esc quits.

Exit codes: 0 done, 1 a run-time failure, 2 a bad flag or value.
)";
}

Result<Options> parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&](std::string& out) -> bool {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (flag == "--help" || flag == "-h") {
      o.help = true;
    } else if (flag == "--headless") {
      o.headless = true;
    } else if (flag == "--no-aerial-perspective") {
      o.aerial_perspective = false;
    } else if (flag == "--size") {
      if (!value(v)) return Error{"--size needs a value WxH"};
      const size_t x = v.find('x');
      if (x == std::string::npos || !parse_int(v.substr(0, x), 1, kMaxSide, o.width) ||
          !parse_int(v.substr(x + 1), 1, kMaxSide, o.height)) {
        return Error{"--size '" + v + "': expected WxH with W and H in 1.." +
                     std::to_string(kMaxSide) + ", e.g. 1280x720"};
      }
    } else if (flag == "--frames") {
      if (!value(v) || !parse_int(v, 1, kMaxFrames, o.frames)) {
        return Error{"--frames '" + v + "': expected an integer in 1.." +
                     std::to_string(kMaxFrames)};
      }
    } else if (flag == "--screenshot") {
      if (!value(v) || v.size() < 5 || v.substr(v.size() - 4) != ".png") {
        return Error{"--screenshot '" + v + "': expected a file name ending in .png"};
      }
      o.screenshot = v;
    } else if (flag == "--probes") {
      if (!value(v) || v.empty()) return Error{"--probes needs a file name"};
      o.probes = v;
    } else if (flag == "--preset") {
      if (!value(v) || !atmosphere::preset(v)) {
        return Error{"--preset '" + v + "': expected one of " + join(atmosphere::preset_names())};
      }
      o.preset = v;
    } else if (flag == "--sun-elevation") {
      if (!value(v) || !parse_double(v, -10.0, 90.0, o.sun_elevation_deg)) {
        return Error{"--sun-elevation '" + v + "': expected degrees in -10..90"};
      }
    } else if (flag == "--sun-azimuth") {
      if (!value(v) || !parse_double(v, -180.0, 180.0, o.sun_azimuth_deg)) {
        return Error{"--sun-azimuth '" + v + "': expected degrees in -180..180"};
      }
    } else if (flag == "--ev100") {
      if (!value(v) || !parse_double(v, -6.0, 24.0, o.ev100)) {
        return Error{"--ev100 '" + v + "': expected an exposure value in -6..24"};
      }
    } else if (flag == "--fog") {
      if (!value(v)) v.clear();
      if (v == "none") {
        o.fog = FogChoice::kNone;
      } else if (v == "exp") {
        o.fog = FogChoice::kExp;
      } else if (v == "height") {
        o.fog = FogChoice::kHeight;
      } else {
        return Error{"--fog '" + v + "': expected none, exp or height"};
      }
    } else if (flag == "--depth") {
      if (!value(v)) v.clear();
      if (v == "auto") {
        o.depth = DepthChoice::kAuto;
      } else if (v == "standard") {
        o.depth = DepthChoice::kStandard;
      } else if (v == "reversed-z") {
        o.depth = DepthChoice::kReversedZ;
      } else {
        return Error{"--depth '" + v + "': expected auto, standard or reversed-z"};
      }
    } else {
      return Error{"unknown option '" + flag + "' (--help lists them)"};
    }
  }
  if (o.headless && o.frames == 0) o.frames = 1;
  return o;
}

}  // namespace example_engine
