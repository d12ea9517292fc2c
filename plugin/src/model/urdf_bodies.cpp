#include "urdf_bodies.h"

#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "format_number.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::model::internal {
namespace {

using fem::InputError;

std::string whereOf(const std::string& file, const tinyxml2::XMLElement& element) {
  std::string text = file + ":" + std::to_string(element.GetLineNum()) + " <" + element.Name();
  if (const char* name = element.Attribute("name")) text += std::string(" name='") + name + "'";
  return text + ">";
}

/// Checks that `attribute` of `element` (if present) is `count` finite numbers, so that
/// urdfdom's terse "Failed converting string to double" never reaches the user.
void requireFiniteNumbers(const std::string& file, const tinyxml2::XMLElement& element, const char* attribute,
                          std::size_t count) {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) return;
  const std::vector<std::string> pieces = xml::splitList(text);
  bool ok = pieces.size() == count;
  for (const std::string& piece : pieces) ok = ok && xml::parseFiniteDouble(piece).has_value();
  if (!ok) {
    throw InputError(whereOf(file, element),
                     std::string("attribute '") + attribute + "' is '" + text + "', which is not " +
                         (count == 1 ? std::string("a finite number") : std::to_string(count) + " finite numbers"),
                     count == 1 ? "write a plain number in SI units (URDF uses m, kg, rad)"
                                : "write " + std::to_string(count) + " plain numbers separated by spaces, in SI "
                                  "units (URDF uses m and rad)");
  }
}

void requireFiniteOrigin(const std::string& file, const tinyxml2::XMLElement& parent) {
  for (const tinyxml2::XMLElement* origin = parent.FirstChildElement("origin"); origin != nullptr;
       origin = origin->NextSiblingElement("origin")) {
    requireFiniteNumbers(file, *origin, "xyz", 3);
    requireFiniteNumbers(file, *origin, "rpy", 3);
  }
}

/// The link tree as the document spells it, checked with line numbers.
struct LinkTree {
  std::vector<const tinyxml2::XMLElement*> links;          ///< in document order
  std::map<std::string, int> link_index;                   ///< name → index into links
  std::vector<int> parent;                                 ///< per link; −1 for the root
  std::vector<const tinyxml2::XMLElement*> parent_joint;   ///< per link; null for the root
  int root = -1;
};

LinkTree checkLinkTree(const tinyxml2::XMLElement& robot, const std::string& file) {
  LinkTree tree;
  for (const tinyxml2::XMLElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (name == nullptr || *name == '\0') {
      throw InputError(whereOf(file, *link), "the link has no name", "add name=\"...\" (e.g. skull, mandible)");
    }
    if (!tree.link_index.emplace(name, static_cast<int>(tree.links.size())).second) {
      throw InputError(whereOf(file, *link), std::string("a second link named '") + name + "'",
                       "give every <link> a unique name");
    }
    tree.links.push_back(link);
    if (const tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial")) {
      requireFiniteOrigin(file, *inertial);
      if (const tinyxml2::XMLElement* mass = inertial->FirstChildElement("mass")) {
        requireFiniteNumbers(file, *mass, "value", 1);
      }
      if (const tinyxml2::XMLElement* inertia = inertial->FirstChildElement("inertia")) {
        for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) requireFiniteNumbers(file, *inertia, a, 1);
      }
    }
  }
  if (tree.links.empty()) {
    throw InputError(whereOf(file, robot), "the model has no <link>",
                     "add the skull (the root link) and the mandible (a floating joint to the skull)");
  }
  tree.parent.assign(tree.links.size(), -1);
  tree.parent_joint.assign(tree.links.size(), nullptr);

  std::set<std::string> joint_names;
  for (const tinyxml2::XMLElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string where = whereOf(file, *joint);
    const char* name = joint->Attribute("name");
    if (name == nullptr || *name == '\0') throw InputError(where, "the joint has no name", "add name=\"...\"");
    if (!joint_names.insert(name).second) {
      throw InputError(where, std::string("a second joint named '") + name + "'", "give every <joint> a unique name");
    }
    const char* type = joint->Attribute("type");
    const std::string type_text = type ? type : "";
    if (type_text != "floating" && type_text != "fixed") {
      throw InputError(where, "joint type '" + type_text + "' is not supported",
                       "use type=\"floating\" (the mandible, or a free hyoid) or type=\"fixed\" (a welded body)");
    }
    requireFiniteOrigin(file, *joint);
    auto linkOf = [&](const char* tag) {
      const tinyxml2::XMLElement* element = joint->FirstChildElement(tag);
      const char* link = element ? element->Attribute("link") : nullptr;
      if (link == nullptr) {
        throw InputError(where, std::string("has no <") + tag + " link=\"...\"/>",
                         std::string("add <") + tag + " link=\"LINK\"/> naming a <link>");
      }
      const auto found = tree.link_index.find(link);
      if (found == tree.link_index.end()) {
        throw InputError(where, std::string("<") + tag + "> names the unknown link '" + link + "'",
                         "name one of the model's <link> elements (names are case-sensitive)");
      }
      return found->second;
    };
    const int parent = linkOf("parent");
    const int child = linkOf("child");
    if (parent == child) throw InputError(where, "connects a link to itself", "give different parent and child links");
    if (tree.parent_joint[child] != nullptr) {
      throw InputError(where,
                       "link '" + std::string(tree.links[child]->Attribute("name")) + "' already has a parent joint (" +
                           whereOf(file, *tree.parent_joint[child]) + ")",
                       "give every link but the root exactly one <joint> whose <child> it is");
    }
    tree.parent[child] = parent;
    tree.parent_joint[child] = joint;
  }

  std::vector<std::string> roots;
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    if (tree.parent[i] < 0) {
      roots.push_back(tree.links[i]->Attribute("name"));
      if (tree.root < 0) tree.root = static_cast<int>(i);
    }
  }
  if (roots.size() != 1) {
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "" : ", ") + r;
    throw InputError(whereOf(file, robot),
                     roots.empty() ? "the joints form a loop: no link is the root"
                                   : "more than one root link (links without a parent joint): " + list,
                     "make the skull the only root and connect every other link to a parent with a <joint>");
  }
  // One parent per link and one root: a link that cannot reach the root lies on a loop.
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    int b = static_cast<int>(i);
    for (std::size_t steps = 0; b != tree.root; ++steps) {
      if (steps > tree.links.size()) {
        throw InputError(whereOf(file, *tree.links[i]), "the link is on a loop of joints",
                         "joints must form a tree rooted at the skull");
      }
      b = tree.parent[b];
    }
  }
  return tree;
}

/// Collects console_bridge's messages while urdfdom parses (instead of printing them).
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors.push_back(text);
    } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      warnings.push_back(text);
    }
  }
  std::vector<std::string> errors, warnings;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, const std::string& file,
                                               LoadReport* report) {
  // console_bridge's handler and level are process-wide: loads in parallel threads take
  // turns here so that each captures only its own messages.
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CapturingOutputHandler capture;
  const console_bridge::LogLevel previous_level = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(&capture);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  urdf::ModelInterfaceSharedPtr parsed;
  try {
    parsed = urdf::parseURDF(text);
  } catch (const std::exception& error) {
    capture.errors.push_back(error.what());
  }
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(previous_level);
  if (report != nullptr) {
    for (const std::string& warning : capture.warnings) report->warnings.push_back(file + ": urdfdom: " + warning);
  }
  if (!parsed) {
    std::string detail;
    for (const std::string& e : capture.errors) detail += (detail.empty() ? "" : "; ") + e;
    throw InputError(file, "urdfdom cannot read the links and joints: " + (detail.empty() ? "no detail" : detail),
                     "correct the URDF elements it names (see the URDF specification)");
  }
  return parsed;
}

Eigen::Matrix3d rotationOf(const urdf::Rotation& rotation) {
  return Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z).normalized().toRotationMatrix();
}

Eigen::Vector3d vectorOf(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

void checkInertia(const Body& body, const std::string& where) {
  if (!(body.mass_kg >= 0)) {
    throw InputError(where, "the mass is " + formatNumber(body.mass_kg) + " kg; it must not be negative",
                     "give <mass value> in kg, >= 0");
  }
  const bool floating = body.joint == JointType::kFloating;
  if (floating && !(body.mass_kg > 0)) {
    throw InputError(where, "a floating body needs a mass > 0 (it is " + formatNumber(body.mass_kg) + " kg)",
                     "give <inertial><mass value=\"...\"/> in kg (the mandible is about 0.2 kg)");
  }
  const Eigen::Matrix3d& I = body.inertia_com_B_kgm2;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const double scale = std::max(std::abs(I.trace()), std::numeric_limits<double>::min());
  const double tolerance = 1e-12 * scale;
  std::ostringstream values;
  values << moments[0] << ", " << moments[1] << ", " << moments[2];
  const std::string fix =
      "give ixx ixy ixz iyy iyz izz (kg m^2, about the centre of mass) of a physical body: a "
      "positive definite matrix whose principal moments satisfy I1 + I2 >= I3";
  if (floating ? !(moments[0] > 0) : !(moments[0] >= -tolerance)) {
    throw InputError(where,
                     "the inertia is not positive " + std::string(floating ? "definite" : "semidefinite") +
                         " (principal moments " + values.str() + " kg m^2)",
                     fix);
  }
  // Ascending order: the only triangle inequality that can fail is I1 + I2 >= I3.
  if (moments[0] + moments[1] < moments[2] - tolerance) {
    throw InputError(where,
                     "the inertia violates the triangle inequality I1 + I2 >= I3 (principal moments " +
                         values.str() + " kg m^2)",
                     fix);
  }
}

std::filesystem::path resolveMeshPath(const std::string& filename, const std::filesystem::path& urdf,
                                      const std::string& where) {
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  if (name.rfind("package://", 0) == 0) {
    throw InputError(where, "mesh '" + filename + "' uses package://, which jawsim does not resolve",
                     "give the mesh path relative to the URDF file's folder");
  }
  std::filesystem::path path(name);
  if (path.is_relative()) path = urdf.parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(where, "mesh file '" + filename + "' not found (looked for " + path.string() + ")",
                     "put the mesh there or correct the file name (relative to the URDF file's folder)");
  }
  return std::filesystem::absolute(path, error);
}

}  // namespace

void readUrdfBodies(const tinyxml2::XMLDocument& document, const std::filesystem::path& urdf,
                    LoadReport* report, JawModel* model) {
  const std::string file = urdf.string();
  const tinyxml2::XMLElement* robot = document.RootElement();
  JAWSIM_ASSERT(robot != nullptr);
  const LinkTree tree = checkLinkTree(*robot, file);

  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  const urdf::ModelInterfaceSharedPtr parsed = parseWithUrdfdom(printer.CStr(), file, report);
  model->name = parsed->getName();

  // Depth-first from the root, children in document order.
  std::vector<std::vector<int>> children(tree.links.size());
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    if (tree.parent[i] >= 0) children[tree.parent[i]].push_back(static_cast<int>(i));
  }
  std::vector<int> order;
  std::vector<int> stack{tree.root};
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    order.push_back(link);
    for (auto c = children[link].rbegin(); c != children[link].rend(); ++c) stack.push_back(*c);
  }
  std::vector<int> body_of_link(tree.links.size(), -1);
  for (std::size_t b = 0; b < order.size(); ++b) body_of_link[order[b]] = static_cast<int>(b);

  model->bodies.clear();
  for (const int link_index : order) {
    const tinyxml2::XMLElement& element = *tree.links[link_index];
    const std::string where = whereOf(file, element);
    const urdf::LinkConstSharedPtr link = parsed->getLink(element.Attribute("name"));
    JAWSIM_ASSERT(link != nullptr);
    Body body;
    body.name = link->name;
    if (tree.parent[link_index] < 0) {
      body.joint = JointType::kRoot;
    } else {
      const urdf::JointConstSharedPtr joint = link->parent_joint;
      JAWSIM_ASSERT(joint != nullptr);
      body.joint = joint->type == urdf::Joint::FLOATING ? JointType::kFloating : JointType::kFixed;
      JAWSIM_ASSERT(joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::FIXED);
      body.parent = body_of_link[tree.parent[link_index]];
      body.R_PB = rotationOf(joint->parent_to_joint_origin_transform.rotation);
      body.p_PB_m = vectorOf(joint->parent_to_joint_origin_transform.position);
    }
    if (link->inertial) {
      const urdf::Inertial& inertial = *link->inertial;
      const urdf::Rotation& r = inertial.origin.rotation;
      if (std::abs(r.x) > 1e-12 || std::abs(r.y) > 1e-12 || std::abs(r.z) > 1e-12) {
        throw InputError(where, "the <inertial><origin rpy> is not zero",
                         "give the inertia in the link's axes (rotate the tensor: I_B = R I R^T) with rpy=\"0 0 0\"");
      }
      body.mass_kg = inertial.mass;
      body.p_B_com_m = vectorOf(inertial.origin.position);
      body.inertia_com_B_kgm2 << inertial.ixx, inertial.ixy, inertial.ixz,  //
          inertial.ixy, inertial.iyy, inertial.iyz,                       //
          inertial.ixz, inertial.iyz, inertial.izz;
    }
    checkInertia(body, where);
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (visual && visual->geometry && visual->geometry->type == urdf::Geometry::MESH) {
        const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
        body.visual_meshes.push_back(resolveMeshPath(mesh.filename, urdf, where));
      }
    }
    model->bodies.push_back(std::move(body));
  }

  // The mandible is the root's floating child; when several bodies float (a free hyoid with
  // its own muscles), it is the one named "mandible".
  std::vector<int> floating_children;
  for (std::size_t b = 1; b < model->bodies.size(); ++b) {
    if (model->bodies[b].parent == 0 && model->bodies[b].joint == JointType::kFloating) {
      floating_children.push_back(static_cast<int>(b));
    }
  }
  model->mandible = floating_children.size() == 1 ? floating_children.front() : -1;
  if (floating_children.size() > 1) {
    for (int b : floating_children) {
      if (model->bodies[b].name == "mandible") model->mandible = b;
    }
  }
  if (model->mandible < 0) {
    std::string list;
    for (int b : floating_children) list += (list.empty() ? "" : ", ") + model->bodies[b].name;
    throw InputError(whereOf(file, *robot),
                     floating_children.empty()
                         ? "no link has a floating joint to the root link '" + model->bodies[0].name + "'"
                         : "several links float on the root (" + list + ") and none is named 'mandible'",
                     "give the mandible a type=\"floating\" joint whose parent is the root, and name "
                     "its link 'mandible' when another body (a free hyoid) floats too");
  }
}

}  // namespace jawsim::plugin::model::internal
