// Each cost has its minimum at the truth on a synthetic view and rises away from it.
#include <gtest/gtest.h>

#include "calib/cost/cost_function.h"
#include "render/geometry/rigid_transform.h"
#include "tests/calib/cost/sim_cost_fixture.h"

namespace roadcalib {
namespace {

const char* kAxes[] = {"x", "y", "z", "roll", "pitch", "yaw"};

// The camera moved on the vehicle by delta (vehicle axes about the camera centre).
Eigen::Isometry3d Moved(const Eigen::Isometry3d& T_cam_vehicle, const Vector6d& delta) {
  Eigen::Isometry3d T_vehicle_cam = T_cam_vehicle.inverse();
  T_vehicle_cam.linear() = RotationFromRpy(delta[3], delta[4], delta[5]) * T_vehicle_cam.linear();
  T_vehicle_cam.translation() += delta.head<3>();
  return T_vehicle_cam.inverse();
}

class CostTerms : public testing::Test {
 protected:
  void SetUp() override {
    scene_ = &test::StraightRoadScene();
    CostLevelOptions level;
    level.scale = 1.0;  // the test drive is at half resolution: this is the default level 0.5
    for (const CostImage& image : scene_->images) {
      levels_.push_back(PrepareCostLevel(image, scene_->drive->stereo.camera, level));
    }
  }
  // The cost function's terms for the camera moved by delta from the truth.
  CostBreakdown At(const CostFunction& f, const Vector6d& delta) const {
    const Eigen::Isometry3d T = Moved(*scene_->drive->ground_truth_T_cam_vehicle, delta);
    std::vector<RenderedView> views;
    for (const CostLevelImage& level : levels_) {
      RenderOptions options;
      options.scale = level.options.scale;
      options.region = level.render_region;
      views.push_back(scene_->raycaster->Render(scene_->drive->stereo.camera,
                                                T * level.source->T_vehicle_world, options));
    }
    return f.Evaluate(levels_, views, T);
  }
  // Expects the named term lowest at the truth along the given axes, at +-step (m, degrees).
  // At most max_missing of the images may lose the term's overlap there (and count its worst).
  void ExpectMinimumAtTruth(const CostOptions& options, const std::string& term,
                            const std::vector<int>& axes, double step_m = 0.1,
                            double step_deg = 1.0, int max_missing = 0) {
    const CostFunction f(options, scene_->road.voxels_world);
    const double truth = At(f, Vector6d::Zero()).Find(term)->value;
    for (int axis : axes) {
      for (double sign : {-1.0, 1.0}) {
        Vector6d delta = Vector6d::Zero();
        delta[axis] = sign * (axis < 3 ? step_m : step_deg * M_PI / 180.0);
        const CostBreakdown off = At(f, delta);
        EXPECT_GT(off.Find(term)->value, truth)
            << term << " along " << kAxes[axis] << (sign > 0 ? "+" : "-");
        EXPECT_LE(off.Find(term)->missing, max_missing)
            << term << " lost the overlap along " << kAxes[axis] << (sign > 0 ? "+" : "-");
      }
    }
  }
  const test::SimRoadScene* scene_ = nullptr;
  std::vector<CostLevelImage> levels_;
};

TEST_F(CostTerms, EdgeAlignmentOnTheSimulatedDriveIsLowestAtTheTruthAcrossTheRoad) {
  // On the simulated drive the map's paint is a trail of single returns and the scene repeats
  // along y (lane lines, the crosswalk's stripes), so the edge cost is noisy near the optimum;
  // across the road (z, roll, pitch, yaw) its broad basin shows at 0.3 m and 3 degrees. The
  // paint returns only about twice what the asphalt does, as on KITTI: seen from 0.3 m higher,
  // one image's render keeps too few of its faint edges under the camera's and counts its worst.
  CostOptions only_edge;
  only_edge.use_nid = only_edge.use_plane = only_edge.use_geometry = false;
  ExpectMinimumAtTruth(only_edge, "edge", {2, 3, 4, 5}, 0.3, 3.0, 1);
}

TEST_F(CostTerms, NidIsLowestAtTheTruth) {
  CostOptions only_nid;
  only_nid.use_edge = only_nid.use_plane = only_nid.use_geometry = false;
  ExpectMinimumAtTruth(only_nid, "nid", {0, 1, 2, 3, 4, 5});
}

TEST_F(CostTerms, NidComparesTheSmoothedRenderWhetherOrNotTheEdgeTermIsOn) {
  // The render is smoothed once for all image terms, so NID does not depend on which other
  // terms are on; as drawn, each pixel one noisy return, the render shares less with the image.
  CostOptions all;
  all.use_geometry = false;  // this scene's images carry no stereo points
  CostOptions only_nid;
  only_nid.use_edge = only_nid.use_plane = only_nid.use_geometry = false;
  CostOptions raw = only_nid;
  raw.nid.smoothed_render = false;
  const auto nid = [&](const CostOptions& options) {
    return At(CostFunction(options, scene_->road.voxels_world), Vector6d::Zero()).Find("nid")->value;
  };
  const double with_edges = nid(all);
  EXPECT_DOUBLE_EQ(nid(only_nid), with_edges);
  EXPECT_GT(std::abs(nid(raw) - with_edges), 1e-4) << "the raw render is not the smoothed one";
}

TEST_F(CostTerms, PlaneFittingIsLowestAtTheTruthAlongTheAxesItObserves) {
  // A road plane constrains height, roll and pitch; sliding along it changes nothing.
  CostOptions only_plane;
  only_plane.use_edge = only_plane.use_nid = only_plane.use_geometry = false;
  ExpectMinimumAtTruth(only_plane, "plane", {2, 3, 4});
}

TEST_F(CostTerms, SumIsLowestAtTheTruth) {
  // The paper's three terms: this scene's images carry no stereo points (the geometry term has
  // its own tests, and the 0013 test checks the whole sum on a real road).
  CostOptions paper_terms;
  paper_terms.use_geometry = false;
  const CostFunction f(paper_terms, scene_->road.voxels_world);
  const double truth = At(f, Vector6d::Zero()).total;
  for (int axis = 0; axis < 6; ++axis) {
    Vector6d delta = Vector6d::Zero();
    delta[axis] = axis < 3 ? 0.1 : 1.0 * M_PI / 180.0;
    EXPECT_GT(At(f, delta).total, truth) << kAxes[axis];
    EXPECT_GT(At(f, -delta).total, truth) << kAxes[axis];
  }
}

TEST(NormalisedInformationDistance, IsZeroForDependentAndOneForIndependentSamples) {
  std::vector<int> a, b, c;
  for (int i = 0; i < 1000; ++i) {
    a.push_back(i % 8);
    b.push_back(7 - i % 8);        // a function of a
    c.push_back((i / 8) % 8);      // independent of a
  }
  EXPECT_NEAR(*NormalisedInformationDistance(a, 8, b, 8), 0.0, 1e-12);
  EXPECT_NEAR(*NormalisedInformationDistance(a, 8, c, 8), 1.0, 1e-2);
  EXPECT_FALSE(NormalisedInformationDistance({}, 8, {}, 8).has_value());
}

TEST(CostFunctionPresets, PaperPresetUsesThePapersWeightsAndRawForms) {
  const CostOptions paper = CostOptions::Paper();
  EXPECT_DOUBLE_EQ(paper.k_edge, 2.0);
  EXPECT_DOUBLE_EQ(paper.k_nid, 500.0);
  EXPECT_DOUBLE_EQ(paper.k_plane, 0.1);
  EXPECT_FALSE(paper.edge.normalise);
  EXPECT_EQ(paper.plane.form, PlaneFittingOptions::Form::kPaperSignedSum);
}

}  // namespace
}  // namespace roadcalib
