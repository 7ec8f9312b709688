// GLEW on OSMesa without an X server (notes/dependencies.md, "VTK into an OSMesa context").
//
// Debian's libGLEW (used by VTK) fetches every GL function through glXGetProcAddressARB, which
// goes through glvnd and hands out do-nothing functions for a context that glvnd did not make
// current, such as OSMesa's. This file defines glXGetProcAddressARB (and glXGetProcAddress) in the
// executable: while an OSMesa context is current, non-glX names are answered by
// OSMesaGetProcAddress; glX* names and every name while no OSMesa context is current go on to the
// real libGLX (dlsym RTLD_NEXT). glewInit is wrapped too: with all functions loaded it still
// returns GLEW_ERROR_NO_GLX_DISPLAY (4), because there is no GLX display; that is mapped to
// GLEW_OK (0) while an OSMesa context is current.
//
// The definitions take effect only if the executable exports them (they must win the global symbol
// lookup over libGLX and libGLEW): roadcalib_enable_offscreen_gl() in report/CMakeLists.txt adds
// LINKER:--export-dynamic-symbol for each. offscreen_context.cc checks that at start-up.
#include "report/plots/gl_interpose.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <atomic>
#include <cstring>

namespace {

using GenericFunction = void (*)();
using GetProcAddressFunction = GenericFunction (*)(const unsigned char*);
using GlewInitFunction = unsigned int (*)();

constexpr unsigned int kGlewOk = 0;
constexpr unsigned int kGlewErrorNoGlxDisplay = 4;

std::atomic<long> names_answered{0};

GenericFunction Lookup(const char* real_name, const unsigned char* name) {
  const char* text = reinterpret_cast<const char*>(name);
  if (text != nullptr && std::strncmp(text, "glX", 3) != 0 &&
      OSMesaGetCurrentContext() != nullptr) {
    names_answered.fetch_add(1, std::memory_order_relaxed);
    return reinterpret_cast<GenericFunction>(OSMesaGetProcAddress(text));
  }
  // The real loader: the next definition after this executable in the lookup order (libGLX).
  void* real = dlsym(RTLD_NEXT, real_name);
  if (real == nullptr) return nullptr;
  return reinterpret_cast<GetProcAddressFunction>(real)(name);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) GenericFunction glXGetProcAddressARB(
    const unsigned char* name) {
  return Lookup("glXGetProcAddressARB", name);
}

__attribute__((visibility("default"))) GenericFunction glXGetProcAddress(
    const unsigned char* name) {
  return Lookup("glXGetProcAddress", name);
}

__attribute__((visibility("default"))) unsigned int glewInit() {
  static const auto real = reinterpret_cast<GlewInitFunction>(dlsym(RTLD_NEXT, "glewInit"));
  if (real == nullptr) return 1;  // GLEW_ERROR_NO_GL_VERSION: libGLEW is not loaded at all
  const unsigned int result = real();
  if (result == kGlewErrorNoGlxDisplay && OSMesaGetCurrentContext() != nullptr) return kGlewOk;
  return result;
}

}  // extern "C"

namespace roadcalib::plots::internal {

bool LoaderInterposed() {
  return dlsym(RTLD_DEFAULT, "glXGetProcAddressARB") ==
         reinterpret_cast<void*>(&glXGetProcAddressARB);
}

bool GlewInitInterposed() {
  return dlsym(RTLD_DEFAULT, "glewInit") == reinterpret_cast<void*>(&glewInit);
}

long LoaderNamesAnswered() { return names_answered.load(std::memory_order_relaxed); }

std::string DiagnoseGlSetup(bool loader_interposed, bool glew_init_interposed,
                            const char* gl_version) {
  std::string problems;
  if (gl_version == nullptr) {
    problems +=
        "glGetString(GL_VERSION) returned NULL in the OSMesa context: libOSMesa must come before "
        "libOpenGL/libGL (and VTK) on the executable's link line, else every plot is black. ";
  }
  if (!loader_interposed || !glew_init_interposed) {
    problems += std::string("the executable does not export the GL loader interposition (") +
                (loader_interposed ? "" : "glXGetProcAddressARB ") +
                (glew_init_interposed ? "" : "glewInit ") +
                "resolve elsewhere), so VTK's GLEW would load do-nothing functions and crash. ";
  }
  if (!problems.empty()) {
    problems +=
        "Fix: call roadcalib_enable_offscreen_gl(<target>) on the executable in CMake "
        "(report/CMakeLists.txt).";
  }
  return problems;
}

}  // namespace roadcalib::plots::internal
