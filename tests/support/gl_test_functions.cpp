#include "support/gl_test_functions.h"

#include <string>

namespace atmosphere::testing {

Result<GlTestFunctions> GlTestFunctions::load(const GlProcLoader& loader) {
  GlTestFunctions f;
#define ATMOSPHERE_GL_TEST_LOAD(type, name)                                       \
  f.name = reinterpret_cast<type>(loader ? loader("gl" #name) : nullptr);         \
  if (f.name == nullptr) {                                                        \
    return Error{"the GL loader has no gl" #name " (the tests need OpenGL 3.3)"}; \
  }
  ATMOSPHERE_GL_TEST_FUNCTIONS(ATMOSPHERE_GL_TEST_LOAD)
#undef ATMOSPHERE_GL_TEST_LOAD
  return f;
}

}  // namespace atmosphere::testing
