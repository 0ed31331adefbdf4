// The one GL type of the public API: a getProcAddress-style loader, through
// which the library loads the OpenGL entry points of the caller's context (it
// links no GL library and includes no GL header).
#pragma once

#include <functional>

namespace atmosphere {

// The address of a GL entry point by name ("glDrawArrays"), or null. Wrap the one
// of your window system, e.g.
//   [](const char* n) { return reinterpret_cast<void*>(glfwGetProcAddress(n)); }
// It is called only during the create() that takes it (every entry point is
// resolved there, with the context current), never kept: it may capture
// references that live no longer than that call. It must not throw.
using GlProcLoader = std::function<void*(const char* name)>;

}  // namespace atmosphere
