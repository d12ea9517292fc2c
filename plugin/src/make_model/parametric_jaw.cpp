#include "../model/model_files_writer.h"
#include "jawsim/plugin/make_model/parametric_jaw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <numeric>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/plugin/make_model/lineage_jaw_data.h"

namespace jawsim::plugin::make_model {

namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

constexpr double kMmToM = 1e-3;

std::string num(double value) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(10) << (value + 0.0);
  return os.str();
}
std::string vec(const Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string vec(const std::array<double, 3>& v) { return vec(Vector3d(v[0], v[1], v[2])); }


}  // namespace

std::vector<int> findNearestVertices(const fem::TriMesh& mesh, const Vector3d& target, int count) {
  std::vector<int> order(static_cast<std::size_t>(mesh.numVertices()));
  std::iota(order.begin(), order.end(), 0);
  const auto distance = [&](int v) { return (mesh.vertices.col(v) - target).squaredNorm(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return distance(a) < distance(b); });
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(count, 0))));
  return order;
}

ParametricJawReport generateParametricJaw(const fs::path& out_dir, const ParametricJawOptions& options) {
  validateTmjShape(options.tmj);
  if (!std::isfinite(options.disk_max_edge_mm) || options.disk_max_edge_mm < 0) {
    throw fem::InputError("jawsim make-model parametric",
                          "--disk-max-edge-mm is " + std::to_string(options.disk_max_edge_mm) +
                              "; it must be a positive length",
                          "give the disk's largest tet edge in mm (about 0.3-0.5), or leave the option out");
  }
  if (!(std::isfinite(options.disk_radius_edge_ratio) && options.disk_radius_edge_ratio >= 1)) {
    throw fem::InputError("jawsim make-model parametric",
                          "the disks' radius-edge ratio is " + std::to_string(options.disk_radius_edge_ratio) +
                              "; TetGen needs at least 1",
                          "give 1.2 to 2 (2 by default)");
  }
  if (options.attachment_nodes < 3) {
    throw fem::InputError("jawsim make-model parametric", "a disk ligament needs at least 3 attachment nodes",
                          "give 3 or more");
  }
  const LineageJawData& data = getLineageJawData();
  const Vector3d& jaw = data.jaw_origin_mm;
  ParametricJawReport report;
  const char* sides[2] = {"left", "right"};
  const Vector3d tops[2] = {data.condyle_top_left_mm, data.condyle_top_right_mm};
  for (int s = 0; s < 2; ++s) report.joints[s] = buildTmjGeometry(sides[s], tops[s], options.tmj);

  std::vector<model::GeneratedFile> meshes;
  const std::string origin_note =
      " of the parametric jaw (jawsim make-model parametric; models/README.md), mm, ";
  for (int s = 0; s < 2; ++s) {
    const TmjGeometry& g = report.joints[s];
    meshes.push_back({"meshes/condyle_" + g.side + ".obj",
                      model::formatObj(g.condyle_G_mm, "condylar articular surface" + origin_note +
                                                           "mandible frame; normals into the joint", jaw)});
    meshes.push_back({"meshes/fossa_" + g.side + ".obj",
                      model::formatObj(g.fossa_G_mm, "fossa and eminence articular surface" + origin_note +
                                                         "skull frame; normals into the joint")});
    meshes.push_back({"meshes/disk_" + g.side + ".obj",
                      model::formatObj(g.disk_G_mm, "disk surface" + origin_note +
                                                         "world frame at the initial pose; FEM node i = vertex i")});
  }

  // --- the common part: markers, muscles, groups, capsule ligaments, bite planes ----------------
  std::ostringstream common;
  common << "    <gravity acceleration_m_per_s2=\"" << vec(data.gravity_m_per_s2) << "\"/>\n"
         << "    <body_damping body=\"mandible\" linear_Ns_per_m=\"" << num(data.jaw_linear_damping_Ns_per_m)
         << "\" angular_Nms_per_rad=\"" << num(data.jaw_angular_damping_Nms_per_rad) << "\"/>\n";
  for (const LineagePoint& m : data.markers) {
    common << "    <marker name=\"" << m.name << "\" body=\"" << m.body << "\" point=\"" << vec(m.point_mm) << "\"/>\n";
  }
  for (int s = 0; s < 2; ++s) {
    common << "    <marker name=\"condyle_" << sides[s] << "\" body=\"mandible\" point=\""
           << vec(report.joints[s].condyle_center_G_mm - jaw) << "\"/>\n";
  }
  common << "    <interincisal upper=\"upper_incisor\" lower=\"lower_incisor\"/>\n"
         << "    <condyle_markers left=\"condyle_left\" right=\"condyle_right\"/>\n";
  for (const LineageMuscle& m : data.muscles) {
    common << "    <muscle name=\"" << m.name << "\" law=\"peck\" max_force_N=\"" << num(m.max_force_N)
           << "\" optimal_length=\"initial\" max_length_ratio=\"" << num(m.max_length_ratio) << "\" tendon_ratio=\""
           << num(m.tendon_ratio) << "\" passive_fraction=\"" << num(data.muscle_passive_fraction) << "\">\n"
           << "      <origin body=\"" << m.origin_body << "\" point=\"" << vec(m.origin_mm) << "\"/>\n"
           << "      <insertion body=\"" << m.insertion_body << "\" point=\"" << vec(m.insertion_mm) << "\"/>\n"
           << "    </muscle>\n";
    ++report.num_muscles;
  }
  for (const LineageGroup& group : data.groups) {
    common << "    <muscle_group name=\"" << group.name << "\" members=\"" << group.members << "\"/>\n";
  }
  for (const char* side : sides) {
    const std::string p(1, side[0]);
    common << "    <ligament name=\"capsule_" << side << "\" stiffness_N_per_m=\"" << num(data.capsule_stiffness_N_per_m)
           << "\" rest_length=\"initial\" slack=\"" << num(data.capsule_slack_mm) << "\">\n";
    for (const char* point : {"CapsulePosterior", "TmjOuterPosterior", "TmjOuterAnterior", "TmjInnerAnterior",
                              "TmjInnerPosterior", "CapsulePosterior"}) {
      const LineagePoint& m = findLineageMarker(p + point);
      common << "      <point body=\"" << m.body << "\" point=\"" << vec(m.point_mm) << "\"/>\n";
    }
    common << "    </ligament>\n";
  }
  std::ostringstream bites;
  for (const LineageBitePlane& plane : data.bite_planes) {
    bites << "    <bite_plane name=\"" << plane.name << "\" stiffness=\"2000000\" exponent=\"1\" dissipation_s_per_m=\"2\">\n"
          << "      <point body=\"mandible\" point=\"" << vec(plane.jaw_point_mm) << "\"/>\n"
          << "      <plane body=\"skull\" point=\"" << vec(plane.plane_point_mm) << "\" normal=\"" << vec(plane.normal)
          << "\"/>\n"
          << "    </bite_plane>\n";
  }

  // --- the disk model's TMJ: disks, articular cartilage layers, contacts, disk ligaments -------
  std::ostringstream disks;
  const TmjShapeOptions& t = options.tmj;
  // The lineage's disk damping (model.yaml fem_disks.damping): α = 40 1/s and β = 10 s, the
  // latter on the corotated stiffness (the default). With β the disks carry the opening,
  // protrusion and chewing in full (models/README.md).
  for (int s = 0; s < 2; ++s) {
    disks << "    <disk name=\"disk_" << sides[s] << "\" side=\"" << sides[s]
          << "\" mass_kg=\"0.0006\" rayleigh_mass_per_s=\"40\" rayleigh_stiffness_s=\"10\" surface=\"meshes/disk_"
          << sides[s] << ".obj\"";
    if (options.disk_max_edge_mm > 0) disks << " max_edge_length=\"" << num(options.disk_max_edge_mm) << "\"";
    disks << " radius_edge_ratio=\"" << num(options.disk_radius_edge_ratio) << "\" preserve_surface=\"true\"";
    // The paper's constants with FEBio's logarithmic bulk potential: with it the opening ran to
    // 0.28 s instead of 0.213 s and the whole rest runs (models/README.md).
    disks << ">\n      <mooney_rivlin c1_pa=\"900000\" c2_pa=\"900\" bulk_modulus_pa=\"90000000\" "
             "bulk_potential=\"logarithmic\"/>\n    </disk>\n";
  }
  const std::string ef = "thickness=\"" + num(t.cartilage_thickness_mm) +
                         "\" youngs_modulus_pa=\"2700000\" poissons_ratio=\"0.49\" damping_n_s_per_m=\"175\"";
  for (int s = 0; s < 2; ++s) {
    disks << "    <cartilage name=\"cartilage_mandible_" << sides[s] << "\" body=\"mandible\" mesh=\"meshes/condyle_"
          << sides[s] << ".obj\" kind=\"articular\" " << ef << "/>\n"
          << "    <cartilage name=\"cartilage_skull_" << sides[s] << "\" body=\"skull\" mesh=\"meshes/fossa_" << sides[s]
          << ".obj\" kind=\"articular\" " << ef << "/>\n";
  }
  for (int s = 0; s < 2; ++s) {
    for (const char* body : {"mandible", "skull"}) {
      disks << "    <disk_contact name=\"disk_" << sides[s] << "_" << body << "\" disk=\"disk_" << sides[s]
            << "\" cartilage=\"cartilage_" << body << "_" << sides[s] << "\" area=\"shared\"/>\n";
    }
  }
  for (const LineageDiskLigament& ligament : data.disk_ligaments) {
    const int s = std::string(ligament.side) == "left" ? 0 : 1;
    const TmjGeometry& g = report.joints[s];
    const double lateral = s == 0 ? 1.0 : -1.0;  // +x is the subject's left
    const double v0 = (g.disk_front_v_mm + g.disk_back_v_mm) / 2;
    const std::string kind = ligament.kind;
    Vector3d target_local;
    if (kind == "anterior") target_local = Vector3d(0, g.disk_front_v_mm, 0);
    if (kind == "posterior") target_local = Vector3d(0, g.disk_back_v_mm, 0);
    if (kind == "lateral") target_local = Vector3d(lateral * g.disk_half_width_mm, v0, 0);
    if (kind == "medial") target_local = Vector3d(-lateral * g.disk_half_width_mm, v0, 0);
    target_local.z() = g.profile.height(target_local.x(), target_local.y()) - t.clearance_mm;  // on the rim
    const std::vector<int> nodes =
        findNearestVertices(g.disk_G_mm, g.origin_G_mm + target_local, options.attachment_nodes);
    disks << "    <disk_ligament name=\"" << ligament.name << "\" disk=\"disk_" << ligament.side
          << "\" stiffness_N_per_m=\"" << num(data.disk_ligament_stiffness_N_per_m) << "\" damping_Ns_per_m=\""
          << num(data.disk_ligament_damping_Ns_per_m) << "\" slack=\"" << num(ligament.slack_mm) << "\""
          << (ligament.wraps ? " initial_length=\"straight\"" : "") << ">\n      <attachment nodes=\"";
    for (std::size_t k = 0; k < nodes.size(); ++k) disks << (k ? " " : "") << nodes[k];
    disks << "\"/>\n      <anchor body=\"" << ligament.anchor_body << "\" point=\"" << vec(ligament.anchor_mm) << "\"/>\n";
    if (ligament.wraps) {
      disks << "      <wrap_cylinder center=\"" << vec(ligament.wrap_center_mm) << "\" axis=\"" << vec(ligament.wrap_axis)
            << "\" radius=\"" << num(ligament.wrap_radius_mm) << "\"/>\n";
    }
    disks << "    </disk_ligament>\n";
  }

  // --- the rigid variant's TMJ: a sphere at the condyle's centre touching the fossa -------------
  std::ostringstream rigid;
  for (int s = 0; s < 2; ++s) {
    const TmjGeometry& g = report.joints[s];
    const fem::TriangleBvh bvh(g.fossa_G_mm);
    const double radius = bvh.findClosestPoint(g.condyle_center_G_mm).distance;
    report.rigid_condyle_radius_mm[s] = radius;
    rigid << "    <tmj_contact name=\"tmj_" << sides[s] << "\" side=\"" << sides[s]
          << "\" stiffness=\"20000000000\" exponent=\"1\" dissipation_s_per_m=\"2\">\n"
          << "      <condyle body=\"mandible\" center=\"" << vec(g.condyle_center_G_mm - jaw) << "\" radius=\""
          << num(radius) << "\"/>\n"
          << "      <articular_surface body=\"skull\" mesh=\"meshes/fossa_" << sides[s] << ".obj\"/>\n"
          << "    </tmj_contact>\n";
  }

  // --- the URDF ------------------------------------------------------------------------------
  std::ostringstream parameters;
  parameters << "eminence slope " << num(t.eminence_slope_deg) << " deg, eminence height " << num(t.eminence_height_mm)
             << " mm, disk bands " << num(t.disk_posterior_band_mm) << " / " << num(t.disk_intermediate_mm) << " / "
             << num(t.disk_anterior_band_mm) << " mm (posterior / intermediate / anterior), cartilage "
             << num(t.cartilage_thickness_mm) << " mm";
  if (options.disk_max_edge_mm > 0) parameters << ", disk max edge " << num(options.disk_max_edge_mm) << " mm";
  const auto formatUrdf = [&](bool with_disks) {
    std::ostringstream urdf;
    const Eigen::Matrix3d I = data.mandible_inertia_kgmm2 * (kMmToM * kMmToM);
    urdf << "<?xml version=\"1.0\"?>\n<!--\n"
         << "  parametric_jaw: jawsim's own default jaw, written by `jawsim make-model parametric`\n"
         << "  (plugin/src/make_model/). Generated file: regenerate it rather than editing it.\n"
         << "  TMJs generated from published figures: " << parameters.str() << ".\n"
         << "  Muscles, ligaments, bite planes, markers, frames and mass: the ArtiSynth jaw lineage\n"
         << "  (Hannam et al. 2008, J. Biomech. 41(5):1069-1076; Sagl et al. 2019, Front. Physiol. 10:1156),\n"
         << "  figures of the data set amir-abdi/artisynth-rl (MIT, (c) 2018 Amir Abdi), transcribed in\n"
         << "  plugin/src/make_model/lineage_jaw_data.cpp. Frames: world = skull frame (+x subject left,\n"
         << "  +y posterior, +z superior); the mandible frame is the lineage's jaw frame. See models/README.md.\n"
         << (with_disks ? "  Variant: FEM TMJ disks between elastic-foundation cartilage layers, held by disk ligaments.\n"
                        : "  Variant: rigid TMJ (condyle spheres against the fossae), no FEM disks.\n")
         << "-->\n<robot name=\"parametric_jaw\">\n";
    const auto visual = [&](const std::string& file) {
      return "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><mesh filename=\"" + file +
             "\" scale=\"0.001 0.001 0.001\"/></geometry>\n    </visual>\n";
    };
    urdf << "  <link name=\"skull\">\n" << visual("meshes/fossa_left.obj") << visual("meshes/fossa_right.obj") << "  </link>\n"
         << "  <link name=\"mandible\">\n    <inertial>\n"
         << "      <origin xyz=\"" << vec(data.mandible_com_mm * kMmToM) << "\" rpy=\"0 0 0\"/>\n"
         << "      <mass value=\"" << num(data.mandible_mass_kg) << "\"/>\n"
         << "      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
         << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2)) << "\"/>\n"
         << "    </inertial>\n"
         << visual("meshes/condyle_left.obj") << visual("meshes/condyle_right.obj") << "  </link>\n"
         << "  <link name=\"hyoid\"/>\n"
         << "  <joint name=\"mandible_joint\" type=\"floating\">\n    <parent link=\"skull\"/>\n    <child link=\"mandible\"/>\n"
         << "    <origin xyz=\"" << vec(jaw * kMmToM) << "\" rpy=\"0 0 0\"/>\n  </joint>\n"
         << "  <joint name=\"hyoid_joint\" type=\"fixed\">\n    <parent link=\"skull\"/>\n    <child link=\"hyoid\"/>\n"
         << "    <origin xyz=\"" << vec(data.hyoid_origin_mm * kMmToM) << "\" rpy=\"0 0 0\"/>\n  </joint>\n"
         << "  <jawsim version=\"1\" length_unit=\"mm\">\n"
         << common.str() << (with_disks ? disks.str() : rigid.str()) << bites.str() << "  </jawsim>\n</robot>\n";
    return urdf.str();
  };

  report.rigid_urdf_path = out_dir / "parametric_jaw_rigid.urdf";
  report.urdf_path = out_dir / "parametric_jaw.urdf";
  report.mesh_paths =
      model::writeModelFiles(out_dir, meshes, {"parametric_jaw_rigid.urdf", formatUrdf(false)}, {"parametric_jaw.urdf", formatUrdf(true)});
  return report;
}

}  // namespace jawsim::plugin::make_model
