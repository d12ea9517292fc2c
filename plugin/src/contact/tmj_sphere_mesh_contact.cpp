#include "jawsim/plugin/contact/tmj_sphere_mesh_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::contact {
namespace {

SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Pseudo-normals (Bærentzen & Aanæs 2005) of every face, edge (per triangle corner pair) and
// vertex: the sign of (p − x)·n at the closest point x is then right on every feature.
struct PseudoNormals {
  std::vector<Eigen::Vector3d> face;         // by triangle; zero for a degenerate one
  std::vector<Eigen::Vector3d> edge;         // 3 per triangle: (0,1), (1,2), (2,0)
  std::vector<Eigen::Vector3d> vertex;       // by vertex
};

PseudoNormals calcPseudoNormals(const fem::TriMesh& mesh) {
  const int nt = mesh.numTriangles();
  PseudoNormals normals;
  normals.face.assign(nt, Eigen::Vector3d::Zero());
  normals.edge.assign(3 * static_cast<size_t>(nt), Eigen::Vector3d::Zero());
  normals.vertex.assign(mesh.numVertices(), Eigen::Vector3d::Zero());
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_sum;
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3i tri = mesh.triangles.col(t);
    const Eigen::Vector3d n = (mesh.vertices.col(tri[1]) - mesh.vertices.col(tri[0]))
                                  .cross(mesh.vertices.col(tri[2]) - mesh.vertices.col(tri[0]));
    const double area2 = n.norm();
    if (!(area2 > 0)) continue;  // degenerate: contributes nothing
    normals.face[t] = n / area2;
    for (int k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3], l = tri[(k + 2) % 3];
      // (Eigen vectors default-construct uninitialised: start each sum at zero explicitly.)
      edge_sum.try_emplace(std::minmax(i, j), Eigen::Vector3d::Zero()).first->second += normals.face[t];
      const Eigen::Vector3d e1 = mesh.vertices.col(j) - mesh.vertices.col(i);
      const Eigen::Vector3d e2 = mesh.vertices.col(l) - mesh.vertices.col(i);
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      normals.vertex[i] += angle * normals.face[t];
    }
  }
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3i tri = mesh.triangles.col(t);
    for (int k = 0; k < 3; ++k) {
      const auto sum = edge_sum.find(std::minmax(tri[k], tri[(k + 1) % 3]));
      if (sum != edge_sum.end()) normals.edge[3 * static_cast<size_t>(t) + k] = sum->second;
    }
  }
  return normals;
}

}  // namespace

namespace internal {

class TmjSphereMeshContactImpl : public SimTK::Force::Custom::Implementation {
 public:
  TmjSphereMeshContactImpl(const SimTK::GeneralForceSubsystem& forces, std::string name,
                           PenaltyLaw law, SimTK::MobilizedBody mandible, SimTK::Vec3 p_M_center,
                           double radius_m, SimTK::MobilizedBody surface_body,
                           const fem::TriMesh& mesh_B)
      : forces_(forces),
        name_(std::move(name)),
        law_(law),
        mandible_(mandible),
        p_M_center_(p_M_center),
        radius_m_(radius_m),
        surface_body_(surface_body),
        bvh_(mesh_B),
        normals_(calcPseudoNormals(mesh_B)),
        triangles_(mesh_B.triangles) {}

  const std::string& getName() const { return name_; }
  const PenaltyLaw& getLaw() const { return law_; }

  void realizeTopology(SimTK::State& state) const override {
    geometry_index_ = forces_.allocateLazyCacheEntry(
        state, SimTK::Stage::Position, new SimTK::Value<TmjContactGeometry>());
  }

  const TmjContactGeometry& getGeometry(const SimTK::State& state) const {
    if (!forces_.isCacheValueRealized(state, geometry_index_)) {
      SimTK::Value<TmjContactGeometry>::updDowncast(forces_.updCacheEntry(state, geometry_index_)) =
          calcGeometry(state);
      forces_.markCacheValueRealized(state, geometry_index_);
    }
    return SimTK::Value<TmjContactGeometry>::downcast(forces_.getCacheEntry(state, geometry_index_));
  }

  TmjContactKinematics calcKinematics(const SimTK::State& state) const {
    TmjContactKinematics k;
    k.geometry = getGeometry(state);
    const TmjContactGeometry& g = k.geometry;
    if (!g.in_contact) return k;
    const SimTK::Transform& X_GS = surface_body_.getBodyTransform(state);
    const SimTK::Vec3 u_G = X_GS.R() * toVec3(g.direction_B);
    const SimTK::Vec3 p_G_center = mandible_.findStationLocationInGround(state, p_M_center_);
    // δ̇ = −d(|C − x|)/dt = −u·(velocity of C relative to the surface body).
    const SimTK::Vec3 v_G_center = mandible_.findStationVelocityInGround(state, p_M_center_);
    const SimTK::Vec3 v_G_surface_at_center =
        surface_body_.findStationVelocityInGround(state, toVec3(g.p_B_center_m));
    k.penetration_rate_m_per_s = -SimTK::dot(u_G, v_G_center - v_G_surface_at_center);
    k.normal_force_N = law_.calcForce(g.penetration_m, k.penetration_rate_m_per_s);
    k.force_on_mandible_G_N = k.normal_force_N * u_G;
    // Midway between x and the sphere's deepest point C − R·u.
    k.p_G_contact_m = p_G_center - (radius_m_ - g.penetration_m / 2) * u_G;
    return k;
  }

  SimTK::Vec3 calcContactPointInGround(const SimTK::State& state) const {
    const TmjContactGeometry& g = getGeometry(state);
    if (!g.in_contact) return SimTK::Vec3(0);
    const Eigen::Vector3d p_B = g.p_B_closest_m - (g.penetration_m / 2) * g.direction_B;
    return surface_body_.getBodyTransform(state) * toVec3(p_B);
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& /*mobility_forces*/) const override {
    if (!getGeometry(state).in_contact) return;
    const TmjContactKinematics k = calcKinematics(state);
    if (!(k.normal_force_N > 0)) return;
    mandible_.applyForceToBodyPoint(state, mandible_.findStationAtGroundPoint(state, k.p_G_contact_m),
                                    k.force_on_mandible_G_N, body_forces);
    surface_body_.applyForceToBodyPoint(
        state, surface_body_.findStationAtGroundPoint(state, k.p_G_contact_m),
        -k.force_on_mandible_G_N, body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    const TmjContactGeometry& g = getGeometry(state);
    return g.in_contact ? law_.calcPotentialEnergy(g.penetration_m) : 0.0;
  }

 private:
  TmjContactGeometry calcGeometry(const SimTK::State& state) const {
    TmjContactGeometry g;
    const SimTK::Vec3 p_G_center = mandible_.findStationLocationInGround(state, p_M_center_);
    g.p_B_center_m = toEigen(~surface_body_.getBodyTransform(state) * p_G_center);
    g.penetration_m = -std::numeric_limits<double>::infinity();
    const fem::TriangleBvh::ClosestPoint closest =
        bvh_.findClosestPoint(g.p_B_center_m, -1, radius_m_);
    if (closest.triangle < 0) return g;  // nothing within R: clear
    g.triangle = closest.triangle;
    g.p_B_closest_m = closest.point;
    const Eigen::Vector3d n = calcPseudoNormal(closest);
    const Eigen::Vector3d offset = g.p_B_center_m - closest.point;
    const double side = offset.dot(n);
    if (!(side > 0) && !(closest.distance == 0)) {
      g.center_behind_surface = true;
      return g;
    }
    g.penetration_m = radius_m_ - closest.distance;
    // On the surface itself u is undefined; the pseudo-normal is its limit from the front.
    g.direction_B = closest.distance > 0 ? Eigen::Vector3d(offset / closest.distance)
                                         : Eigen::Vector3d(n.normalized());
    g.in_contact = g.penetration_m > 0;
    if (!g.in_contact) g.direction_B.setZero();
    return g;
  }

  Eigen::Vector3d calcPseudoNormal(const fem::TriangleBvh::ClosestPoint& closest) const {
    const int t = closest.triangle;
    const auto edge = [&](int k) { return normals_.edge[3 * static_cast<size_t>(t) + k]; };
    switch (closest.feature) {
      case fem::TriangleFeature::kVertexA: return normals_.vertex[triangles_(0, t)];
      case fem::TriangleFeature::kVertexB: return normals_.vertex[triangles_(1, t)];
      case fem::TriangleFeature::kVertexC: return normals_.vertex[triangles_(2, t)];
      case fem::TriangleFeature::kEdgeAB: return edge(0);
      case fem::TriangleFeature::kEdgeBC: return edge(1);
      case fem::TriangleFeature::kEdgeCA: return edge(2);
      case fem::TriangleFeature::kFace: break;
    }
    return normals_.face[t];
  }

  const SimTK::GeneralForceSubsystem& forces_;
  std::string name_;
  PenaltyLaw law_;
  SimTK::MobilizedBody mandible_;
  SimTK::Vec3 p_M_center_;
  double radius_m_;
  SimTK::MobilizedBody surface_body_;
  fem::TriangleBvh bvh_;
  PseudoNormals normals_;
  Eigen::Matrix3Xi triangles_;
  mutable SimTK::CacheEntryIndex geometry_index_;  // set once, in realizeTopology
};

}  // namespace internal

namespace {

internal::TmjSphereMeshContactImpl* makeImpl(
    const SimTK::GeneralForceSubsystem& forces, const model::JawModel& model, int index,
    const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(index >= 0 && index < static_cast<int>(model.tmj_contacts.size()),
                      "TmjSphereMeshContact", "TMJ contact index " + std::to_string(index) +
                          " is not one of the model's " + std::to_string(model.tmj_contacts.size()),
                      "pass an index into JawModel::tmj_contacts");
  JAWSIM_THROW_UNLESS(mobilized_bodies.size() == model.bodies.size(), "TmjSphereMeshContact",
                      "got " + std::to_string(mobilized_bodies.size()) +
                          " mobilized bodies for a model of " + std::to_string(model.bodies.size()) +
                          " bodies",
                      "pass one MobilizedBody per model body");
  const model::TmjContact& tmj = model.tmj_contacts[index];
  const std::string where = "tmj_contact '" + tmj.name + "'";
  const int num_bodies = static_cast<int>(model.bodies.size());
  JAWSIM_THROW_UNLESS(tmj.condyle_center.body >= 0 && tmj.condyle_center.body < num_bodies &&
                          tmj.surface_body >= 0 && tmj.surface_body < num_bodies,
                      where, "refers to a body that does not exist", "name links of the model");
  JAWSIM_THROW_UNLESS(std::isfinite(tmj.condyle_radius_m) && tmj.condyle_radius_m > 0 &&
                          tmj.condyle_center.p_B_m.allFinite(),
                      where, "condyle radius " + std::to_string(tmj.condyle_radius_m) +
                          " m is not a finite length > 0, or its centre is not finite",
                      "give a finite centre and a positive radius");
  return new internal::TmjSphereMeshContactImpl(
      forces, tmj.name, PenaltyLaw(tmj.law, where), mobilized_bodies[tmj.condyle_center.body],
      toVec3(tmj.condyle_center.p_B_m), tmj.condyle_radius_m, mobilized_bodies[tmj.surface_body],
      tmj.surface_B_m);
}

}  // namespace

TmjSphereMeshContact::TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces,
                                           const model::JawModel& model, int index,
                                           const std::vector<SimTK::MobilizedBody>& mobilized_bodies)
    : SimTK::Force::Custom(forces, makeImpl(forces, model, index, mobilized_bodies)) {}

const internal::TmjSphereMeshContactImpl& TmjSphereMeshContact::getImpl() const {
  return dynamic_cast<const internal::TmjSphereMeshContactImpl&>(getImplementation());
}

const std::string& TmjSphereMeshContact::getName() const { return getImpl().getName(); }
const PenaltyLaw& TmjSphereMeshContact::getLaw() const { return getImpl().getLaw(); }
const TmjContactGeometry& TmjSphereMeshContact::getGeometry(const SimTK::State& state) const {
  return getImpl().getGeometry(state);
}
double TmjSphereMeshContact::getPenetration(const SimTK::State& state) const {
  return getImpl().getGeometry(state).penetration_m;
}
SimTK::Vec3 TmjSphereMeshContact::getForceOnMandibleInGround(const SimTK::State& state) const {
  return getImpl().calcKinematics(state).force_on_mandible_G_N;
}
SimTK::Vec3 TmjSphereMeshContact::getContactPointInGround(const SimTK::State& state) const {
  return getImpl().calcContactPointInGround(state);
}
TmjContactKinematics TmjSphereMeshContact::calcKinematics(const SimTK::State& state) const {
  return getImpl().calcKinematics(state);
}

}  // namespace jawsim::plugin::contact
