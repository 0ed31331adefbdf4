#include "demo_frame.h"

#include <utility>

#include "scene_camera.h"

namespace atmosphere_render {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;

namespace {

// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) for the frame, restored after.
class ZeroToOneClipScope {
 public:
  explicit ZeroToOneClipScope(const EngineGl& gl) : gl_(gl) {
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  }
  ~ZeroToOneClipScope() { gl_.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE); }
  ZeroToOneClipScope(const ZeroToOneClipScope&) = delete;
  ZeroToOneClipScope& operator=(const ZeroToOneClipScope&) = delete;

 private:
  const EngineGl& gl_;
};

}  // namespace

Result<DemoFrame> DemoFrame::create(const EngineGl& gl, const DemoScene& scene, int width,
                                    int height) {
  DemoFrame frame;
  frame.gl_ = &gl;
  frame.width_ = width;
  frame.height_ = height;
  // Reversed Z where the context can map NDC z in [0, 1] to the depth range.
  frame.reversed_z_ = gl.ClipControl != nullptr;
  Result<GlObject> colour = make_texture(gl, GL_RGBA32F, GL_RGBA, width, height);
  if (!colour) return Error{colour.message()};
  Result<GlObject> depth =
      make_texture(gl, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, width, height);
  if (!depth) return Error{depth.message()};
  Result<GlObject> scene_framebuffer = make_framebuffer(gl, colour->get(), depth->get());
  if (!scene_framebuffer) return Error{scene_framebuffer.message()};
  Result<GlObject> composite_framebuffer = make_framebuffer(gl, colour->get(), 0);
  if (!composite_framebuffer) return Error{composite_framebuffer.message()};
  frame.colour_ = std::move(colour).value();
  frame.depth_ = std::move(depth).value();
  frame.scene_framebuffer_ = std::move(scene_framebuffer).value();
  frame.composite_framebuffer_ = std::move(composite_framebuffer).value();
  if (Status s = frame.set_scene(scene); !s) return Error{s.message()};
  return frame;
}

Status DemoFrame::set_scene(const DemoScene& scene) {
  geometry_.reset();
  Result<GeometryPass> geometry = GeometryPass::create(*gl_, scene);
  if (!geometry) return Error{geometry.message()};
  geometry_.emplace(std::move(geometry).value());
  return {};
}

Result<DemoFrameReport> DemoFrame::draw(atmosphere::SkyRenderer& renderer,
                                        const atmosphere::SkyView& view,
                                        const atmosphere::DrawOptions& draw_options,
                                        const atmosphere::CompositeOptions& composite_options) {
  const EngineGl& gl = *gl_;
  const atmosphere::SceneView scene_view =
      perspective_scene_view(view, reversed_z_ ? atmosphere::DepthConvention::kReversedZ
                                               : atmosphere::DepthConvention::kStandard);
  std::optional<ZeroToOneClipScope> clip;
  if (reversed_z_) clip.emplace(gl);
  const GLuint framebuffer = scene_framebuffer_.get();
  const float far_depth = reversed_z_ ? 0.0f : 1.0f;
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.Viewport(0, 0, width_, height_);
  const glm::vec4 black(0.0f);
  gl.ClearBufferfv(GL_COLOR, 0, &black[0]);
  gl.DepthMask(GL_TRUE);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(reversed_z_ ? GL_GREATER : GL_LESS);
  geometry_->draw(scene_view.projection * scene_view.view);
  gl.Disable(GL_DEPTH_TEST);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);

  DemoFrameReport report;
  const atmosphere::Viewport viewport{0, 0, width_, height_};
  if (Status s = renderer.draw(scene_view, {framebuffer, viewport}, draw_options); !s) {
    return Error{s.message()};
  }
  report.sky = renderer.last_report();
  const atmosphere::CompositeTarget composite{composite_framebuffer_.get(), viewport, depth_.get(),
                                              atmosphere::SceneDepth::kDepthTexture};
  if (Status s = renderer.composite(scene_view, composite, composite_options); !s) {
    return Error{s.message()};
  }
  report.composite = renderer.last_report();
  return report;
}

Result<atmosphere::Image> DemoFrame::read() const {
  return read_colour(*gl_, composite_framebuffer_.get(), width_, height_);
}

}  // namespace atmosphere_render
