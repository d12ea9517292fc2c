#include "../model/model_files_writer.h"
#include "jawsim/plugin/convert/fem_jaw_converter.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/plugin/convert/yaml_subset.h"

namespace jawsim::plugin::convert {

namespace fs = std::filesystem;
using fem::InputError;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kMmToM = 1e-3;
/// Consistency tolerance between model.yaml's resolved numbers and what the meshes give [mm].
constexpr double kFrameToleranceMm = 1e-3;

// --- formatting ---------------------------------------------------------------------------

std::string num(double value) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(10) << (value + 0.0);  // + 0.0 turns −0 into 0
  return os.str();
}

std::string vec(const Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string formatVector(const Vector3d& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

/// XML comments may not contain "--".
std::string commentSafe(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--")) text.replace(at, 2, "- -");
  return text;
}


// --- model content ------------------------------------------------------------------------

struct Marker {
  std::string name, body;
  Vector3d p_B_mm;
};

struct BodyPointMm {
  std::string body;
  Vector3d p_B_mm;
};

/// The data set's body names → the model's links and their frame origins in G [mm].
class Frames {
 public:
  Frames(const Vector3d& jaw_origin, const Vector3d& hyoid_origin) : jaw_(jaw_origin), hyoid_(hyoid_origin) {}

  /// The link a data body name ("skull", "jaw", "hyoid") becomes.
  static std::string linkOf(const YamlNode& name_node) {
    const std::string& name = name_node.asString();
    if (name == "skull") return "skull";
    if (name == "jaw") return "mandible";
    if (name == "hyoid") return "hyoid";
    throw InputError(name_node.where(), "body '" + name + "' is not one the conversion knows",
                     "use skull, jaw or hyoid");
  }
  const Vector3d& originOf(const std::string& link) const {
    static const Vector3d zero = Vector3d::Zero();
    if (link == "mandible") return jaw_;
    if (link == "hyoid") return hyoid_;
    return zero;  // skull = world
  }
  BodyPointMm local(const std::string& link, const Vector3d& p_G_mm) const { return {link, p_G_mm - originOf(link)}; }

 private:
  Vector3d jaw_, hyoid_;
};

void requireNear(const Vector3d& computed, const YamlNode& given_node, double tolerance, const std::string& what) {
  const Vector3d given = given_node.asVector3();
  if ((computed - given).norm() > tolerance) {
    throw InputError(given_node.where(),
                     what + ": computed " + formatVector(computed) + " mm, model.yaml gives " + formatVector(given) +
                         " mm (difference " + num((computed - given).norm()) + " mm)",
                     "check the rotation matrix, the meshes and model.yaml; they must describe the same data");
  }
}

Vector3d vertexCentroid(const fem::TriMesh& mesh) { return mesh.vertices.rowwise().mean(); }

fem::TriMesh readWorldMesh(const fs::path& data_dir, const std::string& file, const Matrix3d& R, const Vector3d& shift) {
  fem::TriMesh mesh = fem::readObj((data_dir / file).string());
  fem::transformInPlace(mesh, R, shift);  // p_G = R p_file + shift (model.yaml load_transforms)
  return mesh;
}

Matrix3d readAmiraRotation(const YamlNode& yaml) {
  const YamlNode& rotation_node = yaml.at("load_transforms").at("amira_rotation").at("matrix_row_major");
  const Matrix3d R = rotation_node.asMatrix3();
  if ((R.transpose() * R - Matrix3d::Identity()).norm() > 1e-6 || R.determinant() <= 0) {
    throw InputError(rotation_node.where(), "the matrix is not a proper rotation", "give an orthonormal matrix, det +1");
  }
  return R;
}

}  // namespace

MandibleGeometry readFemJawMandibleGeometry(const fs::path& data_dir) {
  const Matrix3d R = readAmiraRotation(readYamlFile(data_dir / "model.yaml"));
  MandibleGeometry geometry;
  geometry.anterior_body_mm = readWorldMesh(data_dir, "mandible_with_cartilage_teeth.obj", R, Vector3d::Zero());
  geometry.condyle_left_mm = vertexCentroid(readWorldMesh(data_dir, "cartilage_mandible_left.obj", R, Vector3d::Zero()));
  geometry.condyle_right_mm =
      vertexCentroid(readWorldMesh(data_dir, "cartilage_mandible_right.obj", R, Vector3d::Zero()));
  return geometry;
}

FemJawConversionReport convertFemJaw(const fs::path& data_dir, const fs::path& out_dir,
                                     const FemJawConversionOptions& options) {
  const fs::path yaml_path = data_dir / "model.yaml";
  const YamlNode yaml = readYamlFile(yaml_path);
  FemJawConversionReport report;

  // --- frames and load transforms ---------------------------------------------------------
  const YamlNode& transforms = yaml.at("load_transforms");
  const Matrix3d R = readAmiraRotation(yaml);
  const Vector3d hyoid_shift = transforms.at("hyoid_translation").at("vector").asVector3();
  const YamlNode& origins = transforms.at("translate_frame").at("frame_origins_world");
  const Vector3d jaw_origin = origins.at("jaw").at("origin").asVector3();
  const Vector3d hyoid_origin = origins.at("hyoid").at("origin").asVector3();
  const Frames frames(jaw_origin, hyoid_origin);

  const YamlNode& jaw_body = yaml.at("bodies").findItemWith("name", "jaw");
  const double jaw_mass_kg = jaw_body.at("mass_kg").asDouble();
  requireNear(jaw_origin, jaw_body.at("frame_origin_world"), kFrameToleranceMm, "jaw frame origin");
  // model.yaml damping is in model units: kg/s = N·s/m, and kg·mm²/s = 1e-6 N·m·s/rad.
  const double linear_damping = jaw_body.at("frame_damping").asDouble();
  const double angular_damping = jaw_body.at("rotary_damping").asDouble() * kMmToM * kMmToM;
  const Vector3d gravity = yaml.at("simulation").at("gravity").asVector3() * kMmToM;  // mm/s² → m/s²

  // --- meshes, into the world frame (checked against model.yaml's centroids) -----------------
  const Vector3d no_shift = Vector3d::Zero();
  const fem::TriMesh anterior_body = readWorldMesh(data_dir, "mandible_with_cartilage_teeth.obj", R, no_shift);
  requireNear(vertexCentroid(anterior_body), origins.at("teeth").at("origin"), kFrameToleranceMm,
              "vertex centroid of the rotated mandible_with_cartilage_teeth.obj");
  const fem::TriMesh hyoid = readWorldMesh(data_dir, "hyoid.obj", R, hyoid_shift);
  requireNear(vertexCentroid(hyoid), origins.at("hyoid").at("origin"), kFrameToleranceMm,
              "vertex centroid of the rotated and shifted hyoid.obj");
  struct SideMeshes {
    std::string side, file_mandible, file_skull;
    fem::TriMesh mandible_cartilage, skull_cartilage;
  };
  SideMeshes sides[2] = {{"left", "cartilage_mandible_left.obj", "cartilage_skull_left.obj", {}, {}},
                         {"right", "cartilage_mandible_right.obj", "cartilage_skull_right.obj", {}, {}}};
  for (SideMeshes& s : sides) {
    s.mandible_cartilage = readWorldMesh(data_dir, s.file_mandible, R, no_shift);
    s.skull_cartilage = readWorldMesh(data_dir, s.file_skull, R, no_shift);
    requireNear(vertexCentroid(s.mandible_cartilage), origins.at("mandible_cartilage_" + s.side).at("origin"),
                kFrameToleranceMm, "vertex centroid of the rotated " + s.file_mandible);
    requireNear(vertexCentroid(s.skull_cartilage), origins.at("skull_cartilage_" + s.side).at("origin"),
                kFrameToleranceMm, "vertex centroid of the rotated " + s.file_skull);
  }

  // --- mandible mass properties (estimate: the full mandible mesh is missing) ----------------
  MandibleInertiaAssumptions assumptions = options.inertia;
  assumptions.total_mass_kg = jaw_mass_kg;
  MandibleGeometry geometry;
  geometry.anterior_body_mm = anterior_body;
  geometry.condyle_left_mm = vertexCentroid(sides[0].mandible_cartilage);
  geometry.condyle_right_mm = vertexCentroid(sides[1].mandible_cartilage);
  report.mandible = estimateMandibleInertia(geometry, assumptions);
  report.p_mandible_com_m = (report.mandible.total.com - jaw_origin) * kMmToM;
  const Matrix3d inertia_kgm2 = report.mandible.total.inertia_about_com * (kMmToM * kMmToM);

  // --- markers ------------------------------------------------------------------------------
  std::vector<Marker> markers;
  std::set<std::string> marker_names;
  const auto addMarker = [&](const std::string& name, const std::string& link, const Vector3d& p_G_mm,
                             const YamlNode& source) {
    if (!marker_names.insert(name).second) {
      throw InputError(source.where(), "marker name '" + name + "' is used twice", "rename one of them");
    }
    markers.push_back({name, link, frames.local(link, p_G_mm).p_B_mm});
  };
  const YamlNode& marker_data = yaml.at("markers");
  Vector3d lower_incisor_G = Vector3d::Zero();
  for (const YamlNode& point : marker_data.at("jaw_points").at("points").getItems()) {
    std::string name = point.at("name").asString();
    const Vector3d p_G = point.at("world").asVector3();
    requireNear(p_G - jaw_origin, point.at("jaw_local"), kFrameToleranceMm, "jaw-local position of " + name);
    if (name == "lowerincisor") {
      name = "lower_incisor";
      lower_incisor_G = p_G;
    }
    addMarker(name, "mandible", p_G, point);
  }
  if (!marker_names.count("lower_incisor")) {
    throw InputError(marker_data.at("jaw_points").where(), "no point named lowerincisor", "add the lower incisor point");
  }
  // The inter-incisal gap is measured from the closed (initial) pose: the upper incisor marker
  // sits on the skull where the lower incisor starts.
  addMarker("upper_incisor", "skull", lower_incisor_G, marker_data.at("jaw_points"));
  const YamlNode& fixed_markers = marker_data.at("jaw_fixed_markers");
  // The condyle centres: the lineage's ltmj point on the left. Its rtmj is ltmj mirrored about
  // the jaw's x = 0, but the right condyle is not the left one's mirror image (its cartilage
  // sits 2.9 mm more posterior and 2.2 mm lower), so the right centre keeps the left centre's
  // offset from its condylar cartilage's centroid, mirrored: both spheres then sit alike in
  // their condyles (docs/fem-jaw-conversion.md).
  const Vector3d left_offset_G = fixed_markers.at("ltmj_world").asVector3() - geometry.condyle_left_mm;
  const Vector3d condyle_G[2] = {
      fixed_markers.at("ltmj_world").asVector3(),
      geometry.condyle_right_mm + Vector3d(-left_offset_G.x(), left_offset_G.y(), left_offset_G.z())};
  addMarker("condyle_left", "mandible", condyle_G[0], fixed_markers.at("ltmj_world"));
  addMarker("condyle_right", "mandible", condyle_G[1], fixed_markers.at("ltmj_world"));
  for (const YamlNode& ligament : yaml.at("ligaments").at("list").getItems()) {
    const YamlNode& bone_marker = ligament.at("bone_marker");
    addMarker(bone_marker.at("name").asString(), Frames::linkOf(bone_marker.at("bone")),
              bone_marker.at("world").asVector3(), bone_marker);
  }
  std::map<std::string, BodyPointMm> capsule_points;
  for (const YamlNode& point : marker_data.at("capsule_points").at("points").getItems()) {
    const std::string name = point.at("name").asString();
    const std::string link = Frames::linkOf(point.at("body"));
    const Vector3d p_G = point.at("world").asVector3();
    addMarker(name, link, p_G, point);
    capsule_points[name] = frames.local(link, p_G);
  }

  // --- muscles ------------------------------------------------------------------------------
  const YamlNode& muscle_data = yaml.at("muscles");
  const double passive_fraction = muscle_data.at("passive_fraction").asDouble();
  const double muscle_damping = muscle_data.at("damping").asDouble();  // kg/s = N·s/m
  std::ostringstream muscles_xml;
  std::set<std::string> muscle_names;
  for (const YamlNode& muscle : muscle_data.at("list").getItems()) {
    const std::string name = muscle.at("name").asString();
    if (!muscle_names.insert(name).second) {
      throw InputError(muscle.where(), "muscle name '" + name + "' is used twice", "rename one of them");
    }
    const Vector3d origin_G = muscle.at("origin_world").asVector3();
    const Vector3d insertion_G = muscle.at("insertion_world").asVector3();
    const double lopt = muscle.at("lopt").asDouble();
    if (std::abs((origin_G - insertion_G).norm() - lopt) > kFrameToleranceMm) {
      throw InputError(muscle.at("lopt").where(),
                       "the initial length " + num((origin_G - insertion_G).norm()) + " mm differs from lopt " +
                           num(lopt) + " mm",
                       "model.yaml's lopt must be the initial length of origin_world to insertion_world");
    }
    const BodyPointMm origin = frames.local(Frames::linkOf(muscle.at("origin_body")), origin_G);
    const BodyPointMm insertion = frames.local(Frames::linkOf(muscle.at("insertion_body")), insertion_G);
    const double max_length_ratio = muscle.at("max_length_code").asDouble() / muscle.at("opt_length_code").asDouble();
    muscles_xml << "    <muscle name=\"" << name << "\" law=\"peck\" max_force_N=\"" << num(muscle.at("fmax_N").asDouble())
                << "\" optimal_length=\"initial\" max_length_ratio=\"" << num(max_length_ratio) << "\" tendon_ratio=\""
                << num(muscle.at("tendon_ratio").asDouble()) << "\" passive_fraction=\"" << num(passive_fraction)
                << "\" damping_Ns_per_m=\"" << num(muscle_damping) << "\">\n"
                << "      <origin body=\"" << origin.body << "\" point=\"" << vec(origin.p_B_mm) << "\"/>\n"
                << "      <insertion body=\"" << insertion.body << "\" point=\"" << vec(insertion.p_B_mm) << "\"/>\n"
                << "    </muscle>\n";
    ++report.num_muscles;
  }

  // --- muscle groups: per side l…/r…, bilateral bi_…, closers, openers ------------------------
  std::ostringstream groups_xml;
  std::set<std::string> group_names;
  const auto addGroup = [&](const std::string& name, const std::vector<std::string>& members, const YamlNode& source) {
    if (!group_names.insert(name).second || muscle_names.count(name)) {
      throw InputError(source.where(), "group name '" + name + "' is used twice or is a muscle's name",
                       "rename the group");
    }
    groups_xml << "    <muscle_group name=\"" << name << "\" members=\"";
    for (std::size_t k = 0; k < members.size(); ++k) groups_xml << (k ? " " : "") << members[k];
    groups_xml << "\"/>\n";
    ++report.num_muscle_groups;
  };
  for (const auto& [group, members_node] : yaml.at("exciters").at("groups").getEntries()) {
    for (const char side : {'l', 'r'}) {
      std::vector<std::string> members;
      for (const YamlNode& member : members_node.getItems()) {
        const std::string& text = member.asString();
        if (text.rfind("s+", 0) != 0) {
          throw InputError(member.where(), "group member '" + text + "' does not start with 's+'",
                           "write members as s+<muscle or group suffix>");
        }
        const std::string name = side + text.substr(2);
        if (!muscle_names.count(name) && !group_names.count(name)) {
          throw InputError(member.where(), "'" + name + "' is neither a muscle nor an earlier group",
                           "define the group before using it, or fix the suffix");
        }
        members.push_back(name);
      }
      addGroup(std::string(1, side) + group, members, members_node);
    }
    addGroup("bi_" + group, {"l" + group, "r" + group}, members_node);
  }
  const YamlNode& groups_node = yaml.at("exciters").at("groups");
  for (const char* required : {"close", "open"}) {
    if (!groups_node.has(required)) {
      throw InputError(groups_node.where(), std::string("no group '") + required + "'", "add it to exciters.groups");
    }
  }
  addGroup("closers", {"bi_close"}, groups_node);
  addGroup("openers", {"bi_open"}, groups_node);

  // --- ligaments: the lineage's condylar capsule loops (rigid-TMJ mode) -----------------------
  const YamlNode& capsule = yaml.at("constraints").at("condylar_capsule");
  const double capsule_stiffness = capsule.at("material").at("elongation_stiffness").asDouble();  // kg/s² = N/m
  const double capsule_damping = capsule.at("material").at("damping").asDouble();               // kg/s = N·s/m
  const double capsule_slack = capsule.at("slack").asDouble();                                  // mm
  std::ostringstream ligaments_xml;
  for (const std::string side : {"left", "right"}) {
    const std::string p = side.substr(0, 1);
    const std::vector<std::string> loop = {p + "CapsulePosterior", p + "TmjOuterPosterior", p + "TmjOuterAnterior",
                                           p + "TmjInnerAnterior", p + "TmjInnerPosterior", p + "CapsulePosterior"};
    ligaments_xml << "    <ligament name=\"capsule_" << side << "\" stiffness_N_per_m=\"" << num(capsule_stiffness)
                  << "\" rest_length=\"initial\" slack=\"" << num(capsule_slack) << "\" damping_Ns_per_m=\""
                  << num(capsule_damping) << "\">\n";
    for (const std::string& name : loop) {
      const auto found = capsule_points.find(name);
      if (found == capsule_points.end()) {
        throw InputError(marker_data.at("capsule_points").where(), "no capsule point '" + name + "'", "add it");
      }
      ligaments_xml << "      <point body=\"" << found->second.body << "\" point=\"" << vec(found->second.p_B_mm)
                    << "\"/>\n";
    }
    ligaments_xml << "    </ligament>\n";
    ++report.num_ligaments;
  }

  // --- penalty laws: a force law for the bite planes, a pressure law for the TMJ --------------
  const auto penaltyLaw = [&](double stiffness, double exponent, double dissipation) {
    return "stiffness=\"" + num(stiffness) + "\" exponent=\"" + num(exponent) + "\" dissipation_s_per_m=\"" +
           num(dissipation) + "\"";
  };
  const std::string law = penaltyLaw(options.contact_stiffness_N_per_m, options.contact_exponent,
                                     options.contact_dissipation_s_per_m);
  const std::string tmj_law =
      penaltyLaw(options.tmj_stiffness_Pa_per_m, options.tmj_exponent, options.tmj_dissipation_s_per_m);

  // --- bite planes: the lineage's five, plus right-side mirrors of the four Brux planes --------
  std::ostringstream bite_xml;
  const auto addBitePlane = [&](const std::string& name, const Vector3d& p_jaw, const Vector3d& p_plane_G,
                                const Vector3d& normal_G) {
    bite_xml << "    <bite_plane name=\"" << name << "\" " << law << ">\n"
             << "      <point body=\"mandible\" point=\"" << vec(p_jaw) << "\"/>\n"
             << "      <plane body=\"skull\" point=\"" << vec(p_plane_G) << "\" normal=\"" << vec(normal_G) << "\"/>\n"
             << "    </bite_plane>\n";
    ++report.num_bite_planes;
  };
  const double midline_x = jaw_origin.x();  // jaw-local x = 0, the lineage's mirror plane
  struct MirroredPlane {
    std::string name;
    Vector3d p_jaw, p_plane_G, normal_G;
  };
  std::vector<MirroredPlane> mirrored;
  for (const YamlNode& plane : yaml.at("constraints").at("bite_planes").at("planes").getItems()) {
    const std::string name = plane.at("name").asString();
    const Vector3d pCA = plane.at("pCA").asVector3();
    const Vector3d point_G = plane.at("point_world").asVector3();
    const Vector3d normal = plane.at("normal_world").asVector3();
    if (std::abs(normal.norm() - 1) > 1e-6) {
      throw InputError(plane.at("normal_world").where(), "the normal is not a unit vector", "normalise it");
    }
    requireNear(jaw_origin + pCA, plane.at("point_world"), kFrameToleranceMm, "bite plane " + name + " point");
    addBitePlane(name, pCA, point_G, normal);
    // The data give the Brux planes on the subject's left only: mirror them about the
    // midsagittal plane x = jaw origin x (jaw-local x → −x, normal x → −x), after the data planes.
    if (name.rfind("Brux_", 0) == 0) {
      mirrored.push_back({name + "_right", Vector3d(-pCA.x(), pCA.y(), pCA.z()),
                          Vector3d(2 * midline_x - point_G.x(), point_G.y(), point_G.z()),
                          Vector3d(-normal.x(), normal.y(), normal.z())});
    }
  }
  for (const MirroredPlane& plane : mirrored) addBitePlane(plane.name, plane.p_jaw, plane.p_plane_G, plane.normal_G);

  // --- rigid TMJ: condyle spheres against the articular faces of the skull cartilages ---------
  std::ostringstream tmj_xml;
  std::vector<model::GeneratedFile> meshes;
  for (int s = 0; s < 2; ++s) {
    const SideMeshes& side = sides[s];
    const std::string source = (data_dir / side.file_skull).string();
    const fem::CartilageLayer layer =
        fem::CartilageLayer::fromClosedShell(side.skull_cartilage, Eigen::Matrix3Xd(condyle_G[s]), source);
    const fem::TriangleBvh::ClosestPoint closest = layer.getBvh().findClosestPoint(condyle_G[s]);
    const Vector3d normal = layer.getTriangleNormals().col(closest.triangle);
    if (!((condyle_G[s] - closest.point).dot(normal) > 0)) {
      throw InputError(source, "the condyle centre " + formatVector(condyle_G[s]) +
                                   " mm is not on the joint side of the articular face",
                       "check the condyle point (model.yaml markers.jaw_fixed_markers) and the mesh");
    }
    const double radius = closest.distance;
    (s == 0 ? report.condyle_radius_left_mm : report.condyle_radius_right_mm) = radius;
    const std::string mesh_name = "meshes/tmj_articular_" + side.side + ".obj";
    meshes.push_back({mesh_name, model::formatObj(layer.getArticularSurface(),
                                           "articular face of " + side.file_skull +
                                               " (rotated into the skull frame, mm; normals toward the condyle)")});
    tmj_xml << "    <tmj_contact name=\"tmj_" << side.side << "\" side=\"" << side.side << "\" " << tmj_law << ">\n"
            << "      <condyle body=\"mandible\" center=\"" << vec(condyle_G[s] - jaw_origin) << "\" radius=\""
            << num(radius) << "\"/>\n"
            << "      <articular_surface body=\"skull\" mesh=\"" << mesh_name << "\"/>\n"
            << "    </tmj_contact>\n";
    ++report.num_tmj_contacts;
  }

  const std::string from = " (amir-abdi/artisynth-rl, MIT), mm, ";
  const std::string& from_data = from;
  // --- the disk model: FEM disks, cartilage layers, disk contacts and disk ligaments -----------
  // (the rigid TMJ above goes only into fem_jaw_rigid.urdf; docs/fem-jaw-conversion.md)
  const YamlNode& fem_disks = yaml.at("fem_disks");
  const YamlNode& mooney_rivlin = fem_disks.at("material_alternative");
  // The lineage's Rayleigh damping D = αM + βK: particle damping α (1/s) and stiffness damping
  // β = 10 s, the latter on the corotated stiffness (positive semi-definite; the tangent would
  // make the Newton matrix indefinite under compression, docs/fem-jaw-conversion.md).
  const double rayleigh_alpha = fem_disks.at("damping").at("particle_damping").asDouble();
  const double rayleigh_beta = fem_disks.at("damping").at("stiffness_damping").asDouble();
  std::ostringstream disks_xml;
  std::map<std::string, fem::TriMesh> disk_world_mm;  // data name (disc_left) → world mesh [mm]
  std::map<std::string, std::string> disk_name_of;    // data name → model name (disk_left)
  for (const YamlNode& disk : fem_disks.at("disks").getItems()) {
    const std::string data_name = disk.at("name").asString();
    std::string side;
    if (data_name == "disc_left") side = "left";
    if (data_name == "disc_right") side = "right";
    if (side.empty()) {
      throw InputError(disk.at("name").where(), "disk '" + data_name + "' is not one the conversion knows",
                       "name the disks disc_left and disc_right");
    }
    const std::string file = disk.at("mesh").asString();
    fem::TriMesh world = readWorldMesh(data_dir, file, R, no_shift);
    if (world.numVertices() != disk.at("surface_vertices").asInt()) {
      throw InputError(disk.at("surface_vertices").where(),
                       file + " has " + std::to_string(world.numVertices()) + " vertices, model.yaml says " +
                           std::to_string(disk.at("surface_vertices").asInt()),
                       "model.yaml and the disk mesh must describe the same data");
    }
    const std::string name = "disk_" + side;
    const std::string mesh_name = "meshes/" + file;
    meshes.push_back({mesh_name, model::formatObj(world, file + from_data + "world (skull) frame; vertex order kept: FEM "
                                                                    "node i = vertex i")});
    disks_xml << "    <disk name=\"" << name << "\" side=\"" << side << "\" mass_kg=\"" << num(disk.at("mass_kg").asDouble())
              << "\" rayleigh_mass_per_s=\"" << num(rayleigh_alpha) << "\" rayleigh_stiffness_s=\"" << num(rayleigh_beta)
              << "\" surface=\""
              << mesh_name << "\">\n"
              << "      <mooney_rivlin c1_pa=\"" << num(mooney_rivlin.at("C10_Pa").asDouble()) << "\" c2_pa=\""
              << num(mooney_rivlin.at("C01_Pa").asDouble()) << "\" bulk_modulus_pa=\""
              << num(mooney_rivlin.at("bulk_modulus_Pa").asDouble()) << "\"/>\n"
              << "    </disk>\n";
    disk_world_mm[data_name] = std::move(world);
    disk_name_of[data_name] = name;
    ++report.num_disks;
  }
  for (const char* required : {"disc_left", "disc_right"}) {
    if (!disk_world_mm.count(required)) {
      throw InputError(fem_disks.at("disks").where(), std::string("no disk '") + required + "'", "add it");
    }
  }
  // Cartilage layers: the four shells, in their bodies' frames (written below as display meshes).
  const YamlNode& ef = yaml.at("contact").at("elastic_foundation");
  const std::string ef_law = "thickness=\"" + num(options.cartilage_thickness_mm) + "\" youngs_modulus_pa=\"" +
                             num(ef.at("youngs_modulus_Pa").asDouble()) + "\" poissons_ratio=\"" +
                             num(ef.at("poissons_ratio").asDouble()) + "\" damping_n_s_per_m=\"" +
                             num(ef.at("damping").asDouble()) + "\"";  // kg/s = N·s/m
  std::ostringstream cartilage_xml, disk_contacts_xml;
  for (const SideMeshes& side : sides) {
    for (const auto& [file, link] : {std::pair{side.file_mandible, std::string("mandible")}, {side.file_skull, std::string("skull")}}) {
      const std::string cartilage = file.substr(0, file.size() - 4);  // cartilage_mandible_left
      cartilage_xml << "    <cartilage name=\"" << cartilage << "\" body=\"" << link << "\" mesh=\"meshes/" << file
                    << "\" kind=\"shell\" " << ef_law << "/>\n";
      disk_contacts_xml << "    <disk_contact name=\"disk_" << side.side << "_" << link << "\" disk=\"disk_" << side.side
                        << "\" cartilage=\"" << cartilage << "\" area=\"" << options.disk_contact_area << "\"/>\n";
      ++report.num_cartilages;
      ++report.num_disk_contacts;
    }
  }
  // Disk ligaments: attachment nodes and weights as in the lineage, the bone markers in their
  // bodies' frames, the anterior ones over their wrap cylinders (fixed to the mandible).
  const YamlNode& ligament_data = yaml.at("ligaments");
  const double disk_ligament_stiffness = ligament_data.at("material").at("elongation_stiffness").asDouble();  // N/m
  const double disk_ligament_damping = ligament_data.at("material").at("damping").asDouble();  // kg/s = N·s/m
  std::ostringstream disk_ligaments_xml;
  for (const YamlNode& ligament : ligament_data.at("list").getItems()) {
    const std::string name = ligament.at("name").asString();
    const std::string data_disk = ligament.at("disk").asString();
    const auto disk = disk_world_mm.find(data_disk);
    if (disk == disk_world_mm.end()) {
      throw InputError(ligament.at("disk").where(), "names the unknown disk '" + data_disk + "'",
                       "name disc_left or disc_right");
    }
    const std::vector<double> indices = ligament.at("node_indices").asDoubles();
    const std::vector<double> weights = ligament.at("node_weights").asDoubles();
    if (indices.size() != weights.size() || indices.empty()) {
      throw InputError(ligament.at("node_weights").where(), "node_indices and node_weights differ in length or are empty",
                       "give one weight per node");
    }
    // The particle P = Σ w_i x_i from the mesh, checked against model.yaml's particle_world.
    Vector3d particle = Vector3d::Zero();
    double weight_sum = 0;
    std::string nodes_text, weights_text;
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const int node = static_cast<int>(indices[k]);
      if (node != indices[k] || node < 0 || node >= disk->second.numVertices()) {
        throw InputError(ligament.at("node_indices").where(),
                         "node " + num(indices[k]) + " is not a vertex index of " + data_disk + " (" +
                             std::to_string(disk->second.numVertices()) + " vertices)",
                         "give 0-based vertex indices of the disk OBJ");
      }
      particle += weights[k] * disk->second.vertices.col(node);
      weight_sum += weights[k];
      nodes_text += (k ? " " : "") + std::to_string(node);
      weights_text += (k ? " " : "") + num(weights[k]);
    }
    requireNear(particle / weight_sum, ligament.at("particle_world"), kFrameToleranceMm,
                "ligament " + name + " attachment point (weighted disk vertices)");
    const YamlNode& bone_marker = ligament.at("bone_marker");
    const std::string link = Frames::linkOf(bone_marker.at("bone"));
    const BodyPointMm anchor = frames.local(link, bone_marker.at("world").asVector3());
    disk_ligaments_xml << "    <disk_ligament name=\"" << name << "\" disk=\"" << disk_name_of[data_disk]
                       << "\" stiffness_N_per_m=\"" << num(disk_ligament_stiffness) << "\" damping_Ns_per_m=\""
                       << num(disk_ligament_damping) << "\" slack=\"" << num(ligament.at("slack").asDouble()) << "\"";
    const YamlNode* wrap_name = ligament.find("wrap_cylinder");
    // The lineage's rest length is the straight initial length + slack, also for the wrapped
    // ligaments (model.yaml ligaments.rest_length_rule).
    if (wrap_name != nullptr) disk_ligaments_xml << " initial_length=\"straight\"";
    disk_ligaments_xml << ">\n      <attachment nodes=\"" << nodes_text << "\" weights=\"" << weights_text << "\"/>\n"
                       << "      <anchor body=\"" << anchor.body << "\" point=\"" << vec(anchor.p_B_mm) << "\"/>\n";
    if (wrap_name != nullptr) {
      const YamlNode& cylinder = ligament_data.at("wrap_cylinders").findItemWith("name", wrap_name->asString());
      if (Frames::linkOf(cylinder.at("attached_to")) != link) {
        throw InputError(cylinder.at("attached_to").where(), "the wrap cylinder is not on the anchor's body " + link,
                         "a disk ligament wraps over a cylinder fixed to its anchor's body");
      }
      disk_ligaments_xml << "      <wrap_cylinder center=\"" << vec(frames.local(link, cylinder.at("center_world").asVector3()).p_B_mm)
                         << "\" axis=\"" << vec(cylinder.at("axis_world").asVector3()) << "\" radius=\""
                         << num(cylinder.at("radius").asDouble()) << "\"/>\n";
    }
    disk_ligaments_xml << "    </disk_ligament>\n";
    ++report.num_disk_ligaments;
  }

  // --- display meshes, in their bodies' frames ------------------------------------------------
  meshes.push_back({"meshes/mandible_anterior_body.obj",
                    model::formatObj(anterior_body, "mandible_with_cartilage_teeth.obj" + from + "mandible frame", jaw_origin)});
  meshes.push_back({"meshes/hyoid.obj", model::formatObj(hyoid, "hyoid.obj" + from + "hyoid frame", hyoid_origin)});
  for (const SideMeshes& side : sides) {
    meshes.push_back({"meshes/" + side.file_mandible,
                      model::formatObj(side.mandible_cartilage, side.file_mandible + from + "mandible frame", jaw_origin)});
    meshes.push_back({"meshes/" + side.file_skull, model::formatObj(side.skull_cartilage, side.file_skull + from + "skull frame")});
  }

  // --- the URDF -----------------------------------------------------------------------------
  const YamlNode& source_info = yaml.at("source");
  // Two variants: the disk model (the paper's: FEM disks, cartilage layers, disk ligaments) and the
  // rigid-TMJ model (condyle spheres against the fossae, no disks).
  const auto formatUrdf = [&](bool with_disks) {
    std::ostringstream urdf;
    urdf << "<?xml version=\"1.0\"?>\n"
         << "<!--\n"
         << commentSafe(
                "  fem_jaw: a jaw model generated by `jawsim convert fem-jaw` from the data set anatomy/fem_jaw\n"
                "  (model.yaml and meshes). Generated file: regenerate it rather than editing it.\n"
                "  Source data: " +
                source_info.at("repository").asString() + ", folder " + source_info.at("folder").asString() +
                ", commit " + source_info.at("commit").asString() + ".\n  License of the data: " +
                source_info.at("license").asString() +
                "; the full text is the data set's LICENSE file.\n"
                "  Model: B. Sagl, M. Schmid-Schwap, E. Piehslinger, M. Kundi, I. Stavness (2019), A Dynamic Jaw\n"
                "  Model With a Finite-Element Temporomandibular Joint, Front. Physiol. 10:1156; after\n"
                "  A. G. Hannam, I. Stavness, J. E. Lloyd, S. Fels (2008), A dynamic model of jaw and hyoid\n"
                "  biomechanics during chewing, J. Biomech. 41(5):1069-1076.\n"
                "  Frames: world = skull frame (+x subject left, +y posterior, +z superior); the mandible frame is\n"
                "  the lineage's jaw frame; the hyoid is in the lineage's shifted position (0, 7, -7) mm.\n"
                "  The mandible's centre of mass and inertia are an estimate (docs/fem-jaw-conversion.md).\n" +
                (with_disks ? "  Variant: FEM TMJ disks between elastic-foundation cartilage layers, held by disk ligaments\n"
                              "  (fem_jaw_rigid.urdf is the same jaw with a rigid TMJ instead).\n"
                            : "  Variant: rigid TMJ (condyle spheres against the articular faces of the skull cartilages), no\n"
                              "  FEM disks (fem_jaw.urdf is the same jaw with the disks).\n"))
         << "-->\n"
         << "<robot name=\"fem_jaw\">\n";
    const std::string scale = "scale=\"0.001 0.001 0.001\"";  // visual meshes are in mm
    const auto visual = [&](const std::string& file) {
      return "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><mesh filename=\"" + file +
             "\" " + scale + "/></geometry>\n    </visual>\n";
    };
    urdf << "  <link name=\"skull\">\n"
         << visual("meshes/cartilage_skull_left.obj") << visual("meshes/cartilage_skull_right.obj") << "  </link>\n";
    urdf << "  <link name=\"mandible\">\n"
         << "    <inertial>\n"
         << "      <origin xyz=\"" << vec(report.p_mandible_com_m) << "\" rpy=\"0 0 0\"/>\n"
         << "      <mass value=\"" << num(report.mandible.total.mass) << "\"/>\n"
         << "      <inertia ixx=\"" << num(inertia_kgm2(0, 0)) << "\" ixy=\"" << num(inertia_kgm2(0, 1)) << "\" ixz=\""
         << num(inertia_kgm2(0, 2)) << "\" iyy=\"" << num(inertia_kgm2(1, 1)) << "\" iyz=\"" << num(inertia_kgm2(1, 2))
         << "\" izz=\"" << num(inertia_kgm2(2, 2)) << "\"/>\n"
         << "    </inertial>\n"
         << visual("meshes/mandible_anterior_body.obj") << visual("meshes/cartilage_mandible_left.obj")
         << visual("meshes/cartilage_mandible_right.obj") << "  </link>\n";
    urdf << "  <link name=\"hyoid\">\n" << visual("meshes/hyoid.obj") << "  </link>\n";
    urdf << "  <joint name=\"mandible_joint\" type=\"floating\">\n"
         << "    <parent link=\"skull\"/>\n    <child link=\"mandible\"/>\n"
         << "    <origin xyz=\"" << vec(jaw_origin * kMmToM) << "\" rpy=\"0 0 0\"/>\n"
         << "  </joint>\n";
    urdf << "  <joint name=\"hyoid_joint\" type=\"fixed\">\n"
         << "    <parent link=\"skull\"/>\n    <child link=\"hyoid\"/>\n"
         << "    <origin xyz=\"" << vec(hyoid_origin * kMmToM) << "\" rpy=\"0 0 0\"/>\n"
         << "  </joint>\n";
    urdf << "  <jawsim version=\"1\" length_unit=\"mm\">\n"
         << "    <gravity acceleration_m_per_s2=\"" << vec(gravity) << "\"/>\n"
         << "    <body_damping body=\"mandible\" linear_Ns_per_m=\"" << num(linear_damping) << "\" angular_Nms_per_rad=\""
         << num(angular_damping) << "\"/>\n";
    for (const Marker& marker : markers) {
      urdf << "    <marker name=\"" << marker.name << "\" body=\"" << marker.body << "\" point=\"" << vec(marker.p_B_mm)
           << "\"/>\n";
    }
    urdf << "    <interincisal upper=\"upper_incisor\" lower=\"lower_incisor\"/>\n"
         << "    <condyle_markers left=\"condyle_left\" right=\"condyle_right\"/>\n"
         << muscles_xml.str() << groups_xml.str() << ligaments_xml.str();
    if (with_disks) {
      urdf << disks_xml.str() << cartilage_xml.str() << disk_contacts_xml.str() << disk_ligaments_xml.str();
    } else {
      urdf << tmj_xml.str();
    }
    urdf << bite_xml.str() << "  </jawsim>\n"
         << "</robot>\n";
    return urdf.str();
  };
  report.num_markers = static_cast<int>(markers.size());

  // --- write: the model as a whole or not at all ---------------------------------------------
  report.rigid_urdf_path = out_dir / "fem_jaw_rigid.urdf";
  report.urdf_path = out_dir / "fem_jaw.urdf";
  report.mesh_paths =
      model::writeModelFiles(out_dir, meshes, {"fem_jaw_rigid.urdf", formatUrdf(false)}, {"fem_jaw.urdf", formatUrdf(true)});
  return report;
}

}  // namespace jawsim::plugin::convert
