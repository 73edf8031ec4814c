#pragma once
// GLSL sources of shaders/*.glsl. They are embedded in the executable at
// build time (app/viewer/viewer.cmake), so an installed or moved binary
// works; a file of the same name in $VOUSSOIR_SHADER_DIR, or in the source
// tree's shaders/ folder when it still exists, is read first (live editing).

#include <string>
#include <vector>

namespace voussoir::viewer {

struct EmbeddedShader {
  const char* name;    // file name, e.g. "mesh.vert.glsl"
  const char* source;
};

// Generated at build time.
const std::vector<EmbeddedShader>& embedded_shaders();

// The source of shader `name`; throws std::runtime_error when unknown.
std::string shader_source(const std::string& name);

}  // namespace voussoir::viewer
