#include "demo_app.h"

// GLFW without its GL header: the demo loads OpenGL through GLFW (engine_gl.h).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include "atmosphere/image_io.h"
#include "atmosphere/renderer.h"
#include "controls.h"
#include "demo_frame.h"
#include "demo_scene.h"
#include "display_pass.h"
#include "engine_gl.h"
#include "glfw_window.h"
#include "overlay.h"

namespace atmosphere_demo {

using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;
using atmosphere_render::DemoFrame;
using atmosphere_render::DemoFrameReport;
using atmosphere_render::EngineGl;

namespace {

// The smoothed frame time is the mean of the frames that began in the last
// half second (at least the last frame): steady to read, quick to follow a
// change, and free of a slow frame (the first one compiles and builds every
// table) as soon as the next one has begun.
constexpr double kFrameTimeWindowS = 0.5;

// What a frame rebuilt or re-sent, as one line ("nothing" when it skipped
// everything). `params_changed`: this frame's set_atmosphere, set_quality or
// set_colour saw a change (their report is replaced by draw()'s).
std::string rebuilt_line(const DemoFrameReport& r, bool params_changed) {
  std::string line;
  auto add = [&](bool built, const char* what) {
    if (!built) return;
    if (!line.empty()) line += ", ";
    line += what;
  };
  add(params_changed, "new parameters");
  add(r.sky.program_built || r.composite.program_built, "programs");
  add(r.sky.table_built || r.composite.table_built, "transmittance table");
  add(r.sky.multiple_scattering_built || r.composite.multiple_scattering_built,
      "multiple-scattering table");
  add(r.sky.colour_fit_built || r.composite.colour_fit_built, "colour fit");
  add(r.sky.uniforms_uploaded || r.composite.uniforms_uploaded, "uniforms");
  add(r.sky_view_built(), "sky-view table");
  add(r.aerial_volume_built(), "aerial-perspective volume");
  return line.empty() ? "nothing (every table reused)" : line;
}

// The next atmosphere-demo-NNN.png that does not exist in the current directory.
std::string next_screenshot_name() {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "atmosphere-demo-%03d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
}

// The default framebuffer's back buffer (what the window is about to show,
// panel included), rows from the top.
Result<atmosphere::Srgb8Image> read_window(const EngineGl& gl, int width, int height) {
  atmosphere::Srgb8Image rows(width, height, 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  while (gl.GetError() != GL_NO_ERROR) {
  }
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.pixels.data());
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"reading the window back failed: GL error " + std::to_string(error)};
  }
  atmosphere::Srgb8Image image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = rows.at(x, height - 1 - y);  // GL: bottom up
      std::uint8_t* q = image.at(x, y);
      q[0] = p[0];
      q[1] = p[1];
      q[2] = p[2];
    }
  }
  return image;
}

class DemoApp {
 public:
  DemoApp(const DemoRun& run, GlfwWindow window, const EngineGl& gl,
          atmosphere::SkyRenderer renderer, DisplayPass display, Overlay overlay)
      : run_(run),
        settings_(run.settings),
        window_(std::move(window)),
        gl_(gl),
        renderer_(std::move(renderer)),
        display_(std::move(display)),
        overlay_(std::move(overlay)) {
    status_.gl = renderer_.gl_description();
  }

  int loop() {
    GLFWwindow* w = window_.get();
    glfwSetWindowUserPointer(w, this);
    install_callbacks(w);
    while (!window_.should_close() && !quit_) {
      const auto start = std::chrono::steady_clock::now();
      glfwPollEvents();
      int width = 0;
      int height = 0;
      window_.framebuffer_size(&width, &height);
      if (width <= 0 || height <= 0) {  // minimised: nothing to draw
        glfwWaitEvents();
        continue;
      }
      if (Status s = apply_settings(width, height); !s) return fail(s.message());
      Result<DemoFrameReport> report =
          frame_->draw(renderer_, view(width, height), draw_, composite_);
      if (!report) return fail("a frame failed: " + report.message());
      report_ = std::move(report).value();
      status_.rebuilt = rebuilt_line(report_, params_changed_);
      if (status_.rebuilt.rfind("nothing", 0) != 0) {
        status_.last_rebuild =
            "frame " + std::to_string(status_.frame + 1) + ": " + status_.rebuilt;
      }
      status_.report = &report_;
      display_.draw(frame_->colour_texture(), width, height, settings_.exposure);
      if (settings_.ui) {
        const DemoAction action = overlay_.draw(settings_, run_.atmospheres, status_);
        act(action);
      }
      ++status_.frame;
      const bool last_frame = run_.frames > 0 && status_.frame >= run_.frames;
      if (last_frame && !run_.screenshot.empty()) {
        pending_ = run_.screenshot_ui ? DemoAction::kScreenshotWithUi : DemoAction::kScreenshot;
      }
      if (pending_ != DemoAction::kNone) {
        const std::string path = run_.screenshot.empty() ? next_screenshot_name() : run_.screenshot;
        const Status written = screenshot(path, pending_, width, height);
        pending_ = DemoAction::kNone;
        if (!written && last_frame) return fail(written.message());
        status_.message = written ? "wrote " + path : written.message();
        std::cout << "atmosphere-demo: " << status_.message << "\n";
      }
      glfwSwapBuffers(w);
      record_frame_time(start, std::chrono::steady_clock::now());
      if (last_frame) break;
    }
    print_summary();
    return 0;
  }

 private:
  static DemoApp& of(GLFWwindow* w) { return *static_cast<DemoApp*>(glfwGetWindowUserPointer(w)); }

  static void install_callbacks(GLFWwindow* w) {
    // Set before ImGui's backend, which calls these after its own.
    glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
      DemoApp& app = of(win);
      if (action == GLFW_RELEASE || (app.settings_.ui && app.overlay_.wants_keyboard())) return;
      app.act(apply_key(key, mods, app.settings_, static_cast<int>(app.run_.atmospheres.size())));
    });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int) {
      DemoApp& app = of(win);
      if (button != GLFW_MOUSE_BUTTON_LEFT) return;
      app.dragging_ = action == GLFW_PRESS && !(app.settings_.ui && app.overlay_.wants_mouse());
      glfwGetCursorPos(win, &app.cursor_x_, &app.cursor_y_);
    });
    glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
      DemoApp& app = of(win);
      if (app.dragging_) {
        // Window coordinates to framebuffer pixels (they differ on a scaled display).
        int window_width = 0, window_height = 0, width = 0, height = 0;
        glfwGetWindowSize(win, &window_width, &window_height);
        app.window_.framebuffer_size(&width, &height);
        const double scale = window_width > 0 ? double(width) / window_width : 1.0;
        apply_drag(scale * (x - app.cursor_x_), scale * (y - app.cursor_y_), width, app.settings_);
      }
      app.cursor_x_ = x;
      app.cursor_y_ = y;
    });
    glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) {
      DemoApp& app = of(win);
      if (!(app.settings_.ui && app.overlay_.wants_mouse())) apply_scroll(dy, app.settings_);
    });
  }

  void act(DemoAction action) {
    switch (action) {
      case DemoAction::kNone:
        break;
      case DemoAction::kScreenshot:
      case DemoAction::kScreenshotWithUi:
        pending_ = action;
        break;
      case DemoAction::kReset:
        settings_ = run_.settings;
        break;
      case DemoAction::kQuit:
        quit_ = true;
        break;
    }
  }

  atmosphere::SkyView view(int width, int height) const {
    return sky_view_for(settings_, width, height);
  }

  // Hands what changed since the last frame to the renderer and the frame.
  Status apply_settings(int width, int height) {
    const DemoSettings& s = settings_;
    params_changed_ = false;
    const AtmosphereEntry& entry = run_.atmospheres[static_cast<size_t>(s.atmosphere)];
    if (!applied_ || s.atmosphere != applied_->atmosphere || s.fog != applied_->fog ||
        s.fog_density_scale != applied_->fog_density_scale) {
      Result<atmosphere::AtmosphereParams> params = atmosphere_for(s, entry);
      if (!params) {
        // A fog that fails validation at this density: keep the last good one.
        status_.message = params.message();
        if (applied_) {
          settings_.fog = applied_->fog;
          settings_.fog_density_scale = applied_->fog_density_scale;
        }
        if (!applied_) return Error{params.message()};
      } else if (Status st = renderer_.set_atmosphere(*params); !st) {
        return st;
      } else {
        params_changed_ = params_changed_ || renderer_.last_report().params_changed;
      }
    }
    if (!applied_ || s.quality != applied_->quality) {
      Result<atmosphere::RenderQuality> quality = quality_for(s);
      if (!quality) return Error{quality.message()};
      if (Status st = quality->apply(renderer_); !st) return st;
      params_changed_ = params_changed_ || renderer_.last_report().params_changed;
      quality->apply(draw_);
      quality->apply(composite_);
    }
    draw_.multiple_scattering = s.multiple_scattering;
    composite_.multiple_scattering = s.multiple_scattering;
    const atmosphere::SkyView v = view(width, height);
    const bool sun_moved = !applied_ || s.sun_elevation_deg != applied_->sun_elevation_deg ||
                           s.sun_azimuth_deg != applied_->sun_azimuth_deg;
    if (!frame_ || frame_->width() != width || frame_->height() != height) {
      frame_.reset();  // its textures go before the new ones are made
      Result<DemoFrame> frame = DemoFrame::create(
          gl_, atmosphere_render::make_demo_scene(atmosphere::sun_direction(v)), width, height);
      if (!frame)
        return Error{"cannot make the " + std::to_string(width) + "x" + std::to_string(height) +
                     " frame: " + frame.message()};
      frame_.emplace(std::move(frame).value());
    } else if (sun_moved) {
      // The scene's faces are shaded by the sun (demo_scene.h).
      if (Status st =
              frame_->set_scene(atmosphere_render::make_demo_scene(atmosphere::sun_direction(v)));
          !st) {
        return st;
      }
    }
    applied_ = settings_;
    return Status::ok_status();
  }

  Status screenshot(const std::string& path, DemoAction what, int width, int height) {
    if (what == DemoAction::kScreenshotWithUi) {
      Result<atmosphere::Srgb8Image> image = read_window(gl_, width, height);
      if (!image) return Error{image.message()};
      return atmosphere::write_png(path, *image);
    }
    Result<atmosphere::Image> image = frame_->read();
    if (!image) return Error{image.message()};
    return atmosphere::write_png(path, *image, settings_.exposure, atmosphere::PngChannels::kRgb);
  }

  void record_frame_time(std::chrono::steady_clock::time_point start,
                         std::chrono::steady_clock::time_point end) {
    status_.frame_ms = std::chrono::duration<double, std::milli>(end - start).count();
    recent_frames_.push_back({start, status_.frame_ms});
    while (recent_frames_.size() > 1 &&
           std::chrono::duration<double>(end - recent_frames_.front().first).count() >
               kFrameTimeWindowS) {
      recent_frames_.pop_front();
    }
    double sum = 0.0;
    for (const auto& f : recent_frames_) sum += f.second;
    status_.smoothed_frame_ms = sum / static_cast<double>(recent_frames_.size());
  }

  int fail(const std::string& message) {
    std::cerr << "atmosphere-demo: error: " << message << "\n";
    return 1;
  }

  void print_summary() const {
    if (run_.frames <= 0) return;
    std::cout << "atmosphere-demo: " << status_.frame << " frames at "
              << (frame_ ? frame_->width() : 0) << "x" << (frame_ ? frame_->height() : 0)
              << ", last frame " << format_ms(status_.frame_ms) << ", smoothed "
              << format_ms(status_.smoothed_frame_ms) << "\n"
              << "  " << status_.gl << "\n"
              << "  last frame rebuilt: " << status_.rebuilt << "\n"
              << "  sky: " << report_.sky.summary() << "\n"
              << "  composite: " << report_.composite.summary() << "\n";
  }

  static std::string format_ms(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", ms);
    return text;
  }

  const DemoRun& run_;
  DemoSettings settings_;
  std::optional<DemoSettings> applied_;  // what the renderer and the frame last got
  GlfwWindow window_;                    // first in, last out: the context outlives every GL object
  const EngineGl& gl_;
  atmosphere::SkyRenderer renderer_;
  DisplayPass display_;
  Overlay overlay_;
  std::optional<DemoFrame> frame_;
  atmosphere::DrawOptions draw_;
  atmosphere::CompositeOptions composite_;
  DemoFrameReport report_;
  OverlayStatus status_;
  // The frames that began in the last kFrameTimeWindowS: start, wall time in ms.
  std::deque<std::pair<std::chrono::steady_clock::time_point, double>> recent_frames_;
  DemoAction pending_ = DemoAction::kNone;
  bool params_changed_ = false;  // this frame's set_* calls saw a change
  bool quit_ = false;
  bool dragging_ = false;
  double cursor_x_ = 0.0;
  double cursor_y_ = 0.0;
};

}  // namespace

int run_demo(const DemoRun& run) {
  auto fail = [](const std::string& message) {
    std::cerr << "atmosphere-demo: error: " << message << "\n";
    return 1;
  };
  Result<GlfwWindow> window = GlfwWindow::open(run.width, run.height, "atmosphere", run.vsync);
  if (!window) {
    return fail("cannot open a window: " + window.message() +
                " (run under xvfb-run for a headless machine)");
  }
  const atmosphere::GlProcLoader loader = window->loader();
  // The demo's GL and the renderer's are loaded separately, as an engine's and
  // a library's are.
  Result<EngineGl> gl = EngineGl::load(loader);
  if (!gl) return fail(gl.message());
  Result<atmosphere::SkyRenderer> renderer = atmosphere::SkyRenderer::create(loader);
  if (!renderer) return fail(renderer.message());
  Result<DisplayPass> display = DisplayPass::create(*gl);
  if (!display) return fail(display.message());
  Result<Overlay> overlay = Overlay::create(window->get());
  if (!overlay) return fail(overlay.message());
  DemoApp app(run, std::move(window).value(), *gl, std::move(renderer).value(),
              std::move(display).value(), std::move(overlay).value());
  return app.loop();
}

}  // namespace atmosphere_demo
