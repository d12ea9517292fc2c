// Motion culling of clear nodes in both area modes: a curved, disk-like node surface pressed into
// a curved layer and moved with the layer's body over warm-started evaluations (translations and
// rotations, nodes entering and leaving contact) gives exactly the outputs of a cold, unculled
// evaluation — forces, areas, every Jacobian block, the totals — with fewer BVH queries; in
// shared-area mode the culled vertices of the triangles around the contact regions are queried
// again, and the test checks that such vertices occurred.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fem_disk/contact/contact_builders.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

constexpr double kBallRadius = 10e-3;  // m, the condyle-like layer
constexpr double kH = 0.4e-3;          // m, layer thickness
constexpr double kBallDepth = 4e-3;    // m, the ball's centre below its body's origin
constexpr double kCapRadius = 20e-3;   // m, radius of curvature of the disk-like node surface
constexpr double kDiskRadius = 7e-3;    // m, the node surface's extent (polar grid)

ElasticFoundationLaw makeLaw() {
  ElasticFoundationParameters p;
  p.thickness_m = kH;
  return ElasticFoundationLaw(p);
}

// The ball's articular surface (joint outside; centre kBallDepth below the body origin, so that
// the body's rotations move it), whole (no rim) or only its cap within 18° of the pole (an open
// layer whose rim the node surface overhangs).
CartilageLayer makeBallLayer(bool open_cap) {
  TriMesh sphere = makeIcosphere(kBallRadius, 4, Eigen::Vector3d(0, 0, -kBallDepth));
  if (!open_cap) return CartilageLayer::fromArticularSurface(sphere, kH, "ball");
  std::vector<int> new_index(static_cast<size_t>(sphere.numVertices()), -1);
  std::vector<Eigen::Vector3i> kept;
  TriMesh cap;
  std::vector<Eigen::Vector3d> vertices;
  for (int t = 0; t < sphere.numTriangles(); ++t) {
    const Eigen::Vector3d centroid = (sphere.vertices.col(sphere.triangles(0, t)) +
                                      sphere.vertices.col(sphere.triangles(1, t)) +
                                      sphere.vertices.col(sphere.triangles(2, t))) / 3;
    if (centroid.z() + kBallDepth < 0.95 * kBallRadius) continue;
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      int& index = new_index[static_cast<size_t>(sphere.triangles(k, t))];
      if (index < 0) {
        index = static_cast<int>(vertices.size());
        vertices.push_back(sphere.vertices.col(sphere.triangles(k, t)));
      }
      tri[k] = index;
    }
    kept.push_back(tri);
  }
  cap.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i) cap.vertices.col(static_cast<Eigen::Index>(i)) = vertices[i];
  cap.triangles.resize(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t t = 0; t < kept.size(); ++t) cap.triangles.col(static_cast<Eigen::Index>(t)) = kept[t];
  return CartilageLayer::fromArticularSurface(cap, kH, "ball cap");
}

// A disk-like node surface over the ball's pole: a cap of the sphere of radius kCapRadius, concave
// towards the ball (nearly conforming, as a disk over a condyle), whose centre dips `depth` into
// the ball; it clears the ball with the distance from its centre, so a central patch penetrates.
// Node positions in the world.
struct NodeSheet {
  EfNodeSurface nodes;
  Eigen::VectorXd x;
};
NodeSheet makeSheet(double depth) {
  const double top = kBallRadius - kBallDepth - depth;
  const TriMesh grid = test::makePolarGrid(kDiskRadius, 24, [&](double r) {
    return top - (kCapRadius - std::sqrt(kCapRadius * kCapRadius - r * r));
  });
  NodeSheet sheet;
  sheet.nodes = makeEfNodeSurface(grid);
  sheet.x = Eigen::Map<const Eigen::VectorXd>(grid.vertices.data(), grid.vertices.size());
  return sheet;
}

// The layer's body at step s: it slides, rotates about two axes and moves towards / away from
// the sheet (the sheet's contact patch grows, shrinks and wanders; nodes enter and leave it).
RigidPose poseAt(int s) {
  RigidPose pose;
  const double t = 0.35 * s;
  pose.rotation = (Eigen::AngleAxisd(0.03 * std::sin(t), Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(0.02 * std::sin(0.7 * t + 0.4), Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.25e-3 * std::sin(0.5 * t), 0.15e-3 * std::cos(0.8 * t) - 0.15e-3,
                                     0.1e-3 * std::sin(1.1 * t));
  return pose;
}

// The sheet's node positions and velocities at step s: it deforms a little (a travelling bump)
// besides the body's motion.
Eigen::VectorXd nodesAt(const NodeSheet& sheet, int s) {
  Eigen::VectorXd x = sheet.x;
  for (Eigen::Index i = 0; i < x.size() / 3; ++i) {
    const double u = x[3 * i] / kDiskRadius, w = x[3 * i + 1] / kDiskRadius;
    x[3 * i + 2] += 20e-6 * std::sin(3 * u + 0.6 * s) * std::cos(2 * w - 0.3 * s);
  }
  return x;
}

Eigen::VectorXd velocitiesAt(const NodeSheet& sheet, int s) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(sheet.x.size());
  for (Eigen::Index i = 0; i < v.size() / 3; ++i) {
    v[3 * i] = 1e-3 * std::sin(0.2 * s + i);
    v[3 * i + 2] = 2e-3 * std::cos(0.3 * s + 0.5 * i);
  }
  return v;
}

// The layer feature of node i's closest point — {0, vertex}, {1, edge's vertices} or {2, triangle}
// — whichever of the triangles sharing it the query reported (the hint decides between them).
std::vector<int> featureOf(const CartilageLayer& layer, const EfContactData& d, size_t i) {
  const Eigen::Matrix3Xi& tris = layer.getArticularSurface().triangles;
  const int t = d.triangle[i];
  const auto feature = static_cast<TriangleFeature>(d.feature[i]);
  switch (feature) {
    case TriangleFeature::kVertexA: return {0, tris(0, t)};
    case TriangleFeature::kVertexB: return {0, tris(1, t)};
    case TriangleFeature::kVertexC: return {0, tris(2, t)};
    case TriangleFeature::kFace: return {2, t};
    default: {
      const int k = feature == TriangleFeature::kEdgeAB ? 0 : (feature == TriangleFeature::kEdgeBC ? 1 : 2);
      const int a = tris(k, t), b = tris((k + 1) % 3, t);
      return {1, std::min(a, b), std::max(a, b)};
    }
  }
}

// Every output of a culled evaluation equals the unculled one, except the per-node query results
// of the nodes it culled (an upper bound of a negative signed distance instead of the value).
void expectSameOutputs(const CartilageLayer& layer, const EfContactData& culled, const EfContactData& exact,
                       const std::string& where) {
  ASSERT_EQ(culled.in_contact, exact.in_contact) << where;
  EXPECT_EQ(culled.area_m2, exact.area_m2) << where;
  EXPECT_EQ(culled.pressure_pa, exact.pressure_pa) << where;
  EXPECT_EQ(culled.elastic_force_n, exact.elastic_force_n) << where;
  EXPECT_EQ(culled.penetration_rate_m_per_s, exact.penetration_rate_m_per_s) << where;
  EXPECT_EQ(culled.force, exact.force) << where;
  EXPECT_EQ(culled.node_stiffness, exact.node_stiffness) << where;
  EXPECT_EQ(culled.node_body_stiffness, exact.node_body_stiffness) << where;
  EXPECT_EQ(culled.node_damping, exact.node_damping) << where;
  EXPECT_EQ(culled.node_body_damping, exact.node_body_damping) << where;
  EXPECT_EQ(culled.body_force, exact.body_force) << where;
  EXPECT_EQ(culled.body_moment, exact.body_moment) << where;
  EXPECT_EQ(culled.body_stiffness, exact.body_stiffness) << where;
  EXPECT_EQ(culled.body_damping, exact.body_damping) << where;
  EXPECT_EQ(culled.num_contacts, exact.num_contacts) << where;
  EXPECT_EQ(culled.contact_area_m2, exact.contact_area_m2) << where;
  EXPECT_EQ(culled.total_normal_force_n, exact.total_normal_force_n) << where;
  EXPECT_EQ(culled.max_pressure_pa, exact.max_pressure_pa) << where;
  EXPECT_EQ(culled.max_penetration_m, exact.max_penetration_m) << where;
  EXPECT_EQ(culled.num_clamped, exact.num_clamped) << where;
  for (size_t i = 0; i < culled.in_contact.size(); ++i) {
    if (culled.queried[i]) {
      ASSERT_EQ(culled.penetration_m[i], exact.penetration_m[i]) << where << " node " << i;
      if (std::isfinite(exact.penetration_m[i])) {
        ASSERT_EQ(featureOf(layer, culled, i), featureOf(layer, exact, i)) << where << " node " << i;
      }
      for (int k = 0; k < 3; ++k) {
        // Another triangle along the same edge can report the point: equal to round-off.
        ASSERT_NEAR(culled.closest_point[3 * i + k], exact.closest_point[3 * i + k], 1e-17)
            << where << " node " << i << (culled.in_contact[i] ? " in contact" : " clear");
        ASSERT_EQ(culled.normal[3 * i + k], exact.normal[3 * i + k]) << where << " node " << i;
      }
    } else {  // culled clear node: an upper bound of its (negative) signed distance, or −∞ if far
      ASSERT_LE(exact.penetration_m[i], culled.penetration_m[i]) << where << " node " << i;
      ASSERT_LT(culled.penetration_m[i], 0.0) << where << " node " << i;
    }
  }
}

// The nodes that the first pass of a warm evaluation culls as clear (0 < bound − moved ≤ search)
// and that are vertices of a triangle with a penetrating vertex: those the shared areas need.
int countCulledRegionVertices(const EfContactData& before, const EfContactData& after, const EfNodeSurface& nodes,
                              const RigidPose& pose, const Eigen::VectorXd& x, double search) {
  if (before.clearance_bound_m.size() != after.in_contact.size()) return 0;
  int count = 0;
  std::vector<unsigned char> counted(after.in_contact.size(), 0);
  for (Eigen::Index t = 0; t < nodes.triangles.cols(); ++t) {
    bool touches = false;
    for (int k = 0; k < 3; ++k) touches = touches || after.in_contact[static_cast<size_t>(nodes.triangles(k, t))];
    if (!touches) continue;
    for (int k = 0; k < 3; ++k) {
      const size_t i = static_cast<size_t>(nodes.triangles(k, t));
      const Eigen::Vector3d xi = x.segment<3>(static_cast<Eigen::Index>(3 * i));
      const Eigen::Vector3d y = pose.rotation.transpose() * (xi - pose.translation);
      const Eigen::Vector3d last(before.query_point_body[3 * i], before.query_point_body[3 * i + 1],
                                 before.query_point_body[3 * i + 2]);
      const double clearance = before.clearance_bound_m[i] - (y - last).norm();
      if (clearance > 0 && clearance <= search && !counted[i]) {
        counted[i] = 1;
        ++count;
      }
    }
  }
  return count;
}

struct Case {
  EfAreaMode mode;
  bool open_cap;
};

class EfMotionCulling : public ::testing::TestWithParam<Case> {};

TEST_P(EfMotionCulling, WarmCulledEvaluationsEqualColdOnesWithFewerQueries) {
  const CartilageLayer layer = makeBallLayer(GetParam().open_cap);
  const ElasticFoundationLaw law = makeLaw();
  const NodeSheet sheet = makeSheet(0.2e-3);
  EfContactOptions warm_options, cold_options;
  warm_options.area_mode = cold_options.area_mode = GetParam().mode;
  cold_options.warm_start = false;
  const double search = 2 * kH;  // the default search distance
  EfContactData warm;
  int warm_queries = 0, cold_queries = 0, min_contacts = 1 << 30, max_contacts = 0, entered = 0, left = 0,
      region_vertices_culled = 0;
  std::vector<unsigned char> previous_contact;
  for (int s = 0; s < 40; ++s) {
    const RigidPose pose = poseAt(s);
    const Eigen::VectorXd x = nodesAt(sheet, s), v = velocitiesAt(sheet, s);
    RigidTwist twist;
    twist.linear = Eigen::Vector3d(0.01, -0.02, 0.03);
    twist.angular = Eigen::Vector3d(0.5, -0.3, 0.2);
    const EfContactData before = warm;
    calcEfContact(layer, law, sheet.nodes, pose, x, v, twist, warm_options, &warm);
    EfContactData cold;
    calcEfContact(layer, law, sheet.nodes, pose, x, v, twist, cold_options, &cold);
    ASSERT_EQ(cold.num_queries, sheet.nodes.numNodes());
    expectSameOutputs(layer, warm, cold, "step " + std::to_string(s));
    if (s > 0) {
      warm_queries += warm.num_queries;
      cold_queries += cold.num_queries;
      region_vertices_culled += countCulledRegionVertices(before, warm, sheet.nodes, pose, x, search);
      for (size_t i = 0; i < warm.in_contact.size(); ++i) {
        entered += warm.in_contact[i] && !previous_contact[i];
        left += !warm.in_contact[i] && previous_contact[i];
      }
    }
    previous_contact = warm.in_contact;
    min_contacts = std::min(min_contacts, warm.num_contacts);
    max_contacts = std::max(max_contacts, warm.num_contacts);
  }
  // The motion changes the contact set substantially, and culling saves most queries.
  EXPECT_GT(min_contacts, 10);
  EXPECT_GT(max_contacts, 2 * min_contacts);
  EXPECT_GT(entered, 100);
  EXPECT_GT(left, 100);
  EXPECT_LT(warm_queries, cold_queries / 2) << warm_queries << " of " << cold_queries;
  if (GetParam().mode == EfAreaMode::kSharedPenetrating) {
    // The second pass had work to do: region vertices that the first pass culled.
    EXPECT_GT(region_vertices_culled, 40);
  }
}

INSTANTIATE_TEST_SUITE_P(AreaModes, EfMotionCulling,
                         ::testing::Values(Case{EfAreaMode::kSharedPenetrating, false},
                                           Case{EfAreaMode::kSharedPenetrating, true},
                                           Case{EfAreaMode::kTributary, false}, Case{EfAreaMode::kTributary, true}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(param.param.mode == EfAreaMode::kTributary ? "Tributary" : "Shared") +
                                  (param.param.open_cap ? "OpenCap" : "Ball");
                         });

TEST(EfMotionCulling, NodesThatMayBeWithinTheExactClearanceAreQueried) {
  // With exact_clearance_m = h/4 (DiskBlock's predicted-contact band), every clear node within
  // h/4 of the face is queried in a warm evaluation (its penetration_m and closest feature those
  // of a cold one), while the farther clear nodes are still culled. Without it (the same motion,
  // a second warm data) some culled nodes carry a bound inside the band though they lie outside
  // it: why a caller predicting contacts from penetration_m needs the option, as DiskSet does.
  const CartilageLayer layer = makeBallLayer(true);
  const ElasticFoundationLaw law = makeLaw();
  const NodeSheet sheet = makeSheet(0.2e-3);
  const double band = 0.25 * kH;
  EfContactOptions exact_options, bound_options, cold_options;
  exact_options.area_mode = bound_options.area_mode = cold_options.area_mode = EfAreaMode::kSharedPenetrating;
  exact_options.exact_clearance_m = band;
  cold_options.warm_start = false;
  EfContactData warm, bounded;
  int in_band = 0, culled = 0, misleading_bounds = 0;
  for (int s = 0; s < 40; ++s) {
    const RigidPose pose = poseAt(s);
    const Eigen::VectorXd x = nodesAt(sheet, s);
    auto evaluate = [&](const EfContactOptions& options, EfContactData* data) {
      calcEfContact(layer, law, sheet.nodes, pose, x, Eigen::VectorXd(), RigidTwist(), options, data);
    };
    EfContactData cold;
    evaluate(exact_options, &warm);
    evaluate(bound_options, &bounded);
    evaluate(cold_options, &cold);
    expectSameOutputs(layer, warm, cold, "step " + std::to_string(s));
    for (size_t i = 0; i < cold.in_contact.size(); ++i) {
      if (!bounded.queried[i]) misleading_bounds += bounded.penetration_m[i] > -band && cold.penetration_m[i] <= -band;
      if (!warm.queried[i]) {
        ++culled;
        ASSERT_LE(warm.penetration_m[i], -band) << "step " << s << " node " << i;
        continue;
      }
      if (cold.in_contact[i] || !(cold.penetration_m[i] > -band)) continue;
      ++in_band;
      ASSERT_EQ(warm.penetration_m[i], cold.penetration_m[i]) << "step " << s << " node " << i;
      ASSERT_EQ(featureOf(layer, warm, i), featureOf(layer, cold, i)) << "step " << s << " node " << i;
    }
    for (size_t i = 0; i < cold.in_contact.size(); ++i) {
      if (!cold.in_contact[i] && cold.penetration_m[i] > -band) {
        ASSERT_TRUE(warm.queried[i]) << "step " << s << " node " << i;
      }
    }
  }
  EXPECT_GT(in_band, 40 * 20);
  EXPECT_GT(culled, 40 * 300);
  EXPECT_GT(misleading_bounds, 20);
}

TEST(EfMotionCulling, ANodeBesideTheRimIsNotCulledAsClear) {
  // An open square layer [−1, 1]² cm at z = 0 (normal +z). A node r = 0.2 mm from its edge x = 1 cm,
  // 20° below the face's plane, is clear (outside the 60° cone about −z); turned about the edge
  // to 40° below, it penetrates by r, though it moved only 2 r sin 10° < r and never came nearer
  // the surface: the distance bound must not cull it.
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(4, 1e-2, 0.0), kH, "plane");
  const ElasticFoundationLaw law = makeLaw();
  EfNodeSurface nodes;
  nodes.tributary_area_m2 = {1e-7};
  const double r = 0.2e-3;
  auto beside = [&](double degrees) {
    const double angle = degrees * M_PI / 180;
    return Eigen::Vector3d(1e-2 + r * std::cos(angle), 1e-3, -r * std::sin(angle));
  };
  for (const EfAreaMode mode : {EfAreaMode::kTributary, EfAreaMode::kSharedPenetrating}) {
    EfContactOptions options;
    options.area_mode = mode;
    EfContactData d;
    Eigen::VectorXd x = beside(20);
    calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), options, &d);
    ASSERT_FALSE(d.in_contact[0]);
    EXPECT_NEAR(d.penetration_m[0], -r, 1e-15);
    EXPECT_EQ(d.rim_feature[0], 1);
    x = beside(40);
    ASSERT_LT((beside(40) - beside(20)).norm(), r);
    calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), options, &d);
    EXPECT_EQ(d.num_queries, 1);
    ASSERT_TRUE(d.in_contact[0]);
    EXPECT_NEAR(d.penetration_m[0], r, 1e-15);
  }
  // Under the face the bound culls: a clear node 0.2 mm above it that moves 0.1 mm is not queried.
  EfContactData d;
  Eigen::VectorXd x = Eigen::Vector3d(0, 1e-3, r);
  calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &d);
  EXPECT_EQ(d.rim_feature[0], 0);
  x = Eigen::Vector3d(0, 1e-3, 0.5 * r);
  calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &d);
  EXPECT_EQ(d.num_queries, 0);
  EXPECT_DOUBLE_EQ(d.penetration_m[0], -0.5 * r);
}

}  // namespace
}  // namespace jawsim::fem
