#include "calib/cost/cost_function.h"

#include <tbb/parallel_for.h>

#include <stdexcept>

namespace roadcalib {

CostOptions CostOptions::Paper() {
  CostOptions options;
  options.k_edge = 2.0;
  options.k_nid = 500.0;
  options.k_plane = 0.1;
  options.edge.normalise = false;
  options.edge.edges = EdgeAlignmentOptions::Edges::kCanny;
  options.plane.form = PlaneFittingOptions::Form::kPaperSignedSum;
  options.use_geometry = false;  // not the paper's
  return options;
}

bool CostOptions::AnyWeightedTerm() const {
  return (use_edge && k_edge > 0) || (use_nid && k_nid > 0) || (use_plane && k_plane > 0) ||
         (use_geometry && k_geometry > 0) || (use_travel && k_travel > 0);
}

bool CostOptions::Check() const {
  for (double k : {k_edge, k_nid, k_plane, k_geometry, k_travel}) {
    if (!(k >= 0 && k <= kMaxCostWeight)) return false;
  }
  return AnyWeightedTerm() && edge.Check() && nid.Check() && plane.Check() && geometry.Check() &&
         travel.Check();
}

const TermValue* CostBreakdown::Find(const std::string& name) const {
  for (const TermValue& term : terms) {
    if (term.name == name) return &term;
  }
  return nullptr;
}

CostFunction::CostFunction(const CostOptions& options,
                           const std::vector<Eigen::Vector3f>& road_voxels_world,
                           const DiscIndex* disc_index,
                           const std::vector<TravelPair>* travel_pairs) {
  if (!options.Check()) throw std::invalid_argument("CostFunction: invalid options");
  smoothing_ = options.edge;
  if (options.use_edge) AddTerm(std::make_unique<EdgeAlignmentCost>(options.edge), options.k_edge);
  if (options.use_nid) AddTerm(std::make_unique<NidCost>(options.nid), options.k_nid);
  if (options.use_plane) {
    AddTerm(std::make_unique<PlaneFittingCost>(road_voxels_world, options.plane), options.k_plane);
  }
  if (options.use_geometry) {
    if (disc_index == nullptr) {
      throw std::invalid_argument("CostFunction: the geometry cost needs the map's disc index");
    }
    AddTerm(std::make_unique<GeometryAlignmentCost>(*disc_index, options.geometry),
            options.k_geometry);
  }
  if (options.use_travel) {
    if (travel_pairs == nullptr) {
      throw std::invalid_argument("CostFunction: the travel cost needs the camera's motions");
    }
    travel_pairs_ = travel_pairs;
    travel_weight_ = options.k_travel;
    travel_ = options.travel;
  }
}

void CostFunction::AddTerm(std::unique_ptr<CostTerm> term, double weight) {
  terms_.push_back(std::move(term));
  weights_.push_back(weight);
}

CostBreakdown CostFunction::Evaluate(const std::vector<CostLevelImage>& images,
                                     const std::vector<RenderedView>& views,
                                     const Eigen::Isometry3d& T_cam_vehicle) const {
  if (images.size() != views.size() || images.empty()) {
    throw std::invalid_argument("CostFunction::Evaluate: one view per image is needed");
  }
  // The images are independent: each thread evaluates every term on its images; the sums are
  // then taken in a fixed order, so the result does not depend on the schedule.
  std::vector<std::vector<std::optional<double>>> values(images.size());
  tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t i) {
    const Eigen::Isometry3d T_cam_world = T_cam_vehicle * images[i].source->T_vehicle_world;
    const cv::Mat smoothed = SmoothedRenderIntensity(views[i], images[i], smoothing_);
    for (const auto& term : terms_) {
      values[i].push_back(
          term->Evaluate(CostInput{images[i], views[i], smoothed, T_cam_vehicle, T_cam_world}));
    }
  });
  CostBreakdown breakdown;
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    TermValue value{terms_[t]->Name(), 0.0, weights_[t], 0};
    for (std::size_t i = 0; i < images.size(); ++i) {
      if (values[i][t]) {
        value.value += *values[i][t];
      } else {
        value.value += terms_[t]->WorstValue(images[i]);
        ++value.missing;
      }
    }
    value.value /= static_cast<double>(images.size());
    breakdown.total += value.weight * value.value;
    breakdown.terms.push_back(value);
  }
  if (travel_pairs_ != nullptr) {
    TermValue value{"travel", TravelDirectionCost(*travel_pairs_, T_cam_vehicle, travel_),
                    travel_weight_, 0};
    breakdown.total += value.weight * value.value;
    breakdown.terms.push_back(value);
  }
  return breakdown;
}

}  // namespace roadcalib
