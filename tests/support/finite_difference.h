#pragma once
/// @file
/// Central finite differences for derivative checks in tests, with a counter so a test can
/// assert that its checks really ran (a loop over an empty set must not pass silently).

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Core>

namespace jawsim::test {

/// Counts the derivative checks that were actually performed in this process.
inline int& derivativeChecksRun() {
  static int count = 0;
  return count;
}

/// Gradient of f: Rⁿ → R at x by central differences with step h·max(1, |x_i|).
inline Eigen::VectorXd calcNumericalGradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                             const Eigen::VectorXd& x, double h = 1e-6) {
  Eigen::VectorXd g(x.size());
  Eigen::VectorXd xp = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double hi = h * std::max(1.0, std::abs(x[i]));
    xp[i] = x[i] + hi;
    const double fp = f(xp);
    xp[i] = x[i] - hi;
    const double fm = f(xp);
    xp[i] = x[i];
    g[i] = (fp - fm) / (2 * hi);
  }
  ++derivativeChecksRun();
  return g;
}

/// Jacobian of f: Rⁿ → Rᵐ at x by central differences; column i is ∂f/∂x_i.
inline Eigen::MatrixXd calcNumericalJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double h = 1e-6) {
  Eigen::MatrixXd J;
  Eigen::VectorXd xp = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double hi = h * std::max(1.0, std::abs(x[i]));
    xp[i] = x[i] + hi;
    const Eigen::VectorXd fp = f(xp);
    xp[i] = x[i] - hi;
    const Eigen::VectorXd fm = f(xp);
    xp[i] = x[i];
    if (i == 0) J.resize(fp.size(), x.size());
    J.col(i) = (fp - fm) / (2 * hi);
  }
  ++derivativeChecksRun();
  return J;
}

/// ‖a − b‖ / max(‖b‖, floor): the relative error used by derivative checks.
inline double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-12) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace jawsim::test
