#pragma once
// Image files of RGBA pixels (rows top to bottom), PNG or JPEG by the path's
// extension, written atomically through core/scene_io.h's
// write_file_atomically (stb_image_write encodes).

#include <string>
#include <vector>

namespace voussoir::viewer {

enum class ImageFormat { Png, Jpeg };

// The format a path asks for: .png, or .jpg / .jpeg (any case). Throws
// InputError naming the path for any other extension, so that a command can
// refuse before it renders.
ImageFormat image_format_of(const std::string& path);

// Encodes in the path's format (JPEG: quality 92, alpha dropped) and writes.
void write_image(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);

}  // namespace voussoir::viewer
