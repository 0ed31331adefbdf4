// The composite pass (aerial perspective and fog over a scene) at 1280x720 on
// OSMesa (llvmpipe), as a ratio to an empty full-screen pass timed in the same
// run, and its error against the double-precision reference on the same scene
// at 96x54 (computed in the same run):
//   build/tests/benchmarks/bench_composite
// The scene is what a game shows: a perspective camera 2 m above a flat ground
// (90 degrees, looking at the horizon), so the lower half of the image is ground
// from ~4 m to 50 km away (a distance texture) and the upper half sky (which the
// composite leaves to the sky pass). Configurations: GL EXP fog alone (no
// aerial perspective), the aerial perspective alone, both, and the aerial
// perspective with a height fog medium (presets/fog/height-fog.json), in the
// default spectral mode (24 wavelengths) and the RGB mode, at the default
// quality: the aerial-perspective volume, built on the first frame of the
// static view and looked up after (bench's frame rebuilds it every frame),
// except in the height fog, where the composite marches per pixel.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "atmosphere/image_compare.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/gpu_timing.h"

namespace {

using namespace atmosphere;         // NOLINT
using namespace atmosphere::bench;  // NOLINT

constexpr double kCameraAltitude = 2.0;         // m
constexpr double kFarthest = 50e3;              // m, the ground's edge
const glm::dvec3 kGround(800.0, 700.0, 600.0);  // linear sRGB, cd m^-2: sunlit soil

SkyView game_view(int width, int height) {
  SkyView view;
  view.camera.model = CameraModel::kPerspective;
  view.camera.width = width;
  view.camera.height = height;
  view.camera.fov_rad = radians(90.0);
  view.altitude_m = kCameraAltitude;
  view.sun_elevation_rad = radians(15.0);
  view.sun_azimuth_rad = radians(30.0);
  return view;
}

// The distance to the flat ground along a view direction, or 0 (the sky).
double ground_distance(const glm::dvec3& direction) {
  if (direction.z >= -1e-9) return 0.0;
  const double d = kCameraAltitude / -direction.z;
  return d <= kFarthest ? d : 0.0;
}

struct Config {
  const char* name;
  const char* fog_file;  // in presets/fog/, or null
  bool aerial_perspective;
  bool rgb;  // the RGB colour mode (3 wavelengths) instead of the default 24
};
const Config kConfigs[] = {
    {"composite gl fog only (exp)", "exp.json", false, false},
    {"composite aerial perspective only", nullptr, true, false},
    {"composite aerial perspective + gl fog (exp)", "exp.json", true, false},
    {"composite aerial perspective + height fog", "height-fog.json", true, false},
    {"composite rgb: aerial perspective only", nullptr, true, true},
    {"composite rgb: aerial perspective + height fog", "height-fog.json", true, true},
};

ColourSettings colour_of(const Config& c) {
  return c.rgb ? ColourSettings::rgb() : ColourSettings::spectral();
}

AtmosphereParams params_of(const Config& c) {
  AtmosphereParams p = earth_preset();
  if (c.fog_file != nullptr) {
    p.fog =
        load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/" + c.fog_file).value();
  }
  return p;
}

// The scene's distance texture (rows from the bottom, as GL stores them) for a
// camera image of width x height.
std::vector<float> distances(const SkyView& view) {
  std::vector<float> d;
  for (int row = 0; row < view.camera.height; ++row) {
    const int y = view.camera.height - 1 - row;
    for (int x = 0; x < view.camera.width; ++x) {
      d.push_back(
          static_cast<float>(ground_distance(*view_direction(view.camera, x + 0.5, y + 0.5))));
    }
  }
  return d;
}

GLuint distance_texture(const SkyView& view) {
  const gl::GlApi& gl = gpu().gl;
  const std::vector<float> d = distances(view);
  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, view.camera.width, view.camera.height, 0, GL_RED,
                GL_FLOAT, d.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

// The composite of the ground on the GPU: the colour cleared to the ground's,
// then composite() (the sky rows keep the clear colour).
Image gpu_image(SkyRenderer& renderer, const SkyView& view, const Config& c, GLuint texture,
                const OffscreenTarget& target) {
  const gl::GlApi& gl = gpu().gl;
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer());
  gl.ClearColor(static_cast<float>(kGround.r), static_cast<float>(kGround.g),
                static_cast<float>(kGround.b), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  CompositeOptions options;
  options.aerial_perspective = c.aerial_perspective;
  (void)renderer.composite(view,
                           {target.framebuffer(),
                            {0, 0, view.camera.width, view.camera.height},
                            texture,
                            SceneDepth::kDistanceTexture},
                           options);
  return target.read().value();
}

void BM_Composite(benchmark::State& state, int index) {
  const Config& c = kConfigs[index];
  Gpu& g = gpu();
  Result<SkyRenderer> renderer = SkyRenderer::create(g.context.loader());
  if (!renderer || !renderer.value().set_atmosphere(params_of(c)).ok() ||
      !renderer.value().set_colour(colour_of(c)).ok() || !renderer.value().prepare().ok()) {
    state.SkipWithError("renderer setup failed");
    return;
  }
  const SkyView view = game_view(kWidth, kHeight);
  const GLuint texture = distance_texture(view);
  CompositeOptions options;
  options.aerial_perspective = c.aerial_perspective;
  const CompositeTarget target{
      g.target.framebuffer(), {0, 0, kWidth, kHeight}, texture, SceneDepth::kDistanceTexture};
  time_frames(state, c.name, [&] {
    if (!renderer.value().composite(view, target, options).ok()) {
      state.SkipWithError("composite failed");
    }
  });
  g.gl.DeleteTextures(1, &texture);
}

// The error of each configuration against the reference, at a small size.
void print_errors() {
  const SkyView view = game_view(96, 54);
  std::printf("\nerror against the reference (48 wavelengths), %dx%d, ground pixels:\n",
              view.camera.width, view.camera.height);
  Result<OffscreenTarget> target =
      OffscreenTarget::create(gpu().context.loader(), view.camera.width, view.camera.height);
  const GLuint texture = distance_texture(view);
  for (const Config& c : kConfigs) {
    const AtmosphereParams params = params_of(c);
    Result<SkyRenderer> renderer = SkyRenderer::create(gpu().context.loader());
    if (!renderer || !renderer.value().set_atmosphere(params).ok() ||
        !renderer.value().set_colour(colour_of(c)).ok() || !target) {
      return;
    }
    const Image actual = gpu_image(renderer.value(), view, c, texture, *target);
    Image expected;
    if (c.aerial_perspective) {
      expected = ReferenceIntegrator(params).render(
          view, nullptr, {}, [](const glm::dvec3&, const glm::dvec3& direction) {
            const double d = ground_distance(direction);
            return d > 0.0 ? std::optional<ScenePoint>(ScenePoint{d, kGround}) : std::nullopt;
          });
    } else {
      // GL fog alone: the fixed-function formula, in double.
      expected = actual;
      for (int y = 0; y < view.camera.height; ++y) {
        for (int x = 0; x < view.camera.width; ++x) {
          const double d = ground_distance(*view_direction(view.camera, x + 0.5, y + 0.5));
          const double f = d > 0.0 ? std::exp(-params.fog->density_per_m * d) : 1.0;
          const glm::dvec3 rgb = d > 0.0 ? f * kGround + (1.0 - f) * params.fog->colour : kGround;
          expected.at(x, y) = glm::vec4(glm::vec3(rgb), 1.0f);
        }
      }
    }
    // The sky rows hold the clear colour in the GPU image: compare the ground.
    Image a = actual;
    Image e = expected;
    for (int y = 0; y < view.camera.height; ++y) {
      for (int x = 0; x < view.camera.width; ++x) {
        if (ground_distance(*view_direction(view.camera, x + 0.5, y + 0.5)) > 0.0) continue;
        a.at(x, y) = glm::vec4(glm::vec3(kGround), 1.0f);
        e.at(x, y) = a.at(x, y);
      }
    }
    const ImageDifference d = compare_images(a, e);
    std::printf("%-44s mean %.3f%%, p99 %.3f%%, max %.3f%% relative luminance\n", c.name,
                100 * d.mean_relative_luminance_error, 100 * d.p99_relative_luminance_error,
                100 * d.max_relative_luminance_error);
  }
  gpu().gl.DeleteTextures(1, &texture);
}

BENCHMARK(BM_EmptyPass)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Composite, gl_fog, 0)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_Composite, aerial_perspective, 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Composite, aerial_perspective_gl_fog, 2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Composite, aerial_perspective_height_fog, 3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Composite, rgb_aerial_perspective, 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Composite, rgb_aerial_perspective_height_fog, 5)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  if (!run_benchmarks(argc, argv)) return 1;
  std::printf("\n%s, %dx%d, perspective 90 deg, ground from 4 m to 50 km in the lower half\n",
              gpu().context.description().c_str(), kWidth, kHeight);
  print_ratios("composite");
  print_errors();
  return 0;
}
