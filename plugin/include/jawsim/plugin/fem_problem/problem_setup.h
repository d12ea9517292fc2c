#pragma once
/// @file
/// Turning a FemProblem into what the solver needs: the rest mesh in m, the material, the
/// FemModel, the node indices of every node set, the constrained degrees of freedom, and the
/// loads at a time t. Separate from the runner so that each step can be tested on its own and
/// reused by other front ends (FEBio .feb problems, scenario disks).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"
#include "jawsim/fem_disk/material/material.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"
#include "jawsim/plugin/fem_problem/fem_problem.h"

namespace jawsim::plugin::fem_problem {

/// Builds the rest mesh [m] from the problem's mesh source: generates the box, reads the tet
/// mesh file, or checks (closed, manifold) and meshes the surface with tetgen; then scales by
/// the file's length unit. Throws InputError naming the mesh element's file line for unreadable
/// files, open surfaces and invalid tets.
fem::TetMesh buildProblemMesh(const MeshSpec& mesh);

/// The material the spec describes (parameters checked by the material's constructor too).
std::shared_ptr<const fem::Material> makeProblemMaterial(const MaterialSpec& spec);

/// The FemModelOptions of the spec (density, formulation, Rayleigh coefficients).
fem::FemModelOptions makeModelOptions(const MaterialSpec& spec);

/// The sorted, unique 0-based node indices `set` selects on `mesh` (positions in m). Throws
/// InputError naming the set and its file line when it selects nothing, or lists a node
/// index that the mesh does not have.
std::vector<int> selectNodes(const NodeSetSpec& set, const fem::TetMesh& mesh);

/// One constrained degree of freedom (3·node + component).
struct ConstrainedDof {
  int dof = 0;
  int prescribed_index = -1;  ///< index into FemProblem::prescribed, −1 when fixed at rest
};

/// The reaction reported for one node set: the constrained DOFs of its nodes, per component.
struct ReactionGroup {
  std::string node_set;
  std::array<std::vector<int>, 3> dofs;  ///< constrained DOFs of the set's nodes, by x, y, z
};

/// A problem ready to run: the model and everything resolved against its mesh.
struct PreparedFemProblem {
  std::unique_ptr<fem::FemModel> model;
  std::vector<std::vector<int>> node_set_nodes;  ///< parallel to FemProblem::node_sets
  std::vector<ConstrainedDof> constraints;       ///< sorted by DOF, each DOF once
  /// One group per node set named by a <fixed> or <prescribed> (first-use order).
  std::vector<ReactionGroup> reaction_groups;
};

/// Builds mesh, material and model, resolves the node sets and collects the constraints.
/// `num_threads` is the assembly's thread count (0: the OpenMP default; results are bitwise
/// identical for any value). Throws InputError for an empty node set, for a DOF that is
/// prescribed by two conditions (naming both lines), and for any error in the mesh or the
/// material.
PreparedFemProblem prepareFemProblem(const FemProblem& problem, int num_threads = 0);

/// The scale factor of a load at time t: the named curve's value, or the linear ramp t/t_end.
double evaluateLoadFactor(const FemProblem& problem, const std::string& curve, double t);

/// The boundary conditions at time t [s]: every constrained DOF's target position [m]
/// (rest position + prescribed displacement) and the dead nodal forces [N].
fem::StaticLoad evaluateLoad(const FemProblem& problem, const PreparedFemProblem& prepared,
                             double t);

/// Reaction forces per group [N]: R = −(f_int + f_ext + inertia_and_damping) summed over the
/// group's constrained DOFs of each component. `residual` is f_int + f_ext − (M a + D v)
/// (for statics simply f_int + f_ext), 3N.
std::vector<Eigen::Vector3d> calcReactions(const PreparedFemProblem& prepared,
                                           const Eigen::VectorXd& residual);

}  // namespace jawsim::plugin::fem_problem
