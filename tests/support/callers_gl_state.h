// An engine's GL state, as hostile as a caller's can be: non-default values
// of everything GlStateSnapshot reads, on the texture units, binding points
// and image unit a renderer with default RendererOptions uses (and beyond),
// with objects of the caller's own bound everywhere. For the GL state contract
// tests (renderer.h, "GL state").
#pragma once

#include <vector>

#include "gl/core/gl_api.h"
#include "support/gl_test_functions.h"

namespace atmosphere::testing {

class CallersGlState {
 public:
  // Creates the caller's objects in the current context (which must stay
  // current until destruction, which deletes them).
  CallersGlState(const gl::GlApi& gl, const GlTestFunctions& more);
  ~CallersGlState();
  CallersGlState(const CallersGlState&) = delete;
  CallersGlState& operator=(const CallersGlState&) = delete;

  // Sets the state (again).
  void apply() const;
  // Puts back the defaults of a fresh context for what apply() set (objects
  // unbound), e.g. before reading an image back.
  void reset() const;

  // Every object name the caller made, by kind, to check that a renderer
  // deleted none of them.
  std::vector<GLuint> textures, samplers, buffers, framebuffers, vertex_arrays, renderbuffers;
  GLuint program = 0;

  static constexpr int kUnits = 8;  // texture units 0..7 hold bound textures and samplers

 private:
  const gl::GlApi& gl_;
  const GlTestFunctions& more_;
};

}  // namespace atmosphere::testing
