// Timing GPU frames (target atmosphere::headless): the empty full-screen pass that
// every cost is stated as a ratio to (a constant colour through one full-screen
// triangle, the cheapest pass a renderer can draw into the same target), and
// frame times ended with glFinish. Shared by `atmosphere-render bench` and the
// benchmarks in tests/benchmarks. A ratio is what carries over between machines
// and loads; the milliseconds move with both.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "atmosphere/gl_loader.h"
#include "atmosphere/result.h"

namespace atmosphere {

class EmptyPass {
 public:
  // Builds the program in the current context (through `loader`).
  static Result<EmptyPass> create(const GlProcLoader& loader);

  // Movable, not copyable; it owns its program and vertex array.
  EmptyPass(EmptyPass&&) noexcept;
  EmptyPass& operator=(EmptyPass&&) noexcept;
  ~EmptyPass();  // its context must be current

  // Draws the constant colour over the viewport (0, 0, width, height) of
  // `framebuffer`. Leaves its program, vertex array, framebuffer and viewport
  // bound (a timing loop draws it again and again).
  void draw(unsigned framebuffer, int width, int height) const;

  struct Impl;

 private:
  explicit EmptyPass(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Calls glFinish through the loader: times end there.
class FrameClock {
 public:
  // Loads glFinish through `loader` (an error if it has none). The clock keeps
  // the function pointer only: use it with the loader's context current.
  static Result<FrameClock> create(const GlProcLoader& loader);
  void finish() const;  // glFinish: waits until the GPU has done everything queued
  // The wall-clock milliseconds of `frame` and everything it queued: glFinish,
  // then frame(), then glFinish.
  double time_ms(const std::function<void()>& frame) const;

 private:
  void (*finish_)() = nullptr;
};

// The median of `values` (the mean of the two middle ones for an even count);
// 0 for none.
double median(std::vector<double> values);

}  // namespace atmosphere
