#include "jawsim/plugin/contact/tmj_sphere_mesh_contact.h"

#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::contact {
namespace {

// The per-triangle data of the quadrature, computed once in the surface body frame.
struct TriangleData {
  Eigen::Matrix3Xd centroids_m;       // g_t
  std::vector<double> areas_m2;       // A_t (0 for a degenerate triangle)
  Eigen::Matrix3Xd normals;           // n_t, unit (0 for a degenerate triangle)
};

TriangleData calcTriangleData(const fem::TriMesh& mesh) {
  const int nt = mesh.numTriangles();
  TriangleData data;
  data.centroids_m.resize(3, nt);
  data.areas_m2.assign(static_cast<size_t>(nt), 0.0);
  data.normals = Eigen::Matrix3Xd::Zero(3, nt);
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t));
    data.centroids_m.col(t) = (a + b + c) / 3.0;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double twice_area = n.norm();
    if (!(twice_area > 0)) continue;  // degenerate: no normal, no area, no contribution
    data.areas_m2[static_cast<size_t>(t)] = twice_area / 2;
    data.normals.col(t) = n / twice_area;
  }
  return data;
}

}  // namespace

namespace internal {

/// One triangle of the sum, at one configuration (surface body frame).
struct TmjTriangleContact {
  int triangle = -1;
  double area_m2 = 0;
  double penetration_m = 0;                          // δ_t > 0
  Eigen::Vector3d u_B = Eigen::Vector3d::Zero();     // (C − g_t)/d_t
};

/// The Position-stage cache entry: the summary, the contributing triangles (for the velocity-
/// dependent dissipation), and the BVH query's scratch vector (kept here, per state, so that
/// the force element stays a pure function of the state and allocation-free once grown).
struct TmjContactCache {
  TmjContactGeometry geometry;
  std::vector<TmjTriangleContact> contacts;
  std::vector<int> candidates;
};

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
        triangles_(calcTriangleData(mesh_B)) {}

  const std::string& getName() const { return name_; }
  const PenaltyLaw& getLaw() const { return law_; }

  void realizeTopology(SimTK::State& state) const override {
    cache_index_ = forces_.allocateLazyCacheEntry(state, SimTK::Stage::Position,
                                                  new SimTK::Value<TmjContactCache>());
  }

  const TmjContactCache& getCache(const SimTK::State& state) const {
    if (!forces_.isCacheValueRealized(state, cache_index_)) {
      // Filled in place, so the vectors keep their capacity from one evaluation to the next.
      updateCache(state,
                  SimTK::Value<TmjContactCache>::updDowncast(forces_.updCacheEntry(state, cache_index_)));
      forces_.markCacheValueRealized(state, cache_index_);
    }
    return SimTK::Value<TmjContactCache>::downcast(forces_.getCacheEntry(state, cache_index_));
  }

  const TmjContactGeometry& getGeometry(const SimTK::State& state) const { return getCache(state).geometry; }

  /// F in B [N], and the velocity of C relative to the surface body in B [m/s].
  Eigen::Vector3d calcForceInB(const SimTK::State& state, const TmjContactCache& cache,
                               Eigen::Vector3d* v_B_relative) const {
    const SimTK::Vec3 v_G_center = mandible_.findStationVelocityInGround(state, p_M_center_);
    const SimTK::Vec3 v_G_surface_at_center =
        surface_body_.findStationVelocityInGround(state, toVec3(cache.geometry.p_B_center_m));
    *v_B_relative = toEigen(~surface_body_.getBodyRotation(state) * (v_G_center - v_G_surface_at_center));
    Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
    for (const TmjTriangleContact& c : cache.contacts) {
      // δ̇_t = −d|C − g_t|/dt = −u_t·(v_C − v_S(g_t)) = −u_t·(v_C − v_S(C)).
      const double rate = -c.u_B.dot(*v_B_relative);
      force_B += (c.area_m2 * law_.calcForce(c.penetration_m, rate)) * c.u_B;
    }
    return force_B;
  }

  TmjContactKinematics calcKinematics(const SimTK::State& state) const {
    const TmjContactCache& cache = getCache(state);
    TmjContactKinematics k;
    k.geometry = cache.geometry;
    if (!cache.geometry.in_contact) return k;
    Eigen::Vector3d v_B_relative;
    const Eigen::Vector3d force_B = calcForceInB(state, cache, &v_B_relative);
    k.normal_force_N = force_B.norm();
    if (k.normal_force_N > 0) k.geometry.direction_B = force_B / k.normal_force_N;
    k.penetration_rate_m_per_s = -k.geometry.direction_B.dot(v_B_relative);
    k.force_on_mandible_G_N = surface_body_.getBodyRotation(state) * toVec3(force_B);
    k.p_G_contact_m = surface_body_.getBodyTransform(state) * toVec3(cache.geometry.p_B_center_m);
    return k;
  }

  SimTK::Vec3 calcContactPointInGround(const SimTK::State& state) const {
    const TmjContactGeometry& g = getGeometry(state);
    if (!g.in_contact) return SimTK::Vec3(0);
    return surface_body_.getBodyTransform(state) * toVec3(g.p_B_center_m);
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& /*mobility_forces*/) const override {
    const TmjContactCache& cache = getCache(state);
    if (!cache.geometry.in_contact) return;
    Eigen::Vector3d v_B_relative;
    const SimTK::Vec3 force_G =
        surface_body_.getBodyRotation(state) * toVec3(calcForceInB(state, cache, &v_B_relative));
    // Both at C: on the mandible its station, on the surface body the material point there.
    mandible_.applyForceToBodyPoint(state, p_M_center_, force_G, body_forces);
    surface_body_.applyForceToBodyPoint(state, toVec3(cache.geometry.p_B_center_m), -force_G, body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    return getGeometry(state).potential_energy_J;
  }

 private:
  void updateCache(const SimTK::State& state, TmjContactCache& cache) const {
    TmjContactGeometry& g = cache.geometry;
    g = TmjContactGeometry();
    cache.contacts.clear();
    const SimTK::Vec3 p_G_center = mandible_.findStationLocationInGround(state, p_M_center_);
    const Eigen::Vector3d center = toEigen(~surface_body_.getBodyTransform(state) * p_G_center);
    g.p_B_center_m = center;
    g.penetration_m = -std::numeric_limits<double>::infinity();
    bvh_.findTrianglesWithin(center, radius_m_, &cache.candidates);
    for (const int t : cache.candidates) {
      const Eigen::Vector3d r = center - triangles_.centroids_m.col(t);
      const double distance_squared = r.squaredNorm();
      if (!(r.dot(triangles_.normals.col(t)) > 0)) {  // behind (or degenerate): no force
        if (distance_squared < radius_m_ * radius_m_ && triangles_.areas_m2[static_cast<size_t>(t)] > 0) {
          g.center_behind_surface = true;
        }
        continue;
      }
      const double distance = std::sqrt(distance_squared);  // > 0: C is strictly in front
      const double penetration = radius_m_ - distance;
      if (penetration > g.penetration_m) g.penetration_m = penetration;
      if (!(penetration > 0)) continue;
      TmjTriangleContact c;
      c.triangle = t;
      c.area_m2 = triangles_.areas_m2[static_cast<size_t>(t)];
      c.penetration_m = penetration;
      c.u_B = r / distance;
      cache.contacts.push_back(c);
      g.contact_area_m2 += c.area_m2;
      g.elastic_force_B_N += (c.area_m2 * law_.calcForce(penetration, 0.0)) * c.u_B;
      g.potential_energy_J += c.area_m2 * law_.calcPotentialEnergy(penetration);
      if (g.triangle < 0 || penetration >= g.penetration_m) {
        g.triangle = t;
        g.p_B_closest_m = triangles_.centroids_m.col(t);
      }
    }
    g.num_contact_triangles = static_cast<int>(cache.contacts.size());
    g.in_contact = g.num_contact_triangles > 0;
    const double elastic = g.elastic_force_B_N.norm();
    if (elastic > 0) g.direction_B = g.elastic_force_B_N / elastic;
  }

  const SimTK::GeneralForceSubsystem& forces_;
  std::string name_;
  PenaltyLaw law_;
  SimTK::MobilizedBody mandible_;
  SimTK::Vec3 p_M_center_;
  double radius_m_;
  SimTK::MobilizedBody surface_body_;
  fem::TriangleBvh bvh_;
  TriangleData triangles_;
  mutable SimTK::CacheEntryIndex cache_index_;  // set once, in realizeTopology
};

}  // namespace internal

namespace {

/// The element for a sphere (centre `center` on one body, radius `radius_m`) against a mesh
/// on another; `where` names the model element in messages.
internal::TmjSphereMeshContactImpl* makeImpl(
    const SimTK::GeneralForceSubsystem& forces, const model::JawModel& model,
    const std::vector<SimTK::MobilizedBody>& mobilized_bodies, const std::string& where,
    const std::string& name, const model::BodyPoint& center, double radius_m, int surface_body,
    const fem::TriMesh& surface_B_m, const model::PenaltyLaw& law) {
  JAWSIM_THROW_UNLESS(mobilized_bodies.size() == model.bodies.size(), "TmjSphereMeshContact",
                      "got " + std::to_string(mobilized_bodies.size()) +
                          " mobilized bodies for a model of " + std::to_string(model.bodies.size()) +
                          " bodies",
                      "pass one MobilizedBody per model body");
  const int num_bodies = static_cast<int>(model.bodies.size());
  JAWSIM_THROW_UNLESS(center.body >= 0 && center.body < num_bodies && surface_body >= 0 &&
                          surface_body < num_bodies,
                      where, "refers to a body that does not exist", "name links of the model");
  JAWSIM_THROW_UNLESS(std::isfinite(radius_m) && radius_m > 0 && center.p_B_m.allFinite(), where,
                      "sphere radius " + std::to_string(radius_m) +
                          " m is not a finite length > 0, or its centre is not finite",
                      "give a finite centre and a positive radius");
  return new internal::TmjSphereMeshContactImpl(forces, name, PenaltyLaw(law, where),
                                                mobilized_bodies[center.body], toVec3(center.p_B_m),
                                                radius_m, mobilized_bodies[surface_body], surface_B_m);
}

internal::TmjSphereMeshContactImpl* makeTmjImpl(
    const SimTK::GeneralForceSubsystem& forces, const model::JawModel& model, int index,
    const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(index >= 0 && index < static_cast<int>(model.tmj_contacts.size()),
                      "TmjSphereMeshContact", "TMJ contact index " + std::to_string(index) +
                          " is not one of the model's " + std::to_string(model.tmj_contacts.size()),
                      "pass an index into JawModel::tmj_contacts");
  const model::TmjContact& tmj = model.tmj_contacts[index];
  return makeImpl(forces, model, mobilized_bodies, "tmj_contact '" + tmj.name + "'", tmj.name,
                  tmj.condyle_center, tmj.condyle_radius_m, tmj.surface_body, tmj.surface_B_m, tmj.law);
}

}  // namespace

TmjSphereMeshContact::TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces,
                                           const model::JawModel& model, int index,
                                           const std::vector<SimTK::MobilizedBody>& mobilized_bodies)
    : SimTK::Force::Custom(forces, makeTmjImpl(forces, model, index, mobilized_bodies)) {}

TmjSphereMeshContact::TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces,
                                           internal::TmjSphereMeshContactImpl* implementation)
    : SimTK::Force::Custom(forces, implementation) {}

TmjSphereMeshContact TmjSphereMeshContact::makeToothContact(
    SimTK::GeneralForceSubsystem& forces, const model::JawModel& model, int index,
    const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(index >= 0 && index < static_cast<int>(model.tooth_contacts.size()),
                      "TmjSphereMeshContact", "tooth contact index " + std::to_string(index) +
                          " is not one of the model's " + std::to_string(model.tooth_contacts.size()),
                      "pass an index into JawModel::tooth_contacts");
  const model::ToothContact& tooth = model.tooth_contacts[index];
  return TmjSphereMeshContact(
      forces, makeImpl(forces, model, mobilized_bodies, "tooth_contact '" + tooth.name + "'", tooth.name,
                       tooth.tooth, tooth.radius_m, tooth.surface_body, tooth.surface_B_m, tooth.law));
}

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
