#pragma once
/// @file
/// FemModel: the immutable description of one FEM body (rest mesh, material, density, rest
/// shape data, stiffness sparsity pattern, parallel assembly schedule). Everything that changes in time
/// (node positions and velocities) lives outside, in the caller's state; scratch and results
/// of a computation live in `FemData` (MuJoCo's mjModel / mjData split).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "jawsim/fem_disk/element/linear_tet.h"
#include "jawsim/fem_disk/material/material.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// Upper-triangular compressed-column matrix, the storage of every symmetric FEM matrix.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Position of entry (row, col), row ≤ col, in the value array of a compressed upper-triangular
/// pattern with sorted rows (such as FemModel::getStiffnessPattern()); the entry must be in the
/// pattern (checked). For tables of fixed positions, so that hot loops add without searching.
int findUpperEntry(const SparseMatrix& upper, int row, int col);

/// How the volumetric energy U(J) of an uncoupled material is evaluated on linear tets.
///  - kElement: per element with the element's J. Locks for nearly incompressible materials.
///  - kNodal:   per node with the nodal-averaged volume ratio Ĵ_n = Σ v_e/4 / Σ V_e/4
///    (average nodal pressure, Bonet & Burton 1998; ArtiSynth's NODAL soft incompressibility).
///    Removes volumetric locking; the tangent then couples each node's 2-ring, so the matrix
///    has more non-zeros.
enum class VolumetricFormulation { kElement, kNodal };

/// The stiffness K_β of the Rayleigh term βK_β v.
///  - kTangent: the tangent ∂²W/∂x² (ArtiSynth's choice). Under compression its geometric
///    part can make it indefinite, and with β ≫ h the Newton matrix then is too.
///  - kCorotatedLinear: the corotated small-strain stiffness (corotated_stiffness.h), positive
///    semi-definite and objective for every deformation.
enum class StiffnessDamping { kTangent, kCorotatedLinear };

struct FemModelOptions {
  double density_kg_per_m3 = 1000;
  VolumetricFormulation volumetric = VolumetricFormulation::kElement;
  /// Rayleigh damping D = α M + β K: α [1/s], β [s].
  double rayleigh_mass_per_s = 0;
  double rayleigh_stiffness_s = 0;
  StiffnessDamping stiffness_damping = StiffnessDamping::kTangent;
  /// Threads for assembly (0: the OpenMP default). At most 2 are used (the schedule has two
  /// parts; more cores go to assembling the two disks concurrently), and meshes under 2048 tets
  /// run on one. Results are bitwise identical for any value.
  int num_threads = 0;
  /// Node groups whose every pair gets a 3×3 block in the stiffness pattern beyond the mesh's
  /// own coupling: forces that tie nodes the elements do not, such as a ligament attached to
  /// several disk nodes through one point (its stiffness couples all of them). Indices < N.
  std::vector<std::vector<int>> coupled_node_groups;
};

class FemModel {
 public:
  /// Builds the model. `rest_mesh` is in m. Throws InputError naming `where` and the element
  /// for an inverted or degenerate tet, a non-finite node, a density ≤ 0, or kNodal with a
  /// material that is not an UncoupledMaterial.
  FemModel(TetMesh rest_mesh, std::shared_ptr<const Material> material, FemModelOptions options,
           const std::string& where);

  const TetMesh& getRestMesh() const { return mesh_; }
  const Material& getMaterial() const { return *material_; }
  const FemModelOptions& getOptions() const { return options_; }
  int numNodes() const { return mesh_.numNodes(); }
  int numElements() const { return mesh_.numTets(); }
  int numDofs() const { return 3 * mesh_.numNodes(); }

  /// Rest node positions as one 3N vector (node-major: 3n + i) [m].
  Eigen::VectorXd getRestPositions() const;
  /// Rest shape gradients, 4×3 per element [1/m], and rest volumes [m³].
  const std::vector<Matrix43d>& getShapeGradients() const { return grad_N_; }
  const Eigen::VectorXd& getRestVolumes() const { return rest_volume_; }
  /// Lumped nodal masses ρ Σ V_e/4 [kg], one per node.
  const Eigen::VectorXd& getLumpedMass() const { return lumped_mass_; }
  double getTotalMass() const { return lumped_mass_.sum(); }

  /// The stiffness matrix with its fixed sparsity pattern (values zero): upper triangle, 3N×3N.
  const SparseMatrix& getStiffnessPattern() const { return pattern_; }
  /// The consistent mass matrix ρ V/20 (1 + δ_ab) I₃ on the stiffness pattern [kg].
  const SparseMatrix& getConsistentMass() const { return consistent_mass_; }

  // Assembly tables (used by fem_disk's assembly; flat, per element / per colour).
  struct ElementScatter {
    std::vector<int> local;  ///< [78·E] column-major index of the entry in the upper node blocks.
    std::vector<int> dest;   ///< [78·E] position in the value array of the global matrix.
  };
  const ElementScatter& getElementScatter() const { return scatter_; }
  /// The parallel assembly schedule. The nodes are split in two halves by the median along
  /// the mesh's longest axis; `parts[p]` holds the elements whose nodes all lie in half p, and
  /// `separator` the elements that straddle the split. The two parts touch disjoint matrix
  /// entries, so two threads assemble them without races; the separator follows. The schedule
  /// does not depend on the thread count, so neither do the sums (bitwise deterministic).
  struct AssemblySchedule {
    std::array<std::vector<int>, 2> parts;
    std::vector<int> separator;
  };
  const AssemblySchedule& getAssemblySchedule() const { return schedule_; }
  /// Nodal formulation tables: for node n, its patch nodes and the value positions of the
  /// upper triangle of the patch's (3P)² outer-product block.
  struct NodalPatches {
    std::vector<int> patch_start;      ///< [N+1] into patch_nodes
    std::vector<int> patch_nodes;      ///< sorted node indices of the patch of each node
    std::vector<int> dest_start;       ///< [N+1] into dest
    /// Value positions of the upper triangle (r ≤ c) of the patch block, column by column:
    /// for patch dof c and each patch node q with 3q ≤ c, the position of entry (3q, c), which
    /// starts the run of rows 3q .. min(3q + 2, c): consecutive in the column-major value
    /// array, since each coupled node pair fills its 3×3 block of the pattern.
    std::vector<int> dest;
    std::vector<int> element_start;    ///< [N+1] into elements
    std::vector<int> elements;         ///< elements incident to each node
    Eigen::VectorXd rest_nodal_volume; ///< [N] V̂_n = Σ V_e/4 [m³]
  };
  const NodalPatches& getNodalPatches() const { return nodal_; }

 private:
  TetMesh mesh_;
  std::shared_ptr<const Material> material_;
  FemModelOptions options_;
  std::vector<Matrix43d> grad_N_;
  Eigen::VectorXd rest_volume_;
  Eigen::VectorXd lumped_mass_;
  SparseMatrix pattern_;
  SparseMatrix consistent_mass_;
  ElementScatter scatter_;
  AssemblySchedule schedule_;
  NodalPatches nodal_;
};

}  // namespace jawsim::fem
