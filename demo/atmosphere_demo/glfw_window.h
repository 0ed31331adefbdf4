// The demo's window: GLFW 3.3 with an OpenGL 3.3 core context (forward
// compatible), made current on the calling thread. GLFW's errors are kept as
// text, so that a failure (no display, no GLX) is reported with GLFW's own
// words.
#pragma once

#include <memory>
#include <string>

#include "atmosphere/gl_loader.h"
#include "atmosphere/result.h"

struct GLFWwindow;

namespace atmosphere_demo {

class GlfwWindow {
 public:
  // Initialises GLFW (once per process) and opens a width x height window
  // (screen coordinates) titled `title`, with its context current; vsync
  // swaps at the display's rate, else as fast as frames come.
  static atmosphere::Result<GlfwWindow> open(int width, int height, const std::string& title,
                                             bool vsync);

  GlfwWindow(GlfwWindow&& other) noexcept;
  GlfwWindow& operator=(GlfwWindow&&) = delete;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;
  ~GlfwWindow();  // destroys the window and terminates GLFW

  GLFWwindow* get() const { return window_; }
  // glfwGetProcAddress, as the library and the demo's own GL load through.
  atmosphere::GlProcLoader loader() const;
  // The framebuffer's size in pixels (the window's size times its content scale).
  void framebuffer_size(int* width, int* height) const;
  bool should_close() const;

  // The last GLFW error's description ("" when none).
  static std::string last_error();

 private:
  explicit GlfwWindow(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_ = nullptr;
};

}  // namespace atmosphere_demo
