// The calibration's objective, the paper's eq. 11: f_sum = k1 f_edge + k2 f_NID + k3 f_plane,
// plus, beyond the paper, k4 f_geometry (stereo's points on the LiDAR map's surface) and
// k5 f_travel (the camera's direction of travel against the odometry's, over the whole drive),
// each image term averaged over the selected images (so that the weights do not depend on how many are
// chosen). Terms can be switched off, and any CostTerm can be added with its weight.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "calib/cost/cost_term.h"
#include "calib/cost/edge_alignment_cost.h"
#include "calib/cost/nid_cost.h"
#include "calib/cost/plane_fitting_cost.h"
#include "calib/cost/geometry_alignment_cost.h"
#include "calib/cost/travel_direction_cost.h"

namespace roadcalib {

struct CostOptions {
  bool use_edge = true;
  bool use_nid = true;
  bool use_plane = true;
  bool use_geometry = true;  // beyond the paper: geometry_alignment_cost.h
  bool use_travel = false;   // beyond the paper: travel_direction_cost.h
  // Default weights, chosen so that edge and NID move f_sum by about 1 per typical misalignment
  // near the optimum: edge in level pixels (about 1 px), NID (about 0.01). The plane term (in
  // metres, Huber) weighs a tenth of that. It constrains only height, pitch and roll, which the
  // image terms already fix well, and the stereo plane of a single image is off by up to 0.4 cm
  // and 0.06 degree on the simulated drive; the calibrator's plane-first stage uses it alone to
  // start. The paper's weights suit its raw forms: CostOptions::Paper(). The geometry term (0..1,
  // a point's truncated squared distance over tau^2) rises by 0.01-0.03 per 10 cm across the
  // road or half a degree of heading on drive 0013 and on the simulated drive, and by 0.1-0.3 per
  // 10 cm in height; at 300 that is about 3-9 and 30-90: it leads where the image terms see
  // nothing (a real road's worn paint), and the image terms still shape its minimum where they do.
  double k_edge = 1.0;
  double k_nid = 100.0;
  double k_plane = 10.0;
  double k_geometry = 300.0;
  // f_travel is in squared degrees. Its floor is the stereo motion's noise (a few tenths of a
  // degree per pair); near its minimum it rises by k_travel * a^2 for a turn of a degrees in pitch
  // or yaw, and the geometry term's V along pitch (about 170 per degree at its weight) leaves the
  // optimum 170 / (2 k_travel) degrees from the travel's own.
  double k_travel = 1000.0;
  EdgeAlignmentOptions edge;
  NidOptions nid;
  PlaneFittingOptions plane;
  GeometryAlignmentOptions geometry;
  TravelDirectionOptions travel;

  static CostOptions Default() { return {}; }
  // The paper's k = (2.0, 500.0, 0.1) with its raw edge sum and signed plane sum, and its three
  // costs only.
  static CostOptions Paper();
  // At least one term on with a weight above 0: something to minimise.
  bool AnyWeightedTerm() const;
  // Weights within 0..kMaxCostWeight, some term weighted, every term's options valid.
  bool Check() const;
};

// A weight far above the others leaves f_sum nothing but that term (and 1e308 overflows).
inline constexpr double kMaxCostWeight = 1e6;

struct TermValue {
  std::string name;
  double value = 0.0;   // mean over images of the unweighted term
  double weight = 0.0;
  int missing = 0;      // images where it had too little overlap (counted at its worst value)
};

struct CostBreakdown {
  double total = 0.0;  // f_sum
  std::vector<TermValue> terms;
  const TermValue* Find(const std::string& name) const;
};

class CostFunction {
 public:
  // road_voxels_world: the plane cost's points; disc_index: the geometry cost's map;
  // travel_pairs: the travel cost's pairs (each needed when its cost is used). All must outlive
  // the function.
  CostFunction(const CostOptions& options, const std::vector<Eigen::Vector3f>& road_voxels_world,
               const DiscIndex* disc_index = nullptr,
               const std::vector<TravelPair>* travel_pairs = nullptr);
  // A further cost, without touching the others.
  void AddTerm(std::unique_ptr<CostTerm> term, double weight);

  // views[i] is the road map rendered into images[i] at the candidate T_cam_vehicle.
  CostBreakdown Evaluate(const std::vector<CostLevelImage>& images,
                         const std::vector<RenderedView>& views,
                         const Eigen::Isometry3d& T_cam_vehicle) const;
  std::size_t size() const { return terms_.size() + (travel_pairs_ != nullptr); }

 private:
  std::vector<std::unique_ptr<CostTerm>> terms_;
  std::vector<double> weights_;
  // The travel cost: one value for the drive, not per image.
  const std::vector<TravelPair>* travel_pairs_ = nullptr;
  double travel_weight_ = 0.0;
  TravelDirectionOptions travel_;
  EdgeAlignmentOptions smoothing_;  // how the render is smoothed for the image terms
};

}  // namespace roadcalib
