#include "app/viewer/block_export.h"

#include <map>

#include "app/viewer/mesh_files.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::viewer {
namespace {

// Block b's OBJ object; `first` is the 1-based index of its first vertex in the file.
void append_obj_block(const BlockGeometry& blocks, int b, std::string& out, int& first) {
  const auto& block = blocks.blocks[b];
  out += "o " + block_name(b) + "\n";
  std::map<int, int> local;
  for (int p : block.corners) {
    local[p] = first + static_cast<int>(local.size());
    out += "v " + exact_number(blocks.points(p, 0)) + " " + exact_number(blocks.points(p, 1)) + " " +
           exact_number(blocks.points(p, 2)) + "\n";
  }
  for (const auto& face : block.faces) {
    out += "f";
    for (int p : face) out += " " + std::to_string(local[p]);
    out += "\n";
  }
  first += static_cast<int>(local.size());
}

}  // namespace

std::string block_stl(const BlockGeometry& blocks, int b) {
  const int first = b >= 0 ? b : 0, last = b >= 0 ? b + 1 : blocks.num_blocks();
  Eigen::Index count = 0;
  for (int k = first; k < last; ++k) count += blocks.blocks[k].triangles.rows();
  Eigen::MatrixX3i triangles(count, 3);
  count = 0;
  for (int k = first; k < last; ++k) {
    triangles.middleRows(count, blocks.blocks[k].triangles.rows()) = blocks.blocks[k].triangles;
    count += blocks.blocks[k].triangles.rows();
  }
  return binary_stl("Voussoir " + (b >= 0 ? block_name(b) : std::string("block assembly")) + " (binary STL)",
                    blocks.points, triangles);
}

std::string block_obj(const BlockGeometry& blocks, int b) {
  std::string out = "# Voussoir " + (b >= 0 ? block_name(b) : std::string("block assembly")) +
                    ": outward polygons, scene coordinates (z up)\n";
  int first = 1;
  for (int k = b >= 0 ? b : 0; k < (b >= 0 ? b + 1 : blocks.num_blocks()); ++k) append_obj_block(blocks, k, out, first);
  return out;
}

std::string block_table_csv(const BlockGeometry& blocks) {
  std::string out = "block,volume,mass,support,centroid_x,centroid_y,centroid_z,neighbours\n";
  for (int b = 0; b < blocks.num_blocks(); ++b) {
    const auto& block = blocks.blocks[b];
    out += block_name(b) + "," + exact_number(block.volume) + "," + exact_number(block.mass) + "," +
           (block.support ? "true" : "false");
    for (int k = 0; k < 3; ++k) out += "," + exact_number(block.centroid[k]);
    out += ",";
    for (size_t n = 0; n < block.neighbours.size(); ++n) out += (n ? " " : "") + block_name(block.neighbours[n]);
    out += "\n";
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> block_export_files(const BlockGeometry& blocks,
                                                                    BlockFileFormat format,
                                                                    const std::string& output,
                                                                    const std::string& source) {
  if (blocks.empty())
    throw InputError(source, "blocks", "the scene has no blocks to export as STL or OBJ",
                     "cut them first with `voussoir blocks`, or export the views as .glb");
  for (int b = 0; b < blocks.num_blocks(); ++b) {
    const std::string problem = closed_surface_problem(blocks.blocks[b].faces);
    if (!problem.empty())
      throw InputError(source, "blocks.blocks[" + std::to_string(b) + "] (" + block_name(b) + ")",
                       "its faces do not bound a closed solid: " + problem,
                       "cut the blocks again with `voussoir blocks`");
  }
  const std::string extension = format == BlockFileFormat::Stl ? ".stl" : ".obj";
  const std::string stem = output.size() > extension.size() &&
                                   output.compare(output.size() - extension.size(), extension.size(), extension) == 0
                               ? output.substr(0, output.size() - extension.size())
                               : output;
  auto bytes = [&](int b) { return format == BlockFileFormat::Stl ? block_stl(blocks, b) : block_obj(blocks, b); };
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(stem + extension, bytes(-1));
  for (int b = 0; b < blocks.num_blocks(); ++b) files.emplace_back(stem + "_" + block_name(b) + extension, bytes(b));
  files.emplace_back(stem + "_blocks.csv", block_table_csv(blocks));
  return files;
}

std::vector<std::string> write_block_files(const BlockGeometry& blocks, BlockFileFormat format,
                                           const std::string& output, const std::string& source) {
  const auto files = block_export_files(blocks, format, output, source);
  std::vector<std::string> written;
  for (const auto& [path, data] : files) {
    write_file_atomically(path, data);
    written.push_back(path);
  }
  return written;
}

}  // namespace voussoir::viewer
