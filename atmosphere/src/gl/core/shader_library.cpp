#include "gl/core/shader_library.h"

#include <utility>

namespace atmosphere::embedded {
struct EmbeddedFile {
  const char* name;
  const char* text;
};
extern const EmbeddedFile kShaderFiles[];
extern const int kShaderFilesCount;
}  // namespace atmosphere::embedded

namespace atmosphere::gl {

const std::map<std::string, std::string>& embedded_shader_files() {
  static const std::map<std::string, std::string> files = [] {
    std::map<std::string, std::string> m;
    for (int i = 0; i < embedded::kShaderFilesCount; ++i) {
      m.emplace(embedded::kShaderFiles[i].name, embedded::kShaderFiles[i].text);
    }
    return m;
  }();
  return files;
}

Result<ShaderSource> embedded_shader(const std::string& name, std::vector<std::string> defines) {
  const auto& files = embedded_shader_files();
  const auto it = files.find(name);
  if (it == files.end()) return Error{"atmosphere: no embedded shader named " + name};
  return ShaderSource{name, it->second, std::move(defines), files};
}

}  // namespace atmosphere::gl
