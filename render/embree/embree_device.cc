#include "render/embree/embree_device.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <mutex>
#include <stdexcept>

namespace roadcalib {

struct EmbreeDevice::Impl {
  RTCDevice device = nullptr;
  mutable std::mutex mutex;
  mutable std::string last_error;  // set by Embree's error callback, read by ThrowIfError
};

namespace {

const char* ErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

// Embree calls this from inside its API; throwing through C code is undefined, so the message
// is recorded and turned into an exception by ThrowIfError.
void RecordError(void* user, RTCError code, const char* message) {
  auto* impl = static_cast<EmbreeDevice::Impl*>(user);
  std::lock_guard<std::mutex> lock(impl->mutex);
  impl->last_error = std::string(ErrorName(code)) + (message ? std::string(": ") + message : "");
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!impl_->device) {
    throw std::runtime_error(std::string("Embree device could not start: ") +
                             ErrorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(impl_->device, RecordError, impl_.get());
}

EmbreeDevice::~EmbreeDevice() {
  if (impl_ && impl_->device) rtcReleaseDevice(impl_->device);
}

void* EmbreeDevice::handle() const { return impl_->device; }

void EmbreeDevice::ThrowIfError(const std::string& what) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const RTCError code = rtcGetDeviceError(impl_->device);
  if (code == RTC_ERROR_NONE && impl_->last_error.empty()) return;
  std::string message = impl_->last_error.empty() ? ErrorName(code) : impl_->last_error;
  impl_->last_error.clear();
  throw std::runtime_error(what + ": Embree " + message);
}

void EnableEmbreeFloatMode() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace roadcalib
