#pragma once
/// @file
/// DiskForces: the FEM disks inside the Simbody State (DESIGN.md, "DiskSubsystem"). A Simbody
/// Force::Custom element that
///  - allocates, per disk, its node positions x [3N, m] (a discrete variable invalidating
///    Stage::Position) and velocities v [3N, m/s] (invalidating Stage::Velocity), so that one
///    State is a complete snapshot of the bodies, activations and disks;
///  - evaluates, lazily once per realized state (a cache entry from Stage::Velocity), the
///    elastic-foundation contacts of every disk surface against its cartilage layers and the
///    disk ligaments, at the layers' current body poses and velocities (fem::calcEfContact,
///    fem::calcNodeLigament), with their Jacobians;
///  - applies the reactions to the rigid bodies (the skull is Ground: its reactions are kept
///    for the outputs only).
/// The disks' own dynamics (elasticity, inertia, damping, weight) are not integrated by Simbody:
/// the coupled backward-Euler stepper (integrate/backward_euler_stepper.h) advances x and v
/// together with the rigid mobilities, reading the node forces evaluated here. Simbody's own
/// integrators would leave the disks frozen, so the scenario runner refuses them for disk models.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/coupling/node_ligament.h"
#include "jawsim/plugin/disk/disk_set.h"

namespace jawsim::plugin::disk {

namespace internal {
class DiskForcesImpl;
}

/// What one realized state's contacts and ligaments give (world frame G, SI).
struct DiskEvaluation {
  std::vector<fem::EfContactData> contacts;       ///< [contacts], node arrays over the disk's surface vertices
  std::vector<fem::NodeLigamentData> ligaments;   ///< [ligaments]
  /// [disks] 3N: the contact and ligament forces on every node [N] (gravity, elasticity and
  /// damping of the disk itself are the stepper's).
  std::vector<Eigen::VectorXd> node_force_N;
  /// [contacts] the spatial force (moment about the body origin, force) [N·m, N] that the disk
  /// applies to the layer's body, and the same for [ligaments].
  std::vector<SimTK::SpatialVec> contact_body_force_G;
  std::vector<SimTK::SpatialVec> ligament_body_force_G;

  /// What this evaluation's contacts were computed from: [disks] the node positions and
  /// velocities, [contacts] the layer body's pose and twist. A later evaluation in the same cache
  /// entry keeps a contact's data whose inputs are all unchanged (bit for bit) instead of
  /// recomputing it: the skull's contacts while only the mandible moves, as in the stepper's
  /// finite-difference columns over the rigid mobilities.
  std::vector<Eigen::VectorXd> input_x, input_v;
  std::vector<fem::RigidPose> input_pose;
  std::vector<fem::RigidTwist> input_twist;
  /// [ligaments] the ligament body's pose and twist of this evaluation's ligaments.
  std::vector<fem::RigidPose> input_ligament_pose;
  std::vector<fem::RigidTwist> input_ligament_twist;
  /// [contacts] whether this evaluation kept the contact's data from the previous one.
  std::vector<bool> contact_reused;
  /// Whether the forces are the first-order expansion of the evaluation before in the bodies'
  /// motion (DiskForces::setLinearized); the per-contact and per-ligament data and the inputs
  /// are then that evaluation's.
  bool linearized = false;
};

class DiskForces : public SimTK::Force::Custom {
 public:
  /// Adds the element to `forces` for the disks of `disks`; `mobilized_bodies[b]` is model body
  /// b's mobilized body (Ground for the root). The set is shared.
  DiskForces(SimTK::GeneralForceSubsystem& forces, std::shared_ptr<const DiskSet> disks,
             std::vector<SimTK::MobilizedBody> mobilized_bodies);
  DiskForces() = default;

  const DiskSet& getDiskSet() const;

  /// Node positions x [3N, m] and velocities v [3N, m/s] of disk `disk` in `state`.
  const Eigen::VectorXd& getNodePositions(const SimTK::State& state, int disk) const;
  const Eigen::VectorXd& getNodeVelocities(const SimTK::State& state, int disk) const;
  /// Sets them (invalidating Stage::Position, resp. Velocity); sizes must be 3N.
  void setNodePositions(SimTK::State& state, int disk, const Eigen::VectorXd& x) const;
  void setNodeVelocities(SimTK::State& state, int disk, const Eigen::VectorXd& v) const;
  /// Writable access for a stepper that moves the nodes in place (invalidates like the setters).
  Eigen::VectorXd& updNodePositions(SimTK::State& state, int disk) const;
  Eigen::VectorXd& updNodeVelocities(SimTK::State& state, int disk) const;

  /// The contacts and ligaments at `state` (realized to Velocity at least); computed on the
  /// first call after the state changed and cached in it.
  const DiskEvaluation& getEvaluation(const SimTK::State& state) const;

  /// Linearised evaluations, for Jacobian columns over the rigid mobilities: while on in `state`,
  /// a realization whose disk nodes (x and v) are those of the last full evaluation in its cache
  /// takes the contact and ligament forces from that evaluation's analytic body Jacobians,
  ///   f = f₀ + ∂f/∂X δX + ∂f/∂V δV   (node forces and body wrenches),
  /// with δX the bodies' displacement (δp; δθ, R R₀ᵀ as a rotation vector) and δV their twist's
  /// change since then, instead of querying the layers again (fem::calcEfContact's and
  /// fem::calcNodeLigament's Jacobians, finite-difference checked in their tests; the damping
  /// forces' variation with position is left out there, as in the coupled matrix). A stepper
  /// turns it on around its differences over u and off after; it invalidates Stage::Velocity.
  void setLinearized(SimTK::State& state, bool on) const;
  bool isLinearized(const SimTK::State& state) const;

  /// The pose (R_GB, p_GB) and twist (ω, velocity of the origin; G) of model body `body` [m, m/s].
  fem::RigidPose getBodyPose(const SimTK::State& state, int body) const;
  fem::RigidTwist getBodyTwist(const SimTK::State& state, int body) const;
  /// The mobilized body of model body `body`.
  const SimTK::MobilizedBody& getMobilizedBody(int body) const;

 private:
  const internal::DiskForcesImpl& getDiskImpl() const;
};

}  // namespace jawsim::plugin::disk
