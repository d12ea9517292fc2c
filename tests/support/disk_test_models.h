#pragma once
// A FEM disk squeezed between two elastic-foundation plates, built in code for tests of the
// coupled disk step: a box disk (mm-sized, Mooney-Rivlin) resting on a flat cartilage layer on
// the skull, under a flat layer on the mandible, which sits on it with its weight.

#include <memory>
#include <string>

#include "jaw_test_models.h"
#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jaw_test {

/// The plane z = height over [−half, half]² as an n × n grid [m], shifted in x and y by
/// `shift_m`; normals +z, or −z if `down`.
inline jawsim::fem::TriMesh makePlate(int n, double half_m, double height_m, bool down,
                                      const Eigen::Vector2d& shift_m = Eigen::Vector2d::Zero()) {
  jawsim::fem::TriMesh m;
  m.vertices.resize(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      m.vertices.col(j * (n + 1) + i) =
          Eigen::Vector3d(shift_m.x() - half_m + 2 * half_m * i / n, shift_m.y() - half_m + 2 * half_m * j / n,
                          height_m);
    }
  }
  m.triangles.resize(3, 2 * n * n);
  int t = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.col(t++) = down ? Eigen::Vector3i(a, c, b) : Eigen::Vector3i(a, b, c);
      m.triangles.col(t++) = down ? Eigen::Vector3i(a, d, c) : Eigen::Vector3i(a, c, d);
    }
  }
  return m;
}

struct DiskBetweenPlatesOptions {
  double disk_half_width_m = 4e-3;     ///< the disk is [−a, a]² × [0, t]
  double disk_thickness_m = 2e-3;
  int divisions = 4;                   ///< per side (and half as many through the thickness)
  double plate_half_width_m = 7e-3;
  double gap_m = 0;                    ///< top plate height above the disk (> 0: starts clear)
  double mandible_mass_kg = 0.2;
  double disk_mass_kg = 0.6e-3;
  double rayleigh_mass_per_s = 40;
  double rayleigh_stiffness_s = 0;     ///< β of the corotated stiffness damping
  /// Four taut disk ligaments from the middles of the disk's side faces to skull points 3 mm
  /// outward (as the capsule holds the TMJ disk): between frictionless plates a free disk is
  /// squeezed out sideways as soon as the plates tilt.
  bool side_ligaments = true;
};

/// The skull and a 0.2 kg mandible (frame at the top plate, COM on the disk's axis) and the disk
/// between the skull's plate (z = 0, normals up) and the mandible's (z = t + gap, normals down).
inline jawsim::plugin::model::JawModel makeDiskBetweenPlates(const DiskBetweenPlatesOptions& o = {}) {
  using namespace jawsim::plugin::model;
  namespace fem = jawsim::fem;
  const double top = o.disk_thickness_m + o.gap_m;
  JawModel model = makeSkullAndMandible(Eigen::Vector3d(0, 0, top));
  model.bodies[1].mass_kg = o.mandible_mass_kg;
  model.bodies[1].p_B_com_m = Eigen::Vector3d(0, 0, 0.01);
  model.bodies[1].linear_damping_Ns_per_m = 5;
  model.bodies[1].angular_damping_Nms_per_rad = 1e-3;
  Disk disk;
  disk.name = "disk_left";
  disk.side = "left";
  disk.mesh_file = "box disk";
  disk.rest_mesh_G_m = fem::makeBoxTetMesh(Eigen::Vector3d(-o.disk_half_width_m, -o.disk_half_width_m, 0),
                                           Eigen::Vector3d(o.disk_half_width_m, o.disk_half_width_m, o.disk_thickness_m),
                                           Eigen::Vector3i(o.divisions, o.divisions, std::max(1, o.divisions / 2)));
  disk.mass_kg = o.disk_mass_kg;
  disk.rayleigh_mass_per_s = o.rayleigh_mass_per_s;
  disk.rayleigh_stiffness_s = o.rayleigh_stiffness_s;
  model.disks.push_back(disk);
  const auto addPlate = [&](const std::string& name, int body, double height_B_m, bool down) {
    Cartilage cartilage;
    cartilage.name = name;
    cartilage.body = body;
    cartilage.mesh_file = name;
    cartilage.closed_shell = false;
    // The plates' grids are shifted off the disk's so that no disk node lies exactly over a plate
    // edge or vertex, where the distance is smooth but the closest feature degenerate.
    cartilage.surface_B_m = makePlate(9, o.plate_half_width_m, height_B_m, down, Eigen::Vector2d(0.37e-3, 0.61e-3));
    cartilage.layer = std::make_shared<const fem::CartilageLayer>(
        fem::CartilageLayer::fromArticularSurface(cartilage.surface_B_m, cartilage.law.thickness_m, name));
    model.cartilages.push_back(cartilage);
    DiskContact contact;
    contact.name = "disk_" + name;
    contact.disk = 0;
    contact.cartilage = static_cast<int>(model.cartilages.size()) - 1;
    model.disk_contacts.push_back(contact);
  };
  addPlate("skull_plate", 0, 0.0, false);
  addPlate("mandible_plate", 1, 0.0, true);
  if (o.side_ligaments) {
    const fem::TetMesh& mesh = model.disks[0].rest_mesh_G_m;
    const Eigen::Vector2d directions[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int side = 0; side < 4; ++side) {
      DiskLigament ligament;
      ligament.name = "side_" + std::to_string(side);
      ligament.disk = 0;
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int n = 0; n < mesh.numNodes(); ++n) {
        const Eigen::Vector3d x = mesh.nodes.col(n);
        const double along = directions[side].dot(x.head<2>());
        const double across = std::abs(directions[side].y() * x.x() - directions[side].x() * x.y());
        if (along > o.disk_half_width_m - 1e-9 && across <= 0.5 * o.disk_half_width_m + 1e-9) {
          ligament.nodes.push_back(n);
          centre += x;
        }
      }
      centre /= static_cast<double>(ligament.nodes.size());
      ligament.anchor.body = 0;
      ligament.anchor.p_B_m = centre + 3e-3 * Eigen::Vector3d(directions[side].x(), directions[side].y(), 0);
      ligament.rest_length_m = 3e-3;
      model.disk_ligaments.push_back(ligament);
    }
  }
  return model;
}

}  // namespace jaw_test
