#include "calib/optim/parabola_fit.h"

#include <Eigen/Dense>
#include <set>
#include <stdexcept>

namespace roadcalib {

Parabola FitParabola(const std::vector<double>& s, const std::vector<double>& f) {
  if (s.size() != f.size() || std::set<double>(s.begin(), s.end()).size() < 3) {
    throw std::invalid_argument(
        "FitParabola: needs as many values as offsets, at three or more "
        "distinct offsets");
  }
  const auto n = static_cast<Eigen::Index>(s.size());
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd values(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double si = s[static_cast<std::size_t>(i)];
    design.row(i) << si * si, si, 1.0;
    values[i] = f[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d abc = design.colPivHouseholderQr().solve(values);
  return {abc[0], abc[1], abc[2]};
}

}  // namespace roadcalib
