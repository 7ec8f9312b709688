#include "report/plots/offscreen_context.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>

#include "report/plots/context_binding.h"
#include "report/plots/gl_interpose.h"

namespace roadcalib::plots {
namespace {

constexpr int kMaxSide = 8192;

std::string GlString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

}  // namespace

OffscreenContext::Impl::Impl() {
  // VTK 9.1 needs OpenGL 3.2 core; Mesa answers a 3.3 core request with 4.5 core (llvmpipe).
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw std::runtime_error(
        "OffscreenContext: OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core context "
        "(is libosmesa6 from Mesa >= 17 installed?)");
  }
  try {
    MakeCurrent(64, 64);
  } catch (...) {
    OSMesaDestroyContext(context);
    throw;
  }
  const GLubyte* version = glGetString(GL_VERSION);
  gl_version = GlString(GL_VERSION);
  gl_renderer = GlString(GL_RENDERER);
  GLint dims[2] = {0, 0};
  if (version != nullptr) glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  max_side = std::min({kMaxSide, static_cast<int>(dims[0]), static_cast<int>(dims[1])});
  Release();
  const std::string problem =
      internal::DiagnoseGlSetup(internal::LoaderInterposed(), internal::GlewInitInterposed(),
                                version == nullptr ? nullptr : gl_version.c_str());
  if (!problem.empty()) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("OffscreenContext: " + problem);
  }
}

OffscreenContext::Impl::~Impl() {
  if (OSMesaGetCurrentContext() == context) Release();
  OSMesaDestroyContext(context);
}

void OffscreenContext::Impl::MakeCurrent(int width, int height) {
  if (width > buffer_width || height > buffer_height) {
    buffer_width = std::max(width, buffer_width);
    buffer_height = std::max(height, buffer_height);
    buffer.assign(static_cast<size_t>(buffer_width) * buffer_height * 4, 0);
  }
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, buffer_width, buffer_height)) {
    throw std::runtime_error("OffscreenContext: OSMesaMakeCurrent failed for a " +
                             std::to_string(buffer_width) + "x" + std::to_string(buffer_height) +
                             " buffer");
  }
}

void OffscreenContext::Impl::Release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {}
OffscreenContext::~OffscreenContext() = default;

OffscreenContext& OffscreenContext::Shared() {
  static OffscreenContext shared;  // a failed construction throws and is retried on next use
  return shared;
}

const std::string& OffscreenContext::GlVersion() const { return impl_->gl_version; }
const std::string& OffscreenContext::GlRenderer() const { return impl_->gl_renderer; }
int OffscreenContext::MaxImageSide() const { return impl_->max_side; }
long OffscreenContext::LoaderNamesAnswered() { return internal::LoaderNamesAnswered(); }

namespace internal {

ContextBinding::ContextBinding(OffscreenContext& context, int width, int height)
    : impl_(context.impl()), lock_(impl_.mutex) {
  if (width < 1 || height < 1 || width > impl_.max_side || height > impl_.max_side) {
    throw std::invalid_argument("OffscreenContext: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1.." +
                                std::to_string(impl_.max_side) + " pixels a side");
  }
  impl_.MakeCurrent(width, height);
}

ContextBinding::~ContextBinding() { impl_.Release(); }

}  // namespace internal
}  // namespace roadcalib::plots
