#pragma once
/// @file
/// Element-to-node averaging of piecewise-constant fields (one value per linear tet, such as
/// von Mises stress) into nodal fields for smooth display and nodal reports.

#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// Weighted average of element values at the nodes:
///   v_n = Σ_{e ∋ n} w_e v_e / Σ_{e ∋ n} w_e,
/// the sums over the tets that use node n. With rest volumes as weights this is the
/// L2-lumped projection of the element field onto the linear nodal basis (up to the
/// constant 1/4 that cancels). Units: those of element_values.
/// A node with no incident tet, or whose incident weights are all 0, gets 0.
/// @param element_values one value per tet (size E).
/// @param element_weights one weight ≥ 0 per tet (size E), typically the rest volumes [m³].
/// @throws InputError if a size differs from E, a value or weight is not finite, a weight is
///         negative, or a tet refers to a node that does not exist (naming the tet).
Eigen::VectorXd averageElementsToNodes(const TetMesh& mesh, const Eigen::VectorXd& element_values,
                                       const Eigen::VectorXd& element_weights);

/// The same for a field of k components per element: element_values is k×E, the result k×N
/// (each row averaged as above with the same weights), e.g. the 6 Cauchy stress components.
/// (A separate name, not an overload: Eigen expressions such as Vector2d would convert to both.)
/// @throws InputError as the scalar version (element_values must have E columns).
Eigen::MatrixXd averageElementComponentsToNodes(const TetMesh& mesh, const Eigen::MatrixXd& element_values,
                                                const Eigen::VectorXd& element_weights);

/// Stress tensors at the nodes as ArtiSynth's FemNode3d averages them for its stress maps: the
/// plain mean of sym(σ_e) over the node's tets (each weighted 1/numAdjacentElements) [Pa]. A node
/// with no tet gets 0.
/// @param element_stresses one Cauchy stress per tet (size E) [Pa].
/// @throws InputError as averageElementsToNodes.
std::vector<Eigen::Matrix3d> averageStressesToNodes(const TetMesh& mesh,
                                                    const std::vector<Eigen::Matrix3d>& element_stresses);

}  // namespace jawsim::fem
