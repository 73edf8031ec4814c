#pragma once
// Block files for fabrication (Panozzo Sec. 6 assemblies), GL-free: each
// block as its own STL or OBJ file, the whole assembly as one more, and a
// CSV table of the blocks. Coordinates are the scene's (z up, scene units).
//
//   STL: binary, the block's outward fan triangles with their unit normals;
//   OBJ: the block's distinct corners and its outward polygons as they are
//        in the scene; the assembly file has one object (o block_NNNN) per block;
//   CSV: block,volume,mass,support,centroid_x,centroid_y,centroid_z,neighbours
//        one row per block, neighbours as block names separated by spaces.

#include <string>
#include <utility>
#include <vector>

#include "app/viewer/block_geometry.h"

namespace voussoir::viewer {

enum class BlockFileFormat { Stl, Obj };

// Binary STL of block b, or of every block when b is -1.
std::string block_stl(const BlockGeometry& blocks, int b);

// OBJ of block b, or of every block (one object each) when b is -1.
std::string block_obj(const BlockGeometry& blocks, int b);

// The CSV table of the blocks (volume, mass and centroid as the scene stores them).
std::string block_table_csv(const BlockGeometry& blocks);

// Every file of an export to `output` (ending in .stl or .obj): `output`
// itself (the assembly), STEM_block_0001.EXT ... beside it, and
// STEM_blocks.csv. Pairs of (path, bytes).
// Throws InputError (source `source`) naming the first block whose surface
// is not closed, or when there are no blocks.
std::vector<std::pair<std::string, std::string>> block_export_files(const BlockGeometry& blocks,
                                                                    BlockFileFormat format,
                                                                    const std::string& output,
                                                                    const std::string& source);

// Builds every file first, then writes each atomically (write_file_atomically):
// bad input writes nothing. Returns the paths written.
std::vector<std::string> write_block_files(const BlockGeometry& blocks, BlockFileFormat format,
                                           const std::string& output, const std::string& source);

}  // namespace voussoir::viewer
