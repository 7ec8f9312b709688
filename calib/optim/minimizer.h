// Minimisation of a cost over the 6-D perturbation with NLopt: the paper's downhill simplex
// (Nelder-Mead, eq. 12) by default, any other NLopt algorithm by name. Every evaluation is
// reported through a callback and kept in the result's trace.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

struct MinimizerOptions {
  std::string algorithm = "LN_NELDERMEAD";  // NLopt's name: LN_SBPLX, LN_BOBYQA, GN_DIRECT_L, ...
  // Bounds; a parameter whose bounds are equal stays fixed.
  Vector6d lower = (Vector6d() << -0.6, -0.6, -0.6, -0.105, -0.105, -0.105).finished();  // m, rad
  Vector6d upper = -lower;
  Vector6d initial_step = (Vector6d() << 0.05, 0.05, 0.05, 0.009, 0.009, 0.009).finished();
  // Absolute: 0.5 mm and 0.003 degree, a tenth of the accuracy the calibration aims at (finer
  // steps only chase the renders' pixel noise).
  Vector6d x_tolerance = (Vector6d() << 5e-4, 5e-4, 5e-4, 5e-5, 5e-5, 5e-5).finished();
  double f_tolerance = 1e-6;  // relative
  int max_evaluations = 400;
  bool Check() const;
};

struct Evaluation {
  int index = 0;  // 1-based, over the whole minimisation
  Vector6d x;
  double value = 0.0;
};

using EvaluationCallback = std::function<void(const Evaluation&)>;

struct MinimizerResult {
  Vector6d x = Vector6d::Zero();
  double value = 0.0;
  int evaluations = 0;
  std::string termination;  // NLopt's reason, in words
  bool converged = false;   // stopped on a tolerance, not on the evaluation budget or an error
  std::vector<Evaluation> trace;
};

// Minimises f from x0 (which must lie within the bounds). Throws std::invalid_argument for an
// unknown algorithm or invalid options.
MinimizerResult Minimize(const std::function<double(const Vector6d&)>& f, const Vector6d& x0,
                         const MinimizerOptions& options,
                         const EvaluationCallback& callback = nullptr);

}  // namespace roadcalib
