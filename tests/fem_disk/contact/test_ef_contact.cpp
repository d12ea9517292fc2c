// EF contact of nodes against a layer on a rigid body: finite-difference checks of every
// Jacobian block (node, rigid pose, velocities), Newton's third law, both area modes, the
// deep-penetration check and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "fem_disk/contact/contact_builders.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

constexpr double kRadius = 10e-3;  // m
constexpr double kH = 0.4e-3;      // m

ElasticFoundationLaw makeLaw() {
  ElasticFoundationParameters p;
  p.thickness_m = kH;
  return ElasticFoundationLaw(p);
}

// A convex ball layer (joint outside, nodes penetrate from inside: mostly face features) or a
// concave socket (joint inside, nodes penetrate from outside the polyhedron: face, edge and vertex
// features).
CartilageLayer makeLayer(bool socket) {
  TriMesh sphere = makeIcosphere(kRadius, socket ? 1 : 2);  // coarse socket: wide edge / vertex regions
  if (socket) sphere.triangles.row(1).swap(sphere.triangles.row(2));
  return CartilageLayer::fromArticularSurface(sphere, kH, socket ? "socket" : "ball");
}

RigidPose makePose() {
  RigidPose pose;
  pose.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.01, -0.02, 0.005);
  return pose;
}

// N nodes in the body frame, by thirds: behind a random point inside a random articular triangle
// (along its normal), behind a random point of one of its edges (along a random direction of the
// edge's normal wedge), and behind one of its vertices (along the vertex pseudo-normal), at depths
// in (−0.3h, 0.9h) (about 3/4 penetrate); mapped to the world; random areas.
struct NodeCloud {
  EfNodeSurface nodes;
  Eigen::VectorXd x;
};
NodeCloud makeNodes(const CartilageLayer& layer, int count, const RigidPose& pose, unsigned seed) {
  std::mt19937 rng(seed);
  const TriMesh& mesh = layer.getArticularSurface();
  std::uniform_int_distribution<int> pick(0, mesh.numTriangles() - 1), corner(0, 2);
  std::uniform_real_distribution<double> unit(0.05, 0.95), mix(0.2, 5.0), depth(-0.3 * kH, 0.9 * kH),
      area(1e-7, 3e-7);
  NodeCloud cloud;
  cloud.x.resize(3 * count);
  cloud.nodes.tributary_area_m2.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const int t = pick(rng), k = corner(rng);
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(k, t));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles((k + 1) % 3, t));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles((k + 2) % 3, t));
    const Eigen::Vector3d n = layer.getTriangleNormals().col(t);
    Eigen::Vector3d q, m;
    if (i % 3 == 0) {
      double u = unit(rng), v = unit(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      q = a + u * (b - a) + v * (c - a);
      m = n;
    } else if (i % 3 == 1) {
      q = a + unit(rng) * (b - a);
      const Eigen::Vector3d e = layer.getEdgeNormals().col(3 * t + k);
      const Eigen::Vector3d other = 2 * e.dot(n) * e - n;  // the neighbour's normal
      m = (n + mix(rng) * other).normalized();
    } else {  // off the exact pseudo-normal, so that no node sits on a medial axis
      q = a;
      const Eigen::Vector3d tilt(mix(rng) - 2.6, mix(rng) - 2.6, mix(rng) - 2.6);
      m = (layer.getVertexNormals().col(mesh.triangles(k, t)) + 0.05 * tilt).normalized();
    }
    const Eigen::Vector3d y = q - depth(rng) * m;
    cloud.x.segment<3>(3 * i) = pose.rotation * y + pose.translation;
    cloud.nodes.tributary_area_m2[static_cast<size_t>(i)] = area(rng);
  }
  return cloud;
}

// The class of a closest feature (0 face, 1 edge, 2 vertex). Equidistant triangles sharing an edge
// or a vertex may be returned in either order, so stability is judged on the class and the point.
int featureClass(signed char feature) {
  const auto f = static_cast<TriangleFeature>(feature);
  return f == TriangleFeature::kFace ? 0 : (f >= TriangleFeature::kEdgeAB ? 1 : 2);
}
bool sameContact(const EfContactData& a, const EfContactData& b, size_t i) {
  if (a.in_contact[i] != b.in_contact[i] || featureClass(a.feature[i]) != featureClass(b.feature[i])) return false;
  const Eigen::Map<const Eigen::Vector3d> qa(&a.closest_point[3 * i]), qb(&b.closest_point[3 * i]);
  return (qa - qb).norm() < 1e-8;
}

Eigen::VectorXd collectForces(const EfContactData& d) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(d.force.size()) + 6);
  for (size_t i = 0; i < d.force.size(); ++i) out[static_cast<Eigen::Index>(i)] = d.force[i];
  out.tail<6>() << d.body_force, d.body_moment;
  return out;
}

RigidPose perturb(const RigidPose& pose, const Eigen::Matrix<double, 6, 1>& xi) {
  RigidPose moved;
  moved.translation = pose.translation + xi.head<3>();
  const double angle = xi.tail<3>().norm();
  const Eigen::Matrix3d rotation =
      angle > 0 ? Eigen::AngleAxisd(angle, xi.tail<3>() / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  moved.rotation = rotation * pose.rotation;
  return moved;
}

class EfContactJacobian : public ::testing::TestWithParam<bool> {};

TEST_P(EfContactJacobian, NodeBlocksAndBodyWrenchMatchFiniteDifferences) {
  const bool socket = GetParam();
  const CartilageLayer layer = makeLayer(socket);
  const ElasticFoundationLaw law = makeLaw();
  const RigidPose pose = makePose();
  const NodeCloud cloud = makeNodes(layer, 60, pose, socket ? 11u : 5u);
  const EfContactOptions options;
  EfContactData base;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, Eigen::VectorXd(), RigidTwist(), options, &base);
  ASSERT_GT(base.num_contacts, 20);

  std::vector<unsigned char> unstable(60, 0);
  const int before = test::derivativeChecksRun();
  const Eigen::MatrixXd numerical = test::calcNumericalJacobian(
      [&](const Eigen::VectorXd& x) {
        EfContactData d;
        calcEfContact(layer, law, cloud.nodes, pose, x, Eigen::VectorXd(), RigidTwist(), options, &d);
        for (size_t i = 0; i < 60; ++i) {
          if (!sameContact(d, base, i)) unstable[i] = 1;
        }
        return collectForces(d);
      },
      cloud.x, 1e-10);
  EXPECT_EQ(test::derivativeChecksRun() - before, 1);

  int checked[3] = {0, 0, 0};  // face, edge, vertex features among checked penetrating nodes
  for (int i = 0; i < 60; ++i) {
    if (unstable[static_cast<size_t>(i)]) continue;
    const Eigen::Map<const Eigen::Matrix3d> analytic(&base.node_stiffness[9 * static_cast<size_t>(i)]);
    const Eigen::Matrix3d block = numerical.block<3, 3>(3 * i, 3 * i);
    if (!base.in_contact[static_cast<size_t>(i)]) {
      EXPECT_LT(block.norm(), 1e-6) << "node " << i;
      EXPECT_EQ(analytic.norm(), 0.0);
      continue;
    }
    const auto feature = static_cast<TriangleFeature>(base.feature[static_cast<size_t>(i)]);
    ++checked[featureClass(base.feature[static_cast<size_t>(i)])];
    EXPECT_LT(test::relativeError(block, analytic), 2e-5) << "node " << i << " feature " << int(feature) << "\n"
                                                          << block << "\n" << analytic;
    // Off-diagonal node blocks vanish: f_i depends on x_i only.
    const int j = (i + 1) % 60;
    EXPECT_LT((numerical.block<3, 3>(3 * j, 3 * i)).norm(), 1e-6 * analytic.norm());
    // The body wrench's derivative w.r.t. the node.
    const Eigen::Matrix<double, 6, 3> wrench =
        base.calcBodyWrenchNodeJacobian(i, pose.translation, cloud.x.segment<3>(3 * i));
    EXPECT_LT(test::relativeError(numerical.block<6, 3>(3 * 60, 3 * i), wrench), 2e-5) << "node " << i;
  }
  EXPECT_GT(checked[0], 5);
  if (socket) {  // the concave side exercises the normal's variation at edges and vertices
    EXPECT_GT(checked[1], 3);
    EXPECT_GT(checked[2], 0);
  }
  int stable = 0;
  for (unsigned char u : unstable) stable += !u;
  EXPECT_GE(stable, 55);
}

TEST_P(EfContactJacobian, RigidPoseBlocksMatchFiniteDifferences) {
  const bool socket = GetParam();
  const CartilageLayer layer = makeLayer(socket);
  const ElasticFoundationLaw law = makeLaw();
  const RigidPose pose = makePose();
  const NodeCloud cloud = makeNodes(layer, 60, pose, socket ? 21u : 3u);
  const EfContactOptions options;
  EfContactData base;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, Eigen::VectorXd(), RigidTwist(), options, &base);
  ASSERT_GT(base.num_contacts, 20);
  bool changed = false;
  const int before = test::derivativeChecksRun();
  const Eigen::MatrixXd numerical = test::calcNumericalJacobian(
      [&](const Eigen::VectorXd& xi) {
        EfContactData d;
        calcEfContact(layer, law, cloud.nodes, perturb(pose, xi), cloud.x, Eigen::VectorXd(), RigidTwist(), options, &d);
        for (size_t i = 0; i < 60; ++i) changed = changed || !sameContact(d, base, i);
        return collectForces(d);
      },
      Eigen::VectorXd::Zero(6), 1e-10);
  EXPECT_EQ(test::derivativeChecksRun() - before, 1);
  ASSERT_FALSE(changed) << "a node changed its closest feature under the perturbation";
  for (int i = 0; i < 60; ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 6>> analytic(&base.node_body_stiffness[18 * static_cast<size_t>(i)]);
    const Eigen::Matrix<double, 3, 6> block = numerical.block<3, 6>(3 * i, 0);
    if (!base.in_contact[static_cast<size_t>(i)]) {
      EXPECT_LT(block.norm(), 1e-6);
      continue;
    }
    EXPECT_LT(test::relativeError(block, analytic), 2e-5) << "node " << i << "\n" << block << "\n" << analytic;
  }
  EXPECT_LT(test::relativeError(numerical.block<6, 6>(3 * 60, 0), base.body_stiffness), 2e-5)
      << numerical.block<6, 6>(3 * 60, 0) << "\n" << base.body_stiffness;
}

TEST_P(EfContactJacobian, DampingVelocityBlocksMatchFiniteDifferences) {
  const bool socket = GetParam();
  const CartilageLayer layer = makeLayer(socket);
  const ElasticFoundationLaw law = makeLaw();
  const RigidPose pose = makePose();
  const NodeCloud cloud = makeNodes(layer, 40, pose, 8u);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::VectorXd v(120);
  for (int k = 0; k < 120; ++k) v[k] = 1e-4 * unit(rng);
  const RigidTwist twist{Eigen::Vector3d(2e-5, -1e-5, 3e-5), Eigen::Vector3d(1e-3, 2e-3, -1e-3)};
  const EfContactOptions options;
  EfContactData base;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, v, twist, options, &base);
  ASSERT_GT(base.num_contacts, 10);
  const int before = test::derivativeChecksRun();
  const Eigen::MatrixXd by_v = test::calcNumericalJacobian(
      [&](const Eigen::VectorXd& vv) {
        EfContactData d;
        calcEfContact(layer, law, cloud.nodes, pose, cloud.x, vv, twist, options, &d);
        return collectForces(d);
      },
      v, 1e-9);
  Eigen::VectorXd t0(6);
  t0 << twist.linear, twist.angular;
  const Eigen::MatrixXd by_twist = test::calcNumericalJacobian(
      [&](const Eigen::VectorXd& t) {
        EfContactData d;
        calcEfContact(layer, law, cloud.nodes, pose, cloud.x, v, RigidTwist{t.head<3>(), t.tail<3>()}, options, &d);
        return collectForces(d);
      },
      t0, 1e-9);
  EXPECT_EQ(test::derivativeChecksRun() - before, 2);
  int damped = 0;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Map<const Eigen::Matrix3d> C(&base.node_damping[9 * static_cast<size_t>(i)]);
    const Eigen::Map<const Eigen::Matrix<double, 3, 6>> B(&base.node_body_damping[18 * static_cast<size_t>(i)]);
    if (!base.in_contact[static_cast<size_t>(i)]) continue;
    ++damped;
    EXPECT_LT(test::relativeError(by_v.block<3, 3>(3 * i, 3 * i), C), 1e-6) << i;
    EXPECT_LT(test::relativeError(by_twist.block<3, 6>(3 * i, 0), B), 1e-6) << i;
    if (C.norm() == 0) {  // the damping was limited so as not to pull: no net force, no damping derivative
      EXPECT_EQ(Eigen::Map<const Eigen::Vector3d>(&base.force[3 * static_cast<size_t>(i)]).norm(), 0.0) << i;
      continue;
    }
    EXPECT_NEAR(C.trace(), -175.0, 1e-9);  // −D n nᵀ
  }
  EXPECT_GT(damped, 10);
  EXPECT_LT(test::relativeError(by_twist.block<6, 6>(120, 0), base.body_damping), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BallAndSocket, EfContactJacobian, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return std::string(param_info.param ? "Socket" : "Ball");
                         });

TEST(EfContact, NewtonsThirdLawForForceAndMoment) {
  const CartilageLayer layer = makeLayer(true);
  const ElasticFoundationLaw law = makeLaw();
  const RigidPose pose = makePose();
  const NodeCloud cloud = makeNodes(layer, 200, pose, 99u);
  Eigen::VectorXd v = Eigen::VectorXd::Constant(600, 3e-5);
  EfContactData d;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, v, RigidTwist(), EfContactOptions(), &d);
  ASSERT_GT(d.num_contacts, 50);
  Eigen::Vector3d force = d.body_force, moment = d.body_moment + pose.translation.cross(d.body_force);
  Eigen::Vector3d moment_at_contact_points = Eigen::Vector3d::Zero(), moment_at_nodes = Eigen::Vector3d::Zero();
  double scale = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d f(d.force[3 * i], d.force[3 * i + 1], d.force[3 * i + 2]);
    const Eigen::Vector3d q(d.closest_point[3 * i], d.closest_point[3 * i + 1], d.closest_point[3 * i + 2]);
    force += f;
    moment += cloud.x.segment<3>(3 * i).cross(f);  // about the world origin
    moment_at_nodes += cloud.x.segment<3>(3 * i).cross(f);
    moment_at_contact_points += q.cross(f);
    scale += f.norm();
  }
  EXPECT_LT(force.norm(), 1e-13 * scale);
  EXPECT_LT(moment.norm(), 1e-13 * scale * 0.03);
  // The force on a node acts along the line through its contact point: same moment there.
  EXPECT_LT((moment_at_contact_points - moment_at_nodes).norm(), 1e-12 * scale * 0.03);
  EXPECT_GT(d.total_normal_force_n, 0);
}

TEST(EfContact, SharedPenetratingAreaIsTheRegionAreaOverItsNodes) {
  // Flat layer z = 0; a node grid z = α(x0 − |x − s|) penetrates (z < 0) on two strips,
  // x < s − x0 and x > s + x0: two regions whose exact areas the linear interpolant reproduces.
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(2, 2e-2, 0.0), kH, "plane");
  const ElasticFoundationLaw law = makeLaw();
  const double half = 5e-3, s = 0.7e-3, x0 = 2.13e-3, alpha = 0.02;
  TriMesh grid = test::makeSquareGrid(40, half, 0.0);
  for (int k = 0; k < grid.numVertices(); ++k) grid.vertices(2, k) = alpha * (x0 - std::abs(grid.vertices(0, k) - s));
  const EfNodeSurface nodes = makeEfNodeSurface(grid);
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(grid.vertices.data(), grid.vertices.size());
  EfContactOptions options;
  options.area_mode = EfAreaMode::kSharedPenetrating;
  EfContactData d;
  calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), options, &d);
  int left = 0, right = 0;
  for (int k = 0; k < grid.numVertices(); ++k) {
    const double xk = grid.vertices(0, k);
    const bool expected = xk < s - x0 || xk > s + x0;
    ASSERT_EQ(d.in_contact[static_cast<size_t>(k)] != 0, expected) << k;
    if (expected) ++(xk < s ? left : right);
  }
  const double width = 2 * half, slope_factor = std::sqrt(1 + alpha * alpha);  // the strips are tilted
  const double left_area = slope_factor * width * (s - x0 + half), right_area = slope_factor * width * (half - s - x0);
  for (int k = 0; k < grid.numVertices(); ++k) {
    if (!d.in_contact[static_cast<size_t>(k)]) continue;
    const double expected = grid.vertices(0, k) < s ? left_area / left : right_area / right;
    EXPECT_NEAR(d.area_m2[static_cast<size_t>(k)], expected, 1e-12 * expected) << k;
  }
  EXPECT_NEAR(d.contact_area_m2, left_area + right_area, 1e-12 * (left_area + right_area));

  // Its Jacobian is the tributary-mode Jacobian with the shared areas frozen.
  EfNodeSurface frozen = nodes;
  for (size_t k = 0; k < frozen.tributary_area_m2.size(); ++k) frozen.tributary_area_m2[k] = d.area_m2[k];
  EfContactData t;
  calcEfContact(layer, law, frozen, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &t);
  for (size_t k = 0; k < d.node_stiffness.size(); ++k) EXPECT_DOUBLE_EQ(d.node_stiffness[k], t.node_stiffness[k]);
  for (size_t k = 0; k < d.force.size(); ++k) EXPECT_DOUBLE_EQ(d.force[k], t.force[k]);
}

TEST(EfContact, TributaryAreasSumToTheSurfaceArea) {
  const TriMesh grid = test::makeSquareGrid(10, 1e-2, 0.0);
  const std::vector<double> area = calcTributaryAreas(grid.triangles, grid.vertices);
  double total = 0;
  for (double a : area) total += a;
  EXPECT_NEAR(total, 4e-4, 1e-16);
  EXPECT_NEAR(area[12], 4e-6, 1e-18);  // an interior node of a uniform grid: one cell
  const TriMesh ball = makeIcosphere(1.0, 3);
  double sphere = 0;
  for (double a : calcTributaryAreas(ball.triangles, ball.vertices)) sphere += a;
  EXPECT_NEAR(sphere, 4 * M_PI, 0.02 * 4 * M_PI);
}

TEST(EfContact, WarmStartGivesTheSameAnswer) {
  const CartilageLayer layer = makeLayer(true);
  const ElasticFoundationLaw law = makeLaw();
  const RigidPose pose = makePose();
  const NodeCloud cloud = makeNodes(layer, 100, pose, 4u);
  EfContactData warm, cold;
  EfContactOptions no_hint;
  no_hint.warm_start = false;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &warm);
  Eigen::VectorXd moved = cloud.x;
  moved.array() += 1e-6;
  calcEfContact(layer, law, cloud.nodes, pose, moved, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &warm);
  calcEfContact(layer, law, cloud.nodes, pose, moved, Eigen::VectorXd(), RigidTwist(), no_hint, &cold);
  EXPECT_EQ(warm.in_contact, cold.in_contact);
  EXPECT_EQ(warm.force, cold.force);
  for (size_t i = 0; i < 100; ++i) {
    if (warm.queried[i]) EXPECT_DOUBLE_EQ(warm.penetration_m[i], cold.penetration_m[i]);
    else EXPECT_GE(warm.penetration_m[i], cold.penetration_m[i]);  // a culled clear node: a bound
  }
  // Without culling inside the search distance, every signed distance is exact.
  EfContactOptions hints_only;
  hints_only.cull_outside_nodes = false;
  EfContactData exact;
  calcEfContact(layer, law, cloud.nodes, pose, cloud.x, Eigen::VectorXd(), RigidTwist(), hints_only, &exact);
  calcEfContact(layer, law, cloud.nodes, pose, moved, Eigen::VectorXd(), RigidTwist(), hints_only, &exact);
  for (size_t i = 0; i < 100; ++i) EXPECT_DOUBLE_EQ(exact.penetration_m[i], cold.penetration_m[i]);
  EXPECT_EQ(warm.num_contacts, cold.num_contacts);
}

TEST(EfContact, MotionCullingIsExactAndSkipsFarNodes) {
  // Nodes scattered through a box around the ball (most far from it), moving randomly and with
  // the body over 30 steps: every warm evaluation equals a cold one.
  const CartilageLayer layer = makeLayer(false);
  const ElasticFoundationLaw law = makeLaw();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> box(-1.3 * kRadius, 1.3 * kRadius), step(-0.1e-3, 0.1e-3);
  const int count = 400;
  Eigen::VectorXd x(3 * count);
  for (int k = 0; k < 3 * count; ++k) x[k] = box(rng);
  for (int i = 0; i < count / 2; ++i) {  // half of them near the surface
    x.segment<3>(3 * i) = (0.992 * kRadius + 2 * step(rng)) * x.segment<3>(3 * i).normalized();
  }
  EfNodeSurface nodes;
  nodes.tributary_area_m2.assign(static_cast<size_t>(count), 2e-7);
  EfContactOptions cold_options;
  cold_options.warm_start = false;
  EfContactData warm, warm_shared;
  RigidPose pose;
  int queries = 0, contacts = 0, left_contact = 0;
  std::vector<unsigned char> last_contact(static_cast<size_t>(count), 0);
  for (int s = 0; s < 30; ++s) {
    for (int k = 0; k < 3 * count; ++k) x[k] += step(rng);
    pose.translation += Eigen::Vector3d(step(rng), step(rng), step(rng));
    pose.rotation = Eigen::AngleAxisd(0.01 * s, Eigen::Vector3d(0, 0, 1)).toRotationMatrix();
    EfContactData cold;
    // Velocities into the layer, so damping blocks are written too; one step without Jacobians
    // in between. The reused data zeroes only the blocks it wrote: nodes that left the contact
    // must read zero like a fresh evaluation's.
    const Eigen::VectorXd v = -0.01 * x;
    if (s == 15) {
      EfContactOptions no_jacobians;
      no_jacobians.compute_jacobians = false;
      calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), no_jacobians, &warm);
      ASSERT_TRUE(warm.node_stiffness.empty());
      no_jacobians.area_mode = EfAreaMode::kSharedPenetrating;  // the same history for both
      calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), no_jacobians, &warm_shared);
    }
    calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), EfContactOptions(), &warm);
    calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), cold_options, &cold);
    ASSERT_EQ(warm.in_contact, cold.in_contact) << "step " << s;
    ASSERT_EQ(warm.force, cold.force) << "step " << s;
    ASSERT_EQ(warm.node_stiffness, cold.node_stiffness) << "step " << s;
    ASSERT_EQ(warm.node_body_stiffness, cold.node_body_stiffness) << "step " << s;
    ASSERT_EQ(warm.node_damping, cold.node_damping) << "step " << s;
    ASSERT_EQ(warm.node_body_damping, cold.node_body_damping) << "step " << s;
    ASSERT_EQ(cold.num_queries, count);
    for (int i = 0; i < count; ++i) {
      const size_t k = static_cast<size_t>(i);
      if (warm.queried[k]) {
        ASSERT_EQ(warm.penetration_m[k], cold.penetration_m[k]) << "step " << s << " node " << i;
      } else {  // culled clear node: an upper bound of its (negative) signed distance, or −∞ if far
        ASSERT_LE(cold.penetration_m[k], warm.penetration_m[k]) << "step " << s << " node " << i;
        ASSERT_LT(warm.penetration_m[k], 0.0);
      }
    }
    // Shared-area mode culls the same way (these nodes have no triangles: no regions to complete;
    // see test_ef_contact_shared_culling.cpp for a node surface).
    EfContactOptions shared = EfContactOptions(), shared_cold = cold_options;
    shared.area_mode = shared_cold.area_mode = EfAreaMode::kSharedPenetrating;
    EfContactData cold_shared;
    calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), shared, &warm_shared);
    calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), shared_cold, &cold_shared);
    ASSERT_EQ(warm_shared.in_contact, cold_shared.in_contact) << "step " << s;
    ASSERT_EQ(warm_shared.queried, warm.queried) << "step " << s;
    ASSERT_EQ(warm_shared.penetration_m, warm.penetration_m) << "step " << s;
    queries += warm.num_queries;
    contacts += warm.num_contacts;
    for (size_t k = 0; k < last_contact.size(); ++k) left_contact += last_contact[k] && !warm.in_contact[k];
    last_contact = warm.in_contact;
  }
  EXPECT_GT(left_contact, 30);  // the case the partial reset must get right did occur
  EXPECT_GT(contacts, 30 * 20);
  EXPECT_LT(queries, 30 * count * 3 / 4);  // the far half and the clear near nodes are mostly culled
}

TEST(EfContact, AtTheLayersMarginOnlyNodesUnderneathPenetrate) {
  // An open square layer [−1, 1]² cm at z = 0. Beyond its edge x = 1 cm the closest point is on
  // the boundary edge; a node counts as penetrating only within 60° of the inward normal (−z).
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(4, 1e-2, 0.0), kH, "plane");
  const ElasticFoundationLaw law = makeLaw();
  EfNodeSurface nodes;
  nodes.tributary_area_m2 = {1e-7, 1e-7, 1e-7};
  Eigen::VectorXd x(9);
  x.segment<3>(0) = Eigen::Vector3d(1e-2 + 0.1e-3, 1e-3, -0.05e-3);  // mostly beside the edge: clear
  x.segment<3>(3) = Eigen::Vector3d(1e-2 + 0.05e-3, 1e-3, -0.2e-3);  // mostly under it: penetrating
  x.segment<3>(6) = Eigen::Vector3d(1e-2 - 0.05e-3, 1e-3, -0.2e-3);  // under the face: penetrating
  EfContactData d;
  calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &d);
  EXPECT_FALSE(d.in_contact[0]);
  EXPECT_NEAR(d.penetration_m[0], -std::hypot(0.1e-3, 0.05e-3), 1e-15);
  ASSERT_TRUE(d.in_contact[1]);
  EXPECT_NEAR(d.penetration_m[1], std::hypot(0.05e-3, 0.2e-3), 1e-15);
  const Eigen::Vector3d n1(d.normal[3], d.normal[4], d.normal[5]);
  EXPECT_LT((n1 - Eigen::Vector3d(-0.05e-3, 0, 0.2e-3).normalized()).norm(), 1e-12);  // towards the edge
  ASSERT_TRUE(d.in_contact[2]);
  EXPECT_NEAR(d.penetration_m[2], 0.2e-3, 1e-15);
  EXPECT_NEAR(d.normal[8], 1.0, 1e-15);
}

TEST(EfContact, DampingNeverPulls) {
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(2, 1e-2, 0.0), kH, "plane");
  const ElasticFoundationLaw law = makeLaw();
  EfNodeSurface nodes;
  nodes.tributary_area_m2 = {1e-7};
  Eigen::VectorXd x(3), v(3);
  x << 0.001, 0.002, -0.1 * kH;
  v << 0, 0, 10.0;  // leaving fast: D ḋ = −1750 N ≫ p A
  EfContactData d;
  calcEfContact(layer, law, nodes, RigidPose(), x, v, RigidTwist(), EfContactOptions(), &d);
  EXPECT_EQ(d.num_contacts, 1);
  EXPECT_EQ(d.force[2], 0.0);
  EXPECT_DOUBLE_EQ(d.penetration_rate_m_per_s[0], -10.0);
  for (double c : d.node_damping) EXPECT_EQ(c, 0.0);
  v << 0, 0, -1e-3;  // approaching: the damping adds D·1e-3 N
  calcEfContact(layer, law, nodes, RigidPose(), x, v, RigidTwist(), EfContactOptions(), &d);
  EXPECT_NEAR(d.force[2], 1e-7 * law.calcPressure(0.1 * kH) + 175.0 * 1e-3, 1e-12);
}

TEST(EfContact, DeepInitialPenetrationIsReportedWithNodeAndDepth) {
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(2, 1e-2, 0.0), kH, "condyle");
  const ElasticFoundationLaw law = makeLaw();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(30);
  for (int i = 0; i < 10; ++i) x.segment<3>(3 * i) = Eigen::Vector3d(1e-3 * i, 0, 1e-4);  // clear
  x[3 * 4 + 2] = -0.9 * kH;                                                                // fine
  EXPECT_NEAR(requireNoDeepPenetration(layer, law, RigidPose(), x, "disk 'left'"), 0.9 * kH, 1e-15);
  x[3 * 7 + 2] = -1.2 * kH;  // through the layer
  x[3 * 8 + 2] = -1.0 * kH;
  try {
    requireNoDeepPenetration(layer, law, RigidPose(), x, "disk 'left'");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "disk 'left': node 7");
    EXPECT_NE(e.problem().find("0.48 mm"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("2 node(s)"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("condyle"), std::string::npos) << e.what();
  }
}

TEST(EfContact, RejectsBadPositions) {
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(2, 1e-2, 0.0), kH, "plane");
  const ElasticFoundationLaw law = makeLaw();
  EfNodeSurface nodes;
  nodes.tributary_area_m2 = {1e-7, 1e-7};
  EfContactData d;
  EXPECT_THROW(calcEfContact(layer, law, nodes, RigidPose(), Eigen::VectorXd::Zero(3), Eigen::VectorXd(), RigidTwist(),
                             EfContactOptions(), &d),
               InputError);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  x[4] = std::nan("");
  EXPECT_THROW(calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &d),
               InputError);
  x[4] = 0;
  EXPECT_THROW(calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd::Zero(5), RigidTwist(),
                             EfContactOptions(), &d),
               InputError);
  EXPECT_THROW(requireNoDeepPenetration(layer, law, RigidPose(), Eigen::VectorXd::Constant(3, std::nan("")), "disk"),
               InputError);
}

}  // namespace
}  // namespace jawsim::fem
