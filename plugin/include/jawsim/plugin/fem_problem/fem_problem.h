#pragma once
/// @file
/// The standalone FE problem: plain data, SI units, independent of any file format. The
/// jawsim XML reader (problem_xml_reader.h) and the FEBio .feb reader (feb_reader.h) fill it. `validateFemProblem` checks what every reader must guarantee, and the
/// runner (problem_runner.h) executes it.
///
/// Every item remembers where it was given (`where`, "file:line <element>"), so errors found
/// after reading (an empty node set, a conflicting constraint) still point at the file line.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"
#include "jawsim/fem_disk/dynamics/backward_euler.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"

namespace jawsim::plugin::fem_problem {

// --- Mesh --------------------------------------------------------------------------------

/// A structured box of tets, generated (no file needed): ideal for verification problems.
struct BoxMeshSource {
  Eigen::Vector3d lower_m = Eigen::Vector3d::Zero();  ///< lower corner [m]
  Eigen::Vector3d upper_m = Eigen::Vector3d::Ones();  ///< upper corner [m]
  Eigen::Vector3i divisions = Eigen::Vector3i::Ones(); ///< cells along x, y, z (each ≥ 1)
};

/// A tet mesh file, any format `readTetMesh` knows (.vtu, .node/.ele, .inp).
struct TetMeshFileSource {
  std::filesystem::path path;  ///< absolute, or resolved against the problem file's folder
};

/// A closed surface (.obj, .stl) meshed through the `tetgen` program.
struct SurfaceMeshSource {
  std::filesystem::path path;          ///< absolute, or resolved against the problem file's folder
  double max_volume_m3 = 0;            ///< largest tet volume [m³]; 0: no limit
  double min_radius_edge_ratio = 1.5;  ///< TetGen's quality bound q (circumradius/shortest edge)
  std::string tetgen_executable;       ///< "" : the default found at build time
  /// Keep the input triangles exactly (TetGen `Y`). Either way the input vertices stay nodes
  /// 0..S−1 in their order; false lets TetGen add nodes on the surface, which a coarse
  /// surface needs before `max_volume` and `min_ratio` can refine the interior.
  bool preserve_surface = true;
};

/// A tet mesh given in the problem file itself (an FEBio <Mesh>), already in m.
struct InlineMeshSource {
  fem::TetMesh mesh;
  /// The file's id of node n (FEBio's 1-based ids, any order, gaps allowed), parallel to the
  /// mesh's nodes; empty: ids are n + 1.
  std::vector<int> node_ids;
  /// The file's id of element e, parallel to the mesh's tets; empty: ids are e + 1.
  std::vector<int> element_ids;
};

struct MeshSpec {
  std::variant<BoxMeshSource, TetMeshFileSource, SurfaceMeshSource, InlineMeshSource> source;
  /// The length unit of the mesh file's coordinates, in m (1e-3 for mm). The mesh is scaled
  /// by it once when it is loaded; everything else in the problem is already in m.
  double file_length_unit_m = 1;
  std::string where;
};

// --- Material ----------------------------------------------------------------------------

enum class MaterialType { kLinearElastic, kNeoHookean, kMooneyRivlin };

struct MaterialSpec {
  MaterialType type = MaterialType::kLinearElastic;
  double youngs_modulus_pa = 0;  ///< E [Pa] (linear, neo-Hookean)
  double poissons_ratio = 0;     ///< ν (linear, neo-Hookean), −1 < ν < 0.5
  double c1_pa = 0;              ///< Mooney-Rivlin C1 [Pa]
  double c2_pa = 0;              ///< Mooney-Rivlin C2 [Pa]
  fem::VolumetricLaw volumetric_law = fem::VolumetricLaw::kLogarithmic;  ///< Mooney-Rivlin U(J)
  double bulk_modulus_pa = 0;    ///< Mooney-Rivlin κ [Pa]
  double density_kg_per_m3 = 1000;
  fem::VolumetricFormulation formulation = fem::VolumetricFormulation::kElement;
  double rayleigh_mass_per_s = 0;   ///< α of D = α M + β K [1/s]
  double rayleigh_stiffness_s = 0;  ///< β of D = α M + β K [s]
  std::string where;
};

// --- Node sets ---------------------------------------------------------------------------

/// Nodes given by 0-based index.
struct IndexSelector {
  std::vector<int> node_indices;
};
/// Nodes whose rest position lies in the closed axis-aligned box [lower, upper] [m].
struct BoxSelector {
  Eigen::Vector3d lower_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_m = Eigen::Vector3d::Zero();
};
/// Nodes with |n·X − d| ≤ tolerance, n a unit normal, d [m] the plane's offset [m].
struct PlaneSelector {
  Eigen::Vector3d unit_normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  double tolerance_m = 0;
};
/// All nodes on the boundary surface of the mesh.
struct SurfaceSelector {};

using NodeSelector = std::variant<IndexSelector, BoxSelector, PlaneSelector, SurfaceSelector>;

/// A named set of nodes: the union of its selectors. It must not come out empty.
struct NodeSetSpec {
  std::string name;
  std::vector<NodeSelector> selectors;
  std::string where;
};

// --- Load curves and boundary conditions -------------------------------------------------

/// kLinear: linear between knots. kStep: holds each knot's value until the next knot.
/// kStepNext: FEBio's STEP (FEPointFunction): between knots the curve already has the value of
/// the next knot, value(t) = values[n] for the first n with times_s[n] > t; at the first and
/// last knot it has their own values.
enum class CurveInterpolation { kLinear, kStep, kStepNext };

/// A piecewise curve value(t) through (time_s[i], values[i]), times strictly increasing.
/// Outside the knots it holds the end values.
struct LoadCurve {
  std::string name;
  std::vector<double> times_s;
  std::vector<double> values;
  CurveInterpolation interpolation = CurveInterpolation::kLinear;
  std::string where;

  /// The curve's value at time t [s] (dimensionless scale factor).
  double evaluate(double t) const;
};

/// Displacement components held at zero.
struct FixedConstraint {
  std::string node_set;
  std::array<bool, 3> components{{false, false, false}};  ///< x, y, z
  std::string where;
};

/// One displacement component prescribed on every node of a set:
/// u_i(t) = displacement_m · curve(t), or · t/t_end when no curve is named (linear ramp).
struct PrescribedDisplacement {
  std::string node_set;
  int component = 0;            ///< 0, 1, 2 for x, y, z
  double displacement_m = 0;    ///< [m]
  std::string curve;            ///< LoadCurve name; "" for the linear ramp
  std::string where;
};

enum class ForceDistribution {
  kTotal,    ///< force_n is the set's total, split equally over its nodes
  kPerNode,  ///< force_n acts on every node of the set
};

/// Dead nodal forces f(t) = force_n · curve(t) (or · t/t_end without a curve).
struct NodalForce {
  std::string node_set;
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< [N]
  ForceDistribution distribution = ForceDistribution::kTotal;
  std::string curve;
  std::string where;
};

// --- Analysis ----------------------------------------------------------------------------

/// Quasi-static load stepping: pseudo-time t runs from 0 to end_time_s in num_steps equal
/// increments, each solved by Newton. A step that fails is retried as two half steps, at most
/// max_step_cuts times in a row.
struct StaticAnalysis {
  int num_steps = 1;
  double end_time_s = 1;
  fem::NewtonOptions newton;
  int max_step_cuts = 4;
  std::string where;
};

/// Backward-Euler time stepping from rest over duration_s with step time_step_s. An inverted
/// element halves the step, at most max_step_cuts times in a row.
struct DynamicAnalysis {
  double time_step_s = 1e-3;
  double duration_s = 0;
  fem::BackwardEulerOptions integrator;
  int max_step_cuts = 4;
  std::string where;
};

/// What to write: a .vtu every `every_n_steps` steps (and always at the end) with a .pvd.
struct OutputSpec {
  int every_n_steps = 1;
  bool write_vtu = true;
  std::string where;
};

// --- Data logs (FEBio <logfile>) ----------------------------------------------------------

/// One quantity of a data log. Node quantities: displacement, current position, reaction
/// force (non-zero only on constrained DOFs). Element quantities: Cauchy stress components,
/// J = det F, von Mises ("effective") stress, principal stresses s1 ≥ s2 ≥ s3.
enum class LogQuantity {
  kUx, kUy, kUz, kX, kY, kZ, kRx, kRy, kRz,
  kSx, kSy, kSz, kSxy, kSyz, kSxz, kJ, kEffectiveStress, kS1, kS2, kS3,
};

/// True for the node quantities (kUx .. kRz), false for the element ones.
bool isNodeQuantity(LogQuantity quantity);

/// A table of node or element values written every step to its own file, in FEBio's logfile
/// layout ("*Step  = n", "*Time  = t", "*Data  = label", then "id<delim>v1<delim>v2..." lines).
struct DataLogRequest {
  bool node_data = true;                 ///< node_data (true) or element_data (false)
  std::filesystem::path file;            ///< relative to the output folder
  std::string data_label;                ///< the data string as given ("ux;uy;uz")
  std::vector<LogQuantity> quantities;   ///< parsed from data_label
  std::string delimiter = " ";           ///< between id and values (FEBio's default: one space)
  std::string node_set;                  ///< node_data only: a node set name; "" for all nodes
  bool comments = true;                  ///< write the "*Step/*Time/*Data" header lines
  std::string where;
};

struct FemProblem {
  std::string name;                       ///< names the default output folder
  std::filesystem::path source_file;      ///< the file it was read from (for messages)
  MeshSpec mesh;
  MaterialSpec material;
  std::vector<NodeSetSpec> node_sets;
  std::vector<LoadCurve> load_curves;
  std::vector<FixedConstraint> fixed;
  std::vector<PrescribedDisplacement> prescribed;
  std::vector<NodalForce> forces;
  std::variant<StaticAnalysis, DynamicAnalysis> analysis;
  OutputSpec output;
  std::vector<DataLogRequest> data_logs;  ///< FEBio logfile tables (none for jawsim XML)
  /// Reader remarks about how the file's settings were mapped (e.g. "FEBio's BFGS is run as
  /// full Newton"): printed before the run and written to summary.json, so that nothing the
  /// file says is dropped without a word.
  std::vector<std::string> notes;

  /// The time at which the default linear ramps reach 1 [s]: end_time_s or duration_s.
  double endTime() const;
  const NodeSetSpec* findNodeSet(const std::string& set_name) const;
  const LoadCurve* findLoadCurve(const std::string& curve_name) const;
};

/// Checks everything that does not need the mesh: parameter ranges (finite, E > 0,
/// −1 < ν < 0.5, C1 ≥ 0, C2 ≥ 0, C1 + C2 > 0, κ > 0, density > 0, Rayleigh ≥ 0, steps ≥ 1,
/// h > 0, ...), unique names, and that every referenced node set and load curve exists.
/// Throws InputError naming the item's `where`, what is wrong and the fix.
void validateFemProblem(const FemProblem& problem);

/// The most steps a dynamic analysis may take (ceil(duration / time_step)); validateFemProblem
/// refuses more, so that the step count fits an int and a run cannot silently last for ever.
inline constexpr double kMaxDynamicSteps = 1e7;

}  // namespace jawsim::plugin::fem_problem
