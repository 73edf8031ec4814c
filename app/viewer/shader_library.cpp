#include "app/viewer/shader_library.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace voussoir::viewer {
namespace {

bool read_file(const std::string& path, std::string& text) {
  std::ifstream file(path);
  if (!file) return false;
  std::stringstream buffer;
  buffer << file.rdbuf();
  text = buffer.str();
  return !text.empty();
}

}  // namespace

std::string shader_source(const std::string& name) {
  std::string text;
  if (const char* dir = std::getenv("VOUSSOIR_SHADER_DIR"); dir && *dir && read_file(std::string(dir) + "/" + name, text))
    return text;
#ifdef VOUSSOIR_SHADER_DIR
  if (read_file(std::string(VOUSSOIR_SHADER_DIR) + "/" + name, text)) return text;
#endif
  for (const EmbeddedShader& shader : embedded_shaders())
    if (name == shader.name) return shader.source;
  throw std::runtime_error("shader " + name + " is neither embedded nor in VOUSSOIR_SHADER_DIR");
}

}  // namespace voussoir::viewer
