#pragma once
/// @file
/// Staged evaluation of an FemModel at node positions x: strain energy, internal force and
/// tangent stiffness, with per-element diagnostics (FEBio-style). Pure functions of
/// (model, x) writing into caller-owned FemData.

#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"

namespace jawsim::fem {

/// Results and scratch of an evaluation, sized for one model by `FemData(model)`.
struct FemData {
  explicit FemData(const FemModel& model);

  Eigen::VectorXd internal_force;    ///< [3N] f = −∂W/∂x [N]
  SparseMatrix stiffness;            ///< K = ∂²W/∂x² [N/m], upper triangle on the model pattern
  Eigen::VectorXd element_energy;    ///< [E] V·W̄ (+ V·U for kElement) [J]
  Eigen::VectorXd element_J;         ///< [E] volume ratio J = det F
  double strain_energy = 0;          ///< W [J], summed in a fixed order
  /// The first element with J ≤ 0 (or a non-finite stress), −1 if none: results are then
  /// not usable and the caller must cut its step or report the element.
  int first_invalid_element = -1;
  int threads_used = 1;              ///< threads that ran the element stage of the last call

  // Scratch of the nodal formulation, kept between calls to avoid allocation.
  std::vector<double> volume_gradients;  ///< [12·E] ∂v_e/∂x of each element [m²]
  std::vector<int> patch_position;       ///< [N] a node's position in the current patch
};

/// What `calcFemState` computes. Each stage includes the ones before it: the energy is always
/// computed (line searches and energy checks need it), then the force, then the stiffness.
enum class AssemblyOutput { kEnergy, kForce, kForceAndStiffness };

/// Evaluates the model at positions x [3N, m] into `data`.
void calcFemState(const FemModel& model, const Eigen::VectorXd& x, AssemblyOutput what,
                  FemData* data);

/// Cauchy stress σ = P Fᵀ / J per element at positions x, for post-processing [Pa]. For kNodal
/// the volumetric part is the element's averaged nodal pressure. An inverted element (J ≤ 0)
/// gives NaN: call it on states that `calcFemState` reported valid.
std::vector<Eigen::Matrix3d> calcElementCauchyStress(const FemModel& model,
                                                     const Eigen::VectorXd& x);

}  // namespace jawsim::fem
