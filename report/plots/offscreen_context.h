// An OpenGL context with no window and no X server (Mesa's OSMesa, software llvmpipe) that the
// VTK plots of the report render into. One context serves every plot of a process; the plotting
// functions use OffscreenContext::Shared() unless given one.
//
// Start-up turns the two silent failure modes of VTK on OSMesa (notes/dependencies.md) into
// exceptions: GL_VERSION is NULL (libOSMesa came after libOpenGL on the link line: all-black
// images), or the executable does not export the GL loader interposition of gl_interpose.cc
// (GLEW would load do-nothing functions: crash). Both are fixed by calling the CMake function
// roadcalib_enable_offscreen_gl(<executable>) (report/CMakeLists.txt).
#pragma once

#include <memory>
#include <string>

namespace roadcalib::plots {

class OffscreenContext {
 public:
  // Creates the context (about 40 ms) and checks it; throws std::runtime_error with what to fix.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // The process-wide context, created on first use (thread-safe); lives until exit.
  static OffscreenContext& Shared();

  const std::string& GlVersion() const;   // e.g. "4.5 (Core Profile) Mesa 22.3.6"
  const std::string& GlRenderer() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  // How many GL function names the interposed loader has answered through OSMesa so far in this
  // process (all contexts): above zero once VTK has initialised GLEW in a plot.
  static long LoaderNamesAnswered();

  // The largest image side in pixels this context can render (GL_MAX_VIEWPORT_DIMS, capped).
  int MaxImageSide() const;

  class Impl;  // defined in report/plots/context_binding.h, used by the plotting code only
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadcalib::plots
