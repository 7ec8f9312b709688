#include "report/plots/vtk_support.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPen.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkJPEGWriter.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/plots/context_binding.h"

namespace roadcalib::plots::internal {
namespace {

// Collects the messages VTK would print.
class CollectingOutputWindow : public vtkOutputWindow {
 public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow)

      void DisplayErrorText(const char* text) override {
    errors.emplace_back(text);
  }
  void DisplayWarningText(const char* text) override { warnings.emplace_back(text); }
  void DisplayGenericWarningText(const char* text) override { warnings.emplace_back(text); }
  void DisplayText(const char* text) override { warnings.emplace_back(text); }
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};
vtkStandardNewMacro(CollectingOutputWindow)

}  // namespace

struct VtkMessageCapture::State {
  vtkSmartPointer<vtkOutputWindow> previous;
  vtkSmartPointer<CollectingOutputWindow> collector;
};

VtkMessageCapture::VtkMessageCapture() : state_(new State) {
  state_->previous = vtkOutputWindow::GetInstance();
  state_->collector = vtkSmartPointer<CollectingOutputWindow>::New();
  vtkOutputWindow::SetInstance(state_->collector);
}

VtkMessageCapture::~VtkMessageCapture() {
  vtkOutputWindow::SetInstance(state_->previous);
  delete state_;
}

void VtkMessageCapture::ThrowIfErrors(const std::string& what) const {
  const auto& errors = state_->collector->errors;
  if (errors.empty()) return;
  std::string message = what + ": VTK reported " + std::to_string(errors.size()) + " error(s):";
  for (const auto& error : errors) message += "\n" + error;
  throw std::runtime_error(message);
}

vtkSmartPointer<vtkGenericOpenGLRenderWindow> NewRenderWindow(int width, int height) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetSize(width, height);
  window->SetOwnContext(0);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetMultiSamples(0);
  window->InitializeFromCurrentContext();
  return window;
}

vtkSmartPointer<vtkImageData> ReadBack(vtkRenderWindow* window) {
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

namespace {

template <typename Writer>
void WriteWith(vtkSmartPointer<Writer> writer, const char* name, vtkImageData* image,
               const std::filesystem::path& file) {
  const auto parent = file.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw std::runtime_error("cannot write " + file.string() + ": folder " + parent.string() +
                             " does not exist");
  }
  writer->SetFileName(file.string().c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::is_regular_file(file) ||
      std::filesystem::file_size(file) == 0) {
    throw std::runtime_error(std::string(name) + " failed to write " + file.string());
  }
}

}  // namespace

void WritePng(vtkImageData* image, const std::filesystem::path& png) {
  WriteWith(vtkSmartPointer<vtkPNGWriter>::New(), "vtkPNGWriter", image, png);
}

void WriteImage(vtkImageData* image, const std::filesystem::path& file, int jpeg_quality) {
  if (file.extension() != ".jpg") {
    WritePng(image, file);
    return;
  }
  auto writer = vtkSmartPointer<vtkJPEGWriter>::New();
  writer->SetQuality(jpeg_quality);
  WriteWith(writer, "vtkJPEGWriter", image, file);
}

namespace {

int ScaledFont(int points, double scale) { return static_cast<int>(std::lround(points * scale)); }

void StyleAxis(vtkAxis* axis, const std::string& title, double scale) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(ScaledFont(15, scale));
  axis->GetTitleProperties()->BoldOff();
  axis->GetLabelProperties()->SetFontSize(ScaledFont(13, scale));
  axis->GetGridPen()->SetColor(225, 225, 225);
}

}  // namespace

vtkSmartPointer<vtkTable> XYTable(const std::vector<double>& x, const std::vector<double>& y) {
  auto table = vtkSmartPointer<vtkTable>::New();
  auto x_column = vtkSmartPointer<vtkDoubleArray>::New();
  x_column->SetName("x");
  auto y_column = vtkSmartPointer<vtkDoubleArray>::New();
  y_column->SetName("y");
  table->AddColumn(x_column);
  table->AddColumn(y_column);
  table->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    table->SetValue(static_cast<vtkIdType>(i), 0, x[i]);
    table->SetValue(static_cast<vtkIdType>(i), 1, y[i]);
  }
  return table;
}

ChartCanvas NewChartCanvas(int width, int height, const std::string& title,
                           const std::string& x_label, const std::string& y_label, bool log_y) {
  ChartCanvas canvas;
  canvas.font_scale = std::clamp(std::min(width / 640.0, height / 420.0), 0.8, 2.0);
  canvas.window = NewRenderWindow(width, height);
  canvas.view = vtkSmartPointer<vtkContextView>::New();
  canvas.view->SetRenderWindow(canvas.window);
  canvas.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  canvas.chart = vtkSmartPointer<vtkChartXY>::New();
  canvas.view->GetScene()->AddItem(canvas.chart);
  canvas.chart->SetTitle(title);
  canvas.chart->GetTitleProperties()->SetFontSize(ScaledFont(17, canvas.font_scale));
  canvas.chart->GetTitleProperties()->BoldOn();
  StyleAxis(canvas.chart->GetAxis(vtkAxis::BOTTOM), x_label, canvas.font_scale);
  StyleAxis(canvas.chart->GetAxis(vtkAxis::LEFT), y_label, canvas.font_scale);
  canvas.chart->GetAxis(vtkAxis::LEFT)->SetLogScale(log_y);
  return canvas;
}

vtkSmartPointer<vtkImageData> RenderChartCanvas(ChartCanvas& canvas, bool log_y) {
  canvas.window->Render();
  if (log_y) canvas.window->Render();
  return ReadBack(canvas.window);
}

void RenderToPng(OffscreenContext& context, int width, int height, const std::string& what,
                 const std::function<vtkSmartPointer<vtkImageData>()>& render,
                 const std::filesystem::path& png) {
  ContextBinding binding(context, width, height);
  VtkMessageCapture messages;
  {
    auto image = render();
    WritePng(image, png);
  }
  messages.ThrowIfErrors(what);
}

}  // namespace roadcalib::plots::internal
