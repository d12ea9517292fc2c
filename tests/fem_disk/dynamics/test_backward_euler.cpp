// Backward Euler on a free-floating elastic body: linear momentum is conserved to round-off,
// angular momentum to O(h) (backward Euler's known first-order drift, which the test measures
// by halving h), and the total energy decays monotonically without external work.
#include "jawsim/fem_disk/dynamics/backward_euler.h"

#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/assembly/corotated_stiffness.h"
#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"

namespace jawsim::fem {
namespace {

FemModel diskBlock(VolumetricFormulation formulation) {
  FemModelOptions options;
  options.density_kg_per_m3 = 1150;
  options.volumetric = formulation;
  auto material = std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
  return FemModel(makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(6e-3, 4e-3, 2e-3), Eigen::Vector3i(3, 2, 2)),
                  material, options, "block");
}

// A spinning, translating block with a deformation mode excited (velocities in m/s).
FemBodyState initialState(const FemModel& model) {
  FemBodyState state{model.getRestPositions(), Eigen::VectorXd::Zero(model.numDofs())};
  const Eigen::Vector3d omega(20, -10, 30), v0(0.1, 0.05, -0.2), center(3e-3, 2e-3, 1e-3);
  for (int n = 0; n < model.numNodes(); ++n) {
    const Eigen::Vector3d r = state.x.segment<3>(3 * n) - center;
    state.v.segment<3>(3 * n) = v0 + omega.cross(r) + Eigen::Vector3d(0, 0, 50 * r.x() * r.x());
  }
  return state;
}

Eigen::Vector3d linearMomentum(const FemModel& model, const Eigen::VectorXd& v) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int n = 0; n < model.numNodes(); ++n) p += model.getLumpedMass()[n] * v.segment<3>(3 * n);
  return p;
}

Eigen::Vector3d angularMomentum(const FemModel& model, const FemBodyState& s) {
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  for (int n = 0; n < model.numNodes(); ++n)
    L += model.getLumpedMass()[n] * s.x.segment<3>(3 * n).cross(s.v.segment<3>(3 * n));
  return L;
}

double totalEnergy(const FemModel& model, const BackwardEulerIntegrator& be, const FemBodyState& s) {
  FemData data(model);
  calcFemState(model, s.x, AssemblyOutput::kEnergy, &data);
  return be.calcKineticEnergy(s.v) + data.strain_energy;
}

// Runs to t_end with step h and returns the relative change of angular momentum.
double angularDrift(const FemModel& model, BackwardEulerMode mode, double h, double t_end) {
  BackwardEulerOptions options;
  options.mode = mode;
  BackwardEulerIntegrator be(model, options);
  FemBodyState s = initialState(model);
  const Eigen::Vector3d L0 = angularMomentum(model, s), p0 = linearMomentum(model, s.v);
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int k = 0; k < steps; ++k) {
    const StepReport r = be.step(h, {}, {}, {}, &s);
    EXPECT_TRUE(r.ok) << r.failure;
    EXPECT_LT((linearMomentum(model, s.v) - p0).norm(), 1e-12 * p0.norm());
  }
  return (angularMomentum(model, s) - L0).norm() / L0.norm();
}

TEST(BackwardEuler, ConservesLinearMomentumAndAngularMomentumToFirstOrder) {
  for (auto formulation : {VolumetricFormulation::kElement, VolumetricFormulation::kNodal}) {
    const FemModel model = diskBlock(formulation);
    for (auto mode : {BackwardEulerMode::kLinearized, BackwardEulerMode::kFullNewton}) {
      const double t_end = 0.02;
      const double coarse = angularDrift(model, mode, 1e-4, t_end);
      const double fine = angularDrift(model, mode, 0.5e-4, t_end);
      const double finer = angularDrift(model, mode, 0.25e-4, t_end);
      std::printf("angular momentum drift over %g s: h = 100 µs %.3e, 50 µs %.3e, 25 µs %.3e\n", t_end, coarse, fine, finer);
      EXPECT_LT(coarse, 0.05);
      // First order: halving h roughly halves the drift, once in the asymptotic range.
      EXPECT_GT(fine / finer, 1.7);
      EXPECT_LT(fine / finer, 2.5);
      EXPECT_GT(coarse / fine, 1.7);
    }
  }
}

TEST(BackwardEuler, EnergyDecaysMonotonicallyWithoutExternalWork) {
  for (auto mode : {BackwardEulerMode::kLinearized, BackwardEulerMode::kFullNewton}) {
    const FemModel model = diskBlock(VolumetricFormulation::kNodal);
    BackwardEulerOptions options;
    options.mode = mode;
    BackwardEulerIntegrator be(model, options);
    FemBodyState s = initialState(model);
    double previous = totalEnergy(model, be, s);
    const double initial = previous;
    for (int k = 0; k < 200; ++k) {
      ASSERT_TRUE(be.step(1e-4, {}, {}, {}, &s).ok);
      const double energy = totalEnergy(model, be, s);
      EXPECT_LE(energy, previous * (1 + 1e-12)) << "step " << k;
      previous = energy;
    }
    EXPECT_LT(previous, initial);
  }
}

TEST(BackwardEuler, FullNewtonSatisfiesTheImplicitEquation) {
  const FemModel model = diskBlock(VolumetricFormulation::kElement);
  BackwardEulerOptions options;
  options.mode = BackwardEulerMode::kFullNewton;
  options.mass = MassMatrixType::kConsistent;
  BackwardEulerIntegrator be(model, options);
  FemBodyState s = initialState(model);
  for (int n = 0; n < model.numNodes(); ++n) s.x[3 * n] *= 1.1;  // stretched 10%: large forces
  const FemBodyState before = s;
  const double h = 2e-4;
  const StepReport report = be.step(h, {}, {}, {}, &s);
  ASSERT_TRUE(report.ok);
  EXPECT_GT(report.newton_iterations, 1);
  // M (v⁺ − v) = h f_int(x⁺) with the consistent mass.
  FemData data(model);
  calcFemState(model, s.x, AssemblyOutput::kForce, &data);
  const Eigen::VectorXd lhs = model.getConsistentMass().selfadjointView<Eigen::Upper>() * (s.v - before.v);
  EXPECT_LT((lhs - h * data.internal_force).norm(), 1e-8 * lhs.norm());
  EXPECT_LT((s.x - before.x - h * s.v).norm(), 1e-15);
}

TEST(BackwardEuler, PrescribedVelocitiesAreImposed) {
  const FemModel model = diskBlock(VolumetricFormulation::kElement);
  BackwardEulerIntegrator be(model, {});
  FemBodyState s{model.getRestPositions(), Eigen::VectorXd::Zero(model.numDofs())};
  const std::vector<int> fixed = {0, 1, 2};
  const std::vector<double> velocity = {0.01, 0, -0.02};
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(be.step(1e-3, fixed, velocity, {}, &s).ok);
  EXPECT_NEAR(s.x[0] - model.getRestPositions()[0], 0.01 * 10e-3, 1e-15);
  EXPECT_NEAR(s.x[2] - model.getRestPositions()[2], -0.02 * 10e-3, 1e-15);
}

FemModel dampedBlock(double alpha_per_s, double beta_s,
                     StiffnessDamping stiffness_damping = StiffnessDamping::kTangent) {
  FemModelOptions options;
  options.density_kg_per_m3 = 1150;
  options.rayleigh_mass_per_s = alpha_per_s;
  options.rayleigh_stiffness_s = beta_s;
  options.stiffness_damping = stiffness_damping;
  auto material = std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
  return FemModel(makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(6e-3, 4e-3, 2e-3), Eigen::Vector3i(3, 2, 2)),
                  material, options, "damped block");
}

TEST(BackwardEuler, MassProportionalDampingDecaysATranslationInClosedForm) {
  // A rigid translation has no internal force, so backward Euler with D = αM gives
  // v⁺ = v / (1 + hα) exactly, step after step.
  const double alpha = 40, h = 1e-3;
  const FemModel model = dampedBlock(alpha, 0);
  for (auto mass : {MassMatrixType::kLumped, MassMatrixType::kConsistent}) {
    BackwardEulerOptions options;
    options.mass = mass;
    BackwardEulerIntegrator be(model, options);
    FemBodyState s{model.getRestPositions(), Eigen::VectorXd::Zero(model.numDofs())};
    for (int n = 0; n < model.numNodes(); ++n) s.v.segment<3>(3 * n) = Eigen::Vector3d(0.2, -0.1, 0.05);
    for (int k = 1; k <= 20; ++k) {
      ASSERT_TRUE(be.step(h, {}, {}, {}, &s).ok);
      const double expected = 0.2 / std::pow(1 + h * alpha, k);
      for (int n = 0; n < model.numNodes(); ++n) EXPECT_NEAR(s.v[3 * n], expected, 1e-12) << "step " << k;
    }
  }
}

TEST(BackwardEuler, StiffnessProportionalDampingEntersTheImplicitEquation) {
  // Full Newton with D = βK(x + h v), the stiffness at the step's predictor:
  // M (v⁺ − v) = h [f_int(x⁺) − β K(x + h v) v⁺].
  const double beta = 2e-3, h = 2e-4;
  const FemModel model = dampedBlock(0, beta);
  BackwardEulerOptions options;
  options.mode = BackwardEulerMode::kFullNewton;
  BackwardEulerIntegrator be(model, options);
  FemBodyState s = initialState(model);
  for (int n = 0; n < model.numNodes(); ++n) s.x[3 * n] *= 1.1;
  const FemBodyState before = s;
  ASSERT_TRUE(be.step(h, {}, {}, {}, &s).ok);
  FemData data(model), predictor(model);
  calcFemState(model, s.x, AssemblyOutput::kForce, &data);
  calcFemState(model, before.x + h * before.v, AssemblyOutput::kForceAndStiffness, &predictor);
  Eigen::VectorXd lumped(model.numDofs());
  for (int n = 0; n < model.numNodes(); ++n) lumped.segment<3>(3 * n).setConstant(model.getLumpedMass()[n]);
  const Eigen::VectorXd lhs = lumped.cwiseProduct(s.v - before.v);
  const Eigen::VectorXd damping = predictor.stiffness.selfadjointView<Eigen::Upper>() * s.v;
  const Eigen::VectorXd rhs = h * (data.internal_force - beta * damping);
  EXPECT_LT((lhs - rhs).norm(), 1e-7 * lhs.norm());
  // The integrator reports the damping force it used, and M a through its own mass matrix.
  EXPECT_LT((be.calcDampingForce(s.v) - beta * damping).norm(), 1e-12 * (beta * damping).norm());
  EXPECT_LT((be.calcInertiaForce(s.v - before.v) - lhs).norm(), 1e-12 * lhs.norm());
  // β damping removes energy from the deformation: compare with the undamped step.
  const FemModel undamped = dampedBlock(0, 0);
  BackwardEulerIntegrator be0(undamped, options);
  FemBodyState s0 = before;
  ASSERT_TRUE(be0.step(h, {}, {}, {}, &s0).ok);
  EXPECT_LT(be.calcKineticEnergy(s.v), be0.calcKineticEnergy(s0.v));
}

TEST(BackwardEuler, CorotatedStiffnessDampingIsHeldFromThePredictor) {
  // Full Newton with D = βK_c(x + h v), the corotated stiffness at the step's predictor:
  // M (v⁺ − v) = h [f_int(x⁺) − β K_c(x + h v) v⁺].
  const double beta = 10, h = 1e-3;
  const FemModel model = dampedBlock(0, beta, StiffnessDamping::kCorotatedLinear);
  BackwardEulerOptions options;
  options.mode = BackwardEulerMode::kFullNewton;
  // hβK_c outweighs the nodal masses some 10⁷-fold here, which puts the round-off floor of
  // the velocity update near 1e-8 of the velocity: the default 1e-10 would never be met.
  options.velocity_tolerance = 1e-6;
  BackwardEulerIntegrator be(model, options);
  FemBodyState s = initialState(model);
  for (int n = 0; n < model.numNodes(); ++n) s.x[3 * n] *= 1.1;
  const FemBodyState before = s;
  const StepReport report = be.step(h, {}, {}, {}, &s);
  ASSERT_TRUE(report.ok) << report.failure;
  FemData data(model);
  calcFemState(model, s.x, AssemblyOutput::kForce, &data);
  SparseMatrix K_c;
  ASSERT_EQ(calcCorotatedLinearStiffness(model, before.x + h * before.v, &K_c), -1);
  Eigen::VectorXd lumped(model.numDofs());
  for (int n = 0; n < model.numNodes(); ++n) lumped.segment<3>(3 * n).setConstant(model.getLumpedMass()[n]);
  const Eigen::VectorXd lhs = lumped.cwiseProduct(s.v - before.v);
  const Eigen::VectorXd damping = K_c.selfadjointView<Eigen::Upper>() * s.v;
  const Eigen::VectorXd rhs = h * (data.internal_force - beta * damping);
  EXPECT_LT((lhs - rhs).norm(), 1e-7 * (h * data.internal_force).norm());
  EXPECT_LT((be.calcDampingForce(s.v) - beta * damping).norm(), 1e-12 * (beta * damping).norm());
}

TEST(BackwardEuler, CorotatedStiffnessDampingLeavesARigidSpinUndamped) {
  // Objectivity: a body spinning rigidly about its centre is not deformed, so stiffness
  // damping must not slow it. βK of the rest shape (not turned with the body) would stop it
  // within a few steps at β = 10 s, and so does K_c held from the step's start x (measured:
  // the kinetic energy falls to 1e-13 of its start): the velocity at the step's end turns by hω
  // against that frame, which K_c reads as a contraction rate hω². Held from the predictor
  // x + hv, the frame is the step end's to O(h²), and the spin keeps its energy.
  const double h = 1e-3, omega = 20;  // rad/s about z
  const auto keptKineticEnergy = [&](double beta) {
    const FemModel model = dampedBlock(0, beta, StiffnessDamping::kCorotatedLinear);
    BackwardEulerIntegrator be(model, {});
    FemBodyState s = initialState(model);
    const Eigen::Vector3d centre(3e-3, 2e-3, 1e-3);
    for (int n = 0; n < model.numNodes(); ++n) {
      s.v.segment<3>(3 * n) = Eigen::Vector3d(0, 0, omega).cross(s.x.segment<3>(3 * n) - centre);
    }
    const double start = be.calcKineticEnergy(s.v);
    for (int k = 0; k < 50; ++k) EXPECT_TRUE(be.step(h, {}, {}, {}, &s).ok);
    return be.calcKineticEnergy(s.v) / start;
  };
  const double undamped = keptKineticEnergy(0), damped = keptKineticEnergy(10);
  EXPECT_GT(undamped, 0.9);
  EXPECT_GT(damped, 0.9 * undamped);
}

}  // namespace
}  // namespace jawsim::fem
