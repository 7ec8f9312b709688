#include "report/plots/vtk_support.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>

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

void WritePng(vtkImageData* image, const std::filesystem::path& png) {
  const auto parent = png.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw std::runtime_error("cannot write " + png.string() + ": folder " + parent.string() +
                             " does not exist");
  }
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(png.string().c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::is_regular_file(png) ||
      std::filesystem::file_size(png) == 0) {
    throw std::runtime_error("vtkPNGWriter failed to write " + png.string());
  }
}

}  // namespace roadcalib::plots::internal
