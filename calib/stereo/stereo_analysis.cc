#include "calib/stereo/stereo_analysis.h"

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "calib/io/input_error.h"

namespace roadcalib {

namespace {

class Stopwatch {
 public:
  double LapMs() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

bool StereoAnalysisOptions::Check() const {
  return disparity.Check() && road.Check() && segments.Check() && vanishing.Check() &&
         utility.Check() && plane.Check() && photometric_plane.Check();
}

bool SelectionOptions::Check() const {
  return analysis.Check() && choice.Check() && frame_step >= 1;
}

ImageAnalysis AnalyseStereoPair(const cv::Mat& image, const cv::Mat& partner,
                                const StereoRig& rig, const StereoAnalysisOptions& options,
                                StereoImages* images) {
  if (!options.Check()) throw std::invalid_argument("AnalyseStereoPair: invalid StereoAnalysisOptions");
  const cv::Size size(rig.camera.width, rig.camera.height);
  if (image.size() != size || partner.size() != size) {
    throw std::invalid_argument("AnalyseStereoPair: the images must have the camera's size");
  }
  ImageAnalysis result;
  Stopwatch clock;
  const auto start = std::chrono::steady_clock::now();
  // 1. Disparity, the calibrated camera as reference.
  const cv::Mat disparity =
      ComputeDisparity(image, partner, rig.PartnerIsRight(), options.disparity);
  result.timings.disparity_ms = clock.LapMs();
  // 2. v-disparity, pi, road mask, horizon.
  const cv::Mat v_disparity = ComputeVDisparity(disparity, options.road.max_disparity);
  result.profile = FitRoadProfile(v_disparity, options.road);
  const cv::Mat road_mask = ComputeRoadMask(disparity, result.profile, options.road);
  result.road_fraction = static_cast<double>(cv::countNonZero(road_mask)) / road_mask.total();
  result.road_found = result.profile.found && result.road_fraction >= options.road.min_road_fraction;
  result.timings.road_ms = clock.LapMs();
  if (images) *images = StereoImages{image, disparity, v_disparity, road_mask, partner};
  if (!result.road_found) {
    result.message = !result.profile.message.empty()
                         ? result.profile.message
                         : "no road found: the road mask covers only " +
                               std::to_string(static_cast<int>(100.0 * result.road_fraction)) +
                               " % of the image";
    result.timings.total_ms = clock.LapMs();
    return result;
  }
  // 3. Segments on the road and the vanishing point near the horizon (eq. 4-6).
  result.segments = DetectRoadSegments(image, road_mask, options.segments);
  result.timings.segments_ms = clock.LapMs();
  result.vanishing =
      VoteVanishingPoint(result.segments, result.profile.horizon_v, size, options.vanishing);
  // 4. Utility (eq. 7).
  result.utility = ImageUtility(result.segments, result.vanishing, options.utility);
  result.few_markings = result.vanishing.voting_lines < options.utility.min_voting_lines;
  result.timings.voting_ms = clock.LapMs();
  if (!result.vanishing.found) {
    result.message = "no vanishing point: no road segment points into the voting window";
  } else if (result.few_markings) {
    result.message = "too few road markings (" + std::to_string(result.vanishing.voting_lines) +
                     " lines vote for the vanishing point, " +
                     std::to_string(options.utility.min_voting_lines) + " expected)";
  }
  // 5. The road plane.
  if (options.fit_plane) {
    result.plane = FitRoadPlane(disparity, road_mask, rig, options.plane);
    if (result.plane.found && options.photometric_plane.enabled) {
      result.plane = RefineRoadPlanePhotometric(image, partner, road_mask, rig, result.plane,
                                                options.photometric_plane)
                         .plane;
    }
    if (!result.plane.found && result.message.empty()) result.message = result.plane.message;
  }
  result.timings.plane_ms = clock.LapMs();
  result.timings.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ImageAnalysis AnalyseImage(const Drive& drive, const StereoFrame& frame,
                           const StereoAnalysisOptions& options, StereoImages* images) {
  Stopwatch clock;
  const cv::Mat image = drive.LoadImage(frame, false);
  const cv::Mat partner = drive.LoadImage(frame, true);
  const double load_ms = clock.LapMs();
  ImageAnalysis result = AnalyseStereoPair(image, partner, drive.stereo, options, images);
  result.frame_index = frame.frame_index;
  result.timestamp_s = frame.timestamp_s;
  if (!drive.trajectory.empty() && drive.trajectory.Covers(frame.timestamp_s)) {
    result.distance_m = drive.trajectory.DistanceAtM(frame.timestamp_s);
  }
  result.timings.load_ms = load_ms;
  result.timings.total_ms += load_ms;
  return result;
}

ImageSelection SelectImages(const Drive& drive, const SelectionOptions& options,
                            const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("SelectImages: invalid SelectionOptions");
  const auto start = std::chrono::steady_clock::now();
  std::vector<const StereoFrame*> frames;
  for (std::size_t i = 0; i < drive.frames.size(); i += options.frame_step) {
    frames.push_back(&drive.frames[i]);
  }
  ImageSelection selection;
  selection.images.resize(frames.size());
  std::vector<std::optional<std::string>> errors(frames.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  ReportProgress(progress, "analysing images", 0, frames.size());
  // Frames in parallel: SGBM and LSD are largely serial, so two frames at a time use two cores.
  tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) {
    try {
      selection.images[i] = AnalyseImage(drive, *frames[i], options.analysis);
    } catch (const InputError& error) {
      ImageAnalysis& failed = selection.images[i];
      failed.frame_index = frames[i]->frame_index;
      failed.timestamp_s = frames[i]->timestamp_s;
      failed.message = error.what();
      errors[i] = error.what();
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    ReportProgress(progress, "analysing images", ++done, frames.size());
  });
  std::size_t failures = 0;
  for (const auto& error : errors) failures += error.has_value();
  if (!frames.empty() && failures == frames.size()) {
    throw InputError(drive.source, "no frame's stereo pair could be read; the first: " + *errors[0]);
  }
  std::vector<Candidate> candidates;
  for (const ImageAnalysis& image : selection.images) {
    candidates.push_back({image.utility, image.timestamp_s, image.distance_m, image.IsUsable()});
  }
  const Choice choice = ChooseImages(candidates, options.choice);
  selection.selected = choice.chosen;
  selection.random = options.choice.random;
  selection.spacing_relaxed = choice.spacing_relaxed;
  selection.message = choice.message;
  std::size_t flagged = 0;
  for (std::size_t i : selection.selected) flagged += selection.images[i].few_markings;
  selection.few_markings = !selection.selected.empty() && 2 * flagged > selection.selected.size();
  auto append = [&](const std::string& text) {
    selection.message += (selection.message.empty() ? "" : "; ") + text;
  };
  if (selection.few_markings) {
    append("too few road markings: most selected images show few lines that point at the "
           "vanishing point; the edge and NID costs will be weak");
  }
  if (failures > 0) append(std::to_string(failures) + " frames could not be read");
  selection.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return selection;
}

}  // namespace roadcalib
