#include "jawsim/plugin/fem_problem/feb_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::fem_problem {

using fem::InputError;
using xml::StrictDocument;
using xml::StrictElement;

namespace {

/// The name of the constant load curve (value 1 at all times) that stands for a FEBio value
/// given without lc=: FEBio applies such a value in full from the first step.
const char* const kConstantCurve = "feb:constant";

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// The trimmed text of a leaf element (no children allowed); attributes as `allowed`.
std::string leafText(const StrictElement& element, std::initializer_list<const char*> allowed = {}) {
  element.checkAttributes(allowed);
  element.checkChildren({}, /*text_allowed=*/true);
  return trim(element.getText());
}

double leafDouble(const StrictElement& element, std::initializer_list<const char*> allowed = {}) {
  const std::string text = leafText(element, allowed);
  const std::optional<double> value = xml::parseFiniteDouble(text);
  if (!value) {
    element.fail("the value '" + text + "' is not a finite number",
                 "write a plain number such as 0.25 or 1e-3");
  }
  return *value;
}

int leafInt(const StrictElement& element) {
  const std::string text = leafText(element);
  const std::optional<int> value = xml::parseInt(text);
  if (!value) element.fail("the value '" + text + "' is not a whole number", "write an integer such as 10");
  return *value;
}

bool leafFlag(const StrictElement& element) {
  const std::string text = leafText(element);
  if (text == "1") return true;
  if (text == "0") return false;
  element.fail("the value '" + text + "' is not 0 or 1", "write 1 (on) or 0 (off)");
}

/// Ids separated by commas or spaces, each a whole number ≥ 1.
std::vector<int> parseIdList(const StrictElement& element, const std::string& text) {
  std::vector<int> ids;
  for (const std::string& piece : xml::splitList(text)) {
    const std::optional<int> id = xml::parseInt(piece);
    if (!id || *id < 1) {
      element.fail("'" + piece + "' is not an id", "FEBio ids are whole numbers ≥ 1, separated by commas");
    }
    ids.push_back(*id);
  }
  return ids;
}

int parseDof(const StrictElement& element) {
  const std::string text = leafText(element);
  if (text == "x" || text == "y" || text == "z") return text[0] - 'x';
  element.fail("the degree of freedom '" + text + "' is not supported",
               "use x, y or z (jawsim's .feb subset has displacement DOFs only)");
}

/// A reference to a load controller: `lc="N"` on a value element, or none.
struct CurveRef {
  std::string curve;  ///< the curve's name in the problem ("" when no lc)
};

/// Everything read so far that later sections refer to.
struct Reader {
  std::string file;
  FemProblem problem;
  std::map<int, int> node_index;                     ///< FEBio node id → 0-based index
  std::vector<int> node_ids;                         ///< index → id
  std::vector<std::string> node_where;               ///< index → where (for unused-node errors)
  std::map<std::string, std::vector<int>> surfaces;  ///< surface name → 0-based nodes
  std::map<std::string, std::string> surface_where;
  std::set<int> curve_ids;
  std::map<std::string, std::string> part_where;     ///< <Elements name> → where
  std::string material_name;
  std::string material_id;
  bool uses_constant_curve = false;
  fem::TetMesh mesh;
  std::vector<int> element_ids;
  std::vector<Eigen::Vector4i> element_node_ids;     ///< FEBio ids, resolved after <Nodes>
  std::vector<std::string> element_where;

  void note(const std::string& text) { problem.notes.push_back(text); }

  int nodeIndex(const StrictElement& element, int id) const {
    const auto found = node_index.find(id);
    if (found == node_index.end()) {
      element.fail("node id " + std::to_string(id) + " is not defined in <Nodes>",
                   "use the id of a <node> (FEBio node ids, 1-based)");
    }
    return found->second;
  }

  /// The load curve a value element names with lc="N" (checked to exist), or the constant
  /// curve when it has none.
  std::string curveOf(const StrictElement& value) {
    if (!value.hasAttribute("lc")) {
      uses_constant_curve = true;
      return kConstantCurve;
    }
    const int id = value.getInt("lc");
    if (curve_ids.count(id) == 0) {
      std::string known;
      for (int k : curve_ids) known += (known.empty() ? "" : ", ") + std::to_string(k);
      value.failAttribute("lc", "names load curve " + std::to_string(id) + ", which <LoadData> does not define",
                          "define <load_controller id=\"" + std::to_string(id) + "\" type=\"loadcurve\"> (defined: " +
                              (known.empty() ? "none" : known) + ")");
    }
    return "lc" + std::to_string(id);
  }

  /// A node_set reference: a <NodeSet> name, or "@surface:NAME" for a surface's nodes (which
  /// becomes a node set of that name).
  std::string nodeSetOf(const StrictElement& element) {
    const std::string name = element.getString("node_set");
    const std::string prefix = "@surface:";
    if (name.compare(0, prefix.size(), prefix) == 0) {
      const std::string surface = name.substr(prefix.size());
      const auto found = surfaces.find(surface);
      if (found == surfaces.end()) {
        element.failAttribute("node_set", "names surface '" + surface + "', which <Mesh> does not define",
                              "define <Surface name=\"" + surface + "\"> or name a <NodeSet>");
      }
      if (problem.findNodeSet(name) == nullptr) {
        NodeSetSpec set;
        set.name = name;
        set.where = surface_where[surface];
        set.selectors.push_back(IndexSelector{found->second});
        problem.node_sets.push_back(set);
      }
      return name;
    }
    if (problem.findNodeSet(name) == nullptr) {
      std::string known;
      for (const NodeSetSpec& set : problem.node_sets) {
        if (set.name.rfind("@", 0) != 0) known += (known.empty() ? "" : ", ") + set.name;
      }
      element.failAttribute("node_set", "names '" + name + "', which is not a <NodeSet>",
                            "use one of: " + (known.empty() ? std::string("(none defined)") : known) +
                                ", or @surface:NAME");
    }
    return name;
  }
};

// --- LoadData --------------------------------------------------------------------------------
void readLoadData(const StrictElement& load_data, Reader* reader) {
  load_data.checkAttributes({});
  load_data.checkChildren({"load_controller"});
  for (const StrictElement& controller : load_data.children("load_controller")) {
    controller.checkAttributes({"id", "type", "name"});
    controller.checkChildren({"interpolate", "extend", "points"});
    const std::string type = controller.getString("type");
    if (type != "loadcurve") {
      controller.failAttribute("type", "is '" + type + "', which jawsim does not support",
                               "use type=\"loadcurve\" with <points>");
    }
    const int id = controller.getInt("id");
    if (id < 1) controller.failAttribute("id", "must be ≥ 1", "number the load controllers 1, 2, ...");
    if (!reader->curve_ids.insert(id).second) {
      controller.failAttribute("id", "is " + std::to_string(id) + ", which is defined twice",
                               "give each load controller its own id");
    }
    LoadCurve curve;
    curve.name = "lc" + std::to_string(id);
    curve.where = controller.where();
    if (std::optional<StrictElement> interpolate = controller.optionalChild("interpolate")) {
      const std::string text = lower(leafText(*interpolate));
      if (text == "linear") {
        curve.interpolation = CurveInterpolation::kLinear;
      } else if (text == "step") {
        curve.interpolation = CurveInterpolation::kStepNext;  // FEBio's STEP semantics
      } else {
        interpolate->fail("the interpolation '" + leafText(*interpolate) + "' is not supported",
                          "use LINEAR or STEP");
      }
    }
    if (std::optional<StrictElement> extend = controller.optionalChild("extend")) {
      const std::string text = leafText(*extend);
      if (lower(text) != "constant") {
        extend->fail("the extension '" + text + "' is not supported",
                     "use CONSTANT (the curve holds its end values outside its points)");
      }
    }
    const StrictElement points = controller.requiredChild("points");
    points.checkAttributes({});
    points.checkChildren({"pt"});
    for (const StrictElement& pt : points.children("pt")) {
      const std::vector<std::string> pieces = xml::splitList(leafText(pt));
      std::optional<double> t = pieces.size() == 2 ? xml::parseFiniteDouble(pieces[0]) : std::nullopt;
      std::optional<double> v = pieces.size() == 2 ? xml::parseFiniteDouble(pieces[1]) : std::nullopt;
      if (!t || !v) pt.fail("the point '" + leafText(pt) + "' is not 'time,value'", "write e.g. <pt>0.5,1</pt>");
      if (!curve.times_s.empty() && *t <= curve.times_s.back()) {
        pt.fail("the time " + pieces[0] + " is not after the previous point's", "list points in increasing time");
      }
      curve.times_s.push_back(*t);
      curve.values.push_back(*v);
    }
    if (curve.times_s.empty()) points.fail("the load curve has no points", "add <pt>time,value</pt> children");
    reader->problem.load_curves.push_back(curve);
  }
}

// --- Control ---------------------------------------------------------------------------------
struct ControlSettings {
  bool dynamic = false;
  int time_steps = 0;
  double step_size = 0;
  fem::NewtonOptions newton;
  int max_step_cuts = 0;  ///< no <time_stepper>: FEBio does not retry a failed step
  bool solver_tolerances_given = false;
  std::string where;
};

void readSolver(const StrictElement& solver, ControlSettings* control, Reader* reader) {
  solver.checkAttributes({"type"});
  const std::string type = solver.getString("type", "solid");
  if (type != "solid") solver.failAttribute("type", "is '" + type + "'", "use type=\"solid\" (the solid module)");
  solver.checkChildren({"dtol", "etol", "rtol", "min_residual", "max_refs", "lstol", "qn_method",
                        "symmetric_stiffness"});
  fem::NewtonOptions& newton = control->newton;
  newton.test = fem::ConvergenceTest::kFebio;
  newton.max_iterations = 15;  // FEBio's max_refs default
  auto nonNegative = [](const StrictElement& element) {
    const double value = leafDouble(element);
    if (value < 0) element.fail("the value is negative", "give a tolerance ≥ 0 (0 turns the test off)");
    return value;
  };
  for (const StrictElement& child : solver.children()) {
    const std::string name = child.name();
    if (name == "dtol") {
      newton.febio.dtol = nonNegative(child);
      control->solver_tolerances_given = true;
    } else if (name == "etol") {
      newton.febio.etol = nonNegative(child);
      control->solver_tolerances_given = true;
    } else if (name == "rtol") {
      newton.febio.rtol = nonNegative(child);
      control->solver_tolerances_given = true;
    } else if (name == "min_residual") {
      newton.febio.min_residual = nonNegative(child);
    } else if (name == "max_refs") {
      newton.max_iterations = leafInt(child);
      if (newton.max_iterations < 1) child.fail("max_refs is below 1", "give max_refs ≥ 1");
    } else if (name == "lstol") {
      const double lstol = nonNegative(child);
      newton.line_search = lstol > 0;
      if (lstol > 0) {
        reader->note(child.where() + ": lstol " + trim(child.getText()) +
                     " turns the line search on; jawsim backtracks on the total potential energy "
                     "(halving the step) instead of FEBio's |u·R(s)| ≤ lstol |u·R(0)| search");
      }
    } else if (name == "symmetric_stiffness") {
      const std::string text = leafText(child);
      if (text != "symmetric" && text != "1") {
        child.fail("symmetric_stiffness '" + text + "' is not supported",
                   "use symmetric (jawsim's hyperelastic tangents are symmetric)");
      }
    } else {  // qn_method
      child.checkAttributes({"type"});
      const std::string method = child.getString("type");
      if (method == "full Newton") {
        child.checkChildren({});
      } else if (method == "BFGS" || method == "Broyden" || method == "modified Newton") {
        child.checkChildren({"max_ups", "max_buffer_size", "cycle_buffer", "cmax"});
        for (const StrictElement& setting : child.children()) leafDouble(setting);
        reader->note(child.where() + ": the quasi-Newton method '" + method +
                     "' is run as full Newton (the stiffness is reformed every iteration, max_refs bounds "
                     "the iterations); the converged state meets the same dtol/etol/rtol tests");
      } else {
        child.failAttribute("type", "is '" + method + "', which jawsim does not support",
                            "use type=\"full Newton\" (or BFGS, run as full Newton)");
      }
    }
  }
}

void readTimeStepper(const StrictElement& stepper, ControlSettings* control, Reader* reader) {
  stepper.checkAttributes({"type"});
  const std::string type = stepper.getString("type", "default");
  if (type != "default") stepper.failAttribute("type", "is '" + type + "'", "use type=\"default\"");
  stepper.checkChildren({"max_retries", "opt_iter", "dtmin", "dtmax", "aggressiveness", "cutback"});
  int max_retries = 5;  // FEBio's default
  double dtmin = 0;
  for (const StrictElement& child : stepper.children()) {
    const std::string name = child.name();
    if (name == "max_retries") {
      max_retries = leafInt(child);
      if (max_retries < 0) child.fail("max_retries is negative", "give max_retries ≥ 0");
    } else if (name == "opt_iter") {
      leafInt(child);
      reader->note(child.where() + ": the time stepper does not grow steps (opt_iter is not used): every step "
                   "is step_size, and a failed one is retried as two half steps");
    } else if (name == "dtmin") {
      dtmin = leafDouble(child);
      if (dtmin < 0) child.fail("dtmin is negative", "give dtmin ≥ 0");
    } else if (name == "dtmax") {
      const double dtmax = leafDouble(child);
      if (control->step_size > 0 && dtmax < control->step_size) {
        child.fail("dtmax is below step_size", "give dtmax ≥ step_size (jawsim never grows a step)");
      }
    } else if (name == "aggressiveness") {
      if (leafInt(child) != 0) child.fail("aggressiveness other than 0 is not supported", "use 0");
    } else {  // cutback
      if (leafDouble(child) != 0.5) {
        child.fail("cutback other than 0.5 is not supported", "use 0.5 (a failed step is retried as two halves)");
      }
    }
  }
  control->max_step_cuts = max_retries;
  if (dtmin > 0 && control->step_size > 0) {
    // Halving k times gives step_size / 2^k; stop before it falls below dtmin.
    int cuts = 0;
    while (cuts < max_retries && control->step_size / std::ldexp(1.0, cuts + 1) >= dtmin) ++cuts;
    control->max_step_cuts = cuts;
  }
}

ControlSettings readControl(const StrictElement& control_element, Reader* reader) {
  control_element.checkAttributes({});
  control_element.checkChildren({"analysis", "time_steps", "step_size", "solver", "time_stepper",
                                 "output_level", "plot_level"});
  ControlSettings control;
  control.where = control_element.where();
  const StrictElement analysis = control_element.requiredChild("analysis");
  const std::string kind = lower(leafText(analysis));
  if (kind == "static") {
    control.dynamic = false;
  } else if (kind == "dynamic") {
    control.dynamic = true;
  } else {
    analysis.fail("the analysis '" + leafText(analysis) + "' is not supported", "use STATIC or DYNAMIC");
  }
  const StrictElement steps = control_element.requiredChild("time_steps");
  control.time_steps = leafInt(steps);
  if (control.time_steps < 1) steps.fail("time_steps is below 1", "give time_steps ≥ 1");
  const StrictElement size = control_element.requiredChild("step_size");
  control.step_size = leafDouble(size);
  if (!(control.step_size > 0)) size.fail("step_size is not positive", "give step_size > 0");
  for (const char* name : {"output_level", "plot_level"}) {
    if (std::optional<StrictElement> level = control_element.optionalChild(name)) {
      const std::string text = leafText(*level);
      const std::string expected = std::string(name) == "output_level" ? "OUTPUT_MAJOR_ITRS" : "PLOT_MAJOR_ITRS";
      if (text != expected) {
        level->fail(std::string(name) + " '" + text + "' is not supported",
                    "use " + expected + " (jawsim writes every converged step)");
      }
    }
  }
  if (std::optional<StrictElement> solver = control_element.optionalChild("solver")) {
    readSolver(*solver, &control, reader);
  } else {
    control.newton.test = fem::ConvergenceTest::kFebio;  // FEBio's defaults
    control.newton.max_iterations = 15;
  }
  if (std::optional<StrictElement> stepper = control_element.optionalChild("time_stepper")) {
    readTimeStepper(*stepper, &control, reader);
  }
  return control;
}

// --- Material --------------------------------------------------------------------------------
MaterialSpec readMaterial(const StrictElement& material_section, Reader* reader) {
  material_section.checkAttributes({});
  material_section.checkChildren({"material"});
  const std::vector<StrictElement> materials = material_section.children("material");
  if (materials.size() != 1) {
    material_section.fail("there are " + std::to_string(materials.size()) + " materials",
                          "give exactly one <material> (jawsim runs one material per problem)");
  }
  const StrictElement& material = materials.front();
  material.checkAttributes({"id", "name", "type"});
  reader->material_name = material.getString("name");
  reader->material_id = material.getString("id", "");
  const std::string type = material.getString("type");
  MaterialSpec spec;
  spec.where = material.where();
  spec.density_kg_per_m3 = 1;  // FEBio's default density
  std::map<std::string, double> values;
  auto read = [&](std::initializer_list<const char*> allowed) {
    material.checkChildren(allowed);
    for (const StrictElement& child : material.children()) {
      if (child.name() == "pressure_model") continue;
      values[child.name()] = leafDouble(child);
    }
  };
  auto require = [&](const char* name) {
    const auto found = values.find(name);
    if (found == values.end()) {
      material.fail("the parameter <" + std::string(name) + "> is missing", "add <" + std::string(name) + ">...</" +
                                                                                 name + "> to the material");
    }
    return found->second;
  };
  if (type == "Mooney-Rivlin") {
    read({"c1", "c2", "k", "density", "pressure_model"});
    spec.type = MaterialType::kMooneyRivlin;
    spec.c1_pa = require("c1");
    spec.c2_pa = values.count("c2") ? values["c2"] : 0.0;
    spec.bulk_modulus_pa = require("k");
    spec.volumetric_law = fem::VolumetricLaw::kLogarithmic;
    if (std::optional<StrictElement> model = material.optionalChild("pressure_model")) {
      const std::string text = leafText(*model);
      if (text == "default" || text == "0") {
        spec.volumetric_law = fem::VolumetricLaw::kLogarithmic;  // U = k/2 (ln J)²
      } else if (text == "Abaqus" || text == "2") {
        spec.volumetric_law = fem::VolumetricLaw::kQuadratic;  // U = k/2 (J − 1)²
      } else {
        model->fail("the pressure model '" + text + "' is not supported",
                    "use default (k/2 (ln J)^2) or Abaqus (k/2 (J-1)^2)");
      }
    }
  } else if (type == "neo-Hookean" || type == "isotropic elastic") {
    read({"E", "v", "density"});
    spec.type = type == "neo-Hookean" ? MaterialType::kNeoHookean : MaterialType::kLinearElastic;
    spec.youngs_modulus_pa = require("E");
    spec.poissons_ratio = require("v");
  } else {
    material.failAttribute("type", "is '" + type + "', which jawsim does not support",
                           "use Mooney-Rivlin, neo-Hookean or isotropic elastic");
  }
  if (values.count("density")) spec.density_kg_per_m3 = values["density"];
  return spec;
}

// --- Mesh ------------------------------------------------------------------------------------
void readNodes(const StrictElement& nodes, Reader* reader) {
  nodes.checkAttributes({"name"});
  nodes.checkChildren({"node"});
  std::vector<Eigen::Vector3d> positions;
  for (const StrictElement& node : nodes.children("node")) {
    node.checkAttributes({"id"});
    node.checkChildren({}, true);
    const int id = node.getInt("id");
    if (id < 1) node.failAttribute("id", "is " + std::to_string(id), "FEBio node ids are ≥ 1");
    const std::vector<std::string> pieces = xml::splitList(node.getText());
    Eigen::Vector3d x;
    bool ok = pieces.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      const std::optional<double> value = xml::parseFiniteDouble(pieces[i]);
      ok = value.has_value();
      if (ok) x[static_cast<Eigen::Index>(i)] = *value;
    }
    if (!ok) node.fail("the coordinates '" + trim(node.getText()) + "' are not three numbers", "write x,y,z");
    const int index = static_cast<int>(reader->node_ids.size());
    if (!reader->node_index.emplace(id, index).second) {
      node.failAttribute("id", "is " + std::to_string(id) + ", which is used twice", "give each node its own id");
    }
    reader->node_ids.push_back(id);
    reader->node_where.push_back(node.where());
    positions.push_back(x);
  }
  const int old_count = reader->mesh.numNodes();
  Eigen::Matrix3Xd all(3, old_count + static_cast<int>(positions.size()));
  if (old_count > 0) all.leftCols(old_count) = reader->mesh.nodes;
  for (std::size_t i = 0; i < positions.size(); ++i) all.col(old_count + static_cast<int>(i)) = positions[i];
  reader->mesh.nodes = all;
}

void readElements(const StrictElement& elements, Reader* reader) {
  elements.checkAttributes({"type", "name", "mat"});
  if (elements.hasAttribute("mat")) {
    elements.failAttribute("mat", "is a FEBio 3 attribute that FEBio 4.0 does not use",
                           "remove it; assign the material with <MeshDomains><SolidDomain name=... mat=...>");
  }
  const std::string type = elements.getString("type");
  if (type != "tet4") {
    elements.failAttribute("type", "is '" + type + "', which jawsim does not support",
                           "use linear tetrahedra, type=\"tet4\" (mesh the part with tets)");
  }
  const std::string name = elements.getString("name");
  if (!reader->part_where.emplace(name, elements.where()).second) {
    elements.failAttribute("name", "'" + name + "' is used by two <Elements>", "give each part its own name");
  }
  elements.checkChildren({"elem"});
  std::set<int> seen(reader->element_ids.begin(), reader->element_ids.end());
  for (const StrictElement& elem : elements.children("elem")) {
    elem.checkAttributes({"id"});
    elem.checkChildren({}, true);
    const int id = elem.getInt("id");
    if (id < 1) elem.failAttribute("id", "is " + std::to_string(id), "FEBio element ids are ≥ 1");
    if (!seen.insert(id).second) {
      elem.failAttribute("id", "is " + std::to_string(id) + ", which is used twice", "give each element its own id");
    }
    const std::vector<int> ids = parseIdList(elem, elem.getText());
    if (ids.size() != 4) {
      elem.fail("a tet4 element needs 4 node ids, this one has " + std::to_string(ids.size()),
                "list the 4 node ids of the tetrahedron");
    }
    reader->element_ids.push_back(id);
    reader->element_node_ids.emplace_back(ids[0], ids[1], ids[2], ids[3]);
    reader->element_where.push_back(elem.where());
  }
}

void readNodeSet(const StrictElement& element, Reader* reader) {
  element.checkAttributes({"name"});
  element.checkChildren({"n"}, /*text_allowed=*/true);
  NodeSetSpec set;
  set.name = element.getString("name");
  set.where = element.where();
  if (set.name.empty() || set.name[0] == '@') {
    element.failAttribute("name", "'" + set.name + "' is empty or starts with '@'", "give the set a plain name");
  }
  if (reader->problem.findNodeSet(set.name) != nullptr) {
    element.failAttribute("name", "'" + set.name + "' is defined twice", "give each <NodeSet> its own name");
  }
  IndexSelector indices;
  for (int id : parseIdList(element, element.getText())) indices.node_indices.push_back(reader->nodeIndex(element, id));
  for (const StrictElement& n : element.children("n")) {
    n.checkAttributes({"id"});
    n.checkChildren({});
    const int id = n.getInt("id");
    indices.node_indices.push_back(reader->nodeIndex(n, id));
  }
  if (indices.node_indices.empty()) element.fail("the node set is empty", "list node ids as <n id=\"...\"/> or 1,2,3");
  set.selectors.push_back(indices);
  reader->problem.node_sets.push_back(set);
}

void readSurface(const StrictElement& surface, Reader* reader) {
  surface.checkAttributes({"name"});
  surface.checkChildren({"tri3"});
  const std::string name = surface.getString("name");
  if (reader->surfaces.count(name)) surface.failAttribute("name", "'" + name + "' is defined twice", "rename one");
  std::set<int> nodes;
  for (const StrictElement& face : surface.children("tri3")) {
    face.checkAttributes({"id"});
    face.checkChildren({}, true);
    face.getInt("id");
    const std::vector<int> ids = parseIdList(face, face.getText());
    if (ids.size() != 3) face.fail("a tri3 face needs 3 node ids", "list the triangle's 3 node ids");
    for (int id : ids) nodes.insert(reader->nodeIndex(face, id));
  }
  if (nodes.empty()) surface.fail("the surface has no faces", "add <tri3 id=\"1\">n1,n2,n3</tri3> faces");
  reader->surfaces[name] = std::vector<int>(nodes.begin(), nodes.end());
  reader->surface_where[name] = surface.where();
}

void readMesh(const StrictElement& mesh, Reader* reader) {
  mesh.checkAttributes({});
  mesh.checkChildren({"Nodes", "Elements", "NodeSet", "Surface"});
  for (const StrictElement& nodes : mesh.children("Nodes")) readNodes(nodes, reader);
  if (reader->node_ids.empty()) mesh.fail("the mesh has no <Nodes>", "add <Nodes> with <node id=...>x,y,z</node>");
  for (const StrictElement& elements : mesh.children("Elements")) readElements(elements, reader);
  if (reader->element_ids.empty()) mesh.fail("the mesh has no <Elements>", "add <Elements type=\"tet4\" name=...>");
  // Connectivity: FEBio ids → 0-based indices, each element's line in its error.
  reader->mesh.tets.resize(4, static_cast<Eigen::Index>(reader->element_ids.size()));
  std::vector<char> used(reader->node_ids.size(), 0);
  for (std::size_t e = 0; e < reader->element_ids.size(); ++e) {
    for (int k = 0; k < 4; ++k) {
      const int id = reader->element_node_ids[e][k];
      const auto found = reader->node_index.find(id);
      if (found == reader->node_index.end()) {
        throw InputError(reader->element_where[e], "node id " + std::to_string(id) + " is not defined in <Nodes>",
                         "use the id of a <node>");
      }
      reader->mesh.tets(k, static_cast<Eigen::Index>(e)) = found->second;
      used[static_cast<std::size_t>(found->second)] = 1;
    }
    const Eigen::Index col = static_cast<Eigen::Index>(e);
    const Eigen::Vector3d a = reader->mesh.nodes.col(reader->mesh.tets(0, col));
    const Eigen::Vector3d b = reader->mesh.nodes.col(reader->mesh.tets(1, col)) - a;
    const Eigen::Vector3d c = reader->mesh.nodes.col(reader->mesh.tets(2, col)) - a;
    const Eigen::Vector3d d = reader->mesh.nodes.col(reader->mesh.tets(3, col)) - a;
    const double volume = b.dot(c.cross(d)) / 6.0;
    if (!(volume > 0)) {
      throw InputError(reader->element_where[e],
                       "element " + std::to_string(reader->element_ids[e]) + " has volume " + std::to_string(volume) +
                           " (inverted or degenerate)",
                       "order the nodes as FEBio's tet4: (n2-n1)x(n3-n1) points towards n4");
    }
  }
  for (std::size_t n = 0; n < used.size(); ++n) {
    if (!used[n]) {
      throw InputError(reader->node_where[n], "node " + std::to_string(reader->node_ids[n]) + " belongs to no element",
                       "remove the node or add the elements that use it (a free node has no stiffness)");
    }
  }
  for (const StrictElement& set : mesh.children("NodeSet")) readNodeSet(set, reader);
  for (const StrictElement& surface : mesh.children("Surface")) readSurface(surface, reader);
}

void readMeshDomains(const StrictElement& domains, Reader* reader) {
  domains.checkAttributes({});
  domains.checkChildren({"SolidDomain"});
  std::set<std::string> covered;
  for (const StrictElement& domain : domains.children("SolidDomain")) {
    domain.checkAttributes({"name", "mat"});
    domain.checkChildren({});
    const std::string name = domain.getString("name");
    if (reader->part_where.count(name) == 0) {
      domain.failAttribute("name", "'" + name + "' is not the name of an <Elements> part",
                           "use the name=\"...\" of an <Elements> block");
    }
    if (!covered.insert(name).second) domain.failAttribute("name", "'" + name + "' has two domains", "keep one");
    const std::string mat = domain.getString("mat");
    if (mat != reader->material_name) {
      const bool is_id = !reader->material_id.empty() && mat == reader->material_id;
      domain.failAttribute("mat", "is '" + mat + "'" + (is_id ? ", the material's id" : ", which names no material"),
                           "give the material's name, mat=\"" + reader->material_name + "\" (FEBio 4.0 refers to "
                           "materials by name)");
    }
  }
  for (const auto& [part, where] : reader->part_where) {
    if (covered.count(part) == 0) {
      throw InputError(where, "the part '" + part + "' has no <SolidDomain>",
                       "add <SolidDomain name=\"" + part + "\" mat=\"" + reader->material_name + "\"/> to <MeshDomains>");
    }
  }
}

// --- Boundary and loads ----------------------------------------------------------------------
void readBoundary(const StrictElement& boundary, Reader* reader) {
  boundary.checkAttributes({});
  boundary.checkChildren({"bc"});
  for (const StrictElement& bc : boundary.children("bc")) {
    bc.checkAttributes({"name", "type", "node_set"});
    const std::string type = bc.getString("type");
    if (type == "zero displacement") {
      bc.checkChildren({"x_dof", "y_dof", "z_dof"});
      FixedConstraint fixed;
      fixed.where = bc.where();
      fixed.node_set = reader->nodeSetOf(bc);
      for (int i = 0; i < 3; ++i) {
        const std::string name = std::string(1, "xyz"[i]) + "_dof";
        if (std::optional<StrictElement> flag = bc.optionalChild(name.c_str())) {
          fixed.components[static_cast<std::size_t>(i)] = leafFlag(*flag);
        }
      }
      if (!fixed.components[0] && !fixed.components[1] && !fixed.components[2]) {
        bc.fail("no degree of freedom is fixed", "set <x_dof>1</x_dof>, <y_dof> or <z_dof> to 1");
      }
      reader->problem.fixed.push_back(fixed);
    } else if (type == "prescribed displacement") {
      bc.checkChildren({"dof", "value", "relative"});
      PrescribedDisplacement prescribed;
      prescribed.where = bc.where();
      prescribed.node_set = reader->nodeSetOf(bc);
      prescribed.component = parseDof(bc.requiredChild("dof"));
      const StrictElement value = bc.requiredChild("value");
      prescribed.displacement_m = leafDouble(value, {"lc"});
      prescribed.curve = reader->curveOf(value);
      // One analysis step that starts at rest: relative (to the step's start) equals absolute.
      if (std::optional<StrictElement> relative = bc.optionalChild("relative")) leafFlag(*relative);
      reader->problem.prescribed.push_back(prescribed);
    } else {
      bc.failAttribute("type", "is '" + type + "', which jawsim does not support",
                       "use \"zero displacement\" or \"prescribed displacement\"");
    }
  }
}

void readLoads(const StrictElement& loads, Reader* reader) {
  loads.checkAttributes({});
  loads.checkChildren({"nodal_load"});
  for (const StrictElement& load : loads.children("nodal_load")) {
    load.checkAttributes({"name", "type", "node_set"});
    load.checkChildren({"dof", "scale"});
    const std::string type = load.getString("type");
    if (type != "nodal_load") {
      load.failAttribute("type", "is '" + type + "', which jawsim does not support", "use type=\"nodal_load\"");
    }
    NodalForce force;
    force.where = load.where();
    force.node_set = reader->nodeSetOf(load);
    force.distribution = ForceDistribution::kPerNode;  // FEBio adds the value to every node
    const int dof = parseDof(load.requiredChild("dof"));
    const StrictElement scale = load.requiredChild("scale");
    force.force_n[dof] = leafDouble(scale, {"lc"});
    force.curve = reader->curveOf(scale);
    reader->problem.forces.push_back(force);
  }
}

// --- Output ----------------------------------------------------------------------------------
LogQuantity parseQuantity(const StrictElement& element, const std::string& name, bool node_data) {
  static const std::vector<std::pair<const char*, LogQuantity>> kNode = {
      {"ux", LogQuantity::kUx}, {"uy", LogQuantity::kUy}, {"uz", LogQuantity::kUz},
      {"x", LogQuantity::kX},   {"y", LogQuantity::kY},   {"z", LogQuantity::kZ},
      {"Rx", LogQuantity::kRx}, {"Ry", LogQuantity::kRy}, {"Rz", LogQuantity::kRz}};
  static const std::vector<std::pair<const char*, LogQuantity>> kElement = {
      {"sx", LogQuantity::kSx},   {"sy", LogQuantity::kSy},   {"sz", LogQuantity::kSz},
      {"sxy", LogQuantity::kSxy}, {"syz", LogQuantity::kSyz}, {"sxz", LogQuantity::kSxz},
      {"J", LogQuantity::kJ},     {"effective stress", LogQuantity::kEffectiveStress},
      {"s1", LogQuantity::kS1},   {"s2", LogQuantity::kS2},   {"s3", LogQuantity::kS3}};
  const auto& table = node_data ? kNode : kElement;
  std::string known;
  for (const auto& [label, quantity] : table) {
    if (name == label) return quantity;
    known += (known.empty() ? "" : ";") + std::string(label);
  }
  element.failAttribute("data", "lists '" + name + "', which jawsim's " +
                                    (node_data ? "node_data" : "element_data") + " does not support",
                        "use names from: " + known);
}

void readLogfile(const StrictElement& logfile, Reader* reader) {
  logfile.checkAttributes({});
  logfile.checkChildren({"node_data", "element_data"});
  for (const StrictElement& record : logfile.children()) {
    const bool node_data = record.name() == "node_data";
    if (node_data) {
      record.checkAttributes({"data", "file", "delim", "node_set"});
    } else {
      record.checkAttributes({"data", "file", "delim"});
    }
    record.checkChildren({});
    DataLogRequest log;
    log.where = record.where();
    log.node_data = node_data;
    log.data_label = record.getString("data");
    for (const std::string& piece : [&] {
           std::vector<std::string> names;
           std::string current;
           for (char c : log.data_label + ";") {
             if (c == ';') {
               names.push_back(trim(current));
               current.clear();
             } else {
               current += c;
             }
           }
           return names;
         }()) {
      log.quantities.push_back(parseQuantity(record, piece, node_data));
    }
    if (!record.hasAttribute("file")) {
      record.fail("the data has no file=", "add file=\"name.txt\"; jawsim writes each log to its own file in the "
                                           "output folder (it has no FEBio .log to append to)");
    }
    const std::filesystem::path file(record.getString("file"));
    if (file.empty() || file.is_absolute() || file.lexically_normal().string().rfind("..", 0) == 0) {
      record.failAttribute("file", "'" + file.string() + "' must be a relative path inside the output folder",
                           "give a plain file name such as disp.txt");
    }
    log.file = file;
    log.delimiter = record.getString("delim", " ");
    if (node_data && record.hasAttribute("node_set")) log.node_set = reader->nodeSetOf(record);
    reader->problem.data_logs.push_back(log);
  }
}

void readOutput(const StrictElement& output, Reader* reader) {
  output.checkAttributes({});
  output.checkChildren({"logfile", "plotfile"});
  for (const StrictElement& logfile : output.children("logfile")) readLogfile(logfile, reader);
  if (std::optional<StrictElement> plotfile = output.optionalChild("plotfile")) {
    plotfile->checkAttributes({"type"});
    const std::string type = plotfile->getString("type", "febio");
    if (type != "febio") plotfile->failAttribute("type", "is '" + type + "'", "use type=\"febio\"");
    plotfile->checkChildren({"var"});
    for (const StrictElement& var : plotfile->children("var")) {
      var.checkAttributes({"type"});
      var.checkChildren({});
      const std::string name = var.getString("type");
      if (name != "displacement" && name != "stress" && name != "relative volume") {
        var.failAttribute("type", "is '" + name + "', which jawsim's .vtu frames do not carry",
                          "use displacement, stress or relative volume");
      }
    }
    reader->note(plotfile->where() + ": no FEBio .xplt plot file is written; the .vtu frames and the .pvd "
                 "series carry the displacement, the Cauchy stress (cauchy_stress), J and the von Mises stress");
  }
}

std::string sanitizeName(const std::string& name) {
  std::string safe;
  for (char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    safe += ok ? c : '_';
  }
  if (safe.empty() || safe == "." || safe == "..") safe = "feb_problem";
  return safe;
}

}  // namespace

FemProblem parseFebProblem(const std::string& text, const std::string& display_name,
                           const std::string& problem_name) {
  const StrictDocument document = StrictDocument::parse(text, display_name);
  const StrictElement root = document.root("febio_spec");
  root.checkAttributes({"version"});
  const std::string version = root.getString("version");
  if (version != "4.0") {
    root.failAttribute("version", "is '" + version + "'; jawsim reads FEBio format 4.0",
                       "convert the file to format 4.0 (FEBio Studio: File > Export FE model, FEBio 4.0)");
  }
  root.checkChildren({"Module", "Globals", "Control", "Material", "Mesh", "MeshDomains", "Boundary",
                      "Loads", "LoadData", "Output"});

  Reader reader;
  reader.file = display_name;
  FemProblem& problem = reader.problem;
  problem.name = sanitizeName(problem_name);
  problem.source_file = display_name;

  const StrictElement module = root.requiredChild("Module");
  module.checkAttributes({"type"});
  module.checkChildren({});
  const std::string module_type = module.getString("type");
  if (module_type != "solid") {
    module.failAttribute("type", "is '" + module_type + "', which jawsim does not support",
                         "use <Module type=\"solid\"/> (jawsim solves solid mechanics only)");
  }
  if (std::optional<StrictElement> globals = root.optionalChild("Globals")) {
    globals->checkAttributes({});
    globals->checkChildren({"Constants"});
    if (std::optional<StrictElement> constants = globals->optionalChild("Constants")) {
      constants->checkAttributes({});
      constants->checkChildren({"T", "R", "Fc"});
      for (const StrictElement& constant : constants->children()) leafDouble(constant);
      reader.note(constants->where() + ": the global constants T, R and Fc are not used by the solid module");
    }
  }

  if (std::optional<StrictElement> load_data = root.optionalChild("LoadData")) readLoadData(*load_data, &reader);
  const ControlSettings control = readControl(root.requiredChild("Control"), &reader);
  problem.material = readMaterial(root.requiredChild("Material"), &reader);
  const StrictElement mesh = root.requiredChild("Mesh");
  readMesh(mesh, &reader);
  readMeshDomains(root.requiredChild("MeshDomains"), &reader);
  if (std::optional<StrictElement> boundary = root.optionalChild("Boundary")) readBoundary(*boundary, &reader);
  if (std::optional<StrictElement> loads = root.optionalChild("Loads")) readLoads(*loads, &reader);
  if (std::optional<StrictElement> output = root.optionalChild("Output")) readOutput(*output, &reader);

  if (reader.uses_constant_curve) {
    LoadCurve constant;
    constant.name = kConstantCurve;
    constant.times_s = {0.0};
    constant.values = {1.0};
    constant.where = root.where();
    problem.load_curves.push_back(constant);
  }

  InlineMeshSource source;
  source.mesh = std::move(reader.mesh);
  source.node_ids = reader.node_ids;
  source.element_ids = reader.element_ids;
  problem.mesh.source = std::move(source);
  problem.mesh.file_length_unit_m = 1;
  problem.mesh.where = mesh.where();

  const double end_time = control.time_steps * control.step_size;
  if (control.dynamic) {
    DynamicAnalysis dynamics;
    dynamics.where = control.where;
    dynamics.time_step_s = control.step_size;
    dynamics.duration_s = end_time;
    dynamics.integrator.mode = fem::BackwardEulerMode::kFullNewton;
    dynamics.integrator.mass = fem::MassMatrixType::kConsistent;
    dynamics.integrator.max_newton_iterations = control.newton.max_iterations;
    dynamics.max_step_cuts = control.max_step_cuts;
    problem.analysis = dynamics;
    reader.note(control.where + ": DYNAMIC is integrated by backward Euler with a consistent mass matrix "
                "(FEBio uses Newmark, beta 0.25, gamma 0.5): backward Euler damps high frequencies numerically");
    if (control.solver_tolerances_given) {
      reader.note(control.where + ": dtol/etol/rtol apply to static steps only; the backward-Euler Newton "
                  "stops at its velocity tolerance " + std::to_string(dynamics.integrator.velocity_tolerance));
    }
  } else {
    StaticAnalysis statics;
    statics.where = control.where;
    statics.num_steps = control.time_steps;
    statics.end_time_s = end_time;
    statics.newton = control.newton;
    statics.max_step_cuts = control.max_step_cuts;
    problem.analysis = statics;
  }
  problem.output.where = root.where();
  validateFemProblem(problem);
  return problem;
}

FemProblem readFebProblem(const std::filesystem::path& path) {
  return parseFebProblem(xml::readTextFile(path), path.string(), path.stem().string());
}

bool isFebFile(const std::filesystem::path& path) {
  return StrictDocument::load(path).rootName() == "febio_spec";
}

}  // namespace jawsim::plugin::fem_problem
