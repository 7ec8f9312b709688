#include "calib/optim/minimizer.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace roadcalib {
namespace {

// A bowl with a known optimum and very different curvatures per axis, as the calibration's
// translations and rotations have.
double Bowl(const Vector6d& x) {
  const Vector6d optimum = (Vector6d() << 0.12, -0.2, 0.05, 0.01, -0.03, 0.02).finished();
  const Vector6d curvature = (Vector6d() << 1, 4, 9, 400, 900, 2500).finished();
  return (curvature.array() * (x - optimum).array().square()).sum();
}

// Rosenbrock in 6-D (scaled into the bounds), minimum 0 at x = 0.1 * (1, ..., 1).
double Rosenbrock(const Vector6d& x) {
  const Vector6d y = 10.0 * x;
  double f = 0.0;
  for (int i = 0; i < 5; ++i) f += 100 * std::pow(y[i + 1] - y[i] * y[i], 2) + std::pow(1 - y[i], 2);
  return f;
}

class MinimizerAlgorithms : public testing::TestWithParam<const char*> {};

TEST_P(MinimizerAlgorithms, FindTheBowlsOptimum) {
  MinimizerOptions options;
  options.algorithm = GetParam();
  options.max_evaluations = 3000;
  int calls = 0;
  const MinimizerResult result =
      Minimize(Bowl, Vector6d::Zero(), options, [&](const Evaluation&) { ++calls; });
  const Vector6d optimum = (Vector6d() << 0.12, -0.2, 0.05, 0.01, -0.03, 0.02).finished();
  EXPECT_TRUE(result.converged) << result.termination;
  EXPECT_LT((result.x - optimum).head<3>().cwiseAbs().maxCoeff(), 1e-3) << result.x.transpose();
  EXPECT_LT((result.x - optimum).tail<3>().cwiseAbs().maxCoeff(), 1e-4) << result.x.transpose();
  EXPECT_EQ(calls, result.evaluations);
  EXPECT_EQ(static_cast<int>(result.trace.size()), result.evaluations);
  EXPECT_DOUBLE_EQ(result.value, Bowl(result.x));
}

INSTANTIATE_TEST_SUITE_P(Nlopt, MinimizerAlgorithms,
                         testing::Values("LN_NELDERMEAD", "LN_SBPLX", "LN_BOBYQA"));

TEST(Minimizer, NelderMeadSolvesRosenbrock) {
  MinimizerOptions options;
  options.lower = Vector6d::Constant(-0.3);
  options.upper = Vector6d::Constant(0.3);
  options.initial_step = Vector6d::Constant(0.02);
  options.x_tolerance = Vector6d::Constant(1e-7);
  options.f_tolerance = 0.0;
  options.max_evaluations = 20000;
  const MinimizerResult result = Minimize(Rosenbrock, Vector6d::Constant(-0.05), options);
  EXPECT_LT(result.value, 1e-6);
  EXPECT_LT((result.x - Vector6d::Constant(0.1)).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Minimizer, ParametersWithEqualBoundsStayFixed) {
  MinimizerOptions options;
  for (int axis : {0, 1, 5}) options.lower[axis] = options.upper[axis] = 0.0;
  const MinimizerResult result = Minimize(Bowl, Vector6d::Zero(), options);
  EXPECT_EQ(result.x[0], 0.0);
  EXPECT_EQ(result.x[1], 0.0);
  EXPECT_EQ(result.x[5], 0.0);
  EXPECT_NEAR(result.x[2], 0.05, 1e-3);   // the free ones still reach the optimum
  EXPECT_NEAR(result.x[4], -0.03, 1e-4);
}

TEST(Minimizer, ReportsABudgetThatRanOut) {
  MinimizerOptions options;
  options.max_evaluations = 10;
  const MinimizerResult result = Minimize(Rosenbrock, Vector6d::Zero(), options);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.evaluations, 10);
  EXPECT_NE(result.termination.find("budget"), std::string::npos) << result.termination;
}

TEST(Minimizer, RejectsUnknownAlgorithmsAndStartsOutsideTheBounds) {
  MinimizerOptions options;
  options.algorithm = "LN_NO_SUCH_THING";
  EXPECT_THROW(Minimize(Bowl, Vector6d::Zero(), options), std::invalid_argument);
  EXPECT_THROW(Minimize(Bowl, Vector6d::Constant(5.0), MinimizerOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
