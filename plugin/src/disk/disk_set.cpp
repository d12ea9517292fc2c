#include "jawsim/plugin/disk/disk_set.h"

#include <algorithm>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"

namespace jawsim::plugin::disk {
namespace {

/// Moves every surface node of `mesh` (its boundary is `extracted`) that starts inside a
/// cartilage layer the disk contacts out onto the layer's articular face, along the contact
/// normal by its penetration: the lineage's right disk overlaps its condylar cartilage by up to
/// 0.17 mm at 73 nodes, which would otherwise start the run with ~25 MPa on those nodes and kick
/// the jaw. Counts the moved nodes and the largest move [m] into `body`.
void resolveInitialOverlap(const model::JawModel& model, int d, const fem::ExtractedSurface& extracted,
                           fem::TetMesh* mesh, DiskBody* body) {
  const fem::EfNodeSurface surface = fem::makeEfNodeSurface(extracted.surface, model.disks[d].name);
  for (const model::DiskContact& contact : model.disk_contacts) {
    if (contact.disk != d) continue;
    const model::Cartilage& cartilage = model.cartilages[contact.cartilage];
    fem::RigidPose pose;
    model::calcInitialBodyPose(model, cartilage.body, &pose.rotation, &pose.translation);
    Eigen::VectorXd x(3 * surface.numNodes());
    for (int k = 0; k < surface.numNodes(); ++k) x.segment<3>(3 * k) = mesh->nodes.col(extracted.surface_to_node[k]);
    fem::EfContactOptions options;
    options.compute_jacobians = false;
    options.warm_start = false;
    fem::EfContactData data;
    fem::calcEfContact(*cartilage.layer, fem::ElasticFoundationLaw(cartilage.law), surface, pose, x, Eigen::VectorXd(),
                       fem::RigidTwist{}, options, &data);
    for (int k = 0; k < surface.numNodes(); ++k) {
      if (!data.in_contact[k]) continue;
      const Eigen::Vector3d n(data.normal[3 * k], data.normal[3 * k + 1], data.normal[3 * k + 2]);
      mesh->nodes.col(extracted.surface_to_node[k]) += data.penetration_m[k] * n;
      ++body->initial_overlap_nodes;
      body->initial_overlap_m = std::max(body->initial_overlap_m, data.penetration_m[k]);
    }
  }
}

DiskBody makeDiskBody(const model::JawModel& model, int d, bool gravity) {
  const model::Disk& disk = model.disks[d];
  const std::string where = "disk '" + disk.name + "' (" + disk.mesh_file.string() + ")";
  DiskBody body;
  body.name = disk.name;
  body.side = disk.side;
  auto material = std::make_shared<fem::MooneyRivlinMaterial>(
      disk.material.c1_pa, disk.material.c2_pa,
      fem::VolumetricEnergy(disk.material.logarithmic_bulk_potential ? fem::VolumetricLaw::kLogarithmic
                                                               : fem::VolumetricLaw::kQuadratic,
                            disk.material.bulk_modulus_pa));
  fem::FemModelOptions options;
  options.volumetric = disk.material.nodal_volumetric ? fem::VolumetricFormulation::kNodal
                                                      : fem::VolumetricFormulation::kElement;
  options.rayleigh_mass_per_s = disk.rayleigh_mass_per_s;
  options.rayleigh_stiffness_s = disk.rayleigh_stiffness_s;
  options.stiffness_damping = disk.stiffness_damping;
  for (const model::DiskLigament& ligament : model.disk_ligaments) {
    if (ligament.disk == d) options.coupled_node_groups.push_back(ligament.nodes);
  }
  // Moving nodes out of an overlap keeps the topology, so the boundary is extracted once.
  fem::TetMesh rest_mesh = disk.rest_mesh_G_m;
  fem::ExtractedSurface extracted = fem::extractSurface(rest_mesh);
  resolveInitialOverlap(model, d, extracted, &rest_mesh, &body);
  for (size_t k = 0; k < extracted.surface_to_node.size(); ++k) {
    extracted.surface.vertices.col(static_cast<Eigen::Index>(k)) = rest_mesh.nodes.col(extracted.surface_to_node[k]);
  }
  const double volume_m3 = fem::calcTetMeshVolume(rest_mesh);
  JAWSIM_THROW_UNLESS(volume_m3 > 0 && disk.mass_kg > 0, where, "the disk has no positive volume or mass",
                      "give a positively oriented tet mesh and mass_kg > 0");
  options.density_kg_per_m3 = disk.mass_kg / volume_m3;  // the density follows from the mass
  body.fem = std::make_shared<fem::FemModel>(std::move(rest_mesh), material, options, where);
  body.surface_to_node = std::move(extracted.surface_to_node);
  body.surface = fem::makeEfNodeSurface(extracted.surface, where + " surface");
  body.gravity_force_N.resize(body.fem->numDofs());
  const Eigen::VectorXd& mass = body.fem->getLumpedMass();
  const Eigen::Vector3d g = gravity ? model.gravity_G_m_per_s2 : Eigen::Vector3d::Zero();
  for (int n = 0; n < body.fem->numNodes(); ++n) body.gravity_force_N.segment<3>(3 * n) = mass[n] * g;
  return body;
}

}  // namespace

DiskSet::DiskSet(const model::JawModel& model, bool gravity) {
  for (int d = 0; d < static_cast<int>(model.disks.size()); ++d) disks_.push_back(makeDiskBody(model, d, gravity));
  for (const model::DiskContact& contact : model.disk_contacts) {
    const model::Cartilage& cartilage = model.cartilages[contact.cartilage];
    JAWSIM_ASSERT(cartilage.layer != nullptr);
    fem::EfContactOptions options;
    options.area_mode = contact.area_mode;
    fem::ElasticFoundationLaw law(cartilage.law, "cartilage '" + cartilage.name + "'");
    // The clear nodes that cannot penetrate yet are not queried (motion culling), except those
    // that may be within h/4 of the face: DiskBlock's predicted contacts read the exact
    // penetration and triangle of the clear nodes within h/4 (DiskBlock::kAnticipatedContactFraction,
    // which asserts this covers it), so the results are those of a full query.
    options.cull_outside_nodes = true;
    options.exact_clearance_m = kExactClearanceFraction * law.getThickness();
    contacts_.push_back({contact.name, contact.disk, cartilage.body, cartilage.layer, law, options});
  }
  for (const model::DiskLigament& ligament : model.disk_ligaments) {
    const int num_nodes = disks_[ligament.disk].fem->numNodes();
    const std::string where = "disk ligament '" + ligament.name + "'";
    fem::NodeLigament node_ligament{
        ligament.name,
        ligament.weights.empty()
            ? fem::DistributedAttachment::makeUniform(ligament.nodes, num_nodes, where)
            : fem::DistributedAttachment(ligament.nodes, ligament.weights, num_nodes, where),
        ligament.anchor.body == 0 ? fem::LigamentAnchorFrame::kWorld : fem::LigamentAnchorFrame::kBody,
        ligament.anchor.p_B_m,
        ligament.has_wrap_cylinder,
        {},
        {ligament.stiffness_N_per_m, ligament.damping_Ns_per_m, ligament.rest_length_m, ligament.blend_fraction}};
    if (ligament.anchor.body == 0) {
      // The root body is the world: its frame is G (the skull), so a body point is a world point.
      Eigen::Matrix3d R_GB;
      Eigen::Vector3d p_GB;
      model::calcInitialBodyPose(model, 0, &R_GB, &p_GB);
      node_ligament.anchor_point = R_GB * ligament.anchor.p_B_m + p_GB;
    }
    if (ligament.has_wrap_cylinder) {
      node_ligament.wrap_cylinder.center = ligament.wrap_cylinder.p_B_center_m;
      node_ligament.wrap_cylinder.axis = ligament.wrap_cylinder.axis_B;
      node_ligament.wrap_cylinder.radius_m = ligament.wrap_cylinder.radius_m;
    }
    fem::validateNodeLigament(node_ligament, where);
    ligaments_.push_back({ligament.name, ligament.disk, ligament.anchor.body, std::move(node_ligament)});
  }
}

int DiskSet::findDiskOnSide(const std::string& side) const {
  for (int d = 0; d < numDisks(); ++d) {
    if (disks_[d].side == side) return d;
  }
  return -1;
}

}  // namespace jawsim::plugin::disk
