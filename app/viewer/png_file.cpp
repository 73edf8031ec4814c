#include "app/viewer/png_file.h"

#include <stb_image_write.h>

#include <stdexcept>

#include "core/scene_io.h"

namespace voussoir::viewer {

void write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &bytes, width, height, 4, rgba.data(), width * 4))
    throw std::runtime_error("PNG encoding failed for " + path);
  write_file_atomically(path, bytes);
}

}  // namespace voussoir::viewer
