#include "jawsim/plugin/integrate/disk_block.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "jawsim/fem_disk/assembly/corotated_stiffness.h"
#include "jawsim/fem_disk/core/block_threads.h"
#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::integrate::internal {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

}  // namespace

DiskBlock::DiskBlock(const SimTK::MultibodySystem& system, const disk::DiskForces& disks, bool reuse_factorization,
                     bool lag_tangent)
    : system_(system),
      disks_(disks),
      reuse_factorization_(reuse_factorization),
      lag_tangent_(lag_tangent),
      solver_(std::max(1, disks.getDiskSet().numDisks())) {
  for (const disk::DiskBody& body : disks.getDiskSet().getDisks()) {
    const fem::FemModel& fem = *body.fem;
    fem_data_.emplace_back(fem);
    tangent_lag_.push_back(kMaxTangentLagMatrices);
    damping_stiffness_.push_back(fem.getStiffnessPattern());
    matrix_.push_back(fem.getStiffnessPattern());
    std::vector<int> diagonal(fem.numDofs());
    const fem::SparseMatrix& pattern = fem.getStiffnessPattern();
    for (int c = 0; c < fem.numDofs(); ++c) {
      // Upper storage, sorted rows: the diagonal is the last entry of its column.
      diagonal[c] = pattern.outerIndexPtr()[c + 1] - 1;
      // addContactBlocks relies on it: a node's own block ends each of its three columns.
      for (int row = c - c % 3; row <= c; ++row) JAWSIM_ASSERT(pattern.innerIndexPtr()[diagonal[c] - (c - row)] == row);
    }
    diagonal_.push_back(std::move(diagonal));
    solver_.analyzePattern(pattern, static_cast<int>(matrix_.size()) - 1);
  }
  for (const disk::DiskLigamentPair& pair : disks.getDiskSet().getLigaments()) {
    const fem::SparseMatrix& A = matrix_[static_cast<size_t>(pair.disk)];
    const std::vector<int>& nodes = pair.ligament.attachment.getNodes();
    std::vector<int> entries;
    for (int a : nodes) {
      for (int i = 0; i < 3; ++i) {
        for (int b : nodes) {
          for (int j = 0; j < 3; ++j) {
            const int row = 3 * a + i, col = 3 * b + j;
            // In the pattern: the attachments are FemModelOptions::coupled_node_groups.
            if (row <= col) entries.push_back(fem::findUpperEntry(A, row, col));
          }
        }
      }
    }
    ligament_entries_.push_back(std::move(entries));
  }
  tangent_x_.resize(numDisks());
  border_B_.resize(numDisks());
  border_E_.resize(numDisks());
  base_force_.resize(numDisks());
}

bool DiskBlock::beginStep(const SimTK::State& state_n, double h) {
  inverted_disk_ = inverted_element_ = -1;
  const Clock::time_point start = Clock::now();
  const int num_disks = numDisks();
  std::vector<Eigen::VectorXd> predictor(static_cast<size_t>(num_disks));
  for (int d = 0; d < num_disks; ++d) {
    const fem::FemModelOptions& options = disks_.getDiskSet().getDisks()[d].fem->getOptions();
    if (options.rayleigh_stiffness_s == 0 || options.stiffness_damping != fem::StiffnessDamping::kCorotatedLinear) {
      continue;
    }
    predictor[d] = disks_.getNodePositions(state_n, d) + h * disks_.getNodeVelocities(state_n, d);
  }
  std::vector<int> inverted(static_cast<size_t>(num_disks), -1);
  // The disks are independent: one thread each (the assembly is serial within a disk).
  const int threads = fem::calcBlockThreads(num_disks);
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (int d = 0; d < num_disks; ++d) {
    if (predictor[d].size() == 0) continue;
    inverted[d] = fem::calcCorotatedLinearStiffness(*disks_.getDiskSet().getDisks()[d].fem, predictor[d],
                                                    &damping_stiffness_[d]);
  }
  times_.assembly_s += secondsSince(start);
  for (int d = 0; d < num_disks; ++d) {
    if (inverted[d] < 0) continue;
    inverted_disk_ = d;
    inverted_element_ = inverted[d];
    return false;
  }
  return true;
}

std::vector<Eigen::VectorXd> DiskBlock::getVelocities(const SimTK::State& state) const {
  std::vector<Eigen::VectorXd> v;
  for (int d = 0; d < numDisks(); ++d) v.push_back(disks_.getNodeVelocities(state, d));
  return v;
}

void DiskBlock::setTrial(const SimTK::State& state_n, const std::vector<Eigen::VectorXd>& v, double h,
                         SimTK::State* trial) const {
  for (int d = 0; d < numDisks(); ++d) {
    disks_.updNodePositions(*trial, d) = disks_.getNodePositions(state_n, d) + h * v[d];
    disks_.updNodeVelocities(*trial, d) = v[d];
  }
}

double DiskBlock::evaluateContacts(const SimTK::State& trial) {
  const Clock::time_point start = Clock::now();
  const disk::DiskEvaluation& evaluation = disks_.getEvaluation(trial);
  const double elapsed_s = secondsSince(start);
  times_.contact_s += elapsed_s;
  contact_count_ = 0;
  for (const fem::EfContactData& data : evaluation.contacts) contact_count_ += data.num_contacts;
  if (evaluation.linearized) {
    times_.contact_pairs_linearized += static_cast<long long>(evaluation.contacts.size());
  } else {
    for (bool kept : evaluation.contact_reused) ++(kept ? times_.contact_pairs_kept : times_.contact_pairs_computed);
  }
  return elapsed_s;
}

void DiskBlock::assemble(int disk, const Eigen::VectorXd& x, bool with_tangent) {
  if (with_tangent && tangent_x_[disk].size() == x.size() && tangent_x_[disk] == x) return;  // assembled already
  const Clock::time_point start = Clock::now();
  const fem::FemModel& fem = *disks_.getDiskSet().getDisks()[disk].fem;
  fem::calcFemState(fem, x, with_tangent ? fem::AssemblyOutput::kForceAndStiffness : fem::AssemblyOutput::kForce,
                    &fem_data_[disk]);
  times_.assembly_s += secondsSince(start);
  const bool complete = fem_data_[disk].first_invalid_element < 0;
  if (with_tangent) tangent_lag_[disk] = complete ? 0 : kMaxTangentLagMatrices;
  if (with_tangent && complete) {
    tangent_x_[disk] = x;
  } else {
    tangent_x_[disk].resize(0);
  }
}

bool DiskBlock::keepsFactorization(double h) const {
  return reuse_factorization_ && factor_usable_ && factor_h_ == h && !refactor_requested_;
}

bool DiskBlock::lagsTangent(int disk, double h) const {
  const fem::FemModelOptions& options = disks_.getDiskSet().getDisks()[disk].fem->getOptions();
  return lag_tangent_ && options.stiffness_damping == fem::StiffnessDamping::kCorotatedLinear &&
         options.rayleigh_stiffness_s >= kTangentLagDampingSteps * h && tangent_lag_[disk] < kMaxTangentLagMatrices &&
         keepsFactorization(h);
}

double DiskBlock::calcResidual(const SimTK::State& state_n, const SimTK::State& trial,
                               const std::vector<Eigen::VectorXd>& v, double h, std::vector<Eigen::VectorXd>* r_v,
                               bool with_tangent) {
  const disk::DiskEvaluation& evaluation = disks_.getEvaluation(trial);
  r_v->resize(numDisks());
  inverted_disk_ = inverted_element_ = -1;
  double merit = 0;
  for (int d = 0; d < numDisks(); ++d) {
    const disk::DiskBody& body = disks_.getDiskSet().getDisks()[d];
    const fem::FemModel& fem = *body.fem;
    assemble(d, disks_.getNodePositions(trial, d), with_tangent && !lagsTangent(d, h));
    if (fem_data_[d].first_invalid_element >= 0) {
      inverted_disk_ = d;
      inverted_element_ = fem_data_[d].first_invalid_element;
      return std::numeric_limits<double>::infinity();
    }
    const Eigen::VectorXd& mass = fem.getLumpedMass();
    const Eigen::VectorXd& v_n = disks_.getNodeVelocities(state_n, d);
    const double alpha = fem.getOptions().rayleigh_mass_per_s, beta = fem.getOptions().rayleigh_stiffness_s;
    Eigen::VectorXd force = fem_data_[d].internal_force + body.gravity_force_N + evaluation.node_force_N[d];
    if (beta != 0) {
      const Eigen::VectorXd Kv = damping_stiffness_[d].selfadjointView<Eigen::Upper>() * v[d];
      force -= beta * Kv;
    }
    Eigen::VectorXd& r = (*r_v)[d];
    r.resize(fem.numDofs());
    for (int n = 0; n < fem.numNodes(); ++n) {
      for (int i = 0; i < 3; ++i) {
        const int k = 3 * n + i;
        r[k] = mass[n] * (v[d][k] - v_n[k]) - h * (force[k] - alpha * mass[n] * v[d][k]);
        merit += r[k] * r[k] / mass[n];
      }
    }
  }
  return std::isfinite(merit) ? merit : std::numeric_limits<double>::infinity();  // Σ r²/m [kg·m²/s²]
}

std::string DiskBlock::describeInversion() const {
  if (inverted_disk_ < 0) return "no element inverted";
  const disk::DiskBody& body = disks_.getDiskSet().getDisks()[inverted_disk_];
  return "disk '" + body.name + "': tet " + std::to_string(inverted_element_) +
         " inverted (J <= 0); a smaller step, a stiffer bulk modulus or a finer mesh where it sits may help";
}

void DiskBlock::beginMatrix(const SimTK::State& trial, double h, bool anticipate_contacts) {
  const disk::DiskEvaluation& evaluation = disks_.getEvaluation(trial);
  matrix_h_ = h;
  const int nu = trial.getNU();
  for (int d = 0; d < numDisks(); ++d) {
    const disk::DiskBody& body = disks_.getDiskSet().getDisks()[d];
    const fem::FemModel& fem = *body.fem;
    if (lagsTangent(d, h)) {
      ++tangent_lag_[d];
      ++lagged_tangents_;
    } else {
      assemble(d, disks_.getNodePositions(trial, d), true);
    }
    const Clock::time_point start = Clock::now();
    const double alpha = fem.getOptions().rayleigh_mass_per_s, beta = fem.getOptions().rayleigh_stiffness_s;
    if (beta != 0 && fem.getOptions().stiffness_damping == fem::StiffnessDamping::kTangent) {
      damping_stiffness_[d] = fem_data_[d].stiffness;  // held for the residual's βKv
    }
    fem::SparseMatrix& A = matrix_[d];
    const double* K = fem_data_[d].stiffness.valuePtr();
    const double* K_beta = damping_stiffness_[d].valuePtr();
    double* a = A.valuePtr();
    for (Eigen::Index i = 0; i < A.nonZeros(); ++i) a[i] = h * h * K[i] + h * beta * K_beta[i];
    const Eigen::VectorXd& mass = fem.getLumpedMass();
    for (int k = 0; k < fem.numDofs(); ++k) a[diagonal_[d][k]] += (1 + h * alpha) * mass[k / 3];
    times_.assembly_s += secondsSince(start);
    addContactBlocks(d, trial, evaluation, h, anticipate_contacts);
    addLigamentBlocks(d, evaluation, h);
    base_force_[d] = evaluation.node_force_N[d];
    border_B_[d].setZero(fem.numDofs(), nu);
    border_E_[d].setZero(nu, fem.numDofs());
  }
  // E: the rigid residual's response to the node velocities, through the disk's spatial force on
  // each rigid body (the skull is Ground and has none), node by node: −h G ∂W/∂v_i with
  // ∂W/∂v_i = (moment; force) damping + h ∂W/∂x_i, G = M_r⁻¹ J_bᵀ.
  const disk::DiskSet& set = disks_.getDiskSet();
  std::map<int, Eigen::MatrixXd> mobility;  // hG per body, formed once (empty for Ground)
  const auto hGof = [&](int body) -> const Eigen::MatrixXd& {
    auto found = mobility.find(body);
    if (found == mobility.end()) found = mobility.emplace(body, h * calcBodyMobility(trial, body)).first;
    return found->second;
  };
  for (size_t c = 0; c < set.getContacts().size(); ++c) {
    const disk::DiskContactPair& pair = set.getContacts()[c];
    const fem::EfContactData& data = evaluation.contacts[c];
    if (data.num_contacts == 0) continue;
    const Eigen::MatrixXd& hG = hGof(pair.body);
    if (hG.size() == 0) continue;
    const disk::DiskBody& body = set.getDisks()[pair.disk];
    const Eigen::VectorXd& x = disks_.getNodePositions(trial, pair.disk);
    const Eigen::Vector3d origin = disks_.getBodyPose(trial, pair.body).translation;
    for (size_t k = 0; k < body.surface_to_node.size(); ++k) {
      if (!data.in_contact[k]) continue;
      const int node = body.surface_to_node[k];
      const Eigen::Vector3d x_i = x.segment<3>(3 * node);
      const Eigen::Matrix<double, 6, 3> dW_dx = data.calcBodyWrenchNodeJacobian(static_cast<int>(k), origin, x_i);
      const Eigen::Map<const Eigen::Matrix3d> damping(&data.node_damping[9 * k]);
      Eigen::Matrix<double, 6, 3> wrench;  // (moment; force)
      wrench.topRows<3>() = -skew(x_i - origin) * damping + h * dW_dx.bottomRows<3>();
      wrench.bottomRows<3>() = -damping + h * dW_dx.topRows<3>();
      border_E_[pair.disk].middleCols<3>(3 * node).noalias() -= hG.lazyProduct(wrench);
    }
  }
  for (size_t l = 0; l < set.getLigaments().size(); ++l) {
    const disk::DiskLigamentPair& pair = set.getLigaments()[l];
    if (pair.ligament.anchor_frame == fem::LigamentAnchorFrame::kWorld) continue;
    const Eigen::MatrixXd& hG = hGof(pair.body);
    if (hG.size() == 0) continue;
    const fem::NodeLigamentData& data = evaluation.ligaments[l];
    const std::vector<int>& nodes = pair.ligament.attachment.getNodes();
    for (size_t j = 0; j < nodes.size(); ++j) {
      const Eigen::Matrix<double, 6, 3> wrench =
          data.body_node_damping.block<6, 3>(0, 3 * j) + h * data.body_node_jacobian.block<6, 3>(0, 3 * j);
      border_E_[pair.disk].middleCols<3>(3 * nodes[j]).noalias() -= hG.lazyProduct(wrench);
    }
  }
}

void DiskBlock::addContactBlocks(int disk, const SimTK::State& trial, const disk::DiskEvaluation& evaluation,
                                 double h, bool anticipate) {
  const disk::DiskSet& set = disks_.getDiskSet();
  const disk::DiskBody& body = set.getDisks()[disk];
  double* a = matrix_[disk].valuePtr();
  const std::vector<int>& diagonal = diagonal_[disk];
  // A node's own 3×3 block: in column 3n + c its rows 3n … 3n + c are the column's last c + 1
  // entries (sorted rows; the node's block is in the pattern and nothing lies between).
  const auto addBlock = [&](int node, const Eigen::Matrix3d& block) {
    for (int col = 0; col < 3; ++col) {
      const int last = diagonal[3 * node + col];
      for (int row = 0; row <= col; ++row) a[last - (col - row)] += block(row, col);
    }
  };
  for (size_t c = 0; c < set.getContacts().size(); ++c) {
    const disk::DiskContactPair& pair = set.getContacts()[c];
    if (pair.disk != disk) continue;
    const fem::EfContactData& data = evaluation.contacts[c];
    const Eigen::Matrix3d R_GB = disks_.getBodyPose(trial, pair.body).rotation;
    const double anticipation_m = kAnticipatedContactFraction * pair.law.getThickness();
    // The clear nodes within the band must have been queried (not culled by motion): their
    // penetration_m and triangle are then exact.
    JAWSIM_ASSERT(!pair.options.cull_outside_nodes || pair.options.exact_clearance_m >= anticipation_m);
    const double slope_at_contact = pair.law.getFoundationModulus() / pair.law.getThickness();
    for (size_t k = 0; k < body.surface_to_node.size(); ++k) {
      const int node = body.surface_to_node[k];
      if (data.in_contact[k]) {
        const Eigen::Map<const Eigen::Matrix3d> stiffness(&data.node_stiffness[9 * k]);
        const Eigen::Map<const Eigen::Matrix3d> damping(&data.node_damping[9 * k]);
        const Eigen::Matrix3d block = -h * h * stiffness - h * damping;
        addBlock(node, 0.5 * (block + block.transpose()));
      } else if (anticipate && data.triangle[k] >= 0 && data.penetration_m[k] > -anticipation_m) {
        // A node about to touch gets the law's stiffness at first contact in the matrix (not in
        // the residual): Newton from outside the contact then cannot drive it deep in one update.
        const Eigen::Vector3d n = R_GB * pair.layer->getTriangleNormals().col(data.triangle[k]);
        addBlock(node, h * h * slope_at_contact * body.surface.tributary_area_m2[k] * n * n.transpose());
      }
    }
  }
}

void DiskBlock::addLigamentBlocks(int disk, const disk::DiskEvaluation& evaluation, double h) {
  const disk::DiskSet& set = disks_.getDiskSet();
  double* values = matrix_[disk].valuePtr();
  for (size_t l = 0; l < set.getLigaments().size(); ++l) {
    const disk::DiskLigamentPair& pair = set.getLigaments()[l];
    if (pair.disk != disk) continue;
    const fem::NodeLigamentData& data = evaluation.ligaments[l];
    const Eigen::MatrixXd block = -h * h * data.node_node_jacobian - h * data.node_node_damping;
    const std::vector<int>& nodes = pair.ligament.attachment.getNodes();
    const int* entry = ligament_entries_[l].data();  // the order of the constructor's loops
    for (size_t a = 0; a < nodes.size(); ++a) {
      for (int i = 0; i < 3; ++i) {
        for (size_t b = 0; b < nodes.size(); ++b) {
          for (int j = 0; j < 3; ++j) {
            if (3 * nodes[a] + i <= 3 * nodes[b] + j) values[*entry++] += block(3 * a + i, 3 * b + j);
          }
        }
      }
    }
  }
}

Eigen::MatrixXd DiskBlock::calcBodyMobility(const SimTK::State& trial, int body) const {
  const SimTK::MobilizedBody& mobod = disks_.getMobilizedBody(body);
  if (mobod.isGround()) return {};
  const SimTK::SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
  const int nu = trial.getNU();
  Eigen::MatrixXd G(nu, 6);
  SimTK::Vector generalized(nu), acceleration(nu);
  for (int k = 0; k < 6; ++k) {
    SimTK::SpatialVec unit(SimTK::Vec3(0), SimTK::Vec3(0));
    unit[k / 3][k % 3] = 1;
    matter.multiplyByFrameJacobianTranspose(trial, mobod.getMobilizedBodyIndex(), SimTK::Vec3(0), unit,
                                            generalized);
    matter.multiplyByMInv(trial, generalized, acceleration);
    for (int i = 0; i < nu; ++i) G(i, k) = acceleration[i];
  }
  return G;
}

void DiskBlock::setBorderColumn(const SimTK::State& perturbed, int j, double du, double h) {
  const disk::DiskEvaluation& evaluation = disks_.getEvaluation(perturbed);
  for (int d = 0; d < numDisks(); ++d) {
    border_B_[d].col(j) = -h * (evaluation.node_force_N[d] - base_force_[d]) / du;
  }
}

void DiskBlock::clearBorder() {
  for (int d = 0; d < numDisks(); ++d) {
    border_B_[d].setZero();
    border_E_[d].setZero();
  }
}

bool DiskBlock::endMatrix(const Eigen::MatrixXd& C) {
  rigid_block_ = C;
  matrix_solved_ = false;
  if (keepsFactorization(matrix_h_)) {
    factor_current_ = false;  // solve preconditions with the factorisation kept
    return true;
  }
  return factorizeMatrix();
}

bool DiskBlock::factorizeMatrix() {
  const Clock::time_point start = Clock::now();
  std::vector<const fem::SparseMatrix*> blocks;
  for (const fem::SparseMatrix& A : matrix_) blocks.push_back(&A);
  factorizations_ += numDisks();
  factor_usable_ = factor_current_ = false;
  if (!solver_.factorizeBlocks(blocks)) {
    times_.factorization_s += secondsSince(start);
    return false;
  }
  bool ok = true;
  try {
    solver_.setBorders(border_B_, border_E_, rigid_block_);
  } catch (const std::runtime_error&) {
    ok = false;
  }
  times_.factorization_s += secondsSince(start);
  factor_usable_ = factor_current_ = ok;
  factor_h_ = matrix_h_;
  refactor_requested_ = false;
  return ok;
}

bool DiskBlock::solve(const std::vector<Eigen::VectorXd>& r_v, const Eigen::VectorXd& r_u,
                      std::vector<Eigen::VectorXd>* dv, Eigen::VectorXd* du) {
  std::vector<Eigen::VectorXd> f(r_v.size());
  for (size_t d = 0; d < r_v.size(); ++d) f[d] = -r_v[d];
  // A matrix solved a second time (a modified Newton keeping it) is worth its factorisation.
  if (!factor_current_ && matrix_solved_ && !factorizeMatrix()) return false;
  matrix_solved_ = true;
  if (!factor_current_) {
    const Clock::time_point start = Clock::now();
    fem::BorderedMatrix K;
    for (int d = 0; d < numDisks(); ++d) {
      K.A_upper.push_back(&matrix_[d]);
      K.B.push_back(&border_B_[d]);
      K.E.push_back(&border_E_[d]);
    }
    K.C = &rigid_block_;
    fem::BorderedGmresOptions options;
    options.relative_tolerance = kGmresTolerance;
    options.max_iterations = kGmresMaxIterations;
    options.single_precision_preconditioner = kSinglePrecisionPreconditioner;
    const fem::BorderedGmresReport report = fem::solveBorderedByGmres(K, solver_, f, -r_u, dv, du, options);
    ++gmres_solves_;
    gmres_iterations_ += report.iterations;
    times_.solve_s += secondsSince(start);
    if (report.converged) {
      refactor_requested_ = report.iterations > kRefactorAfterIterations;
      return true;
    }
    if (!factorizeMatrix()) return false;
  }
  const Clock::time_point start = Clock::now();
  solver_.solve(f, -r_u, dv, du);
  times_.solve_s += secondsSince(start);
  return true;
}

}  // namespace jawsim::plugin::integrate::internal
