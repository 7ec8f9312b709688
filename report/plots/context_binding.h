// Internal: the OSMesa context behind OffscreenContext, and the binding that makes it current on
// the calling thread for one plot (with a colour buffer of at least the plot's size).
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "report/plots/offscreen_context.h"

struct osmesa_context;

namespace roadcalib::plots {

class OffscreenContext::Impl {
 public:
  Impl();
  ~Impl();

  osmesa_context* context = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, what OSMesa renders the default framebuffer into
  int buffer_width = 0;
  int buffer_height = 0;
  int max_side = 0;
  std::string gl_version;
  std::string gl_renderer;
  std::mutex mutex;  // one plot at a time per context

  // Makes the context current on this thread with a buffer of at least width x height.
  void MakeCurrent(int width, int height);
  void Release();
};

namespace internal {

// Holds the context current on this thread for its lifetime; every VTK object of a plot must be
// destroyed before it is (they free GL resources on destruction).
class ContextBinding {
 public:
  ContextBinding(OffscreenContext& context, int width, int height);
  ~ContextBinding();
  ContextBinding(const ContextBinding&) = delete;
  ContextBinding& operator=(const ContextBinding&) = delete;

 private:
  OffscreenContext::Impl& impl_;
  std::lock_guard<std::mutex> lock_;
};

}  // namespace internal
}  // namespace roadcalib::plots
