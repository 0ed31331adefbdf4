// Fuzz target: the parameter-file reader (atmosphere/params.h). One input is
// read the three ways the tools read JSON text: as a parameter file
// (params_from_json), as a fog file (fog_from_json) and as one of the tools'
// own JSON files (check_json_syntax). Besides the sanitizers' checks (no
// crash, no leak, no UB, no timeout), the reader's own promises are checked,
// and a broken one aborts so that libFuzzer keeps the input:
//   - an error always has a message;
//   - an accepted parameter file is well-formed JSON (check_json_syntax agrees);
//   - an accepted file's params_to_json reads back, and writes the same text again
//     (the round trip params.h promises).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "atmosphere/params.h"

namespace {

void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz_params: broken promise: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  const atmosphere::Status syntax = atmosphere::check_json_syntax(text, "fuzz.json");
  require(syntax.ok() || !syntax.message().empty(), "check_json_syntax error without a message");

  const atmosphere::Result<atmosphere::AtmosphereParams> params =
      atmosphere::params_from_json(text, "fuzz.json");
  if (!params) {
    require(!params.message().empty(), "params_from_json error without a message");
  } else {
    require(syntax.ok(), "params_from_json accepted text check_json_syntax rejects");
    const std::string written = atmosphere::params_to_json(*params);
    const atmosphere::Result<atmosphere::AtmosphereParams> again =
        atmosphere::params_from_json(written, "round trip");
    if (!again) std::fprintf(stderr, "%s\n", again.message().c_str());
    require(again.ok(), "params_to_json wrote a file params_from_json rejects");
    require(atmosphere::params_to_json(*again) == written,
            "params_to_json -> params_from_json -> params_to_json changed the text");
  }

  const atmosphere::Result<atmosphere::FogParams> fog = atmosphere::fog_from_json(text, "fog");
  require(fog.ok() || !fog.message().empty(), "fog_from_json error without a message");
  return 0;
}
