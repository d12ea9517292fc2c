#include "jawsim_extension.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <tinyxml2.h>

#include <Eigen/Geometry>

#include "disk_elements.h"
#include "extension_element.h"
#include "format_number.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::model::internal {
namespace {

/// Two points closer than this at the initial pose are "the same point" [m].
constexpr double kCoincidentPoints_m = 1e-9;

/// Reads one extension; holds what the element readers share.
class ExtensionReader {
 public:
  ExtensionReader(const std::filesystem::path& urdf, JawModel* model) : urdf_(urdf), model_(*model) {}

  void read(const ExtensionElement& jawsim) {
    jawsim.checkChildren({"gravity", "body_damping", "marker", "interincisal", "condyle_markers", "muscle",
                          "muscle_group", "ligament", "tmj_contact", "bite_plane", "tooth_contact", "disk", "cartilage",
                          "disk_contact", "disk_ligament"});
    // Markers first: <interincisal> and <condyle_markers> refer to them wherever they are.
    for (const ExtensionElement& e : jawsim.children("marker")) readMarker(e);
    for (const ExtensionElement& e : jawsim.children("muscle")) readMuscle(e);
    // Groups in document order: a group may contain groups defined before it.
    for (const ExtensionElement& e : jawsim.children("muscle_group")) readMuscleGroup(e);
    for (const ExtensionElement& e : jawsim.children("ligament")) readLigament(e);
    for (const ExtensionElement& e : jawsim.children("tmj_contact")) readTmjContact(e);
    for (const ExtensionElement& e : jawsim.children("bite_plane")) readBitePlane(e);
    for (const ExtensionElement& e : jawsim.children("tooth_contact")) readToothContact(e);
    for (const ExtensionElement& e : jawsim.children("body_damping")) readBodyDamping(e);
    readDiskElements(jawsim, urdf_, &model_);
    if (const auto gravity = jawsim.optionalChild("gravity")) {
      gravity->checkAttributes({"acceleration_m_per_s2"});
      gravity->checkChildren({});
      model_.gravity_G_m_per_s2 = gravity->getVector3("acceleration_m_per_s2", model_.gravity_G_m_per_s2);
    }
    if (const auto incisors = jawsim.optionalChild("interincisal")) {
      incisors->checkAttributes({"upper", "lower"});
      incisors->checkChildren({});
      model_.upper_incisor_marker = markerRef(*incisors, "upper");
      model_.lower_incisor_marker = markerRef(*incisors, "lower");
      if (model_.upper_incisor_marker == model_.lower_incisor_marker) {
        incisors->fail("upper and lower name the same marker", "name the upper and the lower incisor markers");
      }
    }
    if (const auto condyles = jawsim.optionalChild("condyle_markers")) {
      condyles->checkAttributes({"left", "right"});
      condyles->checkChildren({});
      model_.condyle_marker_left = markerRef(*condyles, "left");
      model_.condyle_marker_right = markerRef(*condyles, "right");
    }
  }

 private:
  std::string bodyList() const {
    std::string list;
    for (const Body& b : model_.bodies) list += (list.empty() ? "" : ", ") + b.name;
    return list;
  }

  int bodyRef(const ExtensionElement& e, const char* attribute = "body") const {
    const std::string name = e.getString(attribute);
    const int body = model_.findBody(name);
    if (body < 0) {
      e.failAttribute(attribute, "names the unknown body '" + name + "'",
                      "name one of the URDF links: " + bodyList());
    }
    return body;
  }

  int markerRef(const ExtensionElement& e, const char* attribute) const {
    const std::string name = e.getString(attribute);
    const int marker = model_.findMarker(name);
    if (marker < 0) {
      e.failAttribute(attribute, "names the unknown marker '" + name + "'",
                      "define it with <marker name=\"" + name + "\" body=\"...\" point=\"...\"/> or name an "
                      "existing marker");
    }
    return marker;
  }

  /// A `<tag body point/>` child (origin, insertion, point).
  BodyPoint readBodyPoint(const ExtensionElement& e, const char* point_attribute = "point") const {
    BodyPoint point;
    point.body = bodyRef(e);
    point.p_B_m = e.getPoint(point_attribute);
    return point;
  }

  /// The name, checked unique among `used` (one set per kind).
  std::string uniqueName(const ExtensionElement& e, std::set<std::string>& used) const {
    const std::string name = e.getString("name");
    if (!used.insert(name).second) {
      e.fail("a second <" + e.tag() + "> named '" + name + "'", "give every <" + e.tag() + "> a unique name");
    }
    return name;
  }

  Eigen::Vector3d unitVector(const ExtensionElement& e, const char* attribute) const {
    const Eigen::Vector3d v = e.getVector3(attribute);
    if (!(v.norm() > 1e-12)) e.failAttribute(attribute, "is the zero vector", "give a non-zero direction");
    return v.normalized();
  }

  double initialDistance(const BodyPoint& a, const BodyPoint& b) const {
    return (calcInitialPointInWorld(model_, b) - calcInitialPointInWorld(model_, a)).norm();
  }

  void readMarker(const ExtensionElement& e) {
    e.checkAttributes({"name", "body", "point"});
    e.checkChildren({});
    Marker marker;
    marker.name = uniqueName(e, marker_names_);
    marker.point = readBodyPoint(e);
    model_.markers.push_back(marker);
  }

  void readMuscle(const ExtensionElement& e) {
    Muscle m;
    m.name = uniqueName(e, muscle_names_);
    const std::string law = e.getChoice("law", {"peck", "thelen"});
    m.law = law == "peck" ? MuscleLaw::kPeck : MuscleLaw::kThelen;
    if (m.law == MuscleLaw::kPeck) {
      e.checkAttributes({"name", "law", "max_force_N", "optimal_length", "tendon_ratio", "damping_Ns_per_m",
                         "activation_time_s", "deactivation_time_s", "max_length", "max_length_ratio",
                         "passive_fraction"});
    } else {
      e.checkAttributes({"name", "law", "max_force_N", "optimal_length", "tendon_ratio", "damping_Ns_per_m",
                         "activation_time_s", "deactivation_time_s", "fl_shape", "passive_shape",
                         "passive_strain_at_fmax", "fv_shape_af", "fv_max_lengthening",
                         "max_contraction_velocity_per_s"});
    }
    e.checkChildren({"origin", "insertion"});
    const ExtensionElement origin = e.requiredChild("origin");
    const ExtensionElement insertion = e.requiredChild("insertion");
    origin.checkAttributes({"body", "point"});
    insertion.checkAttributes({"body", "point"});
    origin.checkChildren({});
    insertion.checkChildren({});
    m.origin = readBodyPoint(origin);
    m.insertion = readBodyPoint(insertion);
    const double initial_length_m = initialDistance(m.origin, m.insertion);
    if (initial_length_m < kCoincidentPoints_m) {
      e.fail("origin and insertion coincide at the initial pose (distance " + formatNumber(initial_length_m) +
                 " m), so the muscle has no line of action",
             "move the origin or the insertion (points are in their bodies' frames, in length_unit)");
    }

    m.max_force_N = e.getDouble("max_force_N");
    e.requirePositive("max_force_N", m.max_force_N);
    const std::optional<double> lopt = e.getLengthOrInitial("optimal_length");
    if (lopt) e.requirePositive("optimal_length", *lopt);
    m.optimal_length_m = lopt.value_or(initial_length_m);
    m.tendon_ratio = e.getDouble("tendon_ratio");
    if (!(m.tendon_ratio >= 0 && m.tendon_ratio < 1)) {
      e.failAttribute("tendon_ratio", "is " + e.getString("tendon_ratio") + "; it must lie in [0, 1)",
                      "give the tendon's share of the optimal length, 0 <= tendon_ratio < 1");
    }
    m.damping_Ns_per_m = e.getDouble("damping_Ns_per_m", 0.0);
    e.requireNonNegative("damping_Ns_per_m", m.damping_Ns_per_m);
    m.activation_time_s = e.getDouble("activation_time_s", m.activation_time_s);
    if (e.has("activation_time_s")) e.requirePositive("activation_time_s", m.activation_time_s);
    m.deactivation_time_s = e.getDouble("deactivation_time_s", m.deactivation_time_s);
    if (e.has("deactivation_time_s")) e.requirePositive("deactivation_time_s", m.deactivation_time_s);

    if (m.law == MuscleLaw::kPeck) {
      const bool has_length = e.has("max_length");
      const bool has_ratio = e.has("max_length_ratio");
      if (has_length == has_ratio) {
        e.fail(has_length ? "gives both max_length and max_length_ratio" : "gives neither max_length nor max_length_ratio",
               "a peck muscle needs exactly one: max_length (a length) or max_length_ratio (lmax/lopt > 1)");
      }
      if (has_length) {
        m.peck.max_length_m = e.getLength("max_length");
      } else {
        const double ratio = e.getDouble("max_length_ratio");
        if (!(ratio > 1)) {
          e.failAttribute("max_length_ratio", "is " + e.getString("max_length_ratio") + "; it must exceed 1",
                          "give lmax/lopt > 1 (the lineage uses 1.5)");
        }
        m.peck.max_length_m = ratio * m.optimal_length_m;
      }
      if (!(m.peck.max_length_m > m.optimal_length_m)) {
        e.failAttribute(has_length ? "max_length" : "max_length_ratio",
                        "gives lmax = " + formatNumber(m.peck.max_length_m) +
                            " m, not greater than the optimal length lopt = " + formatNumber(m.optimal_length_m) + " m",
                        "give a max_length longer than the optimal length");
      }
      m.peck.passive_fraction = e.getDouble("passive_fraction", m.peck.passive_fraction);
      e.requireNonNegative("passive_fraction", m.peck.passive_fraction);
    } else {
      ThelenParameters& t = m.thelen;
      auto positive = [&](const char* attribute, double* value) {
        *value = e.getDouble(attribute, *value);
        if (e.has(attribute)) e.requirePositive(attribute, *value);
      };
      positive("fl_shape", &t.fl_shape);
      positive("passive_shape", &t.passive_shape);
      positive("passive_strain_at_fmax", &t.passive_strain_at_fmax);
      positive("fv_shape_af", &t.fv_shape_af);
      positive("max_contraction_velocity_per_s", &t.max_contraction_velocity_per_s);
      t.fv_max_lengthening = e.getDouble("fv_max_lengthening", t.fv_max_lengthening);
      if (!(t.fv_max_lengthening >= 1)) {
        e.failAttribute("fv_max_lengthening", "is " + e.getString("fv_max_lengthening") + "; it must be at least 1",
                        "give the lengthening force plateau as a multiple of the isometric force (OpenSim: 1.4)");
      }
    }
    model_.muscles.push_back(m);
  }

  void readMuscleGroup(const ExtensionElement& e) {
    e.checkAttributes({"name", "members"});
    e.checkChildren({});
    MuscleGroup group;
    group.name = uniqueName(e, group_names_);
    if (model_.findMuscle(group.name) >= 0) {
      e.fail("the group has the name of a muscle, so excitations of '" + group.name + "' would be ambiguous",
             "give the group a name that no muscle has");
    }
    const std::vector<std::string> members = xml::splitList(e.getString("members"));
    if (members.empty()) e.failAttribute("members", "lists no muscle", "list muscle or group names, space separated");
    for (const std::string& member : members) {
      if (const int muscle = model_.findMuscle(member); muscle >= 0) {
        group.muscles.push_back(muscle);
      } else if (const int earlier = model_.findMuscleGroup(member); earlier >= 0) {
        const std::vector<int>& nested = model_.muscle_groups[earlier].muscles;
        group.muscles.insert(group.muscles.end(), nested.begin(), nested.end());
      } else {
        e.failAttribute("members", "names '" + member + "', which is no muscle and no earlier group",
                        "list muscles, or groups defined above this one (a group cannot contain itself or a "
                        "later group)");
      }
    }
    std::sort(group.muscles.begin(), group.muscles.end());
    group.muscles.erase(std::unique(group.muscles.begin(), group.muscles.end()), group.muscles.end());
    model_.muscle_groups.push_back(group);
  }

  void readLigament(const ExtensionElement& e) {
    e.checkAttributes({"name", "stiffness_N_per_m", "rest_length", "slack", "damping_Ns_per_m", "toe_strain"});
    e.checkChildren({"point", "wrap_cylinder"});
    Ligament lig;
    lig.name = uniqueName(e, ligament_names_);
    const std::vector<ExtensionElement> points = e.children("point");
    if (points.size() < 2) {
      e.fail("has " + std::to_string(points.size()) + " <point>; a ligament needs at least 2",
             "add <point body=\"...\" point=\"x y z\"/> for the origin, any via points and the termination");
    }
    double initial_length_m = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      points[k].checkAttributes({"body", "point"});
      points[k].checkChildren({});
      lig.points.push_back(readBodyPoint(points[k]));
      if (k > 0) {
        const double segment_m = initialDistance(lig.points[k - 1], lig.points[k]);
        if (segment_m < kCoincidentPoints_m) {
          points[k].fail("coincides with the previous point at the initial pose (distance " +
                             formatNumber(segment_m) + " m)",
                         "remove the duplicate point or move it");
        }
        initial_length_m += segment_m;
      }
    }
    if (const auto wrap = e.optionalChild("wrap_cylinder")) {
      wrap->checkAttributes({"body", "center", "axis", "radius"});
      wrap->checkChildren({});
      lig.has_wrap_cylinder = true;
      lig.wrap_cylinder.body = bodyRef(*wrap);
      lig.wrap_cylinder.p_B_center_m = wrap->getPoint("center");
      lig.wrap_cylinder.axis_B = unitVector(*wrap, "axis");
      lig.wrap_cylinder.radius_m = wrap->getLength("radius");
      wrap->requirePositive("radius", lig.wrap_cylinder.radius_m);
    }
    lig.stiffness_N_per_m = e.getDouble("stiffness_N_per_m");
    e.requireNonNegative("stiffness_N_per_m", lig.stiffness_N_per_m);
    const std::optional<double> rest = e.getLengthOrInitial("rest_length");
    const double slack_m = e.getLength("slack", 0.0);
    lig.rest_length_m = rest.value_or(initial_length_m) + slack_m;
    if (!(lig.rest_length_m > 0)) {
      e.fail("the rest length (rest_length + slack) is " + formatNumber(lig.rest_length_m) + " m; it must be positive",
             "give a positive rest_length, or a slack that does not cancel it");
    }
    lig.damping_Ns_per_m = e.getDouble("damping_Ns_per_m", 0.0);
    e.requireNonNegative("damping_Ns_per_m", lig.damping_Ns_per_m);
    lig.toe_strain = e.getDouble("toe_strain", 0.0);
    e.requireNonNegative("toe_strain", lig.toe_strain);
    model_.ligaments.push_back(lig);
  }

  PenaltyLaw readPenaltyLaw(const ExtensionElement& e) const {
    PenaltyLaw law;
    law.stiffness = e.getDouble("stiffness");
    e.requirePositive("stiffness", law.stiffness);
    law.exponent = e.getDouble("exponent", 1.0);
    if (!(law.exponent >= 1)) {
      e.failAttribute("exponent", "is " + e.getString("exponent") + "; it must be at least 1",
                      "give exponent >= 1 (1: linear, 1.5: Hertz)");
    }
    law.dissipation_s_per_m = e.getDouble("dissipation_s_per_m", 0.0);
    e.requireNonNegative("dissipation_s_per_m", law.dissipation_s_per_m);
    return law;
  }

  std::filesystem::path resolveMesh(const ExtensionElement& e, const char* attribute) const {
    return resolveModelFile(e, attribute, urdf_);
  }

  void readTmjContact(const ExtensionElement& e) {
    e.checkAttributes({"name", "side", "stiffness", "exponent", "dissipation_s_per_m"});
    e.checkChildren({"condyle", "articular_surface"});
    TmjContact tmj;
    tmj.name = uniqueName(e, tmj_names_);
    tmj.side = e.getChoice("side", {"left", "right"});
    tmj.law = readPenaltyLaw(e);
    const ExtensionElement condyle = e.requiredChild("condyle");
    condyle.checkAttributes({"body", "center", "radius"});
    condyle.checkChildren({});
    tmj.condyle_center = readBodyPoint(condyle, "center");
    tmj.condyle_radius_m = condyle.getLength("radius");
    condyle.requirePositive("radius", tmj.condyle_radius_m);
    const ExtensionElement surface = e.requiredChild("articular_surface");
    surface.checkAttributes({"body", "mesh"});
    surface.checkChildren({});
    tmj.surface_body = bodyRef(surface);
    if (tmj.surface_body == tmj.condyle_center.body) {
      surface.failAttribute("body", "is the condyle's body too", "put the articular surface on the other body (the skull)");
    }
    tmj.surface_mesh_file = resolveMesh(surface, "mesh");
    tmj.surface_B_m = fem::readSurfaceMesh(tmj.surface_mesh_file.string());
    if (tmj.surface_B_m.numTriangles() == 0) {
      surface.failAttribute("mesh", "names a mesh without triangles", "give a triangle mesh of the articular surface");
    }
    fem::scaleInPlace(tmj.surface_B_m, e.context().length_scale_m);
    warnIfSurfaceFacesAway(surface, tmj);
    model_.tmj_contacts.push_back(std::move(tmj));
  }

  /// The normals must point into the joint space: seen from the condyle centre at the
  /// initial pose, the nearest triangle's normal should point towards the centre.
  /// A warning, not an error: a centre placed past a thin surface is unusual but legal.
  void warnIfSurfaceFacesAway(const ExtensionElement& surface, const TmjContact& tmj) const {
    Eigen::Matrix3d R_GS;
    Eigen::Vector3d p_GS;
    calcInitialBodyPose(model_, tmj.surface_body, &R_GS, &p_GS);
    const Eigen::Vector3d p_S_center = R_GS.transpose() * (calcInitialPointInWorld(model_, tmj.condyle_center) - p_GS);
    const fem::TriangleBvh bvh(tmj.surface_B_m);
    const fem::TriangleBvh::ClosestPoint closest = bvh.findClosestPoint(p_S_center);
    if (closest.triangle < 0) return;
    const Eigen::Matrix3Xd& v = tmj.surface_B_m.vertices;
    const Eigen::Vector3i t = tmj.surface_B_m.triangles.col(closest.triangle);
    const Eigen::Vector3d edge1 = v.col(t[1]) - v.col(t[0]);
    const Eigen::Vector3d edge2 = v.col(t[2]) - v.col(t[0]);
    const Eigen::Vector3d normal = edge1.cross(edge2);
    if (normal.dot(p_S_center - closest.point) < 0) {
      surface.context().report->warnings.push_back(
          surface.where() + ": the triangle nearest to the condyle centre (" + std::to_string(closest.triangle) +
          ") faces away from it; the normals must point into the joint space (reverse the triangles' "
          "vertex order if the mesh is flipped)");
    }
  }

  void readToothContact(const ExtensionElement& e) {
    e.checkAttributes({"name", "stiffness", "exponent", "dissipation_s_per_m"});
    e.checkChildren({"tooth", "surface"});
    ToothContact contact;
    contact.name = uniqueName(e, tooth_names_);
    contact.law = readPenaltyLaw(e);
    const ExtensionElement tooth = e.requiredChild("tooth");
    tooth.checkAttributes({"body", "point", "radius"});
    tooth.checkChildren({});
    contact.tooth = readBodyPoint(tooth);
    contact.radius_m = tooth.getLength("radius");
    tooth.requirePositive("radius", contact.radius_m);
    const ExtensionElement surface = e.requiredChild("surface");
    surface.checkAttributes({"body", "mesh"});
    surface.checkChildren({});
    contact.surface_body = bodyRef(surface);
    if (contact.surface_body == contact.tooth.body) {
      surface.failAttribute("body", "is the tooth's body too", "put the opposing surface on the other body (the skull)");
    }
    contact.surface_mesh_file = resolveMesh(surface, "mesh");
    contact.surface_B_m = fem::readSurfaceMesh(contact.surface_mesh_file.string());
    if (contact.surface_B_m.numTriangles() == 0) {
      surface.failAttribute("mesh", "names a mesh without triangles", "give a triangle mesh of the opposing surface");
    }
    fem::scaleInPlace(contact.surface_B_m, e.context().length_scale_m);
    model_.tooth_contacts.push_back(std::move(contact));
  }

  void readBitePlane(const ExtensionElement& e) {
    e.checkAttributes({"name", "stiffness", "exponent", "dissipation_s_per_m"});
    e.checkChildren({"point", "plane"});
    BitePlane bite;
    bite.name = uniqueName(e, bite_names_);
    bite.law = readPenaltyLaw(e);
    const ExtensionElement point = e.requiredChild("point");
    point.checkAttributes({"body", "point"});
    point.checkChildren({});
    bite.point = readBodyPoint(point);
    const ExtensionElement plane = e.requiredChild("plane");
    plane.checkAttributes({"body", "point", "normal"});
    plane.checkChildren({});
    bite.plane_body = bodyRef(plane);
    if (bite.plane_body == bite.point.body) {
      plane.failAttribute("body", "is the point's body too", "fix the plane to the skull and the point to the jaw");
    }
    bite.p_B_plane_m = plane.getPoint("point");
    bite.normal_B = unitVector(plane, "normal");
    model_.bite_planes.push_back(bite);
  }

  void readBodyDamping(const ExtensionElement& e) {
    e.checkAttributes({"body", "linear_Ns_per_m", "angular_Nms_per_rad"});
    e.checkChildren({});
    const int body = bodyRef(e);
    if (model_.bodies[body].joint != JointType::kFloating) {
      e.failAttribute("body", "names '" + model_.bodies[body].name + "', which is not a floating body",
                      "damp only bodies with a floating joint (the mandible, a free hyoid)");
    }
    if (!damped_bodies_.insert(body).second) {
      e.fail("a second <body_damping> for body '" + model_.bodies[body].name + "'", "keep one per body");
    }
    Body& b = model_.bodies[body];
    b.linear_damping_Ns_per_m = e.getDouble("linear_Ns_per_m", 0.0);
    e.requireNonNegative("linear_Ns_per_m", b.linear_damping_Ns_per_m);
    b.angular_damping_Nms_per_rad = e.getDouble("angular_Nms_per_rad", 0.0);
    e.requireNonNegative("angular_Nms_per_rad", b.angular_damping_Nms_per_rad);
  }

  std::filesystem::path urdf_;
  JawModel& model_;
  std::set<std::string> marker_names_, muscle_names_, group_names_, ligament_names_, tmj_names_, bite_names_,
      tooth_names_;
  std::set<int> damped_bodies_;
};

}  // namespace

void readJawsimExtension(const tinyxml2::XMLDocument& document, const std::filesystem::path& urdf,
                         const LoadOptions& options, LoadReport* report, JawModel* model) {
  JAWSIM_ASSERT(report != nullptr);
  const tinyxml2::XMLElement* robot = document.RootElement();
  const tinyxml2::XMLElement* jawsim = robot->FirstChildElement("jawsim");
  if (jawsim == nullptr) return;
  ExtensionContext context;
  context.file = urdf.string();
  context.strict = options.strict;
  context.report = report;
  if (const tinyxml2::XMLElement* second = jawsim->NextSiblingElement("jawsim")) {
    ExtensionElement(second, &context).fail("a second <jawsim> element", "put the whole extension in one <jawsim>");
  }
  const ExtensionElement root(jawsim, &context);
  root.checkAttributes({"version", "length_unit"});
  const std::string version = root.getString("version");
  if (version != "1") {
    root.failAttribute("version", "is '" + version + "'; this jawsim reads version 1",
                       "write version=\"1\" and the version-1 format (docs/model-format.md)");
  }
  const std::string unit = root.has("length_unit") ? root.getChoice("length_unit", {"m", "mm"}) : "m";
  context.length_scale_m = unit == "mm" ? 1e-3 : 1.0;
  ExtensionReader(urdf, model).read(root);
}

}  // namespace jawsim::plugin::model::internal
