#pragma once
/// @file
/// DiskSet: the immutable numerical description of a model's FEM disks and what acts on them
/// (DESIGN.md, "DiskSubsystem"), built once from a JawModel: per disk its FemModel (uncoupled
/// Mooney-Rivlin, lumped mass, Rayleigh damping) and its surface nodes; per disk contact the
/// elastic-foundation law and the cartilage layer on its rigid body; per disk ligament its
/// fem::NodeLigament. Everything that changes in time (node positions and velocities) lives in
/// the Simbody State (see disk_forces.h). SI units throughout.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"
#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/coupling/node_ligament.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::disk {

/// One FEM disk.
struct DiskBody {
  std::string name;
  std::string side;
  /// Rest mesh in G at the initial pose [m]: the model's, with the surface nodes that start inside
  /// a cartilage layer moved out onto its articular face (see initial_overlap_nodes).
  /// Its options hold the Rayleigh damping D = αM + βK of the disk.
  std::shared_ptr<const fem::FemModel> fem;
  int initial_overlap_nodes = 0;             ///< surface nodes moved out of a layer at load
  double initial_overlap_m = 0;              ///< the largest such move [m]
  /// The disk's boundary: surface vertex k is node surface_to_node[k] (strictly increasing).
  std::vector<int> surface_to_node;
  fem::EfNodeSurface surface;                ///< triangles over the surface vertices, tributary areas
  Eigen::VectorXd gravity_force_N;           ///< [3N] m_i g, the lumped weight of every node
};

/// A disk's surface against a cartilage layer on a rigid body.
struct DiskContactPair {
  std::string name;
  int disk = -1;                             ///< into DiskSet::disks
  int body = -1;                             ///< model body carrying the layer
  std::shared_ptr<const fem::CartilageLayer> layer;  ///< in the body's frame [m]
  fem::ElasticFoundationLaw law;
  fem::EfContactOptions options;
};

/// A disk ligament from disk nodes to a rigid body (or the world, for the root body).
struct DiskLigamentPair {
  std::string name;
  int disk = -1;
  int body = -1;                             ///< model body of the anchor (the root: a world anchor)
  fem::NodeLigament ligament;
};

class DiskSet {
 public:
  /// The contacts' exact clearance (fem::EfContactOptions::exact_clearance_m) as a fraction of
  /// the layer's thickness h: the band of clear nodes whose penetration and triangle the coupled
  /// step's predicted contacts read (integrate/DiskBlock::kAnticipatedContactFraction, h/4).
  static constexpr double kExactClearanceFraction = 0.25;

  /// Builds the disks of `model` (which must have passed the loader's checks). A disk surface
  /// node that starts inside a layer it contacts is moved onto the layer's articular face (the
  /// disk then starts touching, stress-free; a tet that this inverts is an InputError naming it).
  /// Each disk's density is its mass over its rest volume; its stiffness pattern also couples the nodes of
  /// each ligament attachment (fem::FemModelOptions::coupled_node_groups).
  /// @throws fem::InputError naming the disk for an invalid mesh or material.
  /// `gravity` false leaves the disks weightless (a scenario without gravity).
  explicit DiskSet(const model::JawModel& model, bool gravity = true);

  int numDisks() const { return static_cast<int>(disks_.size()); }
  const std::vector<DiskBody>& getDisks() const { return disks_; }
  const std::vector<DiskContactPair>& getContacts() const { return contacts_; }
  const std::vector<DiskLigamentPair>& getLigaments() const { return ligaments_; }
  /// The index of the disk whose side is `side`, or −1.
  int findDiskOnSide(const std::string& side) const;

 private:
  std::vector<DiskBody> disks_;
  std::vector<DiskContactPair> contacts_;
  std::vector<DiskLigamentPair> ligaments_;
};

}  // namespace jawsim::plugin::disk
