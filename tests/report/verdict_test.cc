// The verdict rule on hand-made results.
#include "calib/verdict.h"

#include <gtest/gtest.h>

#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

// Self-checks that all ran and agree within a centimetre.
SelfCheckResults AgreeingChecks() {
  SelfCheckResults checks;
  checks.repeatability.run = true;
  checks.repeatability.starts.resize(3);
  for (StartOutcome& start : checks.repeatability.starts) start.converged = true;
  checks.repeatability.starts[0].kept = true;
  checks.repeatability.converged = 3;
  checks.repeatability.largest_m = 0.005;
  checks.repeatability.largest_deg = 0.02;
  for (ConsistencyCheck* c : {&checks.stereo, &checks.split}) {
    c->run = true;
    c->converged = true;
    c->first = "left";
    c->second = "right";
    c->mismatch_m = 0.01;
    c->mismatch_deg = 0.05;
  }
  return checks;
}

// A converged result whose cost rises on every axis within the sweep, its checks agreeing.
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
  result.checks = AgreeingChecks();
  return result;
}

bool Mentions(const Verdict& verdict, const std::string& part) {
  for (const std::string& reason : verdict.reasons) {
    if (reason.find(part) != std::string::npos) return true;
  }
  return false;
}

VerdictCheck::State StateOf(const Verdict& verdict, const std::string& name) {
  const VerdictCheck* check = verdict.Find(name);
  EXPECT_NE(check, nullptr) << name;
  return check ? check->state : VerdictCheck::State::kNotRun;
}

TEST(Verdict, ConvergedConstrainedAndConsistentIsUsableWithEveryCheckPassed) {
  const Verdict verdict = JudgeCalibration(Converged());
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
  const std::vector<std::string> names = {"search", "markings", "optimum", "observability",
                                          "uncertainty", "terms agree", "repeatability",
                                          "stereo", "split"};
  ASSERT_EQ(verdict.checks.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(verdict.checks[k].name, names[k]);
    EXPECT_EQ(verdict.checks[k].state, VerdictCheck::State::kPassed) << names[k];
  }
  EXPECT_TRUE(verdict.next_step.empty());
  EXPECT_TRUE(Mentions(verdict, "3 starts ended within 0.5 cm"));
}

TEST(Verdict, FailedAndNotConvergedFailWithTheirReason) {
  CalibrationResult result = Converged();
  result.status = CalibrationResult::Status::kFailed;
  result.message = "the drive is too short";
  Verdict verdict = JudgeCalibration(result);
  EXPECT_EQ(verdict.level, Verdict::Level::kFailed);
  EXPECT_TRUE(Mentions(verdict, "too short"));
  EXPECT_EQ(StateOf(verdict, "search"), VerdictCheck::State::kFailed);
  result.status = CalibrationResult::Status::kNotConverged;
  result.message = "the optimiser did not converge (maximum evaluations)";
  verdict = JudgeCalibration(result);
  EXPECT_EQ(verdict.level, Verdict::Level::kFailed);
  EXPECT_TRUE(Mentions(verdict, "did not converge"));
}

TEST(Verdict, WordsTheUncertaintyWithTheCalibrationsOwnSignificantRise) {
  CalibrationOptions options;
  options.sweep.rise = 1.5;
  const Verdict verdict = JudgeCalibration(Converged(), VerdictOptionsFor(options));
  const VerdictCheck* uncertainty = verdict.Find("uncertainty");
  ASSERT_NE(uncertainty, nullptr);
  EXPECT_NE(uncertainty->detail.find("f_sum has risen by 1.5"), std::string::npos) << uncertainty->detail;
  EXPECT_NE(verdict.Find("observability")->detail.find("significant rise (1.5)"), std::string::npos);
  EXPECT_EQ(JudgeCalibration(Converged()).Find("uncertainty")->detail.find("risen by 1.5"),
            std::string::npos);
}

TEST(Verdict, AFlatAxisFewMarkingsOrALargeUncertaintyAreDoubtfulAndNamed) {
  CalibrationResult flat = Converged();
  flat.uncertainty[0] = 0.3;  // the sweep's range: never rose
  Verdict verdict = JudgeCalibration(flat);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "observability"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "flat (poorly constrained) along x"));
  EXPECT_TRUE(Mentions(verdict, "dash ends, stop lines and crossings fix x"));
  EXPECT_NE(verdict.next_step.find("dash ends"), std::string::npos);

  CalibrationResult wide = Converged();
  wide.uncertainty[5] = 1.5 * kDegToRad;
  verdict = JudgeCalibration(wide);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "uncertainty"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "a large uncertainty along yaw 1.500 deg"));
  EXPECT_EQ(StateOf(verdict, "observability"), VerdictCheck::State::kPassed);

  CalibrationResult markings = Converged();
  markings.selection.few_markings = true;
  verdict = JudgeCalibration(markings);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_TRUE(Mentions(verdict, "few road markings"));
}

TEST(Verdict, ACostCurveLowerBesideTheOptimumFailsTheOptimumCheck) {
  CalibrationResult result = Converged();
  result.sweeps[0].offsets = {-0.3, -0.1, 0.0, 0.1, 0.3};
  result.sweeps[0].total = {2.0, 1.5, 1.0, 0.9, 2.0};  // 0.1 lower 0.1 m ahead
  Verdict verdict = JudgeCalibration(result);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "optimum"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "x +0.1 m (0.10 lower)"));
  // Within the bumps' tolerance it passes.
  result.sweeps[0].total[3] = 0.97;
  verdict = JudgeCalibration(result);
  EXPECT_EQ(StateOf(verdict, "optimum"), VerdictCheck::State::kPassed);
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
}

TEST(Verdict, WithoutCostCurvesTheirChecksDoNotRunAndTheVerdictIsNotUsable) {
  CalibrationResult result = Converged();
  result.sweeps.clear();
  const Verdict verdict = JudgeCalibration(result);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  for (const char* name : {"optimum", "observability", "uncertainty", "terms agree"}) {
    EXPECT_EQ(StateOf(verdict, name), VerdictCheck::State::kNotRun) << name;
  }
  EXPECT_TRUE(Mentions(verdict, "uncertainty (not run): not measured"));
  EXPECT_NE(verdict.next_step.find("without --no-sweep"), std::string::npos);
}

TEST(Verdict, StartsThatDisagreeOrDoNotConvergeFailRepeatability) {
  CalibrationResult spread = Converged();
  spread.checks.repeatability.largest_m = 0.03;  // beyond 2 cm
  Verdict verdict = JudgeCalibration(spread);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "repeatability"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "3 starts ended within 3.0 cm"));

  CalibrationResult stuck = Converged();
  stuck.checks.repeatability.starts[2].converged = false;
  stuck.checks.repeatability.converged = 2;
  verdict = JudgeCalibration(stuck);
  EXPECT_EQ(StateOf(verdict, "repeatability"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "1 of 3 starts around the initial guess did not converge"));

  CalibrationResult one = Converged();
  one.checks.repeatability = RepeatabilityCheck{};
  one.checks.repeatability.not_run = "one start only (--starts 1)";
  verdict = JudgeCalibration(one);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "repeatability"), VerdictCheck::State::kNotRun);
  EXPECT_TRUE(Mentions(verdict, "repeatability (not run): one start only"));
}

TEST(Verdict, AStereoPartnerOffTheBaselineOrHalvesThatDisagreeAreDoubtful) {
  CalibrationResult stereo = Converged();
  stereo.checks.stereo.mismatch_m = 0.06;
  Verdict verdict = JudgeCalibration(stereo);
  EXPECT_EQ(verdict.level, Verdict::Level::kDoubtful);
  EXPECT_EQ(StateOf(verdict, "stereo"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "right lies 6.0 cm and 0.050 deg from where the baseline puts it"));
  EXPECT_NE(verdict.next_step.find("the two cameras disagree"), std::string::npos);

  CalibrationResult split = Converged();
  split.checks.split.mismatch_deg = 0.4;
  verdict = JudgeCalibration(split);
  EXPECT_EQ(StateOf(verdict, "split"), VerdictCheck::State::kFailed);
  EXPECT_EQ(StateOf(verdict, "stereo"), VerdictCheck::State::kPassed);

  CalibrationResult partner_failed = Converged();
  partner_failed.checks.stereo.converged = false;
  partner_failed.checks.stereo.message = "right did not converge: the optimum lies on the bounds";
  verdict = JudgeCalibration(partner_failed);
  EXPECT_EQ(StateOf(verdict, "stereo"), VerdictCheck::State::kFailed);
  EXPECT_TRUE(Mentions(verdict, "right did not converge"));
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
  const Verdict verdict = JudgeCalibration(result);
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
  const Verdict verdict = JudgeCalibration(WithTerms(4, 0.002));
  EXPECT_EQ(verdict.level, Verdict::Level::kUsable);
  EXPECT_TRUE(Mentions(verdict, "every cost term is lowest at the optimum"));
  EXPECT_TRUE(verdict.next_step.empty());
}

}  // namespace
}  // namespace roadcalib
