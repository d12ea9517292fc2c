// Path over a wrap cylinder: the length against a closed form and against an independent
// brute-force minimisation over the two tangent points, the straight case when the segment
// misses, continuity at the transition, and the analytic gradient and Hessian by finite
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/coupling/wrap_path.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A tilted cylinder in the world, and a map from its own (x, y, z) coordinates to the world.
struct Frame {
  WrapCylinder cylinder;
  Eigen::Matrix3d basis;  // columns e1, e2, axis
  Eigen::Vector3d toWorld(const Eigen::Vector3d& local) const { return cylinder.center + basis * local; }
};

Frame tiltedFrame(double radius) {
  Frame f;
  f.basis = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  f.cylinder.center = Eigen::Vector3d(0.055, -0.007, -0.0047);
  f.cylinder.axis = f.basis.col(2);
  f.cylinder.radius_m = radius;
  return f;
}

TEST(WrapPath, SymmetricWrapMatchesTheClosedForm) {
  // P' = (d, 0), Q' = (−d, 0) at heights 0 and h: Δα = π, β = acos(ρ/d), φ = π − 2β,
  // L = √((2√(d² − ρ²) + ρ(π − 2β))² + h²).
  const double rho = 4e-3, d = 7e-3, h = 3e-3;
  const Frame f = tiltedFrame(rho);
  const Eigen::Vector3d P = f.toWorld({d, 1e-15, 0}), Q = f.toWorld({-d, 0, h});
  const PathGeometry path = calcCylinderWrapPath(P, Q, f.cylinder);
  const double beta = std::acos(rho / d);
  const double a = 2 * std::sqrt(d * d - rho * rho) + rho * (kPi - 2 * beta);
  EXPECT_TRUE(path.wrapped);
  EXPECT_NEAR(path.length_m, std::hypot(a, h), 1e-14);
  EXPECT_NEAR(path.wrap_angle_rad, kPi - 2 * beta, 1e-12);
  // The tangent points lie on the cylinder, and at the heights of a uniform helix rise.
  for (const Eigen::Vector3d& T : {path.tangent_point_P, path.tangent_point_Q}) {
    const Eigen::Vector3d local = f.basis.transpose() * (T - f.cylinder.center);
    EXPECT_NEAR(local.head<2>().norm(), rho, 1e-15);
  }
  const double t = std::sqrt(d * d - rho * rho);
  EXPECT_NEAR((f.basis.transpose() * (path.tangent_point_P - f.cylinder.center)).z(), h * t / a, 1e-15);
  // Sum of the three pieces: two straight tangent segments and the helix between the tangent points.
  const double helix = std::hypot(rho * path.wrap_angle_rad, h * rho * path.wrap_angle_rad / a);
  EXPECT_NEAR((P - path.tangent_point_P).norm() + helix + (Q - path.tangent_point_Q).norm(), path.length_m, 1e-14);
}

// Independent check: minimise |P' − T1| + ρ|θ2 − θ1| + |T2 − Q'| (the unrolled in-plane length,
// going either way round) over the two contact angles by a fine grid and golden refinements.
double bruteForceLength(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double rho) {
  const auto planar = [&](double t1, double t2) {
    const Eigen::Vector2d T1 = rho * Eigen::Vector2d(std::cos(t1), std::sin(t1));
    const Eigen::Vector2d T2 = rho * Eigen::Vector2d(std::cos(t2), std::sin(t2));
    const double s1 = (p.head<2>() - T1).norm(), s2 = (q.head<2>() - T2).norm();
    // The segments must not cut through the disc: T must be visible from the point.
    if (T1.dot(p.head<2>() - T1) < -1e-12 || T2.dot(q.head<2>() - T2) < -1e-12) return 1e9;
    double arc = std::abs(t2 - t1);
    arc = std::min(arc, 2 * kPi - arc);
    return s1 + rho * arc + s2;
  };
  double best = 1e9, b1 = 0, b2 = 0;
  const int n = 720;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double t1 = 2 * kPi * i / n, t2 = 2 * kPi * j / n, value = planar(t1, t2);
      if (value < best) best = value, b1 = t1, b2 = t2;
    }
  // Coordinate refinement around the grid optimum.
  for (double step = 2 * kPi / n; step > 1e-13; step *= 0.5)
    for (int sweep = 0; sweep < 4; ++sweep)
      for (const auto& [d1, d2] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
        const double value = planar(b1 + d1, b2 + d2);
        if (value < best) best = value, b1 += d1, b2 += d2;
      }
  return std::hypot(best, q.z() - p.z());
}

TEST(WrapPath, RandomWrapsMatchABruteForceMinimisation) {
  const double rho = 4e-3;
  const Frame f = tiltedFrame(rho);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(4.5e-3, 12e-3), angle(0, 2 * kPi), height(-6e-3, 6e-3);
  int wrapped = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const double a1 = angle(rng), r1 = radius(rng), r2 = radius(rng);
    const double a2 = a1 + 2.2 + 1.5 * (trial % 3) / 3.0;  // mostly wrapping, either way round
    const Eigen::Vector3d p(r1 * std::cos(a1), r1 * std::sin(a1), height(rng));
    const Eigen::Vector3d q(r2 * std::cos(a2), r2 * std::sin(a2), height(rng));
    const PathGeometry path = calcCylinderWrapPath(f.toWorld(p), f.toWorld(q), f.cylinder);
    wrapped += path.wrapped;
    const double expected = path.wrapped ? bruteForceLength(p, q, rho) : (p - q).norm();
    EXPECT_NEAR(path.length_m, expected, 1e-11) << "trial " << trial;
    EXPECT_LE(path.length_m, bruteForceLength(p, q, rho) + 1e-11);
    EXPECT_GE(path.length_m, (p - q).norm() - 1e-15);
  }
  EXPECT_GE(wrapped, 8);
}

TEST(WrapPath, StraightWhenTheSegmentMissesAndContinuousAtTheTransition) {
  const double rho = 4e-3;
  const Frame f = tiltedFrame(rho);
  // The segment from (x, −10) to (x, 10) mm misses for x > ρ and wraps for x < ρ.
  for (const double x : {4.5e-3, 4.0001e-3}) {
    const PathGeometry path = calcCylinderWrapPath(f.toWorld({x, -10e-3, 1e-3}), f.toWorld({x, 10e-3, 0}), f.cylinder);
    EXPECT_FALSE(path.wrapped);
    EXPECT_NEAR(path.length_m, std::hypot(20e-3, 1e-3), 1e-15);
  }
  const double eps = 1e-10;
  const PathGeometry in = calcCylinderWrapPath(f.toWorld({rho - eps, -10e-3, 1e-3}), f.toWorld({rho - eps, 10e-3, 0}),
                                               f.cylinder);
  const PathGeometry out = calcCylinderWrapPath(f.toWorld({rho + eps, -10e-3, 1e-3}), f.toWorld({rho + eps, 10e-3, 0}),
                                                f.cylinder);
  EXPECT_TRUE(in.wrapped);
  EXPECT_FALSE(out.wrapped);
  EXPECT_NEAR(in.length_m, out.length_m, 1e-12);
  EXPECT_LT((in.dLength_dP - out.dLength_dP).norm(), 1e-5);  // C¹
  // An end point inside the cylinder: straight, flagged.
  const PathGeometry inside = calcCylinderWrapPath(f.toWorld({1e-3, 0, 0}), f.toWorld({-9e-3, 0, 0}), f.cylinder);
  EXPECT_TRUE(inside.endpoint_inside);
  EXPECT_NEAR(inside.length_m, 10e-3, 1e-15);
}

TEST(WrapPath, GradientsAndHessianMatchFiniteDifferences) {
  const double rho = 4e-3;
  const Frame f = tiltedFrame(rho);
  const int before = test::derivativeChecksRun();
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cases = {
      {{7e-3, 1e-3, -2e-3}, {-6e-3, 3e-3, 4e-3}},   // wrapped, counter-clockwise
      {{7e-3, -1e-3, 2e-3}, {-6e-3, -3e-3, -1e-3}}, // wrapped, clockwise
      {{9e-3, 0, 1e-3}, {5e-3, 6e-3, -2e-3}},       // straight
  };
  // Positions in mm inside the difference (the helper's step is relative to max(1, |x|)).
  for (const auto& [p_local, q_local] : cases) {
    const Eigen::Vector3d P = f.toWorld(p_local), Q = f.toWorld(q_local);
    const PathGeometry path = calcCylinderWrapPath(P, Q, f.cylinder);
    Eigen::VectorXd pq(6);
    pq << P * 1e3, Q * 1e3;
    const auto length = [&](const Eigen::VectorXd& z) {
      return calcCylinderWrapPath(z.head<3>() * 1e-3, z.tail<3>() * 1e-3, f.cylinder).length_m * 1e3;
    };
    const Eigen::VectorXd grad = test::calcNumericalGradient(length, pq, 1e-6);
    EXPECT_LT(test::relativeError(path.dLength_dP, grad.head<3>()), 1e-8);
    EXPECT_LT(test::relativeError(path.dLength_dQ, grad.tail<3>()), 1e-8);
    const auto gradient = [&](const Eigen::VectorXd& z) {
      return Eigen::VectorXd(calcCylinderWrapPath(z * 1e-3, Q, f.cylinder).dLength_dP);
    };
    const Eigen::MatrixXd hessian_mm = test::calcNumericalJacobian(gradient, P * 1e3, 1e-6);
    EXPECT_LT(test::relativeError(path.d2Length_dP2, hessian_mm * 1e3), 1e-6);
    EXPECT_LT((path.d2Length_dP2 - path.d2Length_dP2.transpose()).norm(), 1e-12 * path.d2Length_dP2.norm());
  }
  EXPECT_EQ(test::derivativeChecksRun() - before, 6);
}

}  // namespace
}  // namespace jawsim::fem

namespace jawsim::fem {
namespace {

// The lineage's anterior ligaments (model.yaml ligaments.list / wrap_cylinders, world frame, mm):
// the disk particle, the mandible marker, and the wrap cylinder (centre, local z axis, radius 4).
// model.yaml gives the straight initial lengths and the wrapped ones ArtiSynth's MultiPointSpring
// found on its first wrap update (30 knots): 4.9199 → 4.9222 mm (left), 3.9449 → 3.9703 mm (right).
struct LineageAnterior {
  Eigen::Vector3d particle, marker, center, axis;
  double straight_mm, wrapped_mm;
};

TEST(WrapPath, ReproducesTheLineageAnteriorLigamentLengths) {
  const LineageAnterior cases[] = {
      {{55.350088, -11.363722, -2.577965}, {57.320702, -11.358528, -7.085973}, {54.812, -6.8707, -4.7085},
       {0.964280963, -0.248668436, -0.0912482}, 4.9199, 4.9222},
      {{-43.165001, -8.512966, -4.814391}, {-45.50147, -9.072108, -7.943355}, {-45.3936, -5.09499, -6.75523},
       {0.987781609, 0.103969227, 0.116094328}, 3.9449, 3.9703},
  };
  for (const LineageAnterior& c : cases) {
    const WrapCylinder cylinder{c.center * 1e-3, c.axis.normalized(), 4e-3};
    const Eigen::Vector3d P = c.particle * 1e-3, Q = c.marker * 1e-3;
    EXPECT_NEAR(calcStraightPath(P, Q).length_m * 1e3, c.straight_mm, 1e-4);
    const PathGeometry path = calcCylinderWrapPath(P, Q, cylinder);
    EXPECT_TRUE(path.wrapped);  // the straight segment passes within the radius of the axis
    // Agrees with ArtiSynth's (30-knot) wrap to the 4 decimals model.yaml prints
    // (measured: 4.92219 and 3.97027 mm).
    EXPECT_NEAR(path.length_m * 1e3, c.wrapped_mm, 5e-5);
    EXPECT_GT(path.length_m * 1e3, c.straight_mm);
  }
}

}  // namespace
}  // namespace jawsim::fem
