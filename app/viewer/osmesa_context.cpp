#include "app/viewer/osmesa_context.h"

// glad first: it defines the GL types and guards out <GL/gl.h>; osmesa.h
// then needs the two calling-convention macros that <GL/gl.h> would define.
#include <glad/gl.h>
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

namespace voussoir::viewer {
namespace {
constexpr int kBufferSide = 16;  // the real picture lives in FBOs
GLADapiproc load_osmesa(const char* name) { return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name)); }
}  // namespace

OsmesaContext::OsmesaContext() = default;

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool OsmesaContext::create() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    error_ = "OSMesa could not create an OpenGL 3.3 core context";
    return false;
  }
  context_ = context;
  buffer_.reset(new unsigned char[kBufferSide * kBufferSide * 4]);
  if (!OSMesaMakeCurrent(context, buffer_.get(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide)) {
    error_ = "OSMesaMakeCurrent failed";
    return false;
  }
  const int version = gladLoadGL(load_osmesa);
  if (!version || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    error_ = "glad could not load OpenGL 3.3 through OSMesa";
    return false;
  }
  return true;
}

}  // namespace voussoir::viewer
