#include "jawsim/plugin/fem_problem/fem_problem.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::fem_problem {

using fem::InputError;

namespace {

std::string format(double value) {
  std::ostringstream os;
  os.precision(12);
  os << value;
  return os.str();
}

void requireFinite(double value, const std::string& where, const std::string& what) {
  JAWSIM_THROW_UNLESS(std::isfinite(value), where, what + " is " + format(value) + ", not finite",
                      "give a finite number");
}

void requirePositive(double value, const std::string& where, const std::string& what,
                     const std::string& fix) {
  requireFinite(value, where, what);
  JAWSIM_THROW_UNLESS(value > 0, where, what + " is " + format(value) + " but must be > 0", fix);
}

void requireNonNegative(double value, const std::string& where, const std::string& what,
                        const std::string& fix) {
  requireFinite(value, where, what);
  JAWSIM_THROW_UNLESS(value >= 0, where, what + " is " + format(value) + " but must be ≥ 0", fix);
}

void validateMesh(const MeshSpec& mesh) {
  requirePositive(mesh.file_length_unit_m, mesh.where, "the length unit", "use mm or m");
  if (const auto* box = std::get_if<BoxMeshSource>(&mesh.source)) {
    for (int i = 0; i < 3; ++i) {
      requireFinite(box->lower_m[i], mesh.where, "the box's lower corner");
      requireFinite(box->upper_m[i], mesh.where, "the box's upper corner");
      JAWSIM_THROW_UNLESS(box->upper_m[i] > box->lower_m[i], mesh.where,
                          "the box's upper corner is not above its lower corner along axis " +
                              std::string(1, "xyz"[i]),
                          "give upper > lower in every component");
      JAWSIM_THROW_UNLESS(box->divisions[i] >= 1, mesh.where,
                          "the box has " + std::to_string(box->divisions[i]) +
                              " divisions along " + std::string(1, "xyz"[i]),
                          "give at least 1 division per axis");
    }
  } else if (const auto* surface = std::get_if<SurfaceMeshSource>(&mesh.source)) {
    requireNonNegative(surface->max_volume_m3, mesh.where, "max_volume",
                       "give a positive largest tet volume, or 0 for no limit");
    requireFinite(surface->min_radius_edge_ratio, mesh.where, "min_ratio");
    JAWSIM_THROW_UNLESS(surface->min_radius_edge_ratio >= 1.0 || surface->min_radius_edge_ratio == 0,
                        mesh.where,
                        "min_ratio is " + format(surface->min_radius_edge_ratio) +
                            "; TetGen needs a radius-edge bound of at least 1",
                        "use a value such as 1.5 (or 0 for no quality bound)");
  }
}

void validateMaterial(const MaterialSpec& m) {
  const std::string& where = m.where;
  switch (m.type) {
    case MaterialType::kLinearElastic:
    case MaterialType::kNeoHookean:
      requirePositive(m.youngs_modulus_pa, where, "Young's modulus E",
                      "give E in Pa, greater than zero");
      requireFinite(m.poissons_ratio, where, "Poisson's ratio");
      JAWSIM_THROW_UNLESS(m.poissons_ratio > -1 && m.poissons_ratio < 0.5, where,
                          "Poisson's ratio is " + format(m.poissons_ratio) +
                              " but must lie in (-1, 0.5)",
                          "give -1 < nu < 0.5 (use mooney-rivlin with kappa for near 0.5)");
      break;
    case MaterialType::kMooneyRivlin:
      requireNonNegative(m.c1_pa, where, "C1", "give C1 ≥ 0 in Pa (the disk uses 9e5)");
      requireNonNegative(m.c2_pa, where, "C2", "give C2 ≥ 0 in Pa (the disk uses 9e2)");
      JAWSIM_THROW_UNLESS(m.c1_pa + m.c2_pa > 0, where, "C1 + C2 is 0: the material has no shear stiffness",
                          "give C1 > 0 or C2 > 0");
      requirePositive(m.bulk_modulus_pa, where, "the bulk modulus kappa",
                      "give kappa > 0 in Pa (the disk uses 9e7)");
      break;
  }
  requirePositive(m.density_kg_per_m3, where, "the density", "give the density in kg/m^3, > 0");
  requireNonNegative(m.rayleigh_mass_per_s, where, "rayleigh_mass", "give alpha ≥ 0 in 1/s");
  requireNonNegative(m.rayleigh_stiffness_s, where, "rayleigh_stiffness", "give beta ≥ 0 in s");
  if (m.formulation == fem::VolumetricFormulation::kNodal) {
    JAWSIM_THROW_UNLESS(m.type == MaterialType::kMooneyRivlin, where,
                        "the nodal volumetric formulation needs an uncoupled material",
                        "use formulation=\"element\", or type=\"mooney-rivlin\"");
  }
}

void validateNodeSet(const NodeSetSpec& set) {
  JAWSIM_THROW_UNLESS(!set.name.empty(), set.where, "the node set has no name",
                      "give it name=\"...\"");
  JAWSIM_THROW_UNLESS(!set.selectors.empty(), set.where,
                      "node set '" + set.name + "' has no selector",
                      "add <nodes>, <box>, <plane> or <surface> inside it");
  for (const NodeSelector& selector : set.selectors) {
    if (const auto* indices = std::get_if<IndexSelector>(&selector)) {
      for (int index : indices->node_indices) {
        JAWSIM_THROW_UNLESS(index >= 0, set.where,
                            "node set '" + set.name + "' lists node " + std::to_string(index),
                            "node indices are 0-based and ≥ 0");
      }
    } else if (const auto* box = std::get_if<BoxSelector>(&selector)) {
      for (int i = 0; i < 3; ++i) {
        requireFinite(box->lower_m[i], set.where, "the box's lower corner");
        requireFinite(box->upper_m[i], set.where, "the box's upper corner");
        JAWSIM_THROW_UNLESS(box->upper_m[i] >= box->lower_m[i], set.where,
                            "node set '" + set.name + "': the box's upper corner is below its lower corner",
                            "give upper ≥ lower in every component");
      }
    } else if (const auto* plane = std::get_if<PlaneSelector>(&selector)) {
      JAWSIM_THROW_UNLESS(plane->unit_normal.allFinite() &&
                              std::abs(plane->unit_normal.norm() - 1.0) < 1e-12,
                          set.where, "node set '" + set.name + "': the plane normal is not a unit vector",
                          "give a non-zero normal");
      requireFinite(plane->offset_m, set.where, "the plane offset");
      requireNonNegative(plane->tolerance_m, set.where, "the plane tolerance",
                         "give a tolerance ≥ 0 in the problem's length unit");
    }
  }
}

void validateCurve(const LoadCurve& curve) {
  JAWSIM_THROW_UNLESS(!curve.name.empty(), curve.where, "the load curve has no name",
                      "give it name=\"...\"");
  JAWSIM_THROW_UNLESS(!curve.times_s.empty() && curve.times_s.size() == curve.values.size(),
                      curve.where, "load curve '" + curve.name + "' has no points",
                      "add <point time=\"...\" value=\"...\"/> children");
  for (std::size_t i = 0; i < curve.times_s.size(); ++i) {
    requireFinite(curve.times_s[i], curve.where, "a point's time");
    requireFinite(curve.values[i], curve.where, "a point's value");
    if (i > 0) {
      JAWSIM_THROW_UNLESS(curve.times_s[i] > curve.times_s[i - 1], curve.where,
                          "load curve '" + curve.name + "': times are not strictly increasing at point " +
                              std::to_string(i + 1),
                          "list the points in increasing time");
    }
  }
}

template <typename Item>
void requireNodeSet(const FemProblem& problem, const Item& item) {
  JAWSIM_THROW_UNLESS(!item.node_set.empty(), item.where, "no node set is named",
                      "add node_set=\"...\"");
  if (problem.findNodeSet(item.node_set) == nullptr) {
    std::string known;
    for (const NodeSetSpec& set : problem.node_sets) known += (known.empty() ? "" : ", ") + set.name;
    throw InputError(item.where, "node set '" + item.node_set + "' is not defined",
                     "define it in <node_sets> or use one of: " + (known.empty() ? "(none defined)" : known));
  }
}

template <typename Item>
void requireCurve(const FemProblem& problem, const Item& item) {
  if (item.curve.empty() || problem.findLoadCurve(item.curve) != nullptr) return;
  std::string known;
  for (const LoadCurve& curve : problem.load_curves) known += (known.empty() ? "" : ", ") + curve.name;
  throw InputError(item.where, "load curve '" + item.curve + "' is not defined",
                   "define it in <load_curves> or use one of: " + (known.empty() ? "(none defined)" : known));
}

}  // namespace

bool isNodeQuantity(LogQuantity quantity) {
  return static_cast<int>(quantity) <= static_cast<int>(LogQuantity::kRz);
}

double LoadCurve::evaluate(double t) const {
  JAWSIM_ASSERT(!times_s.empty() && times_s.size() == values.size());
  if (t <= times_s.front()) return values.front();
  if (t >= times_s.back()) return values.back();
  const auto upper = std::upper_bound(times_s.begin(), times_s.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - times_s.begin());  // times_s[i-1] ≤ t < times_s[i]
  if (interpolation == CurveInterpolation::kStep) return values[i - 1];
  if (interpolation == CurveInterpolation::kStepNext) return values[i];
  const double s = (t - times_s[i - 1]) / (times_s[i] - times_s[i - 1]);
  return values[i - 1] + s * (values[i] - values[i - 1]);
}

double FemProblem::endTime() const {
  if (const auto* statics = std::get_if<StaticAnalysis>(&analysis)) return statics->end_time_s;
  return std::get<DynamicAnalysis>(analysis).duration_s;
}

const NodeSetSpec* FemProblem::findNodeSet(const std::string& set_name) const {
  for (const NodeSetSpec& set : node_sets) {
    if (set.name == set_name) return &set;
  }
  return nullptr;
}

const LoadCurve* FemProblem::findLoadCurve(const std::string& curve_name) const {
  for (const LoadCurve& curve : load_curves) {
    if (curve.name == curve_name) return &curve;
  }
  return nullptr;
}

void validateFemProblem(const FemProblem& problem) {
  const std::string file = problem.source_file.string();
  JAWSIM_THROW_UNLESS(!problem.name.empty(), file, "the problem has no name",
                      "give the root element name=\"...\"");
  validateMesh(problem.mesh);
  validateMaterial(problem.material);

  std::set<std::string> names;
  for (const NodeSetSpec& set : problem.node_sets) {
    validateNodeSet(set);
    JAWSIM_THROW_UNLESS(names.insert(set.name).second, set.where,
                        "node set '" + set.name + "' is defined twice", "give each set its own name");
  }
  names.clear();
  for (const LoadCurve& curve : problem.load_curves) {
    validateCurve(curve);
    JAWSIM_THROW_UNLESS(names.insert(curve.name).second, curve.where,
                        "load curve '" + curve.name + "' is defined twice", "give each curve its own name");
  }
  for (const FixedConstraint& fixed : problem.fixed) {
    requireNodeSet(problem, fixed);
    JAWSIM_THROW_UNLESS(fixed.components[0] || fixed.components[1] || fixed.components[2],
                        fixed.where, "no component is fixed", "give dofs=\"x\", \"xy\", \"xyz\", ...");
  }
  for (const PrescribedDisplacement& prescribed : problem.prescribed) {
    requireNodeSet(problem, prescribed);
    requireCurve(problem, prescribed);
    JAWSIM_THROW_UNLESS(prescribed.component >= 0 && prescribed.component < 3, prescribed.where,
                        "the component is " + std::to_string(prescribed.component),
                        "give dof=\"x\", \"y\" or \"z\"");
    requireFinite(prescribed.displacement_m, prescribed.where, "the displacement");
  }
  for (const NodalForce& force : problem.forces) {
    requireNodeSet(problem, force);
    requireCurve(problem, force);
    JAWSIM_THROW_UNLESS(force.force_n.allFinite(), force.where, "the force is not finite",
                        "give three finite numbers in N");
  }

  if (const auto* statics = std::get_if<StaticAnalysis>(&problem.analysis)) {
    const std::string& where = statics->where;
    JAWSIM_THROW_UNLESS(statics->num_steps >= 1, where,
                        "steps is " + std::to_string(statics->num_steps), "give steps ≥ 1");
    requirePositive(statics->end_time_s, where, "end_time", "give end_time > 0 in s");
    JAWSIM_THROW_UNLESS(statics->newton.max_iterations >= 1, where,
                        "max_iterations is " + std::to_string(statics->newton.max_iterations),
                        "give max_iterations ≥ 1");
    const fem::FebioTolerances& febio = statics->newton.febio;
    requireNonNegative(febio.dtol, where, "dtol", "give dtol ≥ 0 (0 turns the test off)");
    requireNonNegative(febio.etol, where, "etol", "give etol ≥ 0 (0 turns the test off)");
    requireNonNegative(febio.rtol, where, "rtol", "give rtol ≥ 0 (0 turns the test off)");
    requireNonNegative(febio.min_residual, where, "min_residual", "give min_residual ≥ 0");
    JAWSIM_THROW_UNLESS(statics->newton.test != fem::ConvergenceTest::kFebio ||
                            febio.dtol > 0 || febio.etol > 0 || febio.rtol > 0,
                        where, "dtol, etol and rtol are all 0: no convergence test is left",
                        "give at least one of dtol, etol, rtol > 0");
    requirePositive(statics->newton.force_tolerance, where, "force_tolerance", "give a tolerance > 0");
    requirePositive(statics->newton.displacement_tolerance, where, "displacement_tolerance",
                    "give a tolerance > 0");
    JAWSIM_THROW_UNLESS(statics->max_step_cuts >= 0, where, "max_step_cuts is negative",
                        "give max_step_cuts ≥ 0");
  } else {
    const auto& dynamics = std::get<DynamicAnalysis>(problem.analysis);
    const std::string& where = dynamics.where;
    requirePositive(dynamics.time_step_s, where, "time_step", "give the step h > 0 in s");
    requirePositive(dynamics.duration_s, where, "duration", "give the duration > 0 in s");
    JAWSIM_THROW_UNLESS(dynamics.time_step_s <= dynamics.duration_s, where,
                        "the time step is longer than the duration", "give time_step ≤ duration");
    // The runner converts ceil(duration / time_step) to int: bound it first.
    const double num_steps = std::ceil(dynamics.duration_s / dynamics.time_step_s - 1e-9);
    JAWSIM_THROW_UNLESS(num_steps <= kMaxDynamicSteps, where,
                        "duration / time_step is " + format(num_steps) + " steps, more than the " +
                            format(kMaxDynamicSteps) + " supported",
                        "give a larger time_step or a shorter duration");
    JAWSIM_THROW_UNLESS(dynamics.integrator.max_newton_iterations >= 1, where,
                        "max_iterations is below 1", "give max_iterations ≥ 1");
    requirePositive(dynamics.integrator.velocity_tolerance, where, "velocity_tolerance",
                    "give a tolerance > 0");
    JAWSIM_THROW_UNLESS(dynamics.max_step_cuts >= 0, where, "max_step_cuts is negative",
                        "give max_step_cuts ≥ 0");
  }
  names.clear();
  for (const DataLogRequest& log : problem.data_logs) {
    JAWSIM_THROW_UNLESS(!log.quantities.empty(), log.where, "the data log lists no quantity",
                        "give data=\"ux;uy;uz\" or similar");
    for (LogQuantity quantity : log.quantities) {
      JAWSIM_THROW_UNLESS(isNodeQuantity(quantity) == log.node_data, log.where,
                          "the data log mixes node and element quantities",
                          "use node_data for ux..Rz and element_data for sx..s3, J");
    }
    JAWSIM_THROW_UNLESS(!log.file.empty() && log.file.is_relative() && !log.file.has_root_path(),
                        log.where,
                        "the log file name '" + log.file.string() + "' is empty or absolute",
                        "give a file name relative to the output folder");
    for (const std::filesystem::path& component : log.file) {
      JAWSIM_THROW_UNLESS(component != "..", log.where,
                          "the log file name '" + log.file.string() +
                              "' has a '..' component, which could leave the output folder",
                          "give a file name inside the output folder, such as disp.txt or "
                          "logs/disp.txt");
    }
    JAWSIM_THROW_UNLESS(names.insert(log.file.lexically_normal().string()).second, log.where,
                        "the log file '" + log.file.string() + "' is written by two data logs",
                        "give each node_data / element_data its own file");
    if (!log.node_set.empty() && problem.findNodeSet(log.node_set) == nullptr) {
      throw InputError(log.where, "node set '" + log.node_set + "' is not defined",
                       "define it as a <NodeSet> or leave node_set out for all nodes");
    }
  }
  JAWSIM_THROW_UNLESS(problem.output.every_n_steps >= 1, problem.output.where,
                      "every is " + std::to_string(problem.output.every_n_steps), "give every ≥ 1");
}

}  // namespace jawsim::plugin::fem_problem
