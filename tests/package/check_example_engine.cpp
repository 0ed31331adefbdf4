// check_example_engine SHOT.png PROBES.json: checks a screenshot of
// examples/engine (tests/package/example_engine_test.sh runs it) against the
// probe file the example wrote with it (examples/engine/frame_probes.h):
//  - the sky where there is no geometry: every pixel of the rows above the
//    highest geometry is bluer than red, bright, and smooth (no second
//    difference, across or down, beyond what 8-bit rounding of a smooth
//    gradient makes);
//  - the geometry where there is: each tower probe is covered by geometry and
//    visibly differs from the sky just above it, and each "sky above" probe is
//    sky;
//  - the aerial perspective: how far each tower's colour moved toward the sky
//    behind it, k = (after - before) . (sky - before) / |sky - before|^2 in
//    linear radiance, is above zero for the nearest tower and grows strictly
//    with distance (k is 1 - T for a uniform haze: a far tower fades more);
//  - the screenshot is what was probed: its pixel at every probe is the
//    probe's displayed value.
// Exit status: 0 every check passed, 1 a check failed (each failure is
// printed), 2 a bad command line or an unreadable file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"

namespace {

// A smooth gradient's 8-bit samples are each within 0.5 of the true value, so
// a second difference p[i-1] - 2 p[i] + p[i+1] of rounded samples is within
// 0.5 + 1 + 0.5 = 2 levels of the true one (whose own size over one pixel of a
// clear sky is far below a level).
constexpr int kMaxSkySecondDifference = 2;
// Regression guard: the darkest sky pixel's brightest channel is 145 at the
// test's settings (320x180, sun 20 degrees, EV100 14); a sky missing or black
// is far below.
constexpr int kMinSkyLevel = 64;
// Regression guard: the farthest tower differs from the sky above it by 38
// levels in its most different channel at the test's settings.
constexpr int kMinTowerContrast = 8;
// Regression guard: the nearest tower (1 km) moves 2.4% of the way toward the
// sky behind it; a composite that does nothing moves it 0.
constexpr double kMinNearestFade = 0.005;

struct Probe {
  std::string name;
  int x = 0;
  int y = 0;
  double distance_m = 0.0;
  bool geometry = false;
  glm::dvec3 before{0.0};
  glm::dvec3 after{0.0};
  glm::ivec3 display{0};
};

int failures = 0;
void fail(const std::string& message) {
  std::fprintf(stderr, "FAIL: %s\n", message.c_str());
  ++failures;
}

glm::dvec3 vec3_of(const nlohmann::json& j) { return {j.at(0), j.at(1), j.at(2)}; }

std::string text(const glm::dvec3& v) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
  return s;
}

void check_sky_rows(const atmosphere::Srgb8Image& shot, int rows) {
  int darkest = 255;
  int worst_second_difference = 0;
  int not_blue = 0;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < shot.width; ++x) {
      const std::uint8_t* p = shot.at(x, y);
      if (p[2] <= p[0]) ++not_blue;
      darkest = std::min(darkest, static_cast<int>(std::max({p[0], p[1], p[2]})));
      for (int c = 0; c < 3; ++c) {
        if (x > 0 && x + 1 < shot.width) {
          const int d = shot.at(x - 1, y)[c] - 2 * p[c] + shot.at(x + 1, y)[c];
          worst_second_difference = std::max(worst_second_difference, std::abs(d));
        }
        if (y > 0 && y + 1 < rows) {
          const int d = shot.at(x, y - 1)[c] - 2 * p[c] + shot.at(x, y + 1)[c];
          worst_second_difference = std::max(worst_second_difference, std::abs(d));
        }
      }
    }
  }
  std::printf(
      "sky rows 0..%d: darkest brightest channel %d, largest second difference %d, "
      "%d pixels not bluer than red\n",
      rows - 1, darkest, worst_second_difference, not_blue);
  if (not_blue > 0) fail(std::to_string(not_blue) + " sky pixels are not bluer than red");
  if (darkest < kMinSkyLevel) {
    fail("the sky is dark: a pixel's brightest channel is " + std::to_string(darkest) + " < " +
         std::to_string(kMinSkyLevel));
  }
  if (worst_second_difference > kMaxSkySecondDifference) {
    fail("the sky is not smooth: a second difference of " +
         std::to_string(worst_second_difference) + " levels > " +
         std::to_string(kMaxSkySecondDifference));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: check_example_engine SHOT.png PROBES.json\n");
    return 2;
  }
  atmosphere::Result<atmosphere::Srgb8Image> shot = atmosphere::read_png(argv[1], 3);
  if (!shot) {
    std::fprintf(stderr, "check_example_engine: %s\n", shot.message().c_str());
    return 2;
  }
  nlohmann::json probes;
  try {
    std::ifstream file(argv[2]);
    if (!file) throw std::runtime_error("cannot open it");
    probes = nlohmann::json::parse(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_example_engine: %s: %s\n", argv[2], e.what());
    return 2;
  }

  std::vector<Probe> towers;
  std::map<std::string, Probe> by_name;
  try {
    if (probes.at("width") != shot->width || probes.at("height") != shot->height) {
      fail("the screenshot is " + std::to_string(shot->width) + "x" + std::to_string(shot->height) +
           ", the probes are of " + probes.at("width").dump() + "x" + probes.at("height").dump());
      return 1;
    }
    const int top_row = probes.at("geometry_top_row");
    if (top_row < shot->height / 5) {
      fail("geometry reaches row " + std::to_string(top_row) +
           ": the sky check needs the top fifth of the image clear of it");
    } else {
      check_sky_rows(*shot, top_row);
    }
    for (const nlohmann::json& j : probes.at("probes")) {
      Probe p;
      p.name = j.at("name");
      p.x = j.at("x");
      p.y = j.at("y");
      p.distance_m = j.at("distance_m");
      p.geometry = j.at("geometry");
      p.before = vec3_of(j.at("before"));
      p.after = vec3_of(j.at("after"));
      p.display = glm::ivec3(vec3_of(j.at("display")));
      const std::uint8_t* px =
          shot->at(std::clamp(p.x, 0, shot->width - 1), std::clamp(p.y, 0, shot->height - 1));
      if (glm::ivec3(px[0], px[1], px[2]) != p.display) {
        fail(p.name + ": the screenshot's pixel differs from the probe's displayed value");
      }
      by_name[p.name] = p;
      if (p.name.rfind("tower_", 0) == 0) towers.push_back(p);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_example_engine: %s: %s\n", argv[2], e.what());
    return 2;
  }
  if (towers.size() < 2) fail("fewer than two tower probes");
  std::sort(towers.begin(), towers.end(),
            [](const Probe& a, const Probe& b) { return a.distance_m < b.distance_m; });

  double previous_fade = -1.0;
  for (const Probe& tower : towers) {
    const auto sky_it = by_name.find("sky_above_" + tower.name);
    if (sky_it == by_name.end()) {
      fail(tower.name + ": no sky_above_" + tower.name + " probe");
      continue;
    }
    const Probe& sky = sky_it->second;
    if (!tower.geometry) fail(tower.name + ": no geometry at its probe pixel");
    if (sky.geometry) fail(sky.name + ": geometry where the sky should be");
    if (sky.after.b <= sky.after.r) fail(sky.name + ": not bluer than red: " + text(sky.after));
    const glm::ivec3 contrast = glm::abs(tower.display - sky.display);
    const int most = std::max({contrast.x, contrast.y, contrast.z});
    if (most < kMinTowerContrast) {
      fail(tower.name + ": differs from the sky above it by " + std::to_string(most) +
           " levels < " + std::to_string(kMinTowerContrast));
    }
    const glm::dvec3 to_sky = sky.after - tower.before;
    const double fade = glm::dot(tower.after - tower.before, to_sky) / glm::dot(to_sky, to_sky);
    std::printf("%s (%.0f m): before %s, after %s, sky %s: fade %.4f, contrast %d levels\n",
                tower.name.c_str(), tower.distance_m, text(tower.before).c_str(),
                text(tower.after).c_str(), text(sky.after).c_str(), fade, most);
    if (previous_fade < 0.0 && !(fade >= kMinNearestFade)) {
      fail(tower.name + ": the nearest tower is not attenuated: it moved " + std::to_string(fade) +
           " of the way toward the sky (< " + std::to_string(kMinNearestFade) + ")");
    }
    if (previous_fade >= 0.0 && !(fade > previous_fade)) {
      fail(tower.name + ": fades no more than the nearer tower (" + std::to_string(fade) +
           " <= " + std::to_string(previous_fade) + "): no aerial perspective");
    }
    if (!(fade < 1.0))
      fail(tower.name + ": replaced by the sky (fade " + std::to_string(fade) + ")");
    previous_fade = fade;
  }
  if (failures > 0) {
    std::fprintf(stderr, "check_example_engine: %d check(s) failed\n", failures);
    return 1;
  }
  std::printf("check_example_engine: all checks passed\n");
  return 0;
}
