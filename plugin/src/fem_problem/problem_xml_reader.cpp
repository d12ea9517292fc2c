#include "jawsim/plugin/fem_problem/problem_xml_reader.h"

#include <cctype>
#include <cmath>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::fem_problem {

using xml::StrictDocument;
using xml::StrictElement;

namespace {

/// Reading context: the problem's length unit [m] and the folder for relative paths.
struct Context {
  double length_unit_m = 1;
  std::filesystem::path base_dir;
};

std::filesystem::path resolvePath(const StrictElement& element, const Context& context) {
  const std::string text = element.getString("path");
  if (text.empty()) element.failAttribute("path", "is empty", "give the mesh file's path");
  std::filesystem::path path(text);
  if (path.is_relative()) path = context.base_dir / path;
  if (!std::filesystem::exists(path)) {
    element.failAttribute("path", "names '" + path.string() + "', which does not exist",
                          "check the file name; relative paths are relative to the problem file");
  }
  return path;
}

MeshSpec readMesh(const StrictElement& mesh, Context* context) {
  mesh.checkAttributes({"length_unit"});
  mesh.checkChildren({"box", "file", "surface"});
  MeshSpec spec;
  spec.where = mesh.where();
  const std::string unit = mesh.getChoice("length_unit", {"m", "mm"}, "m");
  context->length_unit_m = unit == "mm" ? 1e-3 : 1.0;
  spec.file_length_unit_m = context->length_unit_m;
  const double scale = context->length_unit_m;

  const std::vector<StrictElement> sources = mesh.children();
  if (sources.size() != 1) {
    mesh.fail("<mesh> has " + std::to_string(sources.size()) + " mesh sources",
              "give exactly one of <box>, <file> or <surface>");
  }
  const StrictElement& source = sources.front();
  source.checkChildren({});
  if (source.name() == "box") {
    source.checkAttributes({"lower", "upper", "divisions"});
    BoxMeshSource box;
    box.lower_m = scale * source.getVector3("lower");
    box.upper_m = scale * source.getVector3("upper");
    const Eigen::Vector3d divisions = source.getVector3("divisions");
    for (int i = 0; i < 3; ++i) {
      if (divisions[i] != std::round(divisions[i]) || divisions[i] < 1 || divisions[i] > 1000) {
        source.failAttribute("divisions", "must be three whole numbers between 1 and 1000",
                             "write e.g. divisions=\"10 10 2\"");
      }
      box.divisions[i] = static_cast<int>(divisions[i]);
    }
    const long long num_tets = 6LL * box.divisions.x() * box.divisions.y() * box.divisions.z();
    if (num_tets > fem::kMaxBoxTets) {
      source.failAttribute("divisions",
                           "give 6·nx·ny·nz = " + std::to_string(num_tets) + " tets, more than the " +
                               std::to_string(fem::kMaxBoxTets) + " supported",
                           "use fewer divisions (e.g. 100 100 100 is 6 million tets)");
    }
    spec.source = box;
  } else if (source.name() == "file") {
    source.checkAttributes({"path"});
    spec.source = TetMeshFileSource{resolvePath(source, *context)};
  } else {
    source.checkAttributes({"path", "max_volume", "min_ratio", "preserve_surface", "tetgen"});
    SurfaceMeshSource surface;
    surface.path = resolvePath(source, *context);
    surface.max_volume_m3 = source.getDouble("max_volume", 0.0) * scale * scale * scale;
    surface.min_radius_edge_ratio = source.getDouble("min_ratio", 1.5);
    surface.tetgen_executable = source.getString("tetgen", "");
    surface.preserve_surface = source.getBool("preserve_surface", true);
    spec.source = surface;
  }
  return spec;
}

MaterialSpec readMaterial(const StrictElement& material) {
  material.checkChildren({});
  MaterialSpec spec;
  spec.where = material.where();
  const std::string type =
      material.getChoice("type", {"linear", "neo-hookean", "mooney-rivlin"});
  if (type == "mooney-rivlin") {
    material.checkAttributes({"type", "c1", "c2", "kappa", "volumetric_law", "density",
                              "formulation", "rayleigh_mass", "rayleigh_stiffness"});
    spec.type = MaterialType::kMooneyRivlin;
    spec.c1_pa = material.getDouble("c1");
    spec.c2_pa = material.getDouble("c2", 0.0);
    spec.bulk_modulus_pa = material.getDouble("kappa");
    spec.volumetric_law = fem::parseVolumetricLaw(
        material.getChoice("volumetric_law", {"quadratic", "logarithmic"}, "logarithmic"),
        material.where());
  } else {
    material.checkAttributes({"type", "E", "nu", "density", "formulation", "rayleigh_mass",
                              "rayleigh_stiffness"});
    spec.type = type == "linear" ? MaterialType::kLinearElastic : MaterialType::kNeoHookean;
    spec.youngs_modulus_pa = material.getDouble("E");
    spec.poissons_ratio = material.getDouble("nu");
  }
  spec.density_kg_per_m3 = material.getDouble("density", 1000.0);
  spec.formulation = material.getChoice("formulation", {"element", "nodal"}, "element") == "nodal"
                         ? fem::VolumetricFormulation::kNodal
                         : fem::VolumetricFormulation::kElement;
  spec.rayleigh_mass_per_s = material.getDouble("rayleigh_mass", 0.0);
  spec.rayleigh_stiffness_s = material.getDouble("rayleigh_stiffness", 0.0);
  return spec;
}

NodeSetSpec readNodeSet(const StrictElement& element, const Context& context) {
  element.checkAttributes({"name"});
  element.checkChildren({"nodes", "box", "plane", "surface"});
  NodeSetSpec set;
  set.where = element.where();
  set.name = element.getString("name");
  if (set.name.empty()) element.failAttribute("name", "is empty", "give the set a name");
  const double scale = context.length_unit_m;
  for (const StrictElement& selector : element.children()) {
    if (selector.name() == "nodes") {
      selector.checkAttributes({});
      selector.checkChildren({}, /*text_allowed=*/true);
      IndexSelector indices;
      for (const std::string& piece : xml::splitList(selector.getText())) {
        const std::optional<int> index = xml::parseInt(piece);
        if (!index || *index < 0) {
          selector.fail("'" + piece + "' is not a node index",
                        "list 0-based node indices (whole numbers ≥ 0) separated by spaces");
        }
        indices.node_indices.push_back(*index);
      }
      if (indices.node_indices.empty()) {
        selector.fail("the node list is empty", "list at least one 0-based node index");
      }
      set.selectors.push_back(indices);
    } else if (selector.name() == "box") {
      selector.checkAttributes({"lower", "upper"});
      selector.checkChildren({});
      BoxSelector box;
      box.lower_m = scale * selector.getVector3("lower");
      box.upper_m = scale * selector.getVector3("upper");
      set.selectors.push_back(box);
    } else if (selector.name() == "plane") {
      selector.checkAttributes({"normal", "offset", "tolerance"});
      selector.checkChildren({});
      PlaneSelector plane;
      const Eigen::Vector3d normal = selector.getVector3("normal");
      if (!(normal.norm() > 0)) {
        selector.failAttribute("normal", "is the zero vector", "give a non-zero normal, e.g. \"0 0 1\"");
      }
      plane.unit_normal = normal.normalized();
      plane.offset_m = scale * selector.getDouble("offset");
      plane.tolerance_m = scale * selector.getDouble("tolerance", 1e-6);
      set.selectors.push_back(plane);
    } else {
      selector.checkAttributes({});
      selector.checkChildren({});
      set.selectors.push_back(SurfaceSelector{});
    }
  }
  return set;
}

LoadCurve readLoadCurve(const StrictElement& element) {
  element.checkAttributes({"name", "interpolation"});
  element.checkChildren({"point"});
  LoadCurve curve;
  curve.where = element.where();
  curve.name = element.getString("name");
  curve.interpolation = element.getChoice("interpolation", {"linear", "step"}, "linear") == "step"
                            ? CurveInterpolation::kStep
                            : CurveInterpolation::kLinear;
  for (const StrictElement& point : element.children("point")) {
    point.checkAttributes({"time", "value"});
    point.checkChildren({});
    const double time = point.getDouble("time");
    if (!curve.times_s.empty() && time <= curve.times_s.back()) {
      point.failAttribute("time", "is not after the previous point's time",
                          "list the points in strictly increasing time");
    }
    curve.times_s.push_back(time);
    curve.values.push_back(point.getDouble("value"));
  }
  return curve;
}

int parseComponent(const StrictElement& element, const char* attribute) {
  const std::string text = element.getChoice(attribute, {"x", "y", "z"});
  return text[0] - 'x';
}

void readBoundary(const StrictElement& boundary, const Context& context, FemProblem* problem) {
  boundary.checkAttributes({});
  boundary.checkChildren({"fixed", "prescribed"});
  for (const StrictElement& element : boundary.children()) {
    element.checkChildren({});
    if (element.name() == "fixed") {
      element.checkAttributes({"node_set", "dofs"});
      FixedConstraint fixed;
      fixed.where = element.where();
      fixed.node_set = element.getString("node_set");
      const std::string dofs = element.getString("dofs", "xyz");
      if (dofs.empty()) element.failAttribute("dofs", "is empty", "write e.g. dofs=\"xyz\" or \"z\"");
      for (char c : dofs) {
        if (c != 'x' && c != 'y' && c != 'z') {
          element.failAttribute("dofs", "is '" + dofs + "'", "combine the letters x, y and z, e.g. \"xz\"");
        }
        fixed.components[static_cast<std::size_t>(c - 'x')] = true;
      }
      problem->fixed.push_back(fixed);
    } else {
      element.checkAttributes({"node_set", "dof", "displacement", "curve"});
      PrescribedDisplacement prescribed;
      prescribed.where = element.where();
      prescribed.node_set = element.getString("node_set");
      prescribed.component = parseComponent(element, "dof");
      prescribed.displacement_m = context.length_unit_m * element.getDouble("displacement");
      prescribed.curve = element.getString("curve", "");
      problem->prescribed.push_back(prescribed);
    }
  }
}

void readLoads(const StrictElement& loads, FemProblem* problem) {
  loads.checkAttributes({});
  loads.checkChildren({"nodal_force"});
  for (const StrictElement& element : loads.children("nodal_force")) {
    element.checkAttributes({"node_set", "force", "distribution", "curve"});
    element.checkChildren({});
    NodalForce force;
    force.where = element.where();
    force.node_set = element.getString("node_set");
    force.force_n = element.getVector3("force");
    force.distribution = element.getChoice("distribution", {"total", "per_node"}, "total") == "per_node"
                             ? ForceDistribution::kPerNode
                             : ForceDistribution::kTotal;
    force.curve = element.getString("curve", "");
    problem->forces.push_back(force);
  }
}

StaticAnalysis readStatic(const StrictElement& element) {
  element.checkAttributes({"steps", "end_time", "max_step_cuts"});
  element.checkChildren({"newton"});
  StaticAnalysis analysis;
  analysis.where = element.where();
  analysis.num_steps = element.getInt("steps");
  analysis.end_time_s = element.getDouble("end_time", 1.0);
  analysis.max_step_cuts = element.getInt("max_step_cuts", analysis.max_step_cuts);
  if (std::optional<StrictElement> newton = element.optionalChild("newton")) {
    newton->checkAttributes({"max_iterations", "force_tolerance", "displacement_tolerance",
                             "line_search", "criterion", "dtol", "etol", "rtol", "min_residual"});
    newton->checkChildren({});
    fem::NewtonOptions& options = analysis.newton;
    options.max_iterations = newton->getInt("max_iterations", options.max_iterations);
    options.force_tolerance = newton->getDouble("force_tolerance", options.force_tolerance);
    options.displacement_tolerance =
        newton->getDouble("displacement_tolerance", options.displacement_tolerance);
    options.line_search = newton->getBool("line_search", options.line_search);
    const bool febio = newton->getChoice("criterion", {"jawsim", "febio"}, "jawsim") == "febio";
    options.test = febio ? fem::ConvergenceTest::kFebio : fem::ConvergenceTest::kJawsim;
    for (const char* name : {"dtol", "etol", "rtol", "min_residual"}) {
      if (newton->hasAttribute(name) && !febio) {
        newton->failAttribute(name, "applies only to FEBio's convergence test",
                              "add criterion=\"febio\", or use force_tolerance / displacement_tolerance");
      }
    }
    for (const char* name : {"force_tolerance", "displacement_tolerance"}) {
      if (newton->hasAttribute(name) && febio) {
        newton->failAttribute(name, "does not apply to FEBio's convergence test",
                              "use dtol, etol, rtol and min_residual with criterion=\"febio\"");
      }
    }
    options.febio.dtol = newton->getDouble("dtol", options.febio.dtol);
    options.febio.etol = newton->getDouble("etol", options.febio.etol);
    options.febio.rtol = newton->getDouble("rtol", options.febio.rtol);
    options.febio.min_residual = newton->getDouble("min_residual", options.febio.min_residual);
  }
  return analysis;
}

DynamicAnalysis readDynamic(const StrictElement& element) {
  element.checkAttributes({"time_step", "duration", "mode", "mass", "max_iterations",
                           "velocity_tolerance", "max_step_cuts"});
  element.checkChildren({});
  DynamicAnalysis analysis;
  analysis.where = element.where();
  analysis.time_step_s = element.getDouble("time_step");
  analysis.duration_s = element.getDouble("duration");
  fem::BackwardEulerOptions& options = analysis.integrator;
  options.mode = element.getChoice("mode", {"linearized", "full"}, "linearized") == "full"
                     ? fem::BackwardEulerMode::kFullNewton
                     : fem::BackwardEulerMode::kLinearized;
  options.mass = element.getChoice("mass", {"lumped", "consistent"}, "lumped") == "consistent"
                     ? fem::MassMatrixType::kConsistent
                     : fem::MassMatrixType::kLumped;
  options.max_newton_iterations = element.getInt("max_iterations", options.max_newton_iterations);
  options.velocity_tolerance = element.getDouble("velocity_tolerance", options.velocity_tolerance);
  analysis.max_step_cuts = element.getInt("max_step_cuts", analysis.max_step_cuts);
  return analysis;
}

}  // namespace

FemProblem parseFemProblemXml(const std::string& text, const std::string& display_name,
                              const std::filesystem::path& base_dir) {
  const StrictDocument document = StrictDocument::parse(text, display_name);
  const StrictElement root = document.root("fem_problem");
  root.checkAttributes({"name"});
  root.checkChildren({"mesh", "material", "node_sets", "load_curves", "boundary", "loads",
                      "static", "dynamic", "output"});

  FemProblem problem;
  problem.source_file = display_name;
  problem.name = root.getString("name");
  for (char c : problem.name) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    if (!safe || problem.name == "." || problem.name == "..") {
      root.failAttribute("name", "is '" + problem.name + "'",
                         "use letters, digits, '_', '-' and '.' only (it names the output folder)");
    }
  }
  if (problem.name.empty()) root.failAttribute("name", "is empty", "give the problem a name");

  Context context;
  context.base_dir = base_dir;
  problem.mesh = readMesh(root.requiredChild("mesh"), &context);
  problem.material = readMaterial(root.requiredChild("material"));
  if (std::optional<StrictElement> sets = root.optionalChild("node_sets")) {
    sets->checkAttributes({});
    sets->checkChildren({"node_set"});
    for (const StrictElement& set : sets->children("node_set")) {
      problem.node_sets.push_back(readNodeSet(set, context));
    }
  }
  if (std::optional<StrictElement> curves = root.optionalChild("load_curves")) {
    curves->checkAttributes({});
    curves->checkChildren({"load_curve"});
    for (const StrictElement& curve : curves->children("load_curve")) {
      problem.load_curves.push_back(readLoadCurve(curve));
    }
  }
  if (std::optional<StrictElement> boundary = root.optionalChild("boundary")) {
    readBoundary(*boundary, context, &problem);
  }
  if (std::optional<StrictElement> loads = root.optionalChild("loads")) readLoads(*loads, &problem);

  const std::optional<StrictElement> statics = root.optionalChild("static");
  const std::optional<StrictElement> dynamics = root.optionalChild("dynamic");
  if (statics.has_value() == dynamics.has_value()) {
    root.fail(statics ? "both <static> and <dynamic> are given" : "no analysis is given",
              "give exactly one of <static steps=...> or <dynamic time_step=... duration=...>");
  }
  if (statics) {
    problem.analysis = readStatic(*statics);
  } else {
    problem.analysis = readDynamic(*dynamics);
  }

  problem.output.where = root.where();
  if (std::optional<StrictElement> output = root.optionalChild("output")) {
    output->checkAttributes({"every", "vtu"});
    output->checkChildren({});
    problem.output.where = output->where();
    problem.output.every_n_steps = output->getInt("every", 1);
    problem.output.write_vtu = output->getBool("vtu", true);
  }

  validateFemProblem(problem);
  return problem;
}

FemProblem readFemProblemXml(const std::filesystem::path& path) {
  const std::filesystem::path base =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parseFemProblemXml(xml::readTextFile(path), path.string(), base);
}

}  // namespace jawsim::plugin::fem_problem
