#include "jawsim/plugin/disk/disk_forces.h"

#include <algorithm>
#include <exception>
#include <utility>

#include <Eigen/Geometry>

#if JAWSIM_HAVE_OPENMP
#include <omp.h>
#endif

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::disk {
namespace internal {

using SimTK::Stage;
using SimTK::State;
using SimTK::Value;

class DiskForcesImpl : public SimTK::Force::Custom::Implementation {
 public:
  DiskForcesImpl(SimTK::SubsystemIndex forces, std::shared_ptr<const DiskSet> disks,
                 std::vector<SimTK::MobilizedBody> mobilized_bodies)
      : forces_(forces), disks_(std::move(disks)), mobilized_bodies_(std::move(mobilized_bodies)) {}

  const DiskSet& getDiskSet() const { return *disks_; }
  const SimTK::MobilizedBody& getMobilizedBody(int body) const {
    JAWSIM_ASSERT(body >= 0 && body < static_cast<int>(mobilized_bodies_.size()));
    return mobilized_bodies_[body];
  }

  void realizeTopology(State& state) const override {
    const int n = disks_->numDisks();
    positions_.resize(n);
    velocities_.resize(n);
    for (int d = 0; d < n; ++d) {
      const fem::FemModel& fem = *disks_->getDisks()[d].fem;
      positions_[d] = state.allocateDiscreteVariable(forces_, Stage::Position,
                                                     new Value<Eigen::VectorXd>(fem.getRestPositions()));
      velocities_[d] = state.allocateDiscreteVariable(
          forces_, Stage::Velocity, new Value<Eigen::VectorXd>(Eigen::VectorXd::Zero(fem.numDofs())));
    }
    linearized_ = state.allocateDiscreteVariable(forces_, Stage::Velocity, new Value<bool>(false));
    evaluation_ = state.allocateLazyCacheEntry(forces_, Stage::Velocity, new Value<DiskEvaluation>());
  }

  bool isLinearized(const State& state) const {
    return Value<bool>::downcast(state.getDiscreteVariable(forces_, linearized_)).get();
  }
  void setLinearized(State& state, bool on) const {
    Value<bool>::updDowncast(state.updDiscreteVariable(forces_, linearized_)).upd() = on;
  }

  const Eigen::VectorXd& getPositions(const State& state, int disk) const {
    return Value<Eigen::VectorXd>::downcast(state.getDiscreteVariable(forces_, positions_[checked(disk)])).get();
  }
  const Eigen::VectorXd& getVelocities(const State& state, int disk) const {
    return Value<Eigen::VectorXd>::downcast(state.getDiscreteVariable(forces_, velocities_[checked(disk)])).get();
  }
  Eigen::VectorXd& updPositions(State& state, int disk) const {
    return Value<Eigen::VectorXd>::updDowncast(state.updDiscreteVariable(forces_, positions_[checked(disk)])).upd();
  }
  Eigen::VectorXd& updVelocities(State& state, int disk) const {
    return Value<Eigen::VectorXd>::updDowncast(state.updDiscreteVariable(forces_, velocities_[checked(disk)])).upd();
  }

  fem::RigidPose getPose(const State& state, int body) const {
    const SimTK::Transform& X_GB = getMobilizedBody(body).getBodyTransform(state);
    fem::RigidPose pose;
    pose.rotation = toEigen(X_GB.R());
    pose.translation = toEigen(X_GB.p());
    return pose;
  }
  fem::RigidTwist getTwist(const State& state, int body) const {
    const SimTK::SpatialVec& V_GB = getMobilizedBody(body).getBodyVelocity(state);
    fem::RigidTwist twist;
    twist.angular = toEigen(V_GB[0]);
    twist.linear = toEigen(V_GB[1]);
    return twist;
  }

  const DiskEvaluation& getEvaluation(const State& state) const {
    if (!state.isCacheValueRealized(forces_, evaluation_)) {
      DiskEvaluation& evaluation =
          Value<DiskEvaluation>::updDowncast(state.updCacheEntry(forces_, evaluation_)).upd();
      evaluate(state, &evaluation);
      state.markCacheValueRealized(forces_, evaluation_);
    }
    return Value<DiskEvaluation>::downcast(state.getCacheEntry(forces_, evaluation_)).get();
  }

  void calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const DiskEvaluation& evaluation = getEvaluation(state);
    const auto& contacts = disks_->getContacts();
    for (size_t c = 0; c < contacts.size(); ++c) {
      getMobilizedBody(contacts[c].body).applyBodyForce(state, evaluation.contact_body_force_G[c], body_forces);
    }
    const auto& ligaments = disks_->getLigaments();
    for (size_t l = 0; l < ligaments.size(); ++l) {
      getMobilizedBody(ligaments[l].body).applyBodyForce(state, evaluation.ligament_body_force_G[l], body_forces);
    }
  }

  // The work of the contact and ligament forces is dissipative or stored in the disks; the
  // elastic-foundation energy is reported by the outputs, not as Simbody potential energy.
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  int checked(int disk) const {
    JAWSIM_ASSERT(disk >= 0 && disk < disks_->numDisks());
    return disk;
  }

  // Whether `evaluation` (the cache entry's last value) holds a full evaluation at the nodes of
  // `state`, with every contact and ligament (a linearised evaluation keeps the full one's data
  // and inputs, so the columns of one Jacobian all expand the same one).
  bool canLinearize(const State& state, const DiskEvaluation& evaluation) const {
    const auto& disks = disks_->getDisks();
    if (evaluation.input_x.size() != disks.size() ||
        evaluation.input_pose.size() != disks_->getContacts().size() ||
        evaluation.input_ligament_pose.size() != disks_->getLigaments().size()) {
      return false;
    }
    for (size_t d = 0; d < disks.size(); ++d) {
      const Eigen::VectorXd& x = getPositions(state, static_cast<int>(d));
      if (evaluation.input_x[d].size() != x.size() || evaluation.input_x[d] != x ||
          evaluation.input_v[d] != getVelocities(state, static_cast<int>(d))) {
        return false;
      }
    }
    return true;
  }

  // (δX, δV) of a body since `pose0`, `twist0`: translation-first (δp, δθ; v_p, ω) for the
  // contacts' Jacobians, rotation-first for the ligaments'.
  static Eigen::Matrix<double, 6, 1> calcDisplacement(const fem::RigidPose& pose, const fem::RigidPose& pose0,
                                                      bool rotation_first) {
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(pose.rotation * pose0.rotation.transpose()));
    const Eigen::Vector3d dtheta = turn.angle() * turn.axis();
    const Eigen::Vector3d dp = pose.translation - pose0.translation;
    Eigen::Matrix<double, 6, 1> d;
    if (rotation_first) {
      d << dtheta, dp;
    } else {
      d << dp, dtheta;
    }
    return d;
  }
  static Eigen::Matrix<double, 6, 1> calcTwistChange(const fem::RigidTwist& twist, const fem::RigidTwist& twist0,
                                                     bool rotation_first) {
    Eigen::Matrix<double, 6, 1> d;
    if (rotation_first) {
      d << twist.angular - twist0.angular, twist.linear - twist0.linear;
    } else {
      d << twist.linear - twist0.linear, twist.angular - twist0.angular;
    }
    return d;
  }

  // The first-order expansion of the full evaluation in `evaluation` to the bodies' motion in
  // `state` (setLinearized): node forces and body wrenches only; everything else stays.
  void evaluateLinearized(const State& state, DiskEvaluation* evaluation) const {
    const auto& disks = disks_->getDisks();
    const auto& contacts = disks_->getContacts();
    const auto& ligaments = disks_->getLigaments();
    for (size_t d = 0; d < disks.size(); ++d) evaluation->node_force_N[d].setZero(disks[d].fem->numDofs());
    for (size_t c = 0; c < contacts.size(); ++c) {
      const DiskContactPair& pair = contacts[c];
      const DiskBody& disk = disks[pair.disk];
      const fem::EfContactData& data = evaluation->contacts[c];
      const Eigen::Matrix<double, 6, 1> dX = calcDisplacement(getPose(state, pair.body), evaluation->input_pose[c], false);
      const Eigen::Matrix<double, 6, 1> dV = calcTwistChange(getTwist(state, pair.body), evaluation->input_twist[c], false);
      Eigen::VectorXd& node_force = evaluation->node_force_N[pair.disk];
      for (size_t k = 0; k < disk.surface_to_node.size(); ++k) {
        if (!data.in_contact[k]) continue;
        const Eigen::Map<const Eigen::Matrix<double, 3, 6>> stiffness(&data.node_body_stiffness[18 * k]);
        const Eigen::Map<const Eigen::Matrix<double, 3, 6>> damping(&data.node_body_damping[18 * k]);
        node_force.segment<3>(3 * disk.surface_to_node[k]) +=
            Eigen::Map<const Eigen::Vector3d>(&data.force[3 * k]) + stiffness * dX + damping * dV;
      }
      Eigen::Matrix<double, 6, 1> wrench;  // (F, M)
      wrench << data.body_force, data.body_moment;
      wrench += data.body_stiffness * dX + data.body_damping * dV;
      evaluation->contact_body_force_G[c] = SimTK::SpatialVec(toVec3(wrench.tail<3>()), toVec3(wrench.head<3>()));
    }
    for (size_t l = 0; l < ligaments.size(); ++l) {
      const DiskLigamentPair& pair = ligaments[l];
      const fem::NodeLigamentData& data = evaluation->ligaments[l];
      Eigen::VectorXd node_forces = data.node_forces;
      fem::Vector6d spatial = data.body_spatial_force;  // (M, F)
      if (pair.ligament.anchor_frame == fem::LigamentAnchorFrame::kBody) {
        const Eigen::Matrix<double, 6, 1> dX =
            calcDisplacement(getPose(state, pair.body), evaluation->input_ligament_pose[l], true);
        const Eigen::Matrix<double, 6, 1> dV =
            calcTwistChange(getTwist(state, pair.body), evaluation->input_ligament_twist[l], true);
        node_forces += data.node_body_jacobian * dX + data.node_body_damping * dV;
        spatial += data.body_body_jacobian * dX + data.body_body_damping * dV;
      }
      const std::vector<int>& nodes = pair.ligament.attachment.getNodes();
      for (size_t j = 0; j < nodes.size(); ++j) {
        evaluation->node_force_N[pair.disk].segment<3>(3 * nodes[j]) += node_forces.segment<3>(3 * j);
      }
      evaluation->ligament_body_force_G[l] = SimTK::SpatialVec(toVec3(spatial.head<3>()), toVec3(spatial.tail<3>()));
    }
    evaluation->contact_reused.assign(contacts.size(), false);
    evaluation->linearized = true;
  }

  void evaluate(const State& state, DiskEvaluation* evaluation) const {
    if (isLinearized(state) && canLinearize(state, *evaluation)) {
      evaluateLinearized(state, evaluation);
      return;
    }
    evaluation->linearized = false;
    const auto& disks = disks_->getDisks();
    const auto& contacts = disks_->getContacts();
    const auto& ligaments = disks_->getLigaments();
    evaluation->contacts.resize(contacts.size());
    evaluation->ligaments.resize(ligaments.size());
    evaluation->contact_body_force_G.resize(contacts.size());
    evaluation->ligament_body_force_G.resize(ligaments.size());
    evaluation->node_force_N.resize(disks.size());
    // The inputs are recorded as this evaluation's only once every contact is computed: an
    // evaluation that throws (a non-finite trial) leaves none that a later one could match.
    const bool had_inputs = evaluation->input_pose.size() == contacts.size() &&
                            evaluation->input_x.size() == disks.size();
    std::vector<const Eigen::VectorXd*> x(disks.size()), v(disks.size());
    std::vector<bool> same_nodes(disks.size());
    for (size_t d = 0; d < disks.size(); ++d) {
      evaluation->node_force_N[d].setZero(disks[d].fem->numDofs());
      x[d] = &getPositions(state, static_cast<int>(d));
      v[d] = &getVelocities(state, static_cast<int>(d));
      same_nodes[d] = had_inputs && evaluation->input_x[d].size() == x[d]->size() &&
                      evaluation->input_x[d] == *x[d] && evaluation->input_v[d] == *v[d];
    }
    evaluation->contact_reused.assign(contacts.size(), false);
    // Which contacts need computing; those are independent of each other (each writes its own
    // data), so they run in parallel, and the results do not depend on the thread count.
    std::vector<fem::RigidPose> poses(contacts.size());
    std::vector<fem::RigidTwist> twists(contacts.size());
    std::vector<int> to_compute;
    for (size_t c = 0; c < contacts.size(); ++c) {
      poses[c] = getPose(state, contacts[c].body);
      twists[c] = getTwist(state, contacts[c].body);
      const bool unchanged = same_nodes[contacts[c].disk] &&
                             poses[c].rotation == evaluation->input_pose[c].rotation &&
                             poses[c].translation == evaluation->input_pose[c].translation &&
                             twists[c].linear == evaluation->input_twist[c].linear &&
                             twists[c].angular == evaluation->input_twist[c].angular;
      evaluation->contact_reused[c] = unchanged;
      if (!unchanged) to_compute.push_back(static_cast<int>(c));
    }
    evaluation->input_pose.clear();
    evaluation->input_x.clear();
    const int num_to_compute = static_cast<int>(to_compute.size());
    // An exception must not leave an OpenMP region (it would terminate the program): the first
    // one is kept and rethrown after the loop, so the stepper can cut the step as it does for a
    // serial evaluation.
    std::exception_ptr failure;
#if JAWSIM_HAVE_OPENMP
    const int threads = std::min(2, omp_get_max_threads());  // two disks: two pairs at a time
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1 && num_to_compute > 1)
#endif
    for (int i = 0; i < num_to_compute; ++i) {
      try {
        const int c = to_compute[i];
        const DiskContactPair& pair = contacts[c];
        const DiskBody& disk = disks[pair.disk];
        const int num_surface = static_cast<int>(disk.surface_to_node.size());
        Eigen::VectorXd surface_x(3 * num_surface), surface_v(3 * num_surface);
        for (int k = 0; k < num_surface; ++k) {
          surface_x.segment<3>(3 * k) = x[pair.disk]->segment<3>(3 * disk.surface_to_node[k]);
          surface_v.segment<3>(3 * k) = v[pair.disk]->segment<3>(3 * disk.surface_to_node[k]);
        }
        fem::calcEfContact(*pair.layer, pair.law, disk.surface, poses[c], surface_x, surface_v, twists[c],
                           pair.options, &evaluation->contacts[c]);
      } catch (...) {
#if JAWSIM_HAVE_OPENMP
#pragma omp critical(jawsim_disk_contact_failure)
#endif
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
    evaluation->input_x.resize(disks.size());
    evaluation->input_v.resize(disks.size());
    for (size_t d = 0; d < disks.size(); ++d) {
      evaluation->input_x[d] = *x[d];
      evaluation->input_v[d] = *v[d];
    }
    evaluation->input_pose = poses;
    evaluation->input_twist = twists;
    for (size_t c = 0; c < contacts.size(); ++c) {
      const DiskContactPair& pair = contacts[c];
      const DiskBody& disk = disks[pair.disk];
      const fem::EfContactData& data = evaluation->contacts[c];
      Eigen::VectorXd& node_force = evaluation->node_force_N[pair.disk];
      for (size_t k = 0; k < disk.surface_to_node.size(); ++k) {
        if (!data.in_contact[k]) continue;
        node_force.segment<3>(3 * disk.surface_to_node[k]) += Eigen::Map<const Eigen::Vector3d>(&data.force[3 * k]);
      }
      evaluation->contact_body_force_G[c] = SimTK::SpatialVec(toVec3(data.body_moment), toVec3(data.body_force));
    }
    fem::NodeLigamentOptions options;
    evaluation->input_ligament_pose.resize(ligaments.size());
    evaluation->input_ligament_twist.resize(ligaments.size());
    for (size_t l = 0; l < ligaments.size(); ++l) {
      const DiskLigamentPair& pair = ligaments[l];
      fem::NodeLigamentData& data = evaluation->ligaments[l];
      evaluation->input_ligament_pose[l] = getPose(state, pair.body);
      evaluation->input_ligament_twist[l] = getTwist(state, pair.body);
      fem::calcNodeLigament(pair.ligament, evaluation->input_ligament_pose[l], evaluation->input_ligament_twist[l],
                            getPositions(state, pair.disk), getVelocities(state, pair.disk), options, &data);
      pair.ligament.attachment.addForceToNodes(data.point_force, evaluation->node_force_N[pair.disk]);
      evaluation->ligament_body_force_G[l] =
          SimTK::SpatialVec(toVec3(data.body_spatial_force.head<3>()), toVec3(data.body_spatial_force.tail<3>()));
    }
  }

  SimTK::SubsystemIndex forces_;
  std::shared_ptr<const DiskSet> disks_;
  std::vector<SimTK::MobilizedBody> mobilized_bodies_;
  // Topology "cache": filled in realizeTopology, constant afterwards (Simbody's convention).
  mutable std::vector<SimTK::DiscreteVariableIndex> positions_, velocities_;
  mutable SimTK::DiscreteVariableIndex linearized_;
  mutable SimTK::CacheEntryIndex evaluation_;
};

}  // namespace internal

DiskForces::DiskForces(SimTK::GeneralForceSubsystem& forces, std::shared_ptr<const DiskSet> disks,
                       std::vector<SimTK::MobilizedBody> mobilized_bodies)
    : SimTK::Force::Custom(forces, new internal::DiskForcesImpl(forces.getMySubsystemIndex(), std::move(disks),
                                                                 std::move(mobilized_bodies))) {}

const internal::DiskForcesImpl& DiskForces::getDiskImpl() const {
  return dynamic_cast<const internal::DiskForcesImpl&>(getImplementation());
}

const DiskSet& DiskForces::getDiskSet() const { return getDiskImpl().getDiskSet(); }
const Eigen::VectorXd& DiskForces::getNodePositions(const SimTK::State& state, int disk) const {
  return getDiskImpl().getPositions(state, disk);
}
const Eigen::VectorXd& DiskForces::getNodeVelocities(const SimTK::State& state, int disk) const {
  return getDiskImpl().getVelocities(state, disk);
}
void DiskForces::setNodePositions(SimTK::State& state, int disk, const Eigen::VectorXd& x) const {
  Eigen::VectorXd& target = getDiskImpl().updPositions(state, disk);
  JAWSIM_ASSERT(x.size() == target.size());
  target = x;
}
void DiskForces::setNodeVelocities(SimTK::State& state, int disk, const Eigen::VectorXd& v) const {
  Eigen::VectorXd& target = getDiskImpl().updVelocities(state, disk);
  JAWSIM_ASSERT(v.size() == target.size());
  target = v;
}
Eigen::VectorXd& DiskForces::updNodePositions(SimTK::State& state, int disk) const {
  return getDiskImpl().updPositions(state, disk);
}
Eigen::VectorXd& DiskForces::updNodeVelocities(SimTK::State& state, int disk) const {
  return getDiskImpl().updVelocities(state, disk);
}
void DiskForces::setLinearized(SimTK::State& state, bool on) const { getDiskImpl().setLinearized(state, on); }
bool DiskForces::isLinearized(const SimTK::State& state) const { return getDiskImpl().isLinearized(state); }
const DiskEvaluation& DiskForces::getEvaluation(const SimTK::State& state) const {
  return getDiskImpl().getEvaluation(state);
}
fem::RigidPose DiskForces::getBodyPose(const SimTK::State& state, int body) const {
  return getDiskImpl().getPose(state, body);
}
fem::RigidTwist DiskForces::getBodyTwist(const SimTK::State& state, int body) const {
  return getDiskImpl().getTwist(state, body);
}
const SimTK::MobilizedBody& DiskForces::getMobilizedBody(int body) const {
  return getDiskImpl().getMobilizedBody(body);
}

}  // namespace jawsim::plugin::disk
