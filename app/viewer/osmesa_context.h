#pragma once
// A headless OpenGL core context from OSMesa (llvmpipe), made current on a
// small client buffer; drawing goes to framebuffer objects (frame_target.h).
// The GL functions are then loaded with glad through OSMesaGetProcAddress.
// Works without any display server.

#include <memory>
#include <string>

namespace voussoir::viewer {

class OsmesaContext {
 public:
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  // Creates a core context (3.3 or newer; never forward-compatible), makes it
  // current and loads GL through glad. Returns false and sets error_message().
  bool create();
  const std::string& error_message() const { return error_; }

 private:
  void* context_ = nullptr;
  std::unique_ptr<unsigned char[]> buffer_;
  std::string error_;
};

}  // namespace voussoir::viewer
