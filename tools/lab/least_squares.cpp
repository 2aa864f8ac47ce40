// least_squares.cpp: the damped Gauss-Newton iteration of least_squares.hpp.
#include "tools/lab/least_squares.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace gf {
namespace {

double sum_of_squares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

}  // namespace

FitResult least_squares(const FitProblem& f) {
  const size_t p = f.start.size();
  FitResult out;
  std::vector<double> x = f.start, r, trial_r;
  for (size_t j = 0; j < p; ++j) x[j] = std::clamp(x[j], f.lower[j], f.upper[j]);
  f.residuals(x, r);
  ++out.evaluations;
  double cost = sum_of_squares(r);
  const size_t m = r.size();
  Eigen::MatrixXd J(m, p);
  double lambda = 1e-3;
  const auto jacobian = [&] {
    for (size_t j = 0; j < p; ++j) {
      std::vector<double> xj = x;
      double h = f.step[j];
      if (xj[j] + h > f.upper[j]) h = -h;  // stay inside the bounds
      xj[j] += h;
      f.residuals(xj, trial_r);
      ++out.evaluations;
      for (size_t i = 0; i < m; ++i) J(i, j) = (trial_r[i] - r[i]) / h;
    }
  };
  if (p > 0 && m > 0) {
    jacobian();
    for (int it = 0; it < f.max_iterations; ++it) {
      const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(m));
      const Eigen::MatrixXd A = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * rv;
      bool improved = false;
      for (int tries = 0; tries < 12 && !improved; ++tries) {
        Eigen::MatrixXd D = A;
        for (size_t j = 0; j < p; ++j) D(j, j) += lambda * std::max(A(j, j), 1e-12);
        const Eigen::VectorXd dx = D.ldlt().solve(-g);
        std::vector<double> xt = x;
        for (size_t j = 0; j < p; ++j)
          xt[j] = std::clamp(x[j] + dx(static_cast<Eigen::Index>(j)), f.lower[j], f.upper[j]);
        if (xt == x) break;
        f.residuals(xt, trial_r);
        ++out.evaluations;
        const double c = sum_of_squares(trial_r);
        if (c < cost) {
          improved = true;
          const bool converged = cost - c <= 1e-10 * cost;
          x = xt;
          r = trial_r;
          cost = c;
          lambda = std::max(lambda / 3.0, 1e-9);
          if (converged) it = f.max_iterations;
        } else {
          lambda *= 4.0;
        }
      }
      if (!improved) break;
      jacobian();
    }
  }
  out.x = x;
  out.cost = cost;
  return out;
}

}  // namespace gf
