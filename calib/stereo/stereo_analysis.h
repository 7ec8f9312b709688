// Stereo analysis of a drive's images and the choice of the informative ones (the paper's
// section IV-A): the entry points the calibrator and the report use.
//
// Recipe per image (AnalyseStereoPair):
//   1. disparity D(p_uv) with SGBM, the calibrated camera as reference      (disparity.h)
//   2. v-disparity, road profile pi by RANSAC, road mask, horizon row       (road_profile.h)
//   3. LSD segments on the road mask; vanishing point by voting (eq. 4-6)   (vanishing_point.h)
//   4. utility U_I (eq. 7)                                                  (image_selection.h)
//   5. road plane M = (n, d) from the road mask's disparity (RANSAC)        (road_plane.h)
//      refined on the pair's intensities                                   (photometric_plane.h)
// SelectImages runs it over the frames and chooses the K best.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "calib/io/drive.h"
#include "calib/stereo/disparity.h"
#include "calib/stereo/image_selection.h"
#include "calib/stereo/photometric_plane.h"
#include "calib/stereo/road_plane.h"
#include "calib/stereo/road_profile.h"
#include "calib/stereo/vanishing_point.h"
#include "render/common/progress.h"

namespace roadcalib {

struct StereoAnalysisOptions {
  DisparityOptions disparity;
  RoadProfileOptions road;
  SegmentOptions segments;
  VanishingPointOptions vanishing;
  UtilityOptions utility;
  RoadPlaneOptions plane;
  PhotometricPlaneOptions photometric_plane;
  bool fit_plane = true;  // step 5 (only the selected images need it; it is cheap)
  bool Check() const;
};

struct StereoTimings {  // milliseconds of wall time per step
  double load_ms = 0.0;
  double disparity_ms = 0.0;
  double road_ms = 0.0;      // v-disparity, profile, mask
  double segments_ms = 0.0;  // LSD
  double voting_ms = 0.0;    // vanishing point and utility
  double plane_ms = 0.0;
  double total_ms = 0.0;
};

// The analysis of one stereo pair: what the calibrator needs and the report shows.
struct ImageAnalysis {
  int frame_index = 0;
  double timestamp_s = 0.0;
  double distance_m = -1.0;  // along the drive's path at the image time; < 0 when unknown

  bool road_found = false;
  RoadProfile profile;          // pi, with the horizon row
  double road_fraction = 0.0;   // of the image's pixels on the road mask
  std::vector<LineSegment> segments;  // \hat{L}_{S_L}: LSD segments on the road
  VanishingPoint vanishing;     // p_van, U_van, voting lines, R_van
  double utility = 0.0;         // U_I, eq. 7
  bool few_markings = true;     // fewer voting lines than UtilityOptions::min_voting_lines
  RoadPlane plane;              // M in frame `cam`
  StereoTimings timings;
  std::string message;          // what went wrong or is weak, for the report; empty when fine

  // Road, vanishing point and a positive utility: the image can be selected.
  bool IsUsable() const { return road_found && vanishing.found && utility > 0.0; }
};

// The intermediate images, for diagnostics (kept only on request: they are large).
struct StereoImages {
  cv::Mat image;        // the calibrated camera's grey image
  cv::Mat disparity;    // CV_32F, see ComputeDisparity
  cv::Mat v_disparity;  // CV_32S, see ComputeVDisparity
  cv::Mat road_mask;    // CV_8U, 255 on road
  cv::Mat partner;      // the partner camera's grey image
};

// Steps 1-5 on images already loaded (no I/O). Throws std::invalid_argument for options that
// fail Check() or images that are not 8-bit grey of the rig's size; a pair without road gives a
// result with road_found false and a message.
ImageAnalysis AnalyseStereoPair(const cv::Mat& image, const cv::Mat& partner,
                                const StereoRig& rig, const StereoAnalysisOptions& options,
                                StereoImages* images = nullptr);

// Loads the frame's two images (InputError naming the file when one is missing or of the wrong
// size) and analyses them; fills frame_index, timestamp_s and distance_m.
ImageAnalysis AnalyseImage(const Drive& drive, const StereoFrame& frame,
                           const StereoAnalysisOptions& options, StereoImages* images = nullptr);

struct SelectionOptions {
  StereoAnalysisOptions analysis;
  ChoiceOptions choice;
  int frame_step = 1;  // analyse every n-th frame of the drive
  bool Check() const;
};

struct ImageSelection {
  std::vector<ImageAnalysis> images;  // every analysed frame, in drive order
  std::vector<std::size_t> selected;  // indices into images, highest utility first
  bool random = false;                // chosen at random (ablation)
  bool spacing_relaxed = false;       // see ChoiceOptions
  bool few_markings = false;          // most selected images have too few road markings
  std::string message;                // problems worth showing in the report; empty when fine
  double seconds = 0.0;               // wall time

  bool IsUsable() const { return !selected.empty(); }
};

// Analyses the frames (two at a time), then chooses. A frame whose images cannot be read gets
// the InputError's text as its message and is not usable; when no frame can be read at all,
// throws InputError. Progress stage: "analysing images".
ImageSelection SelectImages(const Drive& drive, const SelectionOptions& options,
                            const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
