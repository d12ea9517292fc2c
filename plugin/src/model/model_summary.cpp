#include "jawsim/plugin/model/model_summary.h"

#include <algorithm>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "format_number.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"

namespace jawsim::plugin::model {
namespace {

using internal::formatNumber;

std::string vec(const Eigen::Vector3d& v, int precision = 6) {
  return formatNumber(v.x(), precision) + " " + formatNumber(v.y(), precision) + " " + formatNumber(v.z(), precision);
}

/// A left-aligned text table with a header row; columns as wide as their widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : rows_{std::move(header)} {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const {
    std::vector<std::size_t> width(rows_.front().size(), 0);
    for (const auto& row : rows_) {
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    for (const auto& row : rows_) {
      std::string line = " ";
      for (std::size_t c = 0; c < row.size(); ++c) {
        line += " " + row[c];
        if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 1, ' ');
      }
      out << line << "\n";
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

const char* jointName(JointType joint) {
  switch (joint) {
    case JointType::kRoot: return "root";
    case JointType::kFloating: return "floating";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

std::string bodyName(const JawModel& model, int body) {
  return body >= 0 && body < static_cast<int>(model.bodies.size()) ? model.bodies[body].name : "-";
}

std::string markerName(const JawModel& model, int marker) {
  return marker >= 0 && marker < static_cast<int>(model.markers.size()) ? model.markers[marker].name : "-";
}

}  // namespace

std::string formatModelSummary(const JawModel& model) {
  std::ostringstream out;
  out << "model '" << model.name << "' (" << model.source_file.string() << ")\n";
  out << "gravity [m/s^2]: " << vec(model.gravity_G_m_per_s2) << "\n";
  out << "mandible: " << bodyName(model, model.mandible) << "\n";
  out << "inter-incisal markers: upper " << markerName(model, model.upper_incisor_marker) << ", lower "
      << markerName(model, model.lower_incisor_marker) << "; condyle markers: left "
      << markerName(model, model.condyle_marker_left) << ", right " << markerName(model, model.condyle_marker_right)
      << "\n";

  out << "\nbodies: " << model.bodies.size() << "\n";
  if (!model.bodies.empty()) {
    TextTable table({"name", "joint", "parent", "mass [kg]", "COM in body [m]", "principal inertia [kg m^2]",
                     "damping [N s/m, N m s/rad]"});
    for (const Body& b : model.bodies) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(b.inertia_com_B_kgm2, Eigen::EigenvaluesOnly);
      table.add({b.name, jointName(b.joint), bodyName(model, b.parent), formatNumber(b.mass_kg), vec(b.p_B_com_m),
                 vec(solver.eigenvalues()),
                 formatNumber(b.linear_damping_Ns_per_m) + ", " + formatNumber(b.angular_damping_Nms_per_rad)});
    }
    table.print(out);
  }

  out << "\nmuscles: " << model.muscles.size() << "\n";
  if (!model.muscles.empty()) {
    TextTable table({"name", "law", "Fmax [N]", "initial length [m]", "lopt [m]", "tendon ratio", "lmax [m]",
                     "origin", "insertion"});
    for (const Muscle& m : model.muscles) {
      const double length_m =
          (calcInitialPointInWorld(model, m.insertion) - calcInitialPointInWorld(model, m.origin)).norm();
      const bool peck = m.law == MuscleLaw::kPeck;
      table.add({m.name, peck ? "peck" : "thelen", formatNumber(m.max_force_N), formatNumber(length_m), formatNumber(m.optimal_length_m),
                 formatNumber(m.tendon_ratio), peck ? formatNumber(m.peck.max_length_m) : "-", bodyName(model, m.origin.body),
                 bodyName(model, m.insertion.body)});
    }
    table.print(out);
  }

  out << "\nmuscle groups: " << model.muscle_groups.size() << "\n";
  for (const MuscleGroup& g : model.muscle_groups) {
    out << "  " << g.name << ":";
    for (int m : g.muscles) out << " " << model.muscles[m].name;
    out << "\n";
  }

  out << "\nligaments: " << model.ligaments.size() << "\n";
  if (!model.ligaments.empty()) {
    TextTable table({"name", "stiffness [N/m]", "rest length [m]", "initial length [m]", "initial slack [m]",
                     "points", "wrap cylinder"});
    for (const Ligament& l : model.ligaments) {
      double length_m = 0;
      for (std::size_t k = 1; k < l.points.size(); ++k) {
        length_m += (calcInitialPointInWorld(model, l.points[k]) - calcInitialPointInWorld(model, l.points[k - 1]))
                        .norm();
      }
      table.add({l.name, formatNumber(l.stiffness_N_per_m), formatNumber(l.rest_length_m), formatNumber(length_m), formatNumber(l.rest_length_m - length_m),
                 std::to_string(l.points.size()),
                 l.has_wrap_cylinder ? "r = " + formatNumber(l.wrap_cylinder.radius_m) + " m on " +
                                           bodyName(model, l.wrap_cylinder.body)
                                     : "-"});
    }
    table.print(out);
  }

  out << "\nTMJ contacts: " << model.tmj_contacts.size() << "\n";
  if (!model.tmj_contacts.empty()) {
    TextTable table({"name", "side", "condyle body", "condyle radius [m]", "surface body", "triangles",
                     "stiffness [Pa/m^e]", "exponent e", "dissipation [s/m]"});
    for (const TmjContact& t : model.tmj_contacts) {
      table.add({t.name, t.side, bodyName(model, t.condyle_center.body), formatNumber(t.condyle_radius_m),
                 bodyName(model, t.surface_body), std::to_string(t.surface_B_m.numTriangles()),
                 formatNumber(t.law.stiffness), formatNumber(t.law.exponent), formatNumber(t.law.dissipation_s_per_m)});
    }
    table.print(out);
  }

  out << "\nbite planes: " << model.bite_planes.size() << "\n";
  if (!model.bite_planes.empty()) {
    TextTable table({"name", "point body", "plane body", "normal", "initial clearance [m]", "stiffness [N/m^e]",
                     "exponent e"});
    for (const BitePlane& b : model.bite_planes) {
      Eigen::Matrix3d R_GP;
      Eigen::Vector3d p_GP;
      calcInitialBodyPose(model, b.plane_body, &R_GP, &p_GP);
      const double clearance_m =
          (R_GP * b.normal_B).dot(calcInitialPointInWorld(model, b.point) - (R_GP * b.p_B_plane_m + p_GP));
      table.add({b.name, bodyName(model, b.point.body), bodyName(model, b.plane_body), vec(b.normal_B, 4),
                 formatNumber(clearance_m), formatNumber(b.law.stiffness), formatNumber(b.law.exponent)});
    }
    table.print(out);
  }

  out << "\ntooth contacts: " << model.tooth_contacts.size() << "\n";
  if (!model.tooth_contacts.empty()) {
    TextTable table({"name", "tooth body", "radius [m]", "surface body", "triangles", "stiffness [Pa/m^e]",
                     "exponent e", "dissipation [s/m]"});
    for (const ToothContact& t : model.tooth_contacts) {
      table.add({t.name, bodyName(model, t.tooth.body), formatNumber(t.radius_m), bodyName(model, t.surface_body),
                 std::to_string(t.surface_B_m.numTriangles()), formatNumber(t.law.stiffness), formatNumber(t.law.exponent),
                 formatNumber(t.law.dissipation_s_per_m)});
    }
    table.print(out);
  }

  out << "\ndisks: " << model.disks.size() << "\n";
  if (!model.disks.empty()) {
    TextTable table({"name", "side", "nodes", "tets", "surface nodes", "volume [m^3]", "mass [kg]",
                     "C1, C2, kappa [Pa]", "volumetric", "Rayleigh alpha [1/s], beta [s]"});
    for (const Disk& d : model.disks) {
      const fem::ExtractedSurface surface = fem::extractSurface(d.rest_mesh_G_m);
      table.add({d.name, d.side, std::to_string(d.rest_mesh_G_m.numNodes()), std::to_string(d.rest_mesh_G_m.numTets()),
                 std::to_string(surface.surface.numVertices()), formatNumber(fem::calcTetMeshVolume(d.rest_mesh_G_m)),
                 formatNumber(d.mass_kg),
                 formatNumber(d.material.c1_pa) + ", " + formatNumber(d.material.c2_pa) + ", " +
                     formatNumber(d.material.bulk_modulus_pa),
                 std::string(d.material.nodal_volumetric ? "nodal" : "element") +
                     (d.material.logarithmic_bulk_potential ? ", (ln J)^2" : ", (J-1)^2"),
                 formatNumber(d.rayleigh_mass_per_s) + ", " + formatNumber(d.rayleigh_stiffness_s) +
                     (d.rayleigh_stiffness_s == 0                                           ? ""
                      : d.stiffness_damping == fem::StiffnessDamping::kTangent ? " (tangent)"
                                                                               : " (corotated)")});
    }
    table.print(out);
  }

  out << "\ncartilages: " << model.cartilages.size() << "\n";
  if (!model.cartilages.empty()) {
    TextTable table({"name", "body", "kind", "triangles", "articular triangles", "articular area [m^2]",
                     "h [m]", "measured thickness [m]", "E [Pa]", "nu", "damping [N s/m]"});
    for (const Cartilage& c : model.cartilages) {
      const bool built = c.layer != nullptr;
      table.add({c.name, bodyName(model, c.body), c.closed_shell ? "shell" : "articular",
                 std::to_string(c.surface_B_m.numTriangles()),
                 built ? std::to_string(c.layer->getArticularSurface().numTriangles()) : "-",
                 built ? formatNumber(c.layer->getArticularArea()) : "-", formatNumber(c.law.thickness_m),
                 built ? formatNumber(c.layer->getMeasuredThickness()) : "-", formatNumber(c.law.youngs_modulus_pa),
                 formatNumber(c.law.poissons_ratio), formatNumber(c.law.damping_n_s_per_m)});
    }
    table.print(out);
  }

  out << "\ndisk contacts: " << model.disk_contacts.size() << "\n";
  if (!model.disk_contacts.empty()) {
    TextTable table({"name", "disk", "cartilage", "area", "initial max penetration [m]", "penetrating nodes"});
    for (const DiskContact& k : model.disk_contacts) {
      const Disk& disk = model.disks[k.disk];
      const Cartilage& c = model.cartilages[k.cartilage];
      std::string depth = "-", count = "-";
      if (c.layer != nullptr) {
        // The loader's initial-state check, repeated: the deepest surface node and how many penetrate.
        const fem::ExtractedSurface surface = fem::extractSurface(disk.rest_mesh_G_m);
        const fem::ElasticFoundationLaw law(c.law, c.name);
        fem::RigidPose pose;
        calcInitialBodyPose(model, c.body, &pose.rotation, &pose.translation);
        const Eigen::Matrix3Xd& x = surface.surface.vertices;
        const Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
        fem::EfContactOptions options;
        options.compute_jacobians = false;
        options.warm_start = false;
        fem::EfContactData data;
        fem::calcEfContact(*c.layer, law, fem::makeEfNodeSurface(surface.surface, disk.name), pose, flat,
                           Eigen::VectorXd(), fem::RigidTwist(), options, &data);
        const double deepest = fem::requireNoDeepPenetration(*c.layer, law, pose, flat, k.name);
        depth = formatNumber(std::max(deepest, 0.0));
        int penetrating = 0;
        for (unsigned char in : data.in_contact) penetrating += in != 0;
        count = std::to_string(penetrating);
      }
      table.add({k.name, disk.name, c.name, k.area_mode == fem::EfAreaMode::kTributary ? "tributary" : "shared", depth,
                 count});
    }
    table.print(out);
  }

  out << "\ndisk ligaments: " << model.disk_ligaments.size() << "\n";
  if (!model.disk_ligaments.empty()) {
    TextTable table({"name", "disk", "nodes", "weights", "anchor body", "rest length [m]", "stiffness [N/m]",
                     "damping [N s/m]", "wrap cylinder"});
    for (const DiskLigament& l : model.disk_ligaments) {
      table.add({l.name, model.disks[l.disk].name, std::to_string(l.nodes.size()), l.weights.empty() ? "uniform" : "given",
                 bodyName(model, l.anchor.body), formatNumber(l.rest_length_m), formatNumber(l.stiffness_N_per_m),
                 formatNumber(l.damping_Ns_per_m),
                 l.has_wrap_cylinder ? "r = " + formatNumber(l.wrap_cylinder.radius_m) + " m" : "-"});
    }
    table.print(out);
  }

  out << "\nmarkers: " << model.markers.size() << "\n";
  if (!model.markers.empty()) {
    TextTable table({"name", "body", "initial position in G [m]"});
    for (const Marker& m : model.markers) {
      table.add({m.name, bodyName(model, m.point.body), vec(calcInitialPointInWorld(model, m.point))});
    }
    table.print(out);
  }
  return out.str();
}

}  // namespace jawsim::plugin::model
