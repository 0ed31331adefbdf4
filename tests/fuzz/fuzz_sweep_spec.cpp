// Fuzz target: the sweep spec parser (demo/atmosphere_render/sweep_spec.h, the
// spec of `atmosphere-render sweep`), with the tool's real backends (their
// check_options is part of checking every point; none is rendered). The input
// is written to a spec file in a private temporary directory and read with
// load_sweep_spec, as the tool reads it. Besides the sanitizers' checks, the
// parser's own promises are checked, and a broken one aborts:
//   - an error always has a message;
//   - an accepted spec has at least one point, each point's atmosphere index is
//     valid, and the render order is a permutation of the points.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "backend.h"
#include "sweep_spec.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_render::Backend;
using atmosphere_render::BackendInfo;

void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz_sweep_spec: broken promise: %s\n", what);
  std::abort();
}

// One directory per process, removed at exit.
class SpecDirectory {
 public:
  SpecDirectory() {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    require(!ec, "no temporary directory");
    for (int attempt = 0; attempt < 100 && path_.empty(); ++attempt) {
      const fs::path candidate = base / ("atmosphere-fuzz-sweep-" + std::to_string(::getpid()) +
                                         "-" + std::to_string(attempt));
      if (fs::create_directory(candidate, ec)) path_ = candidate;
    }
    require(!path_.empty(), "cannot create a temporary directory");
  }
  ~SpecDirectory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string spec_path() const { return (path_ / "spec.json").string(); }

 private:
  fs::path path_;
};

struct Backends {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<Backend>> backends;
  Backend* find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return backends[i].get();
    }
    return nullptr;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const SpecDirectory directory;
  static const Backends backends = [] {
    Backends b;
    for (const BackendInfo& info : atmosphere_render::registered_backends()) {
      b.names.push_back(info.name);
      b.backends.push_back(info.create());
    }
    return b;
  }();

  const std::string path = directory.spec_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    require(static_cast<bool>(out), "cannot write the spec file");
  }
  const auto spec = atmosphere_render::load_sweep_spec(
      path, [](const std::string& name) { return backends.find(name); }, backends.names);
  if (!spec) {
    require(!spec.message().empty(), "load_sweep_spec error without a message");
    return 0;
  }
  require(!spec->points.empty(), "an accepted spec without points");
  require(spec->render_order.size() == spec->points.size(), "render order is not every point");
  std::vector<bool> seen(spec->points.size(), false);
  for (std::size_t p : spec->render_order) {
    require(p < seen.size() && !seen[p], "render order is not a permutation");
    seen[p] = true;
  }
  for (const auto& point : spec->points) {
    require(point.atmosphere < spec->atmospheres.size(), "a point's atmosphere index is invalid");
  }
  return 0;
}
