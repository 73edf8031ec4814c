#include "app/viewer/image_file.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::viewer {

ImageFormat image_format_of(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") return ImageFormat::Png;
  if (extension == ".jpg" || extension == ".jpeg") return ImageFormat::Jpeg;
  throw InputError(path, "", "has no image extension the renderer writes (" +
                                 (extension.empty() ? std::string("none") : extension) + ")",
                   "name the picture .png or .jpg");
}

void write_image(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
  const ImageFormat format = image_format_of(path);
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  const bool encoded = format == ImageFormat::Png
                           ? stbi_write_png_to_func(append, &bytes, width, height, 4, rgba.data(), width * 4)
                           : stbi_write_jpg_to_func(append, &bytes, width, height, 4, rgba.data(), 92);
  if (!encoded) throw std::runtime_error("image encoding failed for " + path);
  write_file_atomically(path, bytes);
}

}  // namespace voussoir::viewer
