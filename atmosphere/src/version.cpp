// The library's version, compiled into the library from the generated header, so
// that version() reports the library actually loaded, whatever headers its caller
// was compiled with.
#include "atmosphere/version.h"

namespace atmosphere {

Version version() noexcept {
  return {ATMOSPHERE_VERSION_MAJOR, ATMOSPHERE_VERSION_MINOR, ATMOSPHERE_VERSION_PATCH,
          ATMOSPHERE_VERSION_STRING};
}

}  // namespace atmosphere
