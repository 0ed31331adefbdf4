// The example's command line. Every bad flag or value is a usage error (exit
// code 2) whose message names the flag, the value and what is valid.
#pragma once

#include <string>

#include "atmosphere/result.h"

namespace example_engine {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // at run time: no context, a GL failure, an unwritable file
constexpr int kExitUsage = 2;    // a bad flag or value

enum class DepthChoice { kAuto, kStandard, kReversedZ };
enum class FogChoice { kNone, kExp, kHeight };

struct Options {
  bool headless = false;
  int width = 1280;
  int height = 720;
  int frames = 0;          // 0: until the window closes (headless: 1)
  std::string screenshot;  // PNG of the last frame's display
  std::string probes;      // JSON of a few pixels of the last frame (frame_probes.h)
  std::string preset = "earth";
  double sun_elevation_deg = 20.0;
  double sun_azimuth_deg = 135.0;  // from the camera's heading, + to the right
  double ev100 = 14.0;             // the camera's exposure value at ISO 100
  FogChoice fog = FogChoice::kNone;
  DepthChoice depth = DepthChoice::kAuto;
  bool aerial_perspective = true;
  bool help = false;
};

const char* usage_text();

// The options of argv; an error is a usage error.
atmosphere::Result<Options> parse_options(int argc, char** argv);

}  // namespace example_engine
