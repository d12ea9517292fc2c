// Disk ligaments on distributed attachments: every Jacobian block by finite differences (straight
// and wrapped paths, body and world anchors, toe and linear regimes, with and without the damping
// position terms), the forces as the gradient of the path length, force and moment balance, the
// static equilibrium of a node set pulled to a fixed point against the closed form, and bad input.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/coupling/node_ligament.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

constexpr int kMeshNodes = 8;

Eigen::VectorXd randomVector(Eigen::Index n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = scale * normal(rng);
  return v;
}

// Mesh nodes scattered by ~1 mm around a disk point P0 (world, m).
Eigen::VectorXd diskNodes() {
  const Eigen::Vector3d P0(0.055, -0.011, -0.0026);
  Eigen::VectorXd x = randomVector(3 * kMeshNodes, 11, 1e-3);
  for (int i = 0; i < kMeshNodes; ++i) x.segment<3>(3 * i) += P0;
  return x;
}

RigidPose jawPose() {
  RigidPose pose;
  pose.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.4).normalized()).toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.045, -0.049, -0.047);
  return pose;
}

Eigen::Vector3d toBody(const RigidPose& pose, const Eigen::Vector3d& world) {
  return pose.rotation.transpose() * (world - pose.translation);
}

enum class Shape { kStraightBody, kWrappedBody, kWorld };

// A ligament from the attachment (nodes 1, 3, 4, 6 with unequal weights) to a point ~6 mm
// away; the wrapped one passes a 3 mm cylinder whose axis is 2 mm from the straight segment.
// `stretch` sets the length above the rest length in units of the toe window w.
NodeLigament makeLigament(Shape shape, double stretch_in_windows) {
  const Eigen::VectorXd x = diskNodes();
  NodeLigament lig{"test", DistributedAttachment({1, 3, 4, 6}, {0.4, 0.1, 0.3, 0.2}, kMeshNodes, "test"),
                   LigamentAnchorFrame::kBody, Eigen::Vector3d::Zero(), false, {}, {}};
  const RigidPose pose = jawPose();
  const Eigen::Vector3d P = lig.attachment.calcPosition(x);
  const Eigen::Vector3d Q = P + Eigen::Vector3d(2e-3, -5e-3, 3e-3);
  if (shape == Shape::kWorld) {
    lig.anchor_frame = LigamentAnchorFrame::kWorld;
    lig.anchor_point = Q;
  } else {
    lig.anchor_point = toBody(pose, Q);
  }
  if (shape == Shape::kWrappedBody) {
    const Eigen::Vector3d along = (Q - P).normalized();
    const Eigen::Vector3d side = along.cross(Eigen::Vector3d(0.3, 0.2, 1)).normalized();
    const Eigen::Vector3d axis = (side.cross(along) + 0.4 * along).normalized();  // tilted: helix rises
    lig.has_wrap_cylinder = true;
    lig.wrap_cylinder.center = toBody(pose, 0.5 * (P + Q) + 2e-3 * side);
    lig.wrap_cylinder.axis = pose.rotation.transpose() * axis;
    lig.wrap_cylinder.radius_m = 3e-3;
  }
  lig.law.rest_length_m = 1.0;
  const double length = calcNodeLigamentLength(lig, pose, x);
  // length = L0 + stretch · 0.01 L0  →  L0 = length / (1 + 0.01 stretch)
  lig.law.rest_length_m = length / (1 + lig.law.blend_fraction * stretch_in_windows);
  validateNodeLigament(lig, "test");
  return lig;
}

Eigen::Matrix3d rotationOf(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

// One evaluation with the body perturbed by (δθ, δp) and its twist (ω, v_p).
struct Evaluation {
  const NodeLigament& lig;
  NodeLigamentOptions options;
  NodeLigamentData operator()(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::VectorXd& body_q,
                              const Eigen::VectorXd& body_u) const {
    RigidPose pose = jawPose();
    pose.rotation = rotationOf(body_q.head<3>()) * pose.rotation;
    pose.translation += body_q.tail<3>();
    RigidTwist twist;
    twist.angular = body_u.head<3>();
    twist.linear = body_u.tail<3>();
    NodeLigamentData data;
    calcNodeLigament(lig, pose, twist, x, v, options, &data);
    return data;
  }
};

Eigen::VectorXd stack(const NodeLigamentData& d) {
  Eigen::VectorXd out(d.node_forces.size() + 6);
  out << d.node_forces, d.body_spatial_force;
  return out;
}

// Attachment-local (3n) to mesh (3N) node vectors.
Eigen::VectorXd scatter(const DistributedAttachment& att, const Eigen::VectorXd& base, const Eigen::VectorXd& local) {
  Eigen::VectorXd out = base;
  for (int k = 0; k < att.numNodes(); ++k) out.segment<3>(3 * att.getNodes()[k]) = local.segment<3>(3 * k);
  return out;
}

struct JacobianCase {
  Shape shape;
  double stretch;         // in toe windows above L0 (< 0.5: toe; > 0.5: linear)
  bool damping_position;  // include_damping_position_terms
  bool moving;            // nonzero velocities
};

class NodeLigamentJacobians : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(NodeLigamentJacobians, MatchFiniteDifferences) {
  const JacobianCase c = GetParam();
  const NodeLigament lig = makeLigament(c.shape, c.stretch);
  Evaluation eval{lig, {}};
  eval.options.include_damping_position_terms = c.damping_position;
  const Eigen::VectorXd x = diskNodes();
  const Eigen::VectorXd v = c.moving ? randomVector(3 * kMeshNodes, 5, 0.02) : Eigen::VectorXd::Zero(3 * kMeshNodes);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd u0 = c.moving ? randomVector(6, 6, 0.05) : Eigen::VectorXd::Zero(6);
  const NodeLigamentData d = eval(x, v, q0, u0);
  ASSERT_GT(d.tension.tension_n, 0);
  ASSERT_FALSE(d.tension.clamped);
  if (c.shape == Shape::kWrappedBody) {
    ASSERT_TRUE(d.path.wrapped);
  }
  const bool body = c.shape != Shape::kWorld;
  const int before = test::derivativeChecksRun();
  const DistributedAttachment& att = lig.attachment;
  const Eigen::VectorXd xl = att.gather(x), vl = att.gather(v);
  // Positions (< 1 m) are perturbed by 1e-8 m, ~1e-4 of the ~60 µm toe window, so the central
  // differences stay inside one regime; rotations by 1e-6 rad, velocities by 1e-6 m/s or rad/s.
  const auto byNodes = [&](const Eigen::VectorXd& z) { return stack(eval(scatter(att, x, z), v, q0, u0)); };
  const auto byNodeVelocities = [&](const Eigen::VectorXd& z) { return stack(eval(x, scatter(att, v, z), q0, u0)); };
  const auto byBody = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd q = z;
    q.tail<3>() *= 1e-2;  // translation step 1e-8 m
    return stack(eval(x, v, q, u0));
  };
  const auto byBodyVelocity = [&](const Eigen::VectorXd& z) { return stack(eval(x, v, q0, z)); };
  const int n3 = 3 * att.numNodes();
  const Eigen::MatrixXd J_x = test::calcNumericalJacobian(byNodes, xl, 1e-8);
  const Eigen::MatrixXd J_v = test::calcNumericalJacobian(byNodeVelocities, vl, 1e-6);
  Eigen::MatrixXd J_q = test::calcNumericalJacobian(byBody, q0, 1e-6);
  J_q.rightCols<3>() /= 1e-2;
  const Eigen::MatrixXd J_u = test::calcNumericalJacobian(byBodyVelocity, u0, 1e-6);
  EXPECT_EQ(test::derivativeChecksRun() - before, 4);

  // Without the damping position terms the analytic position blocks are those of the elastic force:
  // compare with finite differences only when that is the whole force (at rest).
  const bool exact_positions = c.damping_position || !c.moving;
  const double tol = 2e-6;
  if (exact_positions) {
    EXPECT_LT(test::relativeError(d.node_node_jacobian, J_x.topRows(n3)), tol);
    if (body) {
      EXPECT_LT(test::relativeError(d.body_node_jacobian, J_x.bottomRows(6)), tol);
      EXPECT_LT(test::relativeError(d.node_body_jacobian, J_q.topRows(n3)), tol);
      EXPECT_LT(test::relativeError(d.body_body_jacobian, J_q.bottomRows(6)), tol);
    }
  }
  EXPECT_LT(test::relativeError(d.node_node_damping, J_v.topRows(n3)), tol);
  if (body) {
    EXPECT_LT(test::relativeError(d.body_node_damping, J_v.bottomRows(6)), tol);
    EXPECT_LT(test::relativeError(d.node_body_damping, J_u.topRows(n3)), tol);
    EXPECT_LT(test::relativeError(d.body_body_damping, J_u.bottomRows(6)), tol);
  } else {
    EXPECT_EQ(d.body_spatial_force.norm(), 0.0);
    EXPECT_EQ(J_q.norm(), 0.0);  // a world anchor ignores the pose
  }
  // The default (elastic) node block is symmetric: the FEM block stays SPD.
  if (!c.damping_position) {
    EXPECT_LT((d.node_node_jacobian - d.node_node_jacobian.transpose()).norm(), 1e-12 * d.node_node_jacobian.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NodeLigamentJacobians,
    ::testing::Values(JacobianCase{Shape::kStraightBody, 30, false, false}, JacobianCase{Shape::kStraightBody, 30, true, true},
                      JacobianCase{Shape::kStraightBody, 0.2, true, true}, JacobianCase{Shape::kStraightBody, 0.2, false, true},
                      JacobianCase{Shape::kWrappedBody, 30, false, false}, JacobianCase{Shape::kWrappedBody, 30, true, true},
                      JacobianCase{Shape::kWrappedBody, 0.1, true, true}, JacobianCase{Shape::kWorld, 30, true, true},
                      JacobianCase{Shape::kWorld, 0.3, false, false}),
    [](const ::testing::TestParamInfo<JacobianCase>& param_info) {
      const JacobianCase& c = param_info.param;
      const char* shape = c.shape == Shape::kStraightBody ? "Straight" : c.shape == Shape::kWrappedBody ? "Wrapped" : "World";
      return std::string(shape) + (c.stretch < 0.5 ? "Toe" : "Linear") + (c.damping_position ? "FullDamping" : "Elastic") +
             (c.moving ? "Moving" : "AtRest") + std::to_string(param_info.index);
    });

TEST(NodeLigament, ForcesAreMinusTensionTimesTheLengthGradientAndBalance) {
  for (const Shape shape : {Shape::kStraightBody, Shape::kWrappedBody}) {
    const NodeLigament lig = makeLigament(shape, 40);
    const Eigen::VectorXd x = diskNodes();
    const RigidPose pose = jawPose();
    NodeLigamentData d;
    calcNodeLigament(lig, pose, {}, x, Eigen::VectorXd(), {}, &d);
    // f_i = −T ∂L/∂x_i, with ∂L/∂x_i by finite differences of the path length (positions in mm).
    const auto length_mm = [&](const Eigen::VectorXd& z) {
      return 1e3 * calcNodeLigamentLength(lig, pose, scatter(lig.attachment, x, z * 1e-3));
    };
    const int before = test::derivativeChecksRun();
    const Eigen::VectorXd grad = test::calcNumericalGradient(length_mm, lig.attachment.gather(x) * 1e3, 1e-6);
    EXPECT_EQ(test::derivativeChecksRun() - before, 1);
    EXPECT_LT(test::relativeError(d.node_forces, -d.tension.tension_n * grad), 1e-7);
    // Force and moment balance between the nodes and the body (moments about the body origin).
    Eigen::Vector3d force = d.body_spatial_force.tail<3>(), moment = d.body_spatial_force.head<3>();
    for (int k = 0; k < lig.attachment.numNodes(); ++k) {
      const Eigen::Vector3d f = d.node_forces.segment<3>(3 * k);
      force += f;
      moment += (x.segment<3>(3 * lig.attachment.getNodes()[k]) - pose.translation).cross(f);
    }
    EXPECT_LT(force.norm(), 1e-12 * d.tension.tension_n);
    EXPECT_LT(moment.norm(), 1e-14 * d.tension.tension_n);
    if (shape == Shape::kStraightBody) {  // = the force at Q on the body
      const Eigen::Vector3d r = d.anchor_world - pose.translation;
      EXPECT_LT((d.body_spatial_force.head<3>() - r.cross(d.body_spatial_force.tail<3>())).norm(),
                1e-14 * d.tension.tension_n);
    }
  }
}

TEST(NodeLigament, SlackLigamentHasNoForceOrJacobian) {
  const NodeLigament lig = makeLigament(Shape::kStraightBody, -1);
  NodeLigamentData d;
  calcNodeLigament(lig, jawPose(), {}, diskNodes(), randomVector(3 * kMeshNodes, 3, 0.1), {}, &d);
  EXPECT_EQ(d.tension.tension_n, 0.0);
  EXPECT_EQ(d.node_forces.norm(), 0.0);
  EXPECT_EQ(d.node_node_jacobian.norm() + d.node_node_damping.norm() + d.body_body_jacobian.norm(), 0.0);
}

// n nodes, each held to its rest position X_i by a linear spring k_s, pulled by a ligament to a
// fixed point Q. Node i moves by u_i = w_i f/k_s, so P moves by Σw_i² f/k_s: the attachment is a
// spring k_a = k_s/Σw_i² in series with the ligament, and P moves toward Q by
//   δ = k (l₀ − L0) / (k + k_a)   (linear regime), with tension T = k_a δ.
TEST(NodeLigament, StaticEquilibriumMatchesTheClosedForm) {
  const int n = 5;
  const std::vector<double> weights = {0.1, 0.3, 0.25, 0.15, 0.2};
  NodeLigament lig{"pulled", DistributedAttachment({0, 1, 2, 3, 4}, weights, n, "pulled"),
                   LigamentAnchorFrame::kWorld, Eigen::Vector3d(0.010, 0.004, -0.003), false, {}, {}};
  const Eigen::VectorXd X = randomVector(3 * n, 21, 1e-3);
  const double initial_length = (lig.attachment.calcPosition(X) - lig.anchor_point).norm();
  lig.law.rest_length_m = initial_length - 1e-3;  // 1 mm of stretch at the start
  validateNodeLigament(lig, "test");
  const double k_s = 4e4, k = lig.law.stiffness_N_per_m;
  double sum_w2 = 0;
  for (const double w : weights) sum_w2 += w * w;
  const double k_a = k_s / sum_w2;
  const double delta = k * (initial_length - lig.law.rest_length_m) / (k + k_a);

  // Newton on r(x) = f_ligament(x) − k_s (x − X) = 0 with the analytic Jacobian.
  Eigen::VectorXd x = X;
  NodeLigamentData d;
  int iterations = 0;
  for (; iterations < 20; ++iterations) {
    calcNodeLigament(lig, {}, {}, x, Eigen::VectorXd(), {}, &d);
    const Eigen::VectorXd r = d.node_forces - k_s * (x - X);
    if (r.norm() < 1e-10 * d.tension.tension_n) break;
    const Eigen::MatrixXd J = d.node_node_jacobian - k_s * Eigen::MatrixXd::Identity(3 * n, 3 * n);
    x -= J.partialPivLu().solve(r);
  }
  EXPECT_LE(iterations, 6);  // quadratic convergence with the exact Jacobian
  const Eigen::Vector3d P0 = lig.attachment.calcPosition(X), P = lig.attachment.calcPosition(x);
  const Eigen::Vector3d toward_Q = (lig.anchor_point - P0).normalized();
  EXPECT_NEAR((P - P0).dot(toward_Q), delta, 1e-9 * delta);
  EXPECT_LT(((P - P0) - (P - P0).dot(toward_Q) * toward_Q).norm(), 1e-9 * delta);  // along the line
  EXPECT_NEAR(d.tension.tension_n, k_a * delta, 1e-8 * k_a * delta);
  EXPECT_NEAR(d.length_m, initial_length - delta, 1e-12);
}

TEST(NodeLigament, BadInputIsNamed) {
  NodeLigament lig = makeLigament(Shape::kWrappedBody, 10);
  lig.anchor_frame = LigamentAnchorFrame::kWorld;
  EXPECT_THROW(validateNodeLigament(lig, "model.urdf"), InputError);
  lig = makeLigament(Shape::kWrappedBody, 10);
  lig.wrap_cylinder.radius_m = -1;
  EXPECT_THROW(validateNodeLigament(lig, "model.urdf"), InputError);
  lig = makeLigament(Shape::kStraightBody, 10);
  lig.law.damping_Ns_per_m = std::nan("");
  try {
    validateNodeLigament(lig, "model.urdf");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model.urdf: test: damping_Ns_per_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jawsim::fem
