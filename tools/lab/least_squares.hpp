// least_squares.hpp: bounded Levenberg-Marquardt for the curve fits of diagnosis and calibration
// (a few parameters, thousands of residuals from curves). Forward-difference Jacobian; the damped normal
// equations (J^T J + lambda diag(J^T J)) dx = -J^T r; a step is kept only if it lowers the sum
// of squares; parameters are clamped to their bounds after every step. Deterministic: no
// randomness, no threads. (No Gauss-Newton covariance: residuals along a curve are strongly
// correlated, so s^2 (J^T J)^-1 would understate the uncertainty; the diagnosis takes the
// spread over folds and seeds, candidate_fit.hpp.)
#pragma once
#include <functional>
#include <vector>

namespace gf {

struct FitProblem {
  std::vector<double> start, lower, upper, step;  // step: forward-difference step per parameter
  // fills the residual vector (its length must not depend on x)
  std::function<void(const std::vector<double>& x, std::vector<double>& residuals)> residuals;
  int max_iterations = 60;
};

struct FitResult {
  std::vector<double> x;
  double cost = 0.0;  // sum of squared residuals
  int evaluations = 0;
};

FitResult least_squares(const FitProblem& problem);

}  // namespace gf
