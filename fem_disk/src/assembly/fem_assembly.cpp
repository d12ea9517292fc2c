#include "jawsim/fem_disk/assembly/fem_assembly.h"

#include <cmath>

#include <Eigen/LU>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/uncoupled_material.h"
#include "jawsim/fem_disk/material/volumetric_stress.h"

#ifdef JAWSIM_HAVE_OPENMP
#include <omp.h>
#endif

namespace jawsim::fem {
namespace {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

Matrix34d gatherNodes(const TetMesh& mesh, const Eigen::VectorXd& x, int e) {
  Matrix34d xe;
  for (int a = 0; a < 4; ++a) xe.col(a) = x.segment<3>(3 * mesh.tets(a, e));
  return xe;
}

// Below this many elements a second thread costs more than it saves.
constexpr int kMinElementsForThreads = 2048;

int threadCount(const FemModel& model) {
#ifdef JAWSIM_HAVE_OPENMP
  if (model.numElements() < kMinElementsForThreads) return 1;
  return model.getOptions().num_threads > 0 ? model.getOptions().num_threads : omp_get_max_threads();
#else
  (void)model;
  return 1;
#endif
}

// The element stage of the volumetric formulation: everything but the nodal 2-ring term.
struct ElementTerms {
  double energy = 0;  // V·W (kElement) or V·W̄ (kNodal)
  double J = 1;
  Vector12d force;
  Matrix12d stiffness;
  bool valid = true;
};

// Runs `body(e)` for every element: the two parts of the model's schedule concurrently (their
// elements touch disjoint node sets, so their scatters never meet), then the separator
// elements in order. Each matrix entry thus receives its contributions in the same order for
// any thread count: bitwise deterministic. One synchronisation point per call, so a thread
// that loses its core to another process delays the assembly by its own share only.
template <typename Body>
void forEachElement(const FemModel& model, FemData* data, Body&& body) {
  const FemModel::AssemblySchedule& schedule = model.getAssemblySchedule();
  [[maybe_unused]] const int threads = std::min(threadCount(model), 2);
  int used = 1;
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (int part = 0; part < 2; ++part) {
#ifdef JAWSIM_HAVE_OPENMP
    if (part == 0) used = omp_get_num_threads();
#endif
    for (int e : schedule.parts[part]) body(e);
  }
  for (int e : schedule.separator) body(e);
  data->threads_used = used;
}

void scatterElement(const FemModel& model, int e, const ElementTerms& t, AssemblyOutput what,
                    FemData* data) {
  const TetMesh& mesh = model.getRestMesh();
  for (int a = 0; a < 4; ++a) data->internal_force.segment<3>(3 * mesh.tets(a, e)) += t.force.segment<3>(3 * a);
  if (what != AssemblyOutput::kForceAndStiffness) return;
  const auto& scatter = model.getElementScatter();
  double* values = data->stiffness.valuePtr();
  const int* local = scatter.local.data() + 78 * static_cast<size_t>(e);
  const int* dest = scatter.dest.data() + 78 * static_cast<size_t>(e);
  const double* K = t.stiffness.data();  // upper node blocks, column-major (see ElementScatter)
  for (int k = 0; k < 78; ++k) values[dest[k]] += K[local[k]];
}

void assembleElementFormulation(const FemModel& model, const Eigen::VectorXd& x, AssemblyOutput what,
                                FemData* data, std::vector<char>* invalid) {
  const Material& material = model.getMaterial();
  const TetMesh& mesh = model.getRestMesh();
  forEachElement(model, data, [&](int e) {
    const Matrix34d xe = gatherNodes(mesh, x, e);
    const Matrix43d& G = model.getShapeGradients()[e];
    const double V = model.getRestVolumes()[e];
    const Eigen::Matrix3d F = calcTetDeformationGradient(xe, G);
    ElementTerms t;
    t.J = F.determinant();
    data->element_J[e] = t.J;
    if (!(t.J > 0)) {
      (*invalid)[e] = 1;
      data->element_energy[e] = 0;
      return;
    }
    Eigen::Matrix3d P;
    Matrix9d A;
    if (what == AssemblyOutput::kForceAndStiffness) {
      // One material call: the energy agrees with calcEnergyDensity (bitwise for the
      // uncoupled materials), so the energy does not depend on what was asked for.
      t.energy = V * material.calcEnergyStressAndTangent(F, &P, &A);
      data->element_energy[e] = t.energy;
      calcTetStiffnessUpper(A, G, V, &t.stiffness);
    } else {
      t.energy = V * material.calcEnergyDensity(F);
      data->element_energy[e] = t.energy;
      if (what == AssemblyOutput::kEnergy) return;
      P = material.calcFirstPiolaStress(F);
    }
    t.force = calcTetInternalForce(P, G, V);
    if (!P.allFinite()) (*invalid)[e] = 1;
    scatterElement(model, e, t, what, data);
  });
}

// Nodal volume ratios Ĵ_n = Σ_{e∋n} v_e/4 / V̂_n from the element volume ratios.
Eigen::VectorXd calcNodalVolumeRatio(const FemModel& model, const Eigen::VectorXd& element_J) {
  const auto& nodal = model.getNodalPatches();
  const int num_nodes = model.numNodes();
  Eigen::VectorXd J_node(num_nodes);
  for (int n = 0; n < num_nodes; ++n) {
    double v = 0;
    for (int k = nodal.element_start[n]; k < nodal.element_start[n + 1]; ++k) {
      const int e = nodal.elements[k];
      v += element_J[e] * model.getRestVolumes()[e] / 4;
    }
    J_node[n] = v / nodal.rest_nodal_volume[n];
  }
  return J_node;
}

void assembleNodalFormulation(const FemModel& model, const Eigen::VectorXd& x, AssemblyOutput what,
                              FemData* data, std::vector<char>* invalid) {
  const auto& material = static_cast<const UncoupledMaterial&>(model.getMaterial());
  const VolumetricEnergy& U = material.getVolumetricEnergy();
  const TetMesh& mesh = model.getRestMesh();
  const auto& nodal = model.getNodalPatches();
  const int num_nodes = model.numNodes();
  const int num_elements = model.numElements();

  // Element volume ratios and, for the nodal stiffness stage, the element volume gradients
  // ∂v_e/∂x_a = V_e cof(F_e) ∇N_a, once per element into a flat [E × 12] buffer.
  const bool stiffness = what == AssemblyOutput::kForceAndStiffness;
  std::vector<double>& volume_gradients = data->volume_gradients;
  if (stiffness) volume_gradients.resize(12 * static_cast<size_t>(num_elements));
  for (int e = 0; e < num_elements; ++e) {
    const Matrix43d& G = model.getShapeGradients()[e];
    const Eigen::Matrix3d F = calcTetDeformationGradient(gatherNodes(mesh, x, e), G);
    data->element_J[e] = F.determinant();
    if (stiffness) {
      Eigen::Map<Matrix34d>(volume_gradients.data() + 12 * static_cast<size_t>(e)).noalias() =
          (model.getRestVolumes()[e] * calcCofactor(F)) * G.transpose();
    }
  }
  const Eigen::VectorXd J_node = calcNodalVolumeRatio(model, data->element_J);
  Eigen::VectorXd pressure(num_nodes);
  double volumetric_energy = 0;
  bool nodes_valid = true;
  for (int n = 0; n < num_nodes; ++n) {
    if (!(J_node[n] > 0)) {
      nodes_valid = false;
      pressure[n] = 0;
      continue;
    }
    pressure[n] = U.calcPressure(J_node[n]);
    volumetric_energy += nodal.rest_nodal_volume[n] * U.calcEnergy(J_node[n]);
  }

  // Element stage: isochoric terms plus the averaged nodal pressure acting on the element volume.
  forEachElement(model, data, [&](int e) {
    const Matrix34d xe = gatherNodes(mesh, x, e);
    const Matrix43d& G = model.getShapeGradients()[e];
    const double V = model.getRestVolumes()[e];
    const Eigen::Matrix3d F = calcTetDeformationGradient(xe, G);
    ElementTerms t;
    if (!(data->element_J[e] > 0)) {
      (*invalid)[e] = 1;
      data->element_energy[e] = 0;
      return;
    }
    if (what == AssemblyOutput::kEnergy) {
      t.energy = V * material.calcIsochoricEnergyDensity(F);
      data->element_energy[e] = t.energy;
      return;
    }
    const double p_bar =
        0.25 * (pressure[mesh.tets(0, e)] + pressure[mesh.tets(1, e)] + pressure[mesh.tets(2, e)] + pressure[mesh.tets(3, e)]);
    // The averaged pressure acts on the element volume v = J V: its force −p̄ ∂v/∂x and its
    // stiffness p̄ ∂²v/∂x² are the element contractions of p̄ cof F and p̄ ∂(cof F)/∂F (F is
    // linear in x), which the material adds to P̄ and Ā (pressure stiffness 0 here: the U''
    // coupling is the nodal stage's).
    Eigen::Matrix3d P;
    Matrix9d A;
    if (stiffness) {
      t.energy = V * material.calcIsochoricEnergyStressAndTangent(F, p_bar, 0, &P, &A);
      calcTetStiffnessUpper(A, G, V, &t.stiffness);
    } else {
      t.energy = V * material.calcIsochoricEnergyDensity(F);
      P = material.calcIsochoricStress(F) + p_bar * calcCofactor(F);
    }
    data->element_energy[e] = t.energy;
    t.force = calcTetInternalForce(P, G, V);
    if (!P.allFinite()) (*invalid)[e] = 1;
    scatterElement(model, e, t, what, data);
  });
  data->strain_energy = volumetric_energy;
  if (!nodes_valid) {
    for (int n = 0; n < num_nodes; ++n) {
      if (J_node[n] > 0) continue;
      (*invalid)[nodal.elements[nodal.element_start[n]]] = 1;
    }
  }
  if (what != AssemblyOutput::kForceAndStiffness || !nodes_valid) return;

  // Nodal stage: (U''(Ĵ_n)/V̂_n) g gᵀ with g = Σ_{e∋n} ¼ ∂v_e/∂x over the node's patch.
  // local_index[m] is node m's position in the current node's patch; entries of nodes
  // outside the current patch are stale and never read (an element's nodes are in the patch
  // of each of its nodes).
  std::vector<int>& local_index = data->patch_position;
  local_index.resize(num_nodes);
  Eigen::VectorXd g;
  double* values = data->stiffness.valuePtr();
  for (int n = 0; n < num_nodes; ++n) {
    const int* patch = nodal.patch_nodes.data() + nodal.patch_start[n];
    const int patch_size = nodal.patch_start[n + 1] - nodal.patch_start[n];
    for (int k = 0; k < patch_size; ++k) local_index[patch[k]] = k;
    g.setZero(3 * patch_size);
    for (int k = nodal.element_start[n]; k < nodal.element_start[n + 1]; ++k) {
      const int e = nodal.elements[k];
      const double* dv = volume_gradients.data() + 12 * static_cast<size_t>(e);
      for (int a = 0; a < 4; ++a) {
        double* ga = g.data() + 3 * local_index[mesh.tets(a, e)];
        for (int i = 0; i < 3; ++i) ga[i] += 0.25 * dv[3 * a + i];
      }
    }
    const double c = U.calcPressureDerivative(J_node[n]) / nodal.rest_nodal_volume[n];
    // Column by column over the upper triangle: each patch node's rows of a column are one
    // run of consecutive values (see NodalPatches::dest), one table entry per run.
    const int* dest = nodal.dest.data() + nodal.dest_start[n];
    for (int node = 0; node < patch_size; ++node) {
      for (int i = 0; i < 3; ++i) {
        const int col = 3 * node + i;
        const double cg = c * g[col];
        for (int q = 0; q < node; ++q) {
          double* v = values + *dest++;
          v[0] += cg * g[3 * q];
          v[1] += cg * g[3 * q + 1];
          v[2] += cg * g[3 * q + 2];
        }
        double* v = values + *dest++;
        for (int r = 0; r <= i; ++r) v[r] += cg * g[3 * node + r];
      }
    }
  }
}

}  // namespace

FemData::FemData(const FemModel& model)
    : internal_force(Eigen::VectorXd::Zero(model.numDofs())),
      stiffness(model.getStiffnessPattern()),
      element_energy(Eigen::VectorXd::Zero(model.numElements())),
      element_J(Eigen::VectorXd::Ones(model.numElements())) {}

void calcFemState(const FemModel& model, const Eigen::VectorXd& x, AssemblyOutput what, FemData* data) {
  JAWSIM_ASSERT(x.size() == model.numDofs());
  data->internal_force.setZero();
  if (what == AssemblyOutput::kForceAndStiffness) {
    std::fill(data->stiffness.valuePtr(), data->stiffness.valuePtr() + data->stiffness.nonZeros(), 0.0);
  }
  data->strain_energy = 0;
  std::vector<char> invalid(model.numElements(), 0);
  if (model.getOptions().volumetric == VolumetricFormulation::kNodal) {
    assembleNodalFormulation(model, x, what, data, &invalid);
  } else {
    assembleElementFormulation(model, x, what, data, &invalid);
  }
  data->strain_energy += data->element_energy.sum();
  const auto it = std::find(invalid.begin(), invalid.end(), 1);
  data->first_invalid_element = it == invalid.end() ? -1 : static_cast<int>(it - invalid.begin());
}

std::vector<Eigen::Matrix3d> calcElementCauchyStress(const FemModel& model, const Eigen::VectorXd& x) {
  const TetMesh& mesh = model.getRestMesh();
  const int num_elements = model.numElements();
  std::vector<Eigen::Matrix3d> sigma(num_elements);
  std::vector<Eigen::Matrix3d> F(num_elements);
  Eigen::VectorXd J(num_elements);
  for (int e = 0; e < num_elements; ++e) {
    F[e] = calcTetDeformationGradient(gatherNodes(mesh, x, e), model.getShapeGradients()[e]);
    J[e] = F[e].determinant();
  }
  if (model.getOptions().volumetric == VolumetricFormulation::kNodal) {
    const auto& material = static_cast<const UncoupledMaterial&>(model.getMaterial());
    const Eigen::VectorXd J_node = calcNodalVolumeRatio(model, J);
    for (int e = 0; e < num_elements; ++e) {
      const Eigen::Matrix3d P = material.calcIsochoricStress(F[e]);
      double p_bar = 0;
      for (int a = 0; a < 4; ++a) p_bar += 0.25 * material.getVolumetricEnergy().calcPressure(J_node[mesh.tets(a, e)]);
      sigma[e] = P * F[e].transpose() / J[e] + p_bar * Eigen::Matrix3d::Identity();
    }
  } else {
    for (int e = 0; e < num_elements; ++e) {
      sigma[e] = model.getMaterial().calcFirstPiolaStress(F[e]) * F[e].transpose() / J[e];
    }
  }
  return sigma;
}

}  // namespace jawsim::fem
