#include "disk_elements.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "format_number.h"
#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/coupling/distributed_attachment.h"
#include "jawsim/fem_disk/coupling/node_ligament.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::model::internal {
namespace {

/// A disk ligament's attachment point and anchor closer than this at the initial pose coincide [m].
constexpr double kCoincidentPoints_m = 1e-9;

/// The volume of a regular tetrahedron of edge a: a³/(6√2). `max_edge_length` bounds TetGen's
/// tet volume by this (TetGen has no edge-length switch; -a bounds the volume).
double regularTetVolume(double edge) { return edge * edge * edge / (6.0 * std::sqrt(2.0)); }

/// The rest node positions of a mesh as a flat 3N vector (node-major), what fem_disk's contact and
/// ligament functions take.
Eigen::VectorXd flatten(const Eigen::Matrix3Xd& points) {
  return Eigen::Map<const Eigen::VectorXd>(points.data(), points.size());
}

/// Rethrows an InputError from a library call with the element's location in front.
template <typename Function>
auto withElement(const ExtensionElement& e, const std::string& what, Function&& function) -> decltype(function()) {
  try {
    return function();
  } catch (const fem::InputError& error) {
    throw fem::InputError(e.where() + ": " + what + ": " + error.where(), error.problem(), error.fix());
  }
}

/// What the reader keeps per disk besides the JawModel's Disk: its boundary surface at rest.
struct DiskExtra {
  fem::ExtractedSurface surface;  ///< the tet mesh's boundary (vertices = surface nodes, in G, m)
};

class DiskElementReader {
 public:
  DiskElementReader(const std::filesystem::path& urdf, JawModel* model) : urdf_(urdf), model_(*model) {}

  void read(const ExtensionElement& jawsim) {
    for (const ExtensionElement& e : jawsim.children("disk")) readDisk(e);
    std::vector<ExtensionElement> cartilages = jawsim.children("cartilage");
    for (const ExtensionElement& e : cartilages) readCartilage(e);
    std::vector<ExtensionElement> contacts = jawsim.children("disk_contact");
    for (const ExtensionElement& e : contacts) readDiskContact(e);
    // The layers need the contacts (a shell's articular face is voted by its disks' nodes).
    for (std::size_t c = 0; c < cartilages.size(); ++c) buildLayer(cartilages[c], static_cast<int>(c));
    for (std::size_t k = 0; k < contacts.size(); ++k) checkInitialPenetration(contacts[k], model_.disk_contacts[k]);
    for (const ExtensionElement& e : jawsim.children("disk_ligament")) readDiskLigament(e);
  }

 private:
  std::string bodyList() const {
    std::string list;
    for (const Body& b : model_.bodies) list += (list.empty() ? "" : ", ") + b.name;
    return list;
  }

  int bodyRef(const ExtensionElement& e) const {
    const std::string name = e.getString("body");
    const int body = model_.findBody(name);
    if (body < 0) {
      e.failAttribute("body", "names the unknown body '" + name + "'", "name one of the URDF links: " + bodyList());
    }
    return body;
  }

  template <typename T>
  std::string nameList(const std::vector<T>& items) const {
    std::string list;
    for (const T& item : items) list += (list.empty() ? "" : ", ") + item.name;
    return list.empty() ? "(none defined)" : list;
  }

  int diskRef(const ExtensionElement& e) const {
    const std::string name = e.getString("disk");
    for (std::size_t d = 0; d < model_.disks.size(); ++d) {
      if (model_.disks[d].name == name) return static_cast<int>(d);
    }
    e.failAttribute("disk", "names the unknown disk '" + name + "'",
                    "name one of the <disk> elements: " + nameList(model_.disks));
  }

  int cartilageRef(const ExtensionElement& e) const {
    const std::string name = e.getString("cartilage");
    for (std::size_t c = 0; c < model_.cartilages.size(); ++c) {
      if (model_.cartilages[c].name == name) return static_cast<int>(c);
    }
    e.failAttribute("cartilage", "names the unknown cartilage '" + name + "'",
                    "name one of the <cartilage> elements: " + nameList(model_.cartilages));
  }

  std::string uniqueName(const ExtensionElement& e, std::set<std::string>& used) const {
    const std::string name = e.getString("name");
    if (!used.insert(name).second) {
      e.fail("a second <" + e.tag() + "> named '" + name + "'", "give every <" + e.tag() + "> a unique name");
    }
    return name;
  }

  /// A positive, finite SI number attribute (required, or with a default when absent).
  double positive(const ExtensionElement& e, const char* attribute) const {
    const double value = e.getDouble(attribute);
    e.requirePositive(attribute, value);
    return value;
  }
  double nonNegative(const ExtensionElement& e, const char* attribute, double default_value) const {
    const double value = e.getDouble(attribute, default_value);
    if (e.has(attribute)) e.requireNonNegative(attribute, value);
    return value;
  }

  // --- <disk> --------------------------------------------------------------------------------

  void readDisk(const ExtensionElement& e) {
    e.checkAttributes({"name", "side", "mass_kg", "rayleigh_mass_per_s", "rayleigh_stiffness_s", "stiffness_damping", "mesh",
                       "surface", "max_edge_length", "radius_edge_ratio", "preserve_surface"});
    e.checkChildren({"mooney_rivlin"});
    Disk disk;
    disk.name = uniqueName(e, disk_names_);
    disk.side = e.getChoice("side", {"left", "right"});
    disk.mass_kg = positive(e, "mass_kg");
    disk.rayleigh_mass_per_s = nonNegative(e, "rayleigh_mass_per_s", 0.0);
    disk.rayleigh_stiffness_s = nonNegative(e, "rayleigh_stiffness_s", 0.0);
    disk.stiffness_damping = e.has("stiffness_damping") &&
                                     e.getChoice("stiffness_damping", {"corotated", "tangent"}) == "tangent"
                                 ? fem::StiffnessDamping::kTangent
                                 : fem::StiffnessDamping::kCorotatedLinear;

    const ExtensionElement material = e.requiredChild("mooney_rivlin");
    material.checkAttributes({"c1_pa", "c2_pa", "bulk_modulus_pa", "volumetric", "bulk_potential"});
    material.checkChildren({});
    disk.material.c1_pa = positive(material, "c1_pa");
    disk.material.c2_pa = material.getDouble("c2_pa");
    material.requireNonNegative("c2_pa", disk.material.c2_pa);
    disk.material.bulk_modulus_pa = positive(material, "bulk_modulus_pa");
    disk.material.nodal_volumetric =
        material.has("volumetric") && material.getChoice("volumetric", {"element", "nodal"}) == "nodal";
    disk.material.logarithmic_bulk_potential =
        material.has("bulk_potential") &&
        material.getChoice("bulk_potential", {"quadratic", "logarithmic"}) == "logarithmic";

    const bool has_mesh = e.has("mesh");
    const bool has_surface = e.has("surface");
    if (has_mesh == has_surface) {
      e.fail(has_mesh ? "gives both mesh and surface" : "gives neither mesh nor surface",
             "give exactly one: mesh=\"disk.node|.ele|.vtu|.inp\" (a tet mesh) or surface=\"disk.obj|.stl\" (a "
             "closed surface meshed by tetgen at load time)");
    }
    const double scale = e.context().length_scale_m;
    if (has_mesh) {
      for (const char* meshing : {"max_edge_length", "radius_edge_ratio", "preserve_surface"}) {
        if (e.has(meshing)) {
          e.failAttribute(meshing, "is a meshing option, but the disk is given as a tet mesh",
                          "remove it, or give the disk as surface=\"...\" to be meshed at load time");
        }
      }
      disk.mesh_file = resolveModelFile(e, "mesh", urdf_);
      disk.rest_mesh_G_m = withElement(e, "mesh", [&] { return fem::readTetMesh(disk.mesh_file.string()); });
      fem::scaleInPlace(disk.rest_mesh_G_m, scale);
    } else {
      disk.mesh_file = resolveModelFile(e, "surface", urdf_);
      fem::TriMesh surface = withElement(e, "surface", [&] { return fem::readSurfaceMesh(disk.mesh_file.string()); });
      fem::scaleInPlace(surface, scale);
      // Defaults reproduce the lineage's `tetgen -pQ` (no quality or volume refinement).
      fem::TetgenOptions options;
      options.min_radius_edge_ratio = 0;
      options.preserve_surface = false;
      if (e.has("max_edge_length")) {
        const double edge_m = e.getLength("max_edge_length");
        e.requirePositive("max_edge_length", edge_m);
        options.max_volume = regularTetVolume(edge_m);
      }
      if (e.has("radius_edge_ratio")) {
        options.min_radius_edge_ratio = e.getDouble("radius_edge_ratio");
        if (!(options.min_radius_edge_ratio >= 1)) {
          e.failAttribute("radius_edge_ratio", "is " + e.getString("radius_edge_ratio") + "; it must be at least 1",
                          "give TetGen's radius-edge ratio bound q >= 1 (TetGen's default 2; 1.2 to 2 is usual)");
        }
      }
      if (e.has("preserve_surface")) {
        options.preserve_surface = e.getChoice("preserve_surface", {"true", "false"}) == "true";
      }
      disk.rest_mesh_G_m = fem::meshWithTetgen(surface, options, e.where() + ": surface '" + disk.mesh_file.string() + "'");
    }
    // Inverted or degenerate tets, out-of-range indices, non-finite nodes (mesh files; TetGen's
    // output is checked by meshWithTetgen too).
    fem::requireValidTets(disk.rest_mesh_G_m, e.where() + ": mesh '" + disk.mesh_file.string() + "'");
    DiskExtra extra;
    extra.surface = withElement(e, "mesh '" + disk.mesh_file.string() + "'",
                                [&] { return fem::extractSurface(disk.rest_mesh_G_m); });
    model_.disks.push_back(std::move(disk));
    disk_extra_.push_back(std::move(extra));
  }

  // --- <cartilage> ---------------------------------------------------------------------------

  void readCartilage(const ExtensionElement& e) {
    e.checkAttributes({"name", "body", "mesh", "kind", "thickness", "youngs_modulus_pa", "poissons_ratio",
                       "damping_n_s_per_m"});
    e.checkChildren({});
    Cartilage c;
    c.name = uniqueName(e, cartilage_names_);
    c.body = bodyRef(e);
    c.closed_shell = e.getChoice("kind", {"shell", "articular"}) == "shell";
    c.law.thickness_m = e.getLength("thickness", 0.4e-3);
    if (e.has("thickness")) e.requirePositive("thickness", c.law.thickness_m);
    c.law.youngs_modulus_pa = positive(e, "youngs_modulus_pa");
    c.law.poissons_ratio = e.getDouble("poissons_ratio");
    if (!(c.law.poissons_ratio > -1 && c.law.poissons_ratio < 0.5)) {
      e.failAttribute("poissons_ratio", "is " + e.getString("poissons_ratio") + "; it must lie in (-1, 0.5)",
                      "give the layer's Poisson's ratio, -1 < nu < 0.5 (Sagl et al. 2019: 0.49)");
    }
    c.law.damping_n_s_per_m = nonNegative(e, "damping_n_s_per_m", c.law.damping_n_s_per_m);
    withElement(e, "law", [&] { fem::validateElasticFoundationParameters(c.law, "parameters"); });
    c.mesh_file = resolveModelFile(e, "mesh", urdf_);
    c.surface_B_m = withElement(e, "mesh", [&] { return fem::readSurfaceMesh(c.mesh_file.string()); });
    if (c.surface_B_m.numTriangles() == 0) {
      e.failAttribute("mesh", "names a mesh without triangles", "give a triangle mesh of the cartilage layer");
    }
    fem::scaleInPlace(c.surface_B_m, e.context().length_scale_m);
    if (c.closed_shell) {
      fem::requireClosedManifold(c.surface_B_m, e.where() + ": mesh '" + c.mesh_file.string() +
                                                    "' (kind=\"shell\" needs a closed layer; give "
                                                    "kind=\"articular\" and a thickness for an open articular surface)");
    }
    model_.cartilages.push_back(std::move(c));
  }

  void buildLayer(const ExtensionElement& e, int index) {
    Cartilage& c = model_.cartilages[index];
    const std::string source = e.where() + ": mesh '" + c.mesh_file.string() + "'";
    if (!c.closed_shell) {
      c.layer = std::make_shared<const fem::CartilageLayer>(
          fem::CartilageLayer::fromArticularSurface(c.surface_B_m, c.law.thickness_m, source));
      return;
    }
    // The joint side: the rest surface nodes of every disk in contact with the layer, in its body frame.
    Eigen::Matrix3d R_GB;
    Eigen::Vector3d p_GB;
    calcInitialBodyPose(model_, c.body, &R_GB, &p_GB);
    std::vector<const Eigen::Matrix3Xd*> voters;
    Eigen::Index count = 0;
    for (const DiskContact& contact : model_.disk_contacts) {
      if (contact.cartilage != index) continue;
      voters.push_back(&disk_extra_[contact.disk].surface.surface.vertices);
      count += voters.back()->cols();
    }
    if (voters.empty()) {
      e.fail("is a closed shell that no <disk_contact> uses, so nothing tells which of its faces is articular",
             "add a <disk_contact disk=\"...\" cartilage=\"" + c.name +
                 "\"/> (the disk's nodes vote for the joint side), or give kind=\"articular\" with a mesh of "
                 "the articular surface itself");
    }
    Eigen::Matrix3Xd points_B(3, count);
    Eigen::Index at = 0;
    for (const Eigen::Matrix3Xd* points_G : voters) {
      points_B.middleCols(at, points_G->cols()) = R_GB.transpose() * (points_G->colwise() - p_GB);
      at += points_G->cols();
    }
    c.layer = std::make_shared<const fem::CartilageLayer>(
        fem::CartilageLayer::fromClosedShell(c.surface_B_m, points_B, source));
  }

  // --- <disk_contact> ------------------------------------------------------------------------

  void readDiskContact(const ExtensionElement& e) {
    e.checkAttributes({"name", "disk", "cartilage", "area"});
    e.checkChildren({});
    DiskContact contact;
    contact.name = uniqueName(e, contact_names_);
    contact.disk = diskRef(e);
    contact.cartilage = cartilageRef(e);
    if (e.has("area")) {
      contact.area_mode = e.getChoice("area", {"tributary", "shared"}) == "shared" ? fem::EfAreaMode::kSharedPenetrating
                                                                                   : fem::EfAreaMode::kTributary;
    }
    for (const DiskContact& other : model_.disk_contacts) {
      if (other.disk == contact.disk && other.cartilage == contact.cartilage) {
        e.fail("disk '" + model_.disks[contact.disk].name + "' and cartilage '" +
                   model_.cartilages[contact.cartilage].name + "' are already in contact ('" + other.name + "')",
               "keep one <disk_contact> per disk and cartilage");
      }
    }
    model_.disk_contacts.push_back(contact);
  }

  void checkInitialPenetration(const ExtensionElement& e, const DiskContact& contact) const {
    const Cartilage& c = model_.cartilages[contact.cartilage];
    const fem::ElasticFoundationLaw law(c.law, e.where());
    fem::RigidPose pose;
    calcInitialBodyPose(model_, c.body, &pose.rotation, &pose.translation);
    const Eigen::Matrix3Xd& nodes = disk_extra_[contact.disk].surface.surface.vertices;
    try {
      fem::requireNoDeepPenetration(*c.layer, law, pose, flatten(nodes),
                                    e.where() + ": disk '" + model_.disks[contact.disk].name + "' surface");
    } catch (const fem::InputError& error) {
      throw fem::InputError(error.where(), error.problem(),
                            "move the disk or the layer apart at the initial pose (the disk mesh is in the world "
                            "frame, the cartilage mesh in its body's frame), check their units (length_unit), or "
                            "give the layer a larger thickness");
    }
  }

  // --- <disk_ligament> -----------------------------------------------------------------------

  /// The 0-based node indices of an <attachment>: `nodes="i j k"` or `nodes_file` (one per line).
  std::vector<int> readAttachmentNodes(const ExtensionElement& a, int num_nodes) const {
    const bool has_list = a.has("nodes");
    if (has_list == a.has("nodes_file")) {
      a.fail(has_list ? "gives both nodes and nodes_file" : "gives neither nodes nor nodes_file",
             "give nodes=\"i j k ...\" (0-based disk node indices) or nodes_file=\"file.txt\" (one index a line)");
    }
    std::vector<int> nodes;
    const auto check = [&](const std::string& text, const std::string& where) {
      const std::optional<int> index = xml::parseInt(text);
      if (!index) {
        throw fem::InputError(where, "'" + text + "' is not an integer node index",
                              "list 0-based disk node indices (integers)");
      }
      if (*index < 0 || *index >= num_nodes) {
        throw fem::InputError(where,
                              "node index " + text + " is outside the disk mesh (" + std::to_string(num_nodes) +
                                  " nodes: indices 0 to " + std::to_string(num_nodes - 1) + ")",
                              "give 0-based indices of the disk's nodes (nodes 0..S-1 are the surface mesh's "
                              "vertices in file order)");
      }
      nodes.push_back(*index);
    };
    if (has_list) {
      for (const std::string& piece : xml::splitList(a.getString("nodes"))) {
        check(piece, a.where() + ": attribute 'nodes'");
      }
    } else {
      const std::filesystem::path file = resolveModelFile(a, "nodes_file", urdf_);
      std::ifstream in(file);
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        const std::vector<std::string> pieces = xml::splitList(line);
        if (pieces.empty()) continue;
        if (pieces.size() > 1) {
          throw fem::InputError(a.where() + ": " + file.string() + ":" + std::to_string(number),
                                "the line holds " + std::to_string(pieces.size()) + " values",
                                "write one 0-based node index a line");
        }
        check(pieces.front(), a.where() + ": " + file.string() + ":" + std::to_string(number));
      }
    }
    if (nodes.empty()) a.fail("lists no node", "list the disk nodes that carry the ligament's attachment point");
    return nodes;
  }

  void readDiskLigament(const ExtensionElement& e) {
    e.checkAttributes({"name", "disk", "stiffness_N_per_m", "damping_Ns_per_m", "slack", "rest_length",
                       "initial_length", "blend_fraction"});
    e.checkChildren({"attachment", "anchor", "wrap_cylinder"});
    DiskLigament lig;
    lig.name = uniqueName(e, ligament_names_);
    lig.disk = diskRef(e);
    const Disk& disk = model_.disks[lig.disk];
    lig.stiffness_N_per_m = e.getDouble("stiffness_N_per_m", lig.stiffness_N_per_m);
    if (e.has("stiffness_N_per_m")) e.requirePositive("stiffness_N_per_m", lig.stiffness_N_per_m);
    lig.damping_Ns_per_m = nonNegative(e, "damping_Ns_per_m", lig.damping_Ns_per_m);
    lig.blend_fraction = e.getDouble("blend_fraction", lig.blend_fraction);
    if (!(lig.blend_fraction >= 0 && lig.blend_fraction < 1)) {
      e.failAttribute("blend_fraction", "is " + e.getString("blend_fraction") + "; it must lie in [0, 1)",
                      "give the toe window as a fraction of the rest length (ArtiSynth's default 0.01)");
    }

    const ExtensionElement attachment = e.requiredChild("attachment");
    attachment.checkAttributes({"nodes", "nodes_file", "weights"});
    attachment.checkChildren({});
    lig.nodes = readAttachmentNodes(attachment, disk.rest_mesh_G_m.numNodes());
    if (attachment.has("weights")) {
      for (const std::string& piece : xml::splitList(attachment.getString("weights"))) {
        const std::optional<double> w = xml::parseFiniteDouble(piece);
        if (!w) attachment.failAttribute("weights", "holds '" + piece + "', not a finite number", "list numbers");
        lig.weights.push_back(*w);
      }
    }
    // Checks sizes, repeats, Σw = 1 (and rescales the weights to sum to exactly 1).
    const fem::DistributedAttachment distributed =
        lig.weights.empty()
            ? fem::DistributedAttachment::makeUniform(lig.nodes, disk.rest_mesh_G_m.numNodes(), attachment.where())
            : fem::DistributedAttachment(lig.nodes, lig.weights, disk.rest_mesh_G_m.numNodes(), attachment.where());
    if (!lig.weights.empty()) lig.weights = distributed.getWeights();

    const ExtensionElement anchor = e.requiredChild("anchor");
    anchor.checkAttributes({"body", "point"});
    anchor.checkChildren({});
    lig.anchor.body = bodyRef(anchor);
    lig.anchor.p_B_m = anchor.getPoint("point");

    if (const auto wrap = e.optionalChild("wrap_cylinder")) {
      wrap->checkAttributes({"body", "center", "axis", "radius"});
      wrap->checkChildren({});
      if (wrap->has("body") && bodyRef(*wrap) != lig.anchor.body) {
        wrap->failAttribute("body", "is not the anchor's body '" + model_.bodies[lig.anchor.body].name + "'",
                            "a disk ligament's wrap cylinder is fixed to its anchor's body: name that body or "
                            "leave body out");
      }
      lig.has_wrap_cylinder = true;
      lig.wrap_cylinder.body = lig.anchor.body;
      lig.wrap_cylinder.p_B_center_m = wrap->getPoint("center");
      const Eigen::Vector3d axis = wrap->getVector3("axis");
      if (!(axis.norm() > 1e-12)) wrap->failAttribute("axis", "is the zero vector", "give a non-zero direction");
      lig.wrap_cylinder.axis_B = axis.normalized();
      lig.wrap_cylinder.radius_m = wrap->getLength("radius");
      wrap->requirePositive("radius", lig.wrap_cylinder.radius_m);
    }

    // The initial length at the initial pose: the disk at rest, the anchor's body at its URDF pose.
    fem::NodeLigament node_ligament{lig.name, distributed, fem::LigamentAnchorFrame::kBody, lig.anchor.p_B_m,
                                    lig.has_wrap_cylinder, {}, {}};
    node_ligament.wrap_cylinder.center = lig.wrap_cylinder.p_B_center_m;
    node_ligament.wrap_cylinder.axis = lig.wrap_cylinder.axis_B;
    node_ligament.wrap_cylinder.radius_m = lig.wrap_cylinder.radius_m;
    fem::RigidPose pose;
    calcInitialBodyPose(model_, lig.anchor.body, &pose.rotation, &pose.translation);
    const Eigen::VectorXd x = flatten(disk.rest_mesh_G_m.nodes);
    const Eigen::Vector3d P = distributed.calcPosition(x);
    const Eigen::Vector3d Q = pose.rotation * lig.anchor.p_B_m + pose.translation;
    const double straight_m = (P - Q).norm();
    if (!(straight_m >= kCoincidentPoints_m)) {
      e.fail("the attachment point and the anchor coincide at the initial pose (distance " +
                 formatNumber(straight_m) + " m), so the ligament has no direction",
             "move the anchor (a point in its body's frame, in length_unit) or attach other nodes");
    }
    const std::string initial_kind = e.has("initial_length") ? e.getChoice("initial_length", {"path", "straight"}) : "path";
    if (initial_kind == "straight" && !lig.has_wrap_cylinder) {
      e.failAttribute("initial_length", "is 'straight', but the ligament has no wrap cylinder",
                      "remove it (a ligament without a wrap cylinder is straight)");
    }
    const double initial_m = initial_kind == "straight" ? straight_m : fem::calcNodeLigamentLength(node_ligament, pose, x);

    const bool has_slack = e.has("slack");
    const bool has_rest = e.has("rest_length");
    if (has_slack == has_rest) {
      e.fail(has_slack ? "gives both slack and rest_length" : "gives neither slack nor rest_length",
             "give slack=\"...\" (rest length = initial length + slack) or rest_length=\"...\" (a length, or "
             "\"initial\")");
    }
    if (has_slack) {
      lig.rest_length_m = initial_m + e.getLength("slack");
    } else {
      lig.rest_length_m = e.getLengthOrInitial("rest_length").value_or(initial_m);
    }
    if (!(lig.rest_length_m > 0)) {
      e.fail("the rest length is " + formatNumber(lig.rest_length_m) + " m (initial length " + formatNumber(initial_m) +
                 " m); it must be positive",
             "give a positive rest_length, or a slack that does not cancel the initial length");
    }
    node_ligament.law = {lig.stiffness_N_per_m, lig.damping_Ns_per_m, lig.rest_length_m, lig.blend_fraction};
    fem::validateNodeLigament(node_ligament, e.where());
    model_.disk_ligaments.push_back(std::move(lig));
  }

  std::filesystem::path urdf_;
  JawModel& model_;
  std::vector<DiskExtra> disk_extra_;  // parallel to model_.disks
  std::set<std::string> disk_names_, cartilage_names_, contact_names_, ligament_names_;
};

}  // namespace

void readDiskElements(const ExtensionElement& jawsim, const std::filesystem::path& urdf, JawModel* model) {
  DiskElementReader(urdf, model).read(jawsim);
}

}  // namespace jawsim::plugin::model::internal
