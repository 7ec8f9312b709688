#include "report/figure_file.h"

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "calib/io/input_error.h"

namespace roadcalib {

std::string PhotoName(const std::string& stem) { return stem + ".jpg"; }

void SaveFigure(const std::filesystem::path& file, const cv::Mat& image) {
  std::vector<int> parameters;
  if (file.extension() == ".jpg") parameters = {cv::IMWRITE_JPEG_QUALITY, kPhotoJpegQuality};
  if (!cv::imwrite(file.string(), image, parameters)) {
    throw InputError(file, "could not write the image");
  }
}

}  // namespace roadcalib
