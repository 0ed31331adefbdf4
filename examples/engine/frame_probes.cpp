#include "frame_probes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "atmosphere/image_io.h"

namespace example_engine {

namespace {

struct Pixel {
  int x = 0;
  int y = 0;  // from the top
};

// The pixel whose centre a world point projects nearest to.
Pixel project(const atmosphere::SceneView& view, const glm::dvec3& world, int width, int height) {
  const glm::dvec4 clip = view.projection * view.view * glm::dvec4(world, 1.0);
  const double x = (0.5 * clip.x / clip.w + 0.5) * width;
  const double y = (0.5 - 0.5 * clip.y / clip.w) * height;
  return {std::clamp(static_cast<int>(std::floor(x)), 0, width - 1),
          std::clamp(static_cast<int>(std::floor(y)), 0, height - 1)};
}

std::string vec3_json(double r, double g, double b) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.6g, %.6g, %.6g]", r, g, b);
  return text;
}

}  // namespace

atmosphere::Status write_frame_probes(const std::string& path, const Scene& scene,
                                      const atmosphere::SceneView& view,
                                      const FrameCapture& capture, int width, int height,
                                      const ProbeContext& context) {
  // Captures are bottom-up, as glReadPixels returns them.
  const auto index = [&](Pixel p) {
    return static_cast<size_t>(height - 1 - p.y) * width + static_cast<size_t>(p.x);
  };
  int geometry_top_row = height;  // the highest row with any geometry
  for (int y = 0; y < height && geometry_top_row == height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (capture.geometry[index({x, y})].a > 0.5f) {
        geometry_top_row = y;
        break;
      }
    }
  }

  std::string json = "{\n";
  json += "  \"width\": " + std::to_string(width) + ",\n";
  json += "  \"height\": " + std::to_string(height) + ",\n";
  json += "  \"depth\": \"" + context.depth + "\",\n";
  json += "  \"gl_version\": \"" + context.gl_version + "\",\n";
  char number[64];
  std::snprintf(number, sizeof number, "%.6g", context.exposure);
  json += std::string("  \"exposure\": ") + number + ",\n";
  json += "  \"geometry_top_row\": " + std::to_string(geometry_top_row) + ",\n";
  json += "  \"probes\": [\n";
  bool first = true;
  const auto add = [&](const std::string& name, Pixel p, double distance_m) {
    const glm::vec4 before = capture.geometry[index(p)];
    const glm::vec4 after = capture.composited[index(p)];
    const std::uint8_t* shown = &capture.display[4 * index(p)];
    std::snprintf(number, sizeof number, "%.6g", distance_m);
    json += first ? "" : ",\n";
    first = false;
    json += "    {\"name\": \"" + name + "\", \"x\": " + std::to_string(p.x) +
            ", \"y\": " + std::to_string(p.y) + ", \"distance_m\": " + number +
            ", \"geometry\": " + (before.a > 0.5f ? "true" : "false") +
            ", \"before\": " + vec3_json(before.r, before.g, before.b) +
            ", \"after\": " + vec3_json(after.r, after.g, after.b) +
            ", \"display\": " + vec3_json(shown[0], shown[1], shown[2]) + "}";
  };
  add("sky_top", {width / 2, 1}, 0.0);
  for (const Tower& tower : scene.towers) {
    add(tower.name, project(view, tower.probe_point, width, height), tower.distance_m);
    Pixel above = project(view, tower.top_front, width, height);
    above.y = std::max(0, above.y - 3);
    add("sky_above_" + tower.name, above, 0.0);
  }
  json += "\n  ]\n}\n";
  return atmosphere::write_file_atomically(path,
                                           std::vector<std::uint8_t>(json.begin(), json.end()));
}

}  // namespace example_engine
