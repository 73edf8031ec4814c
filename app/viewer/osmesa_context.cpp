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
#include <dlfcn.h>

namespace voussoir::viewer {
namespace {
constexpr int kBufferSide = 16;  // the real picture lives in FBOs

// OSMesa is opened on first use, not linked: with its llvmpipe (LLVM, z3,
// ICU) it is most of the executable's start-up, 20 ms of CPU in every
// command that never renders (docs/compas.md).
struct OsmesaLibrary {
  void* handle = nullptr;
  std::string error;
  decltype(&OSMesaCreateContextAttribs) create_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;

  OsmesaLibrary() {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((handle = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!handle) {
      const char* why = dlerror();
      error = std::string("could not load libOSMesa.so.8 (") + (why ? why : "unknown") +
              "): install libosmesa6 (scripts/install-deps.sh)";
      return;
    }
    create_context = reinterpret_cast<decltype(create_context)>(dlsym(handle, "OSMesaCreateContextAttribs"));
    make_current = reinterpret_cast<decltype(make_current)>(dlsym(handle, "OSMesaMakeCurrent"));
    get_proc_address = reinterpret_cast<decltype(get_proc_address)>(dlsym(handle, "OSMesaGetProcAddress"));
    destroy_context = reinterpret_cast<decltype(destroy_context)>(dlsym(handle, "OSMesaDestroyContext"));
    if (!create_context || !make_current || !get_proc_address || !destroy_context)
      error = "libOSMesa.so.8 lacks OSMesaCreateContextAttribs, OSMesaMakeCurrent, OSMesaGetProcAddress or "
              "OSMesaDestroyContext (Mesa 11.2 or newer is needed)";
  }
};

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library;  // kept open: glad's pointers live as long as the process
  return library;
}

GLADapiproc load_osmesa(const char* name) { return reinterpret_cast<GLADapiproc>(osmesa().get_proc_address(name)); }
}  // namespace

OsmesaContext::OsmesaContext() = default;

OsmesaContext::~OsmesaContext() {
  if (context_) osmesa().destroy_context(static_cast<OSMesaContext>(context_));
}

bool OsmesaContext::create() {
  const OsmesaLibrary& library = osmesa();
  if (!library.error.empty()) {
    error_ = library.error;
    return false;
  }
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = library.create_context(attributes, nullptr);
  if (!context) {
    error_ = "OSMesa could not create an OpenGL 3.3 core context";
    return false;
  }
  context_ = context;
  buffer_.reset(new unsigned char[kBufferSide * kBufferSide * 4]);
  if (!library.make_current(context, buffer_.get(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide)) {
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
