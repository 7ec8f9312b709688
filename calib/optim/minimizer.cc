#include "calib/optim/minimizer.h"

#include <nlopt.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace roadcalib {
namespace {

struct Objective {
  const std::function<double(const Vector6d&)>* f;
  const EvaluationCallback* callback;
  MinimizerResult* result;
};

double Evaluate(unsigned n, const double* x, double* gradient, void* data) {
  (void)n;
  (void)gradient;  // derivative-free algorithms only
  auto* objective = static_cast<Objective*>(data);
  const Vector6d v = Eigen::Map<const Vector6d>(x);
  double value = (*objective->f)(v);
  if (!std::isfinite(value)) value = std::numeric_limits<double>::max();
  MinimizerResult& result = *objective->result;
  const Evaluation evaluation{static_cast<int>(result.trace.size()) + 1, v, value};
  result.trace.push_back(evaluation);
  if (value < result.value) {
    result.value = value;
    result.x = v;
  }
  if (*objective->callback) (*objective->callback)(evaluation);
  return value;
}

std::string Describe(nlopt::result code) {
  switch (code) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "target value reached";
    case nlopt::FTOL_REACHED: return "converged: cost change below tolerance";
    case nlopt::XTOL_REACHED: return "converged: step below tolerance";
    case nlopt::MAXEVAL_REACHED: return "stopped: evaluation budget used up";
    case nlopt::MAXTIME_REACHED: return "stopped: time budget used up";
    case nlopt::ROUNDOFF_LIMITED: return "stopped: round-off limited";
    case nlopt::FORCED_STOP: return "stopped: forced";
    default: return "failed";
  }
}

}  // namespace

bool MinimizerOptions::Check() const {
  return (upper - lower).minCoeff() >= 0 && (upper - lower).maxCoeff() > 0 &&
         initial_step.minCoeff() > 0 &&
         x_tolerance.minCoeff() >= 0 && f_tolerance >= 0 && max_evaluations > 0;
}

MinimizerResult Minimize(const std::function<double(const Vector6d&)>& f, const Vector6d& x0,
                         const MinimizerOptions& options, const EvaluationCallback& callback) {
  if (!options.Check()) throw std::invalid_argument("Minimize: invalid options");
  if ((x0 - options.lower).minCoeff() < 0 || (options.upper - x0).minCoeff() < 0) {
    throw std::invalid_argument("Minimize: the start lies outside the bounds");
  }
  const int code = nlopt_algorithm_from_string(options.algorithm.c_str());  // -1 when unknown
  if (code < 0) {
    throw std::invalid_argument("unknown NLopt algorithm '" + options.algorithm +
                                "' (for example LN_NELDERMEAD, LN_SBPLX, LN_BOBYQA, GN_DIRECT_L)");
  }
  nlopt::opt optimizer(static_cast<nlopt::algorithm>(code), 6);
  const auto to_vector = [](const Vector6d& v) { return std::vector<double>(v.data(), v.data() + 6); };
  optimizer.set_lower_bounds(to_vector(options.lower));
  optimizer.set_upper_bounds(to_vector(options.upper));
  optimizer.set_initial_step(to_vector(options.initial_step));
  optimizer.set_xtol_abs(to_vector(options.x_tolerance));
  optimizer.set_ftol_rel(options.f_tolerance);
  optimizer.set_maxeval(options.max_evaluations);

  MinimizerResult result;
  result.x = x0;
  result.value = std::numeric_limits<double>::infinity();
  Objective objective{&f, &callback, &result};
  optimizer.set_min_objective(Evaluate, &objective);
  std::vector<double> x = to_vector(x0);
  double value = 0.0;
  try {
    const nlopt::result reason = optimizer.optimize(x, value);
    result.termination = Describe(reason);
    result.converged = reason == nlopt::SUCCESS || reason == nlopt::FTOL_REACHED ||
                       reason == nlopt::XTOL_REACHED || reason == nlopt::STOPVAL_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    result.termination = Describe(nlopt::ROUNDOFF_LIMITED);
  } catch (const std::exception& error) {
    result.termination = std::string("failed: ") + error.what();
  }
  result.evaluations = static_cast<int>(result.trace.size());
  return result;
}

}  // namespace roadcalib
