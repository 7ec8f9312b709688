// Internal: the VTK pieces every plot shares. Render windows drawing into the current
// OffscreenContext, read-back and PNG writing, and VTK error messages turned into exceptions.
#pragma once

#include <vtkSmartPointer.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

class vtkAxis;
class vtkChartXY;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkRenderWindow;
class vtkTable;

namespace roadcalib::plots {
class OffscreenContext;
}

namespace roadcalib::plots::internal {

// A window of the given size rendering into the context current on this thread
// (SetOwnContext(0), SetIsCurrent(true), SetReadyForRendering(true),
// InitializeFromCurrentContext()).
vtkSmartPointer<vtkGenericOpenGLRenderWindow> NewRenderWindow(int width, int height);

// The last rendered frame as RGB (vtkWindowToImageFilter with ShouldRerenderOff()).
vtkSmartPointer<vtkImageData> ReadBack(vtkRenderWindow* window);

// Writes RGB image data as PNG with vtkPNGWriter; throws std::runtime_error naming the file.
void WritePng(vtkImageData* image, const std::filesystem::path& png);
// As JPEG of `jpeg_quality` (vtkJPEGWriter) when the name ends in .jpg, else as PNG.
void WriteImage(vtkImageData* image, const std::filesystem::path& file, int jpeg_quality);

// A two-column table ("x", "y") for a chart plot; x and y have the same size.
vtkSmartPointer<vtkTable> XYTable(const std::vector<double>& x, const std::vector<double>& y);

// An empty 2D chart on a white view in a new window, in the house style: a bold title, light
// grid lines, fonts scaled with the plot's size relative to 640x420 (within 0.8-2x).
struct ChartCanvas {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkContextView> view;
  vtkSmartPointer<vtkChartXY> chart;
  double font_scale = 1.0;
};
ChartCanvas NewChartCanvas(int width, int height, const std::string& title,
                           const std::string& x_label, const std::string& y_label, bool log_y);

// Renders the canvas and reads it back as RGB. VTK 9.1 transforms the data for a log axis only
// once the axis has found the log scale active, which happens during the first render: a log
// chart needs a second one (about 10 ms).
vtkSmartPointer<vtkImageData> RenderChartCanvas(ChartCanvas& canvas, bool log_y);

// Binds `context` at width x height, collects VTK's messages, writes what `render` draws to
// `png`, and throws std::runtime_error prefixed by `what` if VTK reported errors.
void RenderToPng(OffscreenContext& context, int width, int height, const std::string& what,
                 const std::function<vtkSmartPointer<vtkImageData>()>& render,
                 const std::filesystem::path& png);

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
