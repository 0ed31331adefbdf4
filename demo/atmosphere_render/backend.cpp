// The backend registry: a function-local static, so registrations from other
// translation units' static initialisers are safe in any order.
#include "backend.h"

#include <algorithm>
#include <utility>

namespace atmosphere_render {
namespace {

std::vector<BackendInfo>& registry() {
  static std::vector<BackendInfo> backends;
  return backends;
}

}  // namespace

BackendRegistration::BackendRegistration(std::string name, std::string description, int priority,
                                         std::function<std::unique_ptr<Backend>()> create) {
  registry().push_back(
      BackendInfo{std::move(name), std::move(description), priority, std::move(create)});
}

std::vector<BackendInfo> registered_backends() {
  std::vector<BackendInfo> backends = registry();
  std::sort(backends.begin(), backends.end(), [](const BackendInfo& a, const BackendInfo& b) {
    return a.priority != b.priority ? a.priority > b.priority : a.name < b.name;
  });
  return backends;
}

std::string default_backend_name() {
  const std::vector<BackendInfo> backends = registered_backends();
  return backends.empty() ? std::string() : backends.front().name;
}

}  // namespace atmosphere_render
