// Figure files drawn with OpenCV: photographs as JPEG, charts and masks as PNG.
//
// A camera image with drawings over it (an overlay, the vanishing lines, the road mask, the QA
// renders) is a photograph: as JPEG it is a tenth of its PNG, which keeps a report folder light.
// A chart (v-disparity) or anything read back by pixel value stays lossless.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

namespace roadcalib {

inline constexpr int kPhotoJpegQuality = 80;

// STEM.jpg: the file name of a photograph.
std::string PhotoName(const std::string& stem);

// Writes `image` to `file`, as JPEG of kPhotoJpegQuality when its name ends in .jpg, else in the
// format its extension names. Throws InputError naming the file when it cannot be written.
void SaveFigure(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace roadcalib
