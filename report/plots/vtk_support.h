// Internal: the VTK pieces every plot shares. Render windows drawing into the current
// OffscreenContext, read-back and PNG writing, and VTK error messages turned into exceptions.
#pragma once

#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkRenderWindow;

namespace roadcalib::plots::internal {

// A window of the given size rendering into the context current on this thread
// (SetOwnContext(0), SetIsCurrent(true), SetReadyForRendering(true),
// InitializeFromCurrentContext()).
vtkSmartPointer<vtkGenericOpenGLRenderWindow> NewRenderWindow(int width, int height);

// The last rendered frame as RGB (vtkWindowToImageFilter with ShouldRerenderOff()).
vtkSmartPointer<vtkImageData> ReadBack(vtkRenderWindow* window);

// Writes RGB image data as PNG with vtkPNGWriter; throws std::runtime_error naming the file.
void WritePng(vtkImageData* image, const std::filesystem::path& png);

// While alive, VTK's error and warning messages are collected instead of printed (process-wide).
class VtkMessageCapture {
 public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  // Throws std::runtime_error listing VTK's errors, if any, prefixed by `what`.
  void ThrowIfErrors(const std::string& what) const;

 private:
  struct State;
  State* state_;
};

}  // namespace roadcalib::plots::internal
