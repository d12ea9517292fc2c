// The coupled step's matrix blocks against central finite differences of its residuals: the disk
// block A = ∂r_v/∂v (material tangent, elastic-foundation contact and its damping, mass), the
// coupling E = ∂r_u/∂v (the disk's reaction on the mandible through Simbody's mass matrix) and
// B = ∂r_v/∂u (the contact forces' response to the mandible's motion), both from full evaluations
// of the perturbed states and, as the stepper forms it, from their linearised evaluations.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../../support/disk_test_models.h"
#include "../../support/finite_difference.h"
#include "jawsim/plugin/integrate/disk_block.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::integrate::internal::DiskBlock;
using jawsim::plugin::system::JawSystem;

constexpr double kStep = 1e-3;

struct Residuals {
  Eigen::VectorXd r_u;
  std::vector<Eigen::VectorXd> r_v;
};

/// The stepper's residuals at the iterate (u, v) from state_n, in `trial`.
Residuals calcResiduals(const JawSystem& jaw, DiskBlock* block, const SimTK::State& state_n, const SimTK::Vector& u,
                        const std::vector<Eigen::VectorXd>& v, SimTK::State* trial) {
  const SimTK::SimbodyMatterSubsystem& matter = jaw.getMatter();
  SimTK::Vector qdot;
  matter.multiplyByN(state_n, false, u, qdot);
  trial->updQ() = state_n.getQ() + kStep * qdot;
  trial->updU() = u;
  block->setTrial(state_n, v, kStep, trial);
  jaw.getSystem().realize(*trial, SimTK::Stage::Acceleration);
  Residuals r;
  r.r_u.resize(u.size());
  for (int i = 0; i < u.size(); ++i) r.r_u[i] = u[i] - state_n.getU()[i] - kStep * trial->getUDot()[i];
  block->calcResidual(state_n, *trial, v, kStep, &r.r_v);
  return r;
}

// With β > 0, A also holds hβK_c, the corotated stiffness damping held from the predictor.
class DiskBlockJacobians : public testing::TestWithParam<double> {};

TEST_P(DiskBlockJacobians, MatrixBlocksMatchFiniteDifferencesOfTheCoupledResidual) {
  jaw_test::DiskBetweenPlatesOptions options;
  options.rayleigh_stiffness_s = GetParam();
  const int checks_before = jawsim::test::derivativeChecksRun();
  auto model = std::make_shared<const jawsim::plugin::model::JawModel>(jaw_test::makeDiskBetweenPlates(options));
  JawSystem jaw(model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{}));
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  SimTK::State state_n = jaw.makeInitialState();
  jaw.getSystem().realize(state_n, SimTK::Stage::Acceleration);
  SimTK::State trial = state_n;
  DiskBlock block(jaw.getSystem(), disks);

  // The iterate: the disk stretched 0.02 mm into each plate, so that both faces penetrate, at
  // rest (the damping forces' position derivatives, which the matrix omits as ArtiSynth does,
  // then vanish; their velocity derivatives are checked in full).
  Eigen::VectorXd x0 = disks.getNodePositions(state_n, 0);
  const double stretch = 1 + 0.04e-3 / options.disk_thickness_m;
  for (int n = 0; n < x0.size() / 3; ++n) x0[3 * n + 2] = stretch * x0[3 * n + 2] - 0.02e-3;
  disks.setNodePositions(state_n, 0, x0);
  jaw.getSystem().realize(state_n, SimTK::Stage::Acceleration);
  std::vector<Eigen::VectorXd> v = block.getVelocities(state_n);
  SimTK::Vector u = state_n.getU();
  ASSERT_TRUE(block.beginStep(state_n, kStep));
  calcResiduals(jaw, &block, state_n, u, v, &trial);
  block.evaluateContacts(trial);
  ASSERT_GT(block.getContactCount(), 10);
  block.beginMatrix(trial, kStep, false);
  const jawsim::fem::SparseMatrix A_full = block.getMatrixA(0).selfadjointView<Eigen::Upper>();
  const Eigen::MatrixXd A(A_full);
  const Eigen::MatrixXd E = block.getBorderE(0);
  // B: the border columns by the stepper's forward differences over u.
  const SimTK::Vector u_base = u;
  for (int j = 0; j < u.size(); ++j) {
    SimTK::Vector u_plus = u_base;
    const double du = 1e-7;
    u_plus[j] += du;
    calcResiduals(jaw, &block, state_n, u_plus, v, &trial);
    block.setBorderColumn(trial, j, du, kStep);
  }
  const Eigen::MatrixXd B = block.getBorderB(0);
  // The stepper's B: the same columns with the perturbed states' disk forces expanded from the
  // iterate's evaluation (DiskForces::setLinearized), which the trial must hold.
  calcResiduals(jaw, &block, state_n, u_base, v, &trial);
  disks.setLinearized(trial, true);
  for (int j = 0; j < u.size(); ++j) {
    SimTK::Vector u_plus = u_base;
    const double du = 1e-7;
    u_plus[j] += du;
    calcResiduals(jaw, &block, state_n, u_plus, v, &trial);
    ASSERT_TRUE(disks.getEvaluation(trial).linearized);
    block.setBorderColumn(trial, j, du, kStep);
  }
  disks.setLinearized(trial, false);
  const Eigen::MatrixXd B_linearized = block.getBorderB(0);

  // Central differences over the velocities of a few nodes in contact (top and bottom faces,
  // corners and middles) and over every rigid mobility.
  const int n_dofs = static_cast<int>(x0.size());
  std::vector<int> columns;
  for (int n = 0; n < n_dofs / 3; ++n) {
    const bool on_face = x0[3 * n + 2] < 0 || x0[3 * n + 2] > options.disk_thickness_m;
    if (on_face && n % 7 == 0) {
      for (int i = 0; i < 3; ++i) columns.push_back(3 * n + i);
    }
  }
  ASSERT_GT(columns.size(), 12u);
  const double dv = 1e-6;
  for (int k : columns) {
    std::vector<Eigen::VectorXd> v_plus = v, v_minus = v;
    v_plus[0][k] += dv;
    v_minus[0][k] -= dv;
    const Residuals plus = calcResiduals(jaw, &block, state_n, u, v_plus, &trial);
    const Residuals minus = calcResiduals(jaw, &block, state_n, u, v_minus, &trial);
    const Eigen::VectorXd dA = (plus.r_v[0] - minus.r_v[0]) / (2 * dv);
    const Eigen::VectorXd dE = (plus.r_u - minus.r_u) / (2 * dv);
    EXPECT_LT(jawsim::test::relativeError(A.col(k), dA), 1e-4) << "A column " << k;
    if (getenv("JAWSIM_DEBUG") && jawsim::test::relativeError(A.col(k), dA) > 1e-4) {
      for (int i = 0; i < dA.size(); ++i)
        if (std::abs(dA[i]) + std::abs(A(i, k)) > 1e-3 * dA.norm()) printf("  row %d: A %g fd %g\n", i, A(i, k), dA[i]);
    }
    EXPECT_LE((E.col(k) - dE).norm(), 1e-6 * std::max(dE.norm(), 1e-3 * E.norm())) << "E column " << k;
    ++jawsim::test::derivativeChecksRun();
  }
  for (int j = 0; j < u.size(); ++j) {
    SimTK::Vector u_plus = u, u_minus = u;
    const double du = 1e-6;
    u_plus[j] += du;
    u_minus[j] -= du;
    const Residuals plus = calcResiduals(jaw, &block, state_n, u_plus, v, &trial);
    const Residuals minus = calcResiduals(jaw, &block, state_n, u_minus, v, &trial);
    const Eigen::VectorXd dB = (plus.r_v[0] - minus.r_v[0]) / (2 * du);
    EXPECT_LT(jawsim::test::relativeError(B.col(j), dB), 1e-4) << "B column " << j;
    EXPECT_LT(jawsim::test::relativeError(B_linearized.col(j), dB), 1e-4) << "linearised B column " << j;
    ++jawsim::test::derivativeChecksRun();
  }
  EXPECT_GT(E.norm(), 0);
  EXPECT_GT(B.norm(), 0);
  EXPECT_EQ(jawsim::test::derivativeChecksRun() - checks_before, static_cast<int>(columns.size() + u.size()));
}

INSTANTIATE_TEST_SUITE_P(StiffnessDamping, DiskBlockJacobians, testing::Values(0.0, 10.0),
                         [](const testing::TestParamInfo<double>& param) {
                           return param.param == 0 ? std::string("None") : std::string("CorotatedBeta10s");
                         });

}  // namespace
