// The verdict rule on hand-made results.
#include "calib/verdict.h"

#include <gtest/gtest.h>

#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

// A converged result whose cost rises on every axis within the sweep.
CalibrationResult Converged() {
  CalibrationResult result;
  result.status = CalibrationResult::Status::kConverged;
  result.T_cam_vehicle = FromXyzRpy((Vector6d() << 0.2, 1.6, -1.7, 0.1, -1.5, 0.2).finished());
  for (int axis = 0; axis < 6; ++axis) {
    CostSweep sweep;
    sweep.axis = axis;
    const double range = axis < 3 ? 0.3 : 3.0 * kDegToRad;
    sweep.offsets = {-range, 0.0, range};
    sweep.total = {2.0, 1.0, 2.0};
    result.sweeps.push_back(sweep);
    result.uncertainty[axis] = axis < 3 ? 0.02 : 0.2 * kDegToRad;
  }
  return result;
}

bool Mentions(const Verdict& verdict, const std::string& part) {
  for (const std::string& reason : verdict.reasons) {
    if (reason.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(Verdict, ConvergedAndConstrainedIsUsable) {
  const CalibrationResult result = Converged();
  const CalibrationOptions defaults;
  const Verdict verdict = JudgeCalibration(result, result.T_cam_vehicle, defaults);
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
  EXPECT_TRUE(Mentions(verdict, "ground truth"));
}

TEST(Verdict, FailedAndNotConvergedFailWithTheirReason) {
  CalibrationResult result = Converged();
  result.status = CalibrationResult::Status::kFailed;
  result.message = "the drive is too short";
  Verdict verdict = JudgeCalibration(result, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kFailed);
  EXPECT_TRUE(Mentions(verdict, "too short"));
  result.status = CalibrationResult::Status::kNotConverged;
  result.message = "the optimiser did not converge (maximum evaluations)";
  verdict = JudgeCalibration(result, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kFailed);
  EXPECT_TRUE(Mentions(verdict, "did not converge"));
}

TEST(Verdict, AnErrorAboveTheToleranceIsDoubtful) {
  const CalibrationResult result = Converged();
  const Vector6d off = (Vector6d() << 0.06, 0, 0, 0, 0, 0).finished();
  const Eigen::Isometry3d truth = FromXyzRpy(ToXyzRpy(result.T_cam_vehicle) + off);
  const Verdict verdict = JudgeCalibration(result, truth, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "error against the ground truth"));
  EXPECT_NE(verdict.next_step.find("at the ground truth"), std::string::npos);
  // Another reason beside it advises first: it says why.
  CalibrationResult flat_x = result;
  flat_x.uncertainty[0] = 0.3;
  const Verdict both = JudgeCalibration(flat_x, truth, std::nullopt);
  EXPECT_NE(both.next_step.find("dash ends"), std::string::npos);
}

TEST(Verdict, AFlatAxisFewMarkingsALargeUncertaintyOrTheBoundsAreDoubtful) {
  CalibrationResult flat = Converged();
  flat.uncertainty[0] = 0.3;  // the sweep's range: never rose
  Verdict verdict = JudgeCalibration(flat, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "flat along x"));

  CalibrationResult wide = Converged();
  wide.uncertainty[5] = 1.5 * kDegToRad;
  verdict = JudgeCalibration(wide, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "uncertainty along yaw"));

  CalibrationResult markings = Converged();
  markings.selection.few_markings = true;
  verdict = JudgeCalibration(markings, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "few road markings"));

  CalibrationResult bounds = Converged();
  CalibrationOptions options;
  bounds.delta[2] = options.minimizer.upper[2];
  verdict = JudgeCalibration(bounds, std::nullopt, options);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "search bounds along z"));
}

TEST(Verdict, WithoutSweepsTheUncertaintyIsANoteNotADoubt) {
  CalibrationResult result = Converged();
  result.sweeps.clear();
  const Verdict verdict = JudgeCalibration(result, std::nullopt, std::nullopt);
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
  ASSERT_EQ(verdict.notes.size(), 1u);
  EXPECT_NE(verdict.notes[0].find("uncertainty is unknown"), std::string::npos);
}

// Two terms on every curve: the edges lowest at the optimum, NID (weight 100) falling towards the
// sweep's end along `nid_axis` by `nid_fall` unweighted.
CalibrationResult WithTerms(int nid_axis, double nid_fall) {
  CalibrationResult result = Converged();
  result.final_costs.terms = {{"edge", 1.0, 1.0}, {"nid", 0.99, 100.0}};
  for (CostSweep& sweep : result.sweeps) {
    sweep.names = {"edge", "nid"};
    const double fall = sweep.axis == nid_axis ? nid_fall : 0.0;
    sweep.terms = {{1.5, 1.0, 1.5}, {0.995, 0.99, 0.99 - fall}};
  }
  return result;
}

TEST(Verdict, ATermLowerAwayFromTheOptimumIsDoubtfulAndNamed) {
  const CalibrationResult result = WithTerms(4, 0.005);  // pitch: NID 0.5 lower at +3 deg
  const Verdict verdict = JudgeCalibration(result, std::nullopt, CalibrationOptions{});
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "the cost terms disagree: nid alone"));
  EXPECT_TRUE(Mentions(verdict, "pitch +3 deg (0.50 lower)"));
  EXPECT_NE(verdict.next_step.find("the map does not look like the image"), std::string::npos);
  const std::vector<TermDisagreement> found = TermDisagreements(result);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].axis, 4);
  EXPECT_NEAR(found[0].drop, 0.5, 1e-9);
}

TEST(Verdict, TermsThatAgreeWithinTheToleranceStayUsable) {
  // NID 0.2 lower at the end of the pitch curve: below the 0.25 that counts.
  const Verdict verdict = JudgeCalibration(WithTerms(4, 0.002), std::nullopt, CalibrationOptions{});
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
  EXPECT_TRUE(Mentions(verdict, "every cost term is lowest at the optimum"));
  EXPECT_TRUE(verdict.next_step.empty());
}

}  // namespace
}  // namespace roadcalib
