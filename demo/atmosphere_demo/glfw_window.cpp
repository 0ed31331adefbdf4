#include "glfw_window.h"

// GLFW without its GL header: the demo loads OpenGL through GLFW (engine_gl.h).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <utility>

namespace atmosphere_demo {

using atmosphere::Error;
using atmosphere::Result;

namespace {

// GLFW reports errors through one process-wide callback; the demo has one window
// on one thread, so the last message is all it needs.
std::string& last_error_text() {
  static std::string text;
  return text;
}

void on_glfw_error(int code, const char* description) {
  last_error_text() = std::string(description != nullptr ? description : "unknown error") +
                      " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

std::string GlfwWindow::last_error() { return last_error_text(); }

Result<GlfwWindow> GlfwWindow::open(int width, int height, const std::string& title, bool vsync) {
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() != GLFW_TRUE) return Error{"GLFW cannot start: " + last_error()};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The frame is rendered into the demo's own float framebuffer: the window
  // needs neither depth nor multisampling.
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    const std::string why = last_error();
    glfwTerminate();
    return Error{"no OpenGL 3.3 core window: " + why};
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(vsync ? 1 : 0);
  return GlfwWindow(window);
}

GlfwWindow::GlfwWindow(GlfwWindow&& other) noexcept
    : window_(std::exchange(other.window_, nullptr)) {}

GlfwWindow::~GlfwWindow() {
  if (window_ == nullptr) return;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

atmosphere::GlProcLoader GlfwWindow::loader() const {
  return [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); };
}

void GlfwWindow::framebuffer_size(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

}  // namespace atmosphere_demo
