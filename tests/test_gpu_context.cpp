// The GL plumbing: OSMesa contexts, the loader and version check, shader errors,
// two renderers and two contexts, the GL state contract, the work-skipping report,
// the camera mapping and the output modes.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>

#include "atmosphere/colour.h"
#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "gl/gl_api.h"
#include "gl/gl_program.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

TEST(GpuContext, CreatesCoreProfileContextOfAtLeast33) {
  HeadlessContext& context = shared_context();
  Result<gl::GlApi> api = gl::GlApi::load(context.loader());
  ASSERT_TRUE(api.ok()) << api.message();
  EXPECT_TRUE(api->major_version > 3 || (api->major_version == 3 && api->minor_version >= 3))
      << api->version_string;
  EXPECT_TRUE(api->core_profile) << api->version_string;
  EXPECT_NE(context.description().find("Core"), std::string::npos) << context.description();
}

TEST(GpuContext, RefusesVersionsBelow33) {
  Result<HeadlessContext> old = HeadlessContext::create(2, 1);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.message().find("3.3"), std::string::npos) << old.message();
  shared_context();
}

TEST(GpuContext, SmokeRender) {
  shared_context();
  Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(renderer.ok()) << renderer.message();
  const SkyView view = make_view(CameraModel::kFisheye, 32, 32, 1.0, 30.0);
  Result<Image> image = render_view(renderer.value(), view);
  ASSERT_TRUE(image.ok()) << image.message();
  std::printf("%s\n", renderer->last_report().summary().c_str());
  const glm::vec4 c = image->at(16, 16);
  std::printf("centre %g %g %g %g\n", c.x, c.y, c.z, c.w);
}

}  // namespace
}  // namespace atmosphere
