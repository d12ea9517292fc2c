#include "jawsim/fem_disk/contact/ef_contact.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

// On the articular face's boundary (the layer's rim), a node counts as penetrating only inside a
// cone of this half-angle cosine about the inward pseudo-normal.
constexpr double kBoundaryConeCosine = 0.5;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// The signed penetration of a body-frame point against the articular face, with the contact
// normal and its derivative (body frame).
struct NodeQuery {
  int triangle = -1;
  TriangleFeature feature = TriangleFeature::kFace;
  double penetration = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Matrix3d normal_derivative = Eigen::Matrix3d::Zero();  // ∂n/∂y
  bool rim = false;  // the closest point is on the layer's boundary (a boundary edge or vertex)
};

NodeQuery queryNode(const CartilageLayer& layer, const Eigen::Vector3d& y, int hint, double max_distance) {
  NodeQuery q;
  const TriangleBvh::ClosestPoint cp = layer.getBvh().findClosestPoint(y, hint, max_distance);
  if (cp.triangle < 0) return q;
  q.triangle = cp.triangle;
  q.feature = cp.feature;
  q.closest = cp.point;
  const Eigen::Vector3d w = y - cp.point;
  const double r = w.norm();
  const int t = cp.triangle;
  if (cp.feature == TriangleFeature::kFace) {
    const Eigen::Vector3d n = layer.getTriangleNormals().col(t);
    q.penetration = -w.dot(n);
    q.normal = n;
    return q;
  }
  const TriMesh& mesh = layer.getArticularSurface();
  Eigen::Vector3d pseudo;
  bool boundary = false;
  Eigen::Vector3d edge_direction = Eigen::Vector3d::Zero();
  bool is_edge = false;
  auto edge_slot = [&](int k) {
    is_edge = true;
    pseudo = layer.getEdgeNormals().col(3 * t + k);
    boundary = layer.getBoundaryEdges()[static_cast<size_t>(3 * t + k)] != 0;
    edge_direction = (mesh.vertices.col(mesh.triangles((k + 1) % 3, t)) - mesh.vertices.col(mesh.triangles(k, t))).normalized();
  };
  auto vertex_slot = [&](int k) {
    const int v = mesh.triangles(k, t);
    pseudo = layer.getVertexNormals().col(v);
    boundary = layer.getBoundaryVertices()[static_cast<size_t>(v)] != 0;
  };
  switch (cp.feature) {
    case TriangleFeature::kEdgeAB: edge_slot(0); break;
    case TriangleFeature::kEdgeBC: edge_slot(1); break;
    case TriangleFeature::kEdgeCA: edge_slot(2); break;
    case TriangleFeature::kVertexA: vertex_slot(0); break;
    case TriangleFeature::kVertexB: vertex_slot(1); break;
    default: vertex_slot(2); break;
  }
  q.rim = boundary;
  if (!(r > 1e-15 * layer.getMeasuredThickness())) {  // on the surface: no penetration
    q.penetration = 0;
    q.normal = pseudo;
    return q;
  }
  const double cosine = w.dot(pseudo) / r;
  const bool penetrating = boundary ? cosine <= -kBoundaryConeCosine : cosine < 0;
  if (!penetrating) {
    q.penetration = -r;
    q.normal = pseudo;
    return q;
  }
  q.penetration = r;
  q.normal = -w / r;
  Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - q.normal * q.normal.transpose();
  if (is_edge) projector -= edge_direction * edge_direction.transpose();
  q.normal_derivative = -projector / r;
  return q;
}

// Area of the part of a triangle where the linear interpolant of (a, b, c) is positive, as a fraction.
double calcPositiveFraction(double a, double b, double c) {
  const int positive = (a > 0) + (b > 0) + (c > 0);
  if (positive == 0) return 0.0;
  if (positive == 3) return 1.0;
  if (positive == 1) {
    const double p = a > 0 ? a : (b > 0 ? b : c);
    const double n1 = a > 0 ? b : a;
    const double n2 = c > 0 ? b : c;
    return p * p / ((p - n1) * (p - n2));
  }
  const double n = a <= 0 ? a : (b <= 0 ? b : c);
  const double p1 = a <= 0 ? b : a;
  const double p2 = c <= 0 ? b : c;
  return 1.0 - n * n / ((n - p1) * (n - p2));
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

void requirePositions(const Eigen::Ref<const Eigen::VectorXd>& x, int num_nodes, const std::string& what) {
  JAWSIM_THROW_UNLESS(x.size() == 3 * static_cast<Eigen::Index>(num_nodes), "calcEfContact",
                      what + " has " + std::to_string(x.size()) + " entries, expected 3 × " +
                          std::to_string(num_nodes),
                      "pass one 3-vector per contact node");
  JAWSIM_THROW_UNLESS(x.allFinite(), "calcEfContact", what + " has a non-finite entry",
                      "check the state for NaN or Inf");
}

// Zeroes the force and Jacobian blocks. The last call wrote them for its nodes in contact only, so
// when the arrays still have this call's sizes only those nodes' blocks are zeroed (most of a
// surface is clear of a layer). Must run before in_contact is reset.
void resetNodeBlocks(size_t n, bool jacobians, EfContactData* data) {
  EfContactData& d = *data;
  const bool sized = d.in_contact.size() == n && d.force.size() == 3 * n &&
                     (!jacobians || (d.node_stiffness.size() == 9 * n && d.node_body_stiffness.size() == 18 * n &&
                                     d.node_damping.size() == 9 * n && d.node_body_damping.size() == 18 * n));
  if (!sized) {
    d.force.assign(3 * n, 0.0);
    if (jacobians) {
      d.node_stiffness.assign(9 * n, 0.0);
      d.node_body_stiffness.assign(18 * n, 0.0);
      d.node_damping.assign(9 * n, 0.0);
      d.node_body_damping.assign(18 * n, 0.0);
    }
  } else {
    const auto zero = [](std::vector<double>& values, size_t block, size_t node) {
      std::fill_n(values.begin() + static_cast<std::ptrdiff_t>(block * node), block, 0.0);
    };
    for (size_t i = 0; i < n; ++i) {
      if (!d.in_contact[i]) continue;
      zero(d.force, 3, i);
      if (!jacobians) continue;
      zero(d.node_stiffness, 9, i);
      zero(d.node_body_stiffness, 18, i);
      zero(d.node_damping, 9, i);
      zero(d.node_body_damping, 18, i);
    }
  }
  if (!jacobians) {  // no blocks are written: none could be known to be zero later
    d.node_stiffness.clear();
    d.node_body_stiffness.clear();
    d.node_damping.clear();
    d.node_body_damping.clear();
  }
}

}  // namespace

std::vector<double> calcTributaryAreas(const Eigen::Matrix3Xi& triangles, const Eigen::Matrix3Xd& x) {
  const Eigen::Index n = x.cols();
  JAWSIM_THROW_UNLESS(x.allFinite(), "calcTributaryAreas", "a position is not finite", "check the positions");
  std::vector<double> area(static_cast<size_t>(n), 0.0);
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      JAWSIM_THROW_UNLESS(triangles(k, t) >= 0 && triangles(k, t) < n, "calcTributaryAreas: triangle " + std::to_string(t),
                          "vertex index " + std::to_string(triangles(k, t)) + " is outside [0, " + std::to_string(n) + ")",
                          "correct the triangle indices");
    }
    const Eigen::Vector3d a = x.col(triangles(0, t)), b = x.col(triangles(1, t)), c = x.col(triangles(2, t));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[static_cast<size_t>(triangles(k, t))] += third;
  }
  return area;
}

EfNodeSurface makeEfNodeSurface(const TriMesh& surface, const std::string& where) {
  JAWSIM_THROW_UNLESS(surface.numVertices() > 0 && surface.numTriangles() > 0, where,
                      "the node surface has no vertices or no triangles", "give the disk's surface mesh");
  EfNodeSurface nodes;
  nodes.triangles = surface.triangles;
  nodes.tributary_area_m2 = calcTributaryAreas(surface.triangles, surface.vertices);
  return nodes;
}

Eigen::Matrix<double, 6, 3> EfContactData::calcBodyWrenchNodeJacobian(int node, const Eigen::Vector3d& body_origin,
                                                                      const Eigen::Vector3d& node_position) const {
  Eigen::Matrix<double, 6, 3> jacobian = Eigen::Matrix<double, 6, 3>::Zero();
  const size_t i = static_cast<size_t>(node);
  if (!in_contact[i]) return jacobian;
  const Eigen::Map<const Eigen::Matrix3d> stiffness(&node_stiffness[9 * i]);
  const Eigen::Vector3d n(normal[3 * i], normal[3 * i + 1], normal[3 * i + 2]);
  const Eigen::Vector3d f = elastic_force_n[i] * n;
  const Eigen::Vector3d r = node_position - body_origin;
  jacobian.topRows<3>() = -stiffness;
  jacobian.bottomRows<3>() = -skew(r) * stiffness + skew(f);
  return jacobian;
}

void calcEfContact(const CartilageLayer& layer, const ElasticFoundationLaw& law, const EfNodeSurface& nodes,
                   const RigidPose& pose, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& v, const RigidTwist& twist,
                   const EfContactOptions& options, EfContactData* data) {
  JAWSIM_ASSERT(data != nullptr);
  const int num_nodes = nodes.numNodes();
  requirePositions(x, num_nodes, "the node positions x");
  const bool damped = v.size() > 0;
  if (damped) requirePositions(v, num_nodes, "the node velocities v");
  const size_t n = static_cast<size_t>(num_nodes);
  EfContactData& d = *data;
  const bool reuse = options.warm_start && d.layer_identity == &layer && d.triangle.size() == n &&
                     d.query_point_body.size() == 3 * n && d.clearance_bound_m.size() == n &&
                     d.rim_feature.size() == n;
  if (!reuse) {
    d.triangle.assign(n, -1);
    d.query_point_body.assign(3 * n, 0.0);
    d.clearance_bound_m.assign(n, 0.0);
    d.rim_feature.assign(n, 0);
    d.layer_identity = &layer;
  }
  d.feature.assign(n, static_cast<signed char>(TriangleFeature::kFace));
  d.penetration_m.assign(n, -std::numeric_limits<double>::infinity());
  resetNodeBlocks(n, options.compute_jacobians, &d);
  d.in_contact.assign(n, 0);
  d.queried.assign(n, 0);
  d.closest_point.assign(3 * n, 0.0);
  d.normal.assign(3 * n, 0.0);
  d.area_m2.assign(n, 0.0);
  d.pressure_pa.assign(n, 0.0);
  d.elastic_force_n.assign(n, 0.0);
  d.penetration_rate_m_per_s.assign(n, 0.0);
  d.body_force.setZero();
  d.body_moment.setZero();
  d.body_stiffness.setZero();
  d.body_damping.setZero();
  d.num_contacts = 0;
  d.contact_area_m2 = 0;
  d.total_normal_force_n = 0;
  d.max_pressure_pa = 0;
  d.max_penetration_m = 0;
  d.num_clamped = 0;
  d.num_queries = 0;

  const double search = options.search_distance_m > 0 ? options.search_distance_m : 2 * law.getThickness();
  const double cull_radius = search + (options.cull_margin_m > 0 ? options.cull_margin_m : search);
  const bool cull_outside = options.cull_outside_nodes;
  const double exact_clearance = std::max(options.exact_clearance_m, 0.0);
  const bool shared = options.area_mode == EfAreaMode::kSharedPenetrating;
  const Eigen::Matrix3d& R = pose.rotation;
  const Eigen::Vector3d& p = pose.translation;
  std::vector<Eigen::Matrix3d> normal_derivative(n, Eigen::Matrix3d::Zero());  // world, in-contact nodes

  // The query of node i at its body-frame position y, into d (and its warm start).
  auto queryInto = [&](size_t i, const Eigen::Vector3d& y) {
    const int hint = reuse ? d.triangle[i] : -1;
    const NodeQuery q = queryNode(layer, y, hint, cull_radius);
    ++d.num_queries;
    d.queried[i] = 1;
    Eigen::Map<Eigen::Vector3d>(&d.query_point_body[3 * i]) = y;
    // A lower bound on the distance for the culling test; none for a penetrating node (it must be
    // queried every time, however deep).
    d.clearance_bound_m[i] = q.triangle < 0 ? cull_radius : std::max(-q.penetration, 0.0);
    // Beside the rim a clear node can turn penetrating without reaching the surface (into the
    // cone of its boundary feature): it is not culled as clear.
    d.rim_feature[i] = q.triangle >= 0 && q.rim ? 1 : 0;
    if (q.triangle >= 0) d.triangle[i] = q.triangle;
    d.penetration_m[i] = -std::numeric_limits<double>::infinity();
    if (q.triangle < 0 || std::abs(q.penetration) > search) return;  // beyond the search distance
    d.feature[i] = static_cast<signed char>(q.feature);
    d.penetration_m[i] = q.penetration;
    Eigen::Map<Eigen::Vector3d>(&d.closest_point[3 * i]) = R * q.closest + p;
    Eigen::Map<Eigen::Vector3d>(&d.normal[3 * i]) = R * q.normal;
    if (q.penetration > 0) {
      d.in_contact[i] = 1;
      normal_derivative[i] = R * q.normal_derivative * R.transpose();
    }
  };
  auto bodyPoint = [&](size_t i) -> Eigen::Vector3d {
    return R.transpose() * (x.segment<3>(static_cast<Eigen::Index>(3 * i)) - p);
  };

  // 1. Queries.
  std::vector<unsigned char> culled_outside(n, 0);  // culled with the bound −clearance in penetration_m
  bool any_culled_outside = false;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d y = bodyPoint(i);
    if (reuse) {
      const Eigen::Map<const Eigen::Vector3d> last_query(&d.query_point_body[3 * i]);
      const double clearance = d.clearance_bound_m[i] - (y - last_query).norm();  // ≤ the current distance
      if (clearance > search) continue;  // culled: still beyond the search distance
      if (cull_outside && clearance > exact_clearance && !d.rim_feature[i]) {  // culled: cannot penetrate yet
        d.penetration_m[i] = -clearance;
        culled_outside[i] = 1;
        any_culled_outside = true;
        continue;
      }
    }
    queryInto(i, y);
  }

  // 1b. Shared areas interpolate the signed values of every vertex of the triangles around the
  // penetrating nodes: query the culled ones among them (repeated in case one of them penetrates
  // after all, which brings in its own triangles).
  if (shared && any_culled_outside) {
    for (bool again = true; again;) {
      again = false;
      for (Eigen::Index t = 0; t < nodes.triangles.cols(); ++t) {
        const size_t a = static_cast<size_t>(nodes.triangles(0, t)), b = static_cast<size_t>(nodes.triangles(1, t)),
                     c = static_cast<size_t>(nodes.triangles(2, t));
        if (!(d.in_contact[a] || d.in_contact[b] || d.in_contact[c])) continue;
        for (const size_t k : {a, b, c}) {
          if (!culled_outside[k]) continue;
          culled_outside[k] = 0;
          queryInto(k, bodyPoint(k));
          if (d.in_contact[k]) again = true;
        }
      }
    }
  }

  // 2. Areas.
  if (options.area_mode == EfAreaMode::kTributary) {
    for (size_t i = 0; i < n; ++i) {
      if (d.in_contact[i]) d.area_m2[i] = nodes.tributary_area_m2[i];
    }
  } else {
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (Eigen::Index t = 0; t < nodes.triangles.cols(); ++t) {
      int first = -1;
      for (int k = 0; k < 3; ++k) {
        const int a = nodes.triangles(k, t);
        if (!d.in_contact[static_cast<size_t>(a)]) continue;
        if (first < 0) first = a;
        else parent[static_cast<size_t>(findRoot(parent, a))] = findRoot(parent, first);
      }
    }
    std::vector<double> region_area(n, 0.0);
    std::vector<int> region_count(n, 0);
    auto signed_value = [&](int a) { return std::max(d.penetration_m[static_cast<size_t>(a)], -search); };
    for (Eigen::Index t = 0; t < nodes.triangles.cols(); ++t) {
      int first = -1;
      for (int k = 0; k < 3 && first < 0; ++k) {
        if (d.in_contact[static_cast<size_t>(nodes.triangles(k, t))]) first = nodes.triangles(k, t);
      }
      if (first < 0) continue;
      const int a = nodes.triangles(0, t), b = nodes.triangles(1, t), c = nodes.triangles(2, t);
      const Eigen::Vector3d xa = x.segment<3>(3 * a), xb = x.segment<3>(3 * b), xc = x.segment<3>(3 * c);
      const double area = 0.5 * (xb - xa).cross(xc - xa).norm();
      region_area[static_cast<size_t>(findRoot(parent, first))] +=
          area * calcPositiveFraction(signed_value(a), signed_value(b), signed_value(c));
    }
    for (size_t i = 0; i < n; ++i) {
      if (d.in_contact[i]) ++region_count[static_cast<size_t>(findRoot(parent, static_cast<int>(i)))];
    }
    for (size_t i = 0; i < n; ++i) {
      if (!d.in_contact[i]) continue;
      const size_t root = static_cast<size_t>(findRoot(parent, static_cast<int>(i)));
      d.area_m2[i] = region_area[root] / region_count[root];
    }
  }

  // 3. Forces and Jacobians.
  const double damping = law.getDamping();
  for (size_t i = 0; i < n; ++i) {
    if (!d.in_contact[i]) continue;
    const Eigen::Vector3d xi = x.segment<3>(static_cast<Eigen::Index>(3 * i));
    const Eigen::Vector3d r = xi - p;
    const Eigen::Vector3d normal(d.normal[3 * i], d.normal[3 * i + 1], d.normal[3 * i + 2]);
    const ElasticFoundationResponse response = law.calcResponse(d.penetration_m[i], d.area_m2[i]);
    d.pressure_pa[i] = response.pressure_pa;
    d.elastic_force_n[i] = response.force_n;
    double damping_force = 0;
    bool damping_active = false;
    if (damped) {
      const Eigen::Vector3d v_rel = v.segment<3>(static_cast<Eigen::Index>(3 * i)) - (twist.linear + twist.angular.cross(r));
      const double rate = -normal.dot(v_rel);
      d.penetration_rate_m_per_s[i] = rate;
      damping_force = damping * rate;
      damping_active = damping > 0;
      if (response.force_n + damping_force < 0) {  // never pull: limit the damping
        damping_force = -response.force_n;
        damping_active = false;
      }
    }
    const double normal_force = response.force_n + damping_force;
    const Eigen::Vector3d f = normal_force * normal;
    Eigen::Map<Eigen::Vector3d>(&d.force[3 * i]) = f;
    d.body_force -= f;
    d.body_moment -= r.cross(f);
    ++d.num_contacts;
    d.contact_area_m2 += d.area_m2[i];
    d.total_normal_force_n += normal_force;
    d.max_pressure_pa = std::max(d.max_pressure_pa, response.pressure_pa);
    d.max_penetration_m = std::max(d.max_penetration_m, d.penetration_m[i]);
    d.num_clamped += response.clamped ? 1 : 0;
    if (!options.compute_jacobians) continue;

    const Eigen::Vector3d f_elastic = response.force_n * normal;
    const Eigen::Matrix3d J = -response.stiffness_n_per_m * normal * normal.transpose() +
                              response.force_n * normal_derivative[i];
    Eigen::Map<Eigen::Matrix3d>(&d.node_stiffness[9 * i]) = J;
    Eigen::Matrix<double, 3, 6> G;
    G.leftCols<3>() = -J;
    G.rightCols<3>() = -skew(f_elastic) + J * skew(r);
    Eigen::Map<Eigen::Matrix<double, 3, 6>>(&d.node_body_stiffness[18 * i]) = G;
    d.body_stiffness.topRows<3>() -= G;
    d.body_stiffness.block<3, 3>(3, 0) += skew(r) * J - skew(f_elastic);
    d.body_stiffness.block<3, 3>(3, 3) += skew(r) * skew(f_elastic) - skew(r) * J * skew(r);
    if (damping_active) {
      const Eigen::Matrix3d C = -damping * normal * normal.transpose();
      Eigen::Map<Eigen::Matrix3d>(&d.node_damping[9 * i]) = C;
      Eigen::Matrix<double, 3, 6> B;
      B.leftCols<3>() = -C;
      B.rightCols<3>() = C * skew(r);
      Eigen::Map<Eigen::Matrix<double, 3, 6>>(&d.node_body_damping[18 * i]) = B;
      d.body_damping.topRows<3>() -= B;
      d.body_damping.bottomRows<3>() -= skew(r) * B;
    }
  }
}

double requireNoDeepPenetration(const CartilageLayer& layer, const ElasticFoundationLaw& law, const RigidPose& pose,
                                const Eigen::Ref<const Eigen::VectorXd>& x, const std::string& where) {
  JAWSIM_THROW_UNLESS(x.size() % 3 == 0 && x.allFinite(), where,
                      "the node positions are not 3N finite numbers", "check the initial state");
  const Eigen::Index n = x.size() / 3;
  const double h = law.getThickness();
  double deepest = -std::numeric_limits<double>::infinity();
  Eigen::Index deepest_node = -1;
  int count = 0;
  int hint = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d y = pose.rotation.transpose() * (x.segment<3>(3 * i) - pose.translation);
    const NodeQuery q = queryNode(layer, y, hint, std::numeric_limits<double>::infinity());
    hint = q.triangle;
    if (q.penetration >= h) ++count;
    if (q.penetration > deepest) {
      deepest = q.penetration;
      deepest_node = i;
    }
  }
  if (count > 0) {
    std::ostringstream os;
    os.precision(6);
    os << "starts " << deepest * 1e3 << " mm deep in the layer '" << layer.getSource() << "', at or beyond its thickness h = "
       << h * 1e3 << " mm (" << count << " node(s) with d ≥ h)";
    throw InputError(where + ": node " + std::to_string(deepest_node), os.str(),
                     "move the disk or the bodies apart in the initial state so that every node starts with d < h");
  }
  return deepest;
}

}  // namespace jawsim::fem
