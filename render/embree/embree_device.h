// An Embree device owned by RAII. Embree's types stay in the .cc files: the rest of roadcalib
// sees only this class and the scenes built on it (render/embree/*_scene.h).
#pragma once

#include <memory>
#include <string>

namespace roadcalib {

class EmbreeDevice {
 public:
  // Creates the device (Embree picks the best ISA; `config` is Embree's configuration string).
  // Throws std::runtime_error with Embree's message when it can't start.
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  // The RTCDevice, as an opaque pointer for the scene classes' .cc files.
  void* handle() const;

  // Throws std::runtime_error naming `what` and Embree's last message when the device has
  // recorded an error since the last check. Scene classes call it after building.
  void ThrowIfError(const std::string& what) const;

  struct Impl;  // defined in the .cc, where Embree's error callback fills it

 private:
  std::unique_ptr<Impl> impl_;
};

// Sets flush-to-zero and denormals-are-zero in the calling thread, as Embree recommends for
// every thread that traces rays.
void EnableEmbreeFloatMode();

}  // namespace roadcalib
