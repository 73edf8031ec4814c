#pragma once
// PNG files of RGBA pixels (rows top to bottom), written atomically through
// core/scene_io.h's write_file_atomically (stb_image_write encodes).

#include <string>
#include <vector>

namespace voussoir::viewer {

void write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);

}  // namespace voussoir::viewer
