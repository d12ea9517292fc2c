#pragma once
/// @file
/// JawSystem: the Simbody MultibodySystem built from a JawModel (DESIGN.md, "plugin/system"):
/// the skull is Ground, the mandible a Free mobilizer whose q = 0 is the model's initial pose,
/// other bodies welded (or free), and one Force::Custom per force concept: gravity, body
/// damping, muscles with their activation states, ligaments (SegmentedLigament through via
/// points; CableLigament, a Simbody CablePath, over a wrap cylinder), the rigid TMJ contacts,
/// the bite planes and the tooth contacts. The model is shared and never modified.
///
/// Measurements for outputs are SI and in the world frame G; each needs the state realized to
/// the stage named in its comment.

#include <memory>
#include <vector>

#include <Simbody.h>

#include "jawsim/plugin/model/jaw_model.h"

#include "jawsim/plugin/contact/bite_plane_contact.h"
#include "jawsim/plugin/contact/tmj_sphere_mesh_contact.h"
#include "jawsim/plugin/disk/disk_forces.h"
#include "jawsim/plugin/ligament/cable_ligament.h"
#include "jawsim/plugin/ligament/segmented_ligament.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/muscle/muscle_activations.h"
#include "jawsim/plugin/muscle/point_to_point_muscle.h"

namespace jawsim::plugin::system {

struct SystemOptions {
  bool gravity = true;                 ///< false: no gravity force at all
};

/// Per-muscle quantities for muscles.sto (state realized to Velocity).
struct MuscleSample {
  double excitation = 0, activation = 0, length_m = 0, lengthening_speed_m_per_s = 0,
         tension_N = 0;
};
/// Per-ligament quantities for ligaments.sto (Velocity).
struct LigamentSample {
  double length_m = 0, lengthening_speed_m_per_s = 0, tension_N = 0;
};
/// One rigid TMJ contact (Velocity): the force the skull applies to the mandible.
struct TmjSample {
  SimTK::Vec3 force_on_mandible_G_N{0};
  SimTK::Vec3 contact_point_G_m{0};   ///< where the force acts (0 without contact)
  double penetration_m = 0;           ///< the deepest point's
  double contact_area_m2 = 0;         ///< the articular surface's area in contact
  int contact_triangles = 0;          ///< its triangles in the distributed contact
};

class JawSystem {
 public:
  /// Builds the system. `excitations` supplies the muscles' excitation at any time (one value
  /// per model muscle); it must outlive nothing: the system shares it.
  JawSystem(std::shared_ptr<const model::JawModel> model,
            std::shared_ptr<const muscle::ExcitationSource> excitations,
            const SystemOptions& options = {});
  ~JawSystem();
  JawSystem(const JawSystem&) = delete;
  JawSystem& operator=(const JawSystem&) = delete;

  /// The model the system was built from.
  const model::JawModel& getModel() const { return *model_; }
  /// The Simbody system (realize, integrate) and its matter subsystem.
  const SimTK::MultibodySystem& getSystem() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
  /// The mobilized body of model body `body` (the root gives Ground).
  const SimTK::MobilizedBody& getMobilizedBody(int body) const { return mobilized_bodies_[body]; }

  /// The default state: every body at the model's initial pose at rest, activations 0,
  /// time 0, realized to Position.
  SimTK::State makeInitialState() const;

  /// A marker's location in G [m] (Position).
  SimTK::Vec3 findMarkerLocationInGround(const SimTK::State& state, int marker) const;
  /// |lower − upper incisor marker| [m]; 0 when the model names no incisor markers (Position).
  double calcInterincisalGap(const SimTK::State& state) const;
  /// The outputs of model muscle `muscle`, ligament `ligament` and TMJ contact `contact` (indices
  /// into the model's lists; SI, see the sample structs); state realized to Velocity.
  MuscleSample calcMuscleSample(const SimTK::State& state, int muscle) const;
  LigamentSample calcLigamentSample(const SimTK::State& state, int ligament) const;
  TmjSample calcTmjSample(const SimTK::State& state, int contact) const;
  /// The bite plane's normal contact force on the jaw, ≥ 0 [N] (Velocity).
  double calcBiteForce(const SimTK::State& state, int plane) const;
  /// The magnitude of a tooth contact's force on the jaw, ≥ 0 [N] (Velocity).
  double calcToothForce(const SimTK::State& state, int contact) const;

  /// The muscles' activation states (a_i in Z; set initial activations through it).
  const muscle::MuscleActivations& getActivations() const { return activations_; }

  /// Whether some ligament wraps over a cylinder, i.e. follows a Simbody CablePath, whose path
  /// data only Simbody's own integrators keep current (see segmented_ligament.h).
  bool usesCablePaths() const { return !cable_ligaments_.empty(); }

  /// The FEM disks in the state (node positions and velocities, contacts, disk ligaments), or
  /// null when the model has no disks.
  const disk::DiskForces* getDiskForces() const { return disk_forces_.isEmptyHandle() ? nullptr : &disk_forces_; }

 private:
  std::shared_ptr<const model::JawModel> model_;
  std::shared_ptr<const muscle::ExcitationSource> excitations_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::CableTrackerSubsystem cables_;
  std::vector<SimTK::MobilizedBody> mobilized_bodies_;       ///< [bodies]
  // Force handles (Simbody's force subsystem owns the implementations).
  muscle::MuscleActivations activations_;
  std::vector<muscle::PointToPointMuscle> muscles_;          ///< [muscles]
  /// Each model ligament is a CableLigament (with a wrap cylinder) or a SegmentedLigament.
  struct LigamentSlot {
    bool wrapped;
    int index;   ///< into cable_ligaments_ or segmented_ligaments_
  };
  std::vector<LigamentSlot> ligament_slots_;                 ///< [ligaments]
  std::vector<ligament::CableLigament> cable_ligaments_;
  std::vector<ligament::SegmentedLigament> segmented_ligaments_;
  std::vector<contact::TmjSphereMeshContact> tmj_contacts_;  ///< [tmj contacts]
  std::vector<contact::BitePlaneContact> bite_planes_;       ///< [bite planes]
  std::vector<contact::TmjSphereMeshContact> tooth_contacts_;  ///< [tooth contacts]
  disk::DiskForces disk_forces_;                             ///< empty without disks
};

}  // namespace jawsim::plugin::system
