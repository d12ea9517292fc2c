// Assembly of an FemModel: force and stiffness against finite differences of the assembled
// energy (both volumetric formulations), rigid-motion invariance, bitwise determinism across
// thread counts, the linear-field patch test through the static solver, and input errors.
#include "jawsim/fem_disk/assembly/fem_assembly.h"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/neo_hookean.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

std::shared_ptr<const Material> diskMaterial() {
  return std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
}

// A 4 × 3 × 2 mm block of 2 × 2 × 1 hexes (48 tets): small enough for dense finite differences.
TetMesh smallBlock(int nx = 2, int ny = 2, int nz = 1) {
  return makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(4e-3, 3e-3, 2e-3), Eigen::Vector3i(nx, ny, nz));
}

Eigen::VectorXd perturbed(const FemModel& model, unsigned seed, double amplitude_m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = model.getRestPositions();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += amplitude_m * u(rng);
  return x;
}

Eigen::MatrixXd denseStiffness(const FemData& data) {
  return Eigen::MatrixXd(SparseMatrix(data.stiffness.selfadjointView<Eigen::Upper>()));
}

struct Case {
  const char* name;
  std::shared_ptr<const Material> material;
  VolumetricFormulation formulation;
};

std::vector<Case> allCases() {
  return {{"mooney-rivlin/element", diskMaterial(), VolumetricFormulation::kElement},
          {"mooney-rivlin/nodal", diskMaterial(), VolumetricFormulation::kNodal},
          {"mooney-rivlin-log/nodal",
           std::make_shared<MooneyRivlinMaterial>(1e5, 3e4, VolumetricEnergy(VolumetricLaw::kLogarithmic, 5e6)),
           VolumetricFormulation::kNodal},
          {"neo-hookean/element", std::make_shared<NeoHookeanMaterial>(2.7e6, 0.45), VolumetricFormulation::kElement},
          {"linear/element", std::make_shared<LinearElasticMaterial>(2.7e6, 0.3), VolumetricFormulation::kElement}};
}

TEST(FemAssembly, ForceAndStiffnessMatchFiniteDifferencesOfTheEnergy) {
  const int checks_before = test::derivativeChecksRun();
  int cases = 0;
  for (const Case& c : allCases()) {
    FemModelOptions options;
    options.volumetric = c.formulation;
    const FemModel model(smallBlock(), c.material, options, "test block");
    const Eigen::VectorXd x = perturbed(model, 7, 0.2e-3);
    FemData data(model);
    calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
    ASSERT_EQ(data.first_invalid_element, -1) << c.name;
    FemData probe(model);
    const auto energy = [&](const Eigen::VectorXd& q) {
      calcFemState(model, q, AssemblyOutput::kEnergy, &probe);
      return probe.strain_energy;
    };
    const auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
      calcFemState(model, q, AssemblyOutput::kForce, &probe);
      return probe.internal_force;
    };
    EXPECT_LT(test::relativeError(data.internal_force, -test::calcNumericalGradient(energy, x, 1e-8)), 1e-6) << c.name;
    EXPECT_LT(test::relativeError(denseStiffness(data), -test::calcNumericalJacobian(force, x, 1e-8)), 1e-6) << c.name;
    ++cases;
  }
  EXPECT_EQ(cases, 5);
  EXPECT_EQ(test::derivativeChecksRun() - checks_before, 2 * cases);
}

TEST(FemAssembly, RigidMotionGivesNoForceAndNoEnergy) {
  for (const Case& c : allCases()) {
    if (std::string(c.name).rfind("linear", 0) == 0) continue;  // small strain is not objective
    FemModelOptions options;
    options.volumetric = c.formulation;
    const FemModel model(smallBlock(), c.material, options, "test block");
    const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(0.3, -1.0, 2.0);
    const Eigen::Matrix3Xd moved = (R * model.getRestMesh().nodes).colwise() + t;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(moved.data(), moved.size());
    FemData data(model);
    calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
    const double force_scale = c.material->getShearModulus() * 1e-6;  // μ·(1 mm)², a typical force
    EXPECT_LT(data.internal_force.norm(), 1e-9 * force_scale) << c.name;
    EXPECT_LT(std::abs(data.strain_energy), 1e-9 * force_scale * 1e-3) << c.name;
    // The stiffness annihilates the rigid translations.
    const Eigen::MatrixXd K = denseStiffness(data);
    for (int i = 0; i < 3; ++i) {
      Eigen::VectorXd translation = Eigen::VectorXd::Zero(x.size());
      for (int n = 0; n < model.numNodes(); ++n) translation[3 * n + i] = 1;
      EXPECT_LT((K * translation).norm(), 1e-9 * K.norm()) << c.name;
    }
  }
}

TEST(FemAssembly, ResultsAreBitwiseIdenticalForAnyThreadCount) {
  for (VolumetricFormulation formulation : {VolumetricFormulation::kElement, VolumetricFormulation::kNodal}) {
    FemModelOptions one, two;
    one.num_threads = 1;
    two.num_threads = 2;
    one.volumetric = two.volumetric = formulation;
    // Large enough (2880 tets) that the two-thread model really runs in parallel.
    const FemModel serial(smallBlock(10, 8, 6), diskMaterial(), one, "block");
    const FemModel parallel(smallBlock(10, 8, 6), diskMaterial(), two, "block");
    ASSERT_FALSE(serial.getAssemblySchedule().parts[0].empty());
    ASSERT_FALSE(serial.getAssemblySchedule().parts[1].empty());
    const Eigen::VectorXd x = perturbed(serial, 3, 0.05e-3);
    FemData a(serial), b(parallel);
    calcFemState(serial, x, AssemblyOutput::kForceAndStiffness, &a);
    calcFemState(parallel, x, AssemblyOutput::kForceAndStiffness, &b);
#ifdef JAWSIM_HAVE_OPENMP
    ASSERT_EQ(b.threads_used, 2) << "the comparison is only meaningful if two threads really ran";
#else
    GTEST_SKIP() << "built without OpenMP: assembly is serial";
#endif
    EXPECT_EQ(a.threads_used, 1);
    ASSERT_EQ(a.stiffness.nonZeros(), b.stiffness.nonZeros());
    EXPECT_EQ(0, std::memcmp(a.stiffness.valuePtr(), b.stiffness.valuePtr(), sizeof(double) * a.stiffness.nonZeros()));
    EXPECT_EQ(0, std::memcmp(a.internal_force.data(), b.internal_force.data(), sizeof(double) * a.internal_force.size()));
    EXPECT_EQ(a.strain_energy, b.strain_energy);
  }
}

TEST(FemModel, FindUpperEntryGivesEachPatternEntrysValuePosition) {
  const FemModel model(smallBlock(), diskMaterial(), {}, "block");
  const SparseMatrix& pattern = model.getStiffnessPattern();
  int checked = 0;
  for (int col = 0; col < pattern.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(pattern, col); it; ++it) {
      const int k = findUpperEntry(pattern, static_cast<int>(it.row()), col);
      EXPECT_EQ(pattern.innerIndexPtr()[k], it.row());
      EXPECT_GE(k, pattern.outerIndexPtr()[col]);
      EXPECT_LT(k, pattern.outerIndexPtr()[col + 1]);
      ++checked;
    }
  }
  EXPECT_EQ(checked, pattern.nonZeros());
  // Nodes 0 and the last share no element: not in the pattern, which is an internal error.
  EXPECT_THROW(findUpperEntry(pattern, 0, model.numDofs() - 1), std::exception);
}

TEST(FemAssembly, ScheduleCoversEveryElementOnceAndItsPartsShareNoNode) {
  const FemModel model(smallBlock(10, 8, 6), diskMaterial(), {}, "block");
  const auto& schedule = model.getAssemblySchedule();
  std::vector<int> seen_elements(model.numElements(), 0);
  std::vector<int> node_part(model.numNodes(), -1);
  for (int part = 0; part < 2; ++part) {
    for (int e : schedule.parts[part]) {
      ++seen_elements[e];
      for (int a = 0; a < 4; ++a) {
        int& owner = node_part[model.getRestMesh().tets(a, e)];
        EXPECT_TRUE(owner == -1 || owner == part) << "element " << e << " shares a node with the other part";
        owner = part;
      }
    }
  }
  for (int e : schedule.separator) ++seen_elements[e];
  for (int count : seen_elements) EXPECT_EQ(count, 1);
  // The split is balanced and the separator is a thin layer.
  const double n0 = static_cast<double>(schedule.parts[0].size()), n1 = static_cast<double>(schedule.parts[1].size());
  EXPECT_LT(std::abs(n0 - n1), 0.2 * (n0 + n1));
  EXPECT_LT(static_cast<double>(schedule.separator.size()), 0.25 * model.numElements());
}

TEST(FemAssembly, LinearFieldPatchTestIsExactForEveryMaterialAndFormulation) {
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 1.04, 0.02, -0.01, 0.0, 0.97, 0.03, 0.01, -0.02, 1.02).finished();
  const Eigen::Vector3d b(1e-4, -2e-4, 3e-4);
  for (const Case& c : allCases()) {
    FemModelOptions options;
    options.volumetric = c.formulation;
    const FemModel model(smallBlock(3, 3, 3), c.material, options, "patch");
    const Eigen::Matrix3Xd& X = model.getRestMesh().nodes;
    const Eigen::Vector3d lo = X.rowwise().minCoeff(), hi = X.rowwise().maxCoeff();
    StaticLoad load;
    int interior = 0;
    for (int n = 0; n < model.numNodes(); ++n) {
      const bool boundary = ((X.col(n) - lo).array().abs() < 1e-12).any() || ((X.col(n) - hi).array().abs() < 1e-12).any();
      if (!boundary) {
        ++interior;
        continue;
      }
      const Eigen::Vector3d target = A * X.col(n) + b;
      for (int i = 0; i < 3; ++i) {
        load.fixed_dofs.push_back(3 * n + i);
        load.fixed_positions_m.push_back(target[i]);
      }
    }
    ASSERT_EQ(interior, 8);
    Eigen::VectorXd x = model.getRestPositions();
    NewtonOptions tight;
    tight.force_tolerance = 1e-14;
    tight.displacement_tolerance = 1e-15;
    const NewtonReport report = solveStaticEquilibrium(model, load, tight, &x);
    ASSERT_TRUE(report.converged) << c.name << ": " << report.failure;
    for (int n = 0; n < model.numNodes(); ++n) {
      // Exact up to round-off: 1e-12 of the 4 mm block.
      EXPECT_LT((x.segment<3>(3 * n) - (A * X.col(n) + b)).norm(), 4e-15) << c.name << " node " << n;
    }
    // Constant strain: every element carries the same stress.
    const auto sigma = calcElementCauchyStress(model, x);
    for (const auto& s : sigma) EXPECT_LT((s - sigma[0]).norm(), 1e-6 * sigma[0].norm()) << c.name;
  }
}

TEST(FemAssembly, BadInputIsReportedWithTheElement) {
  TetMesh mesh = smallBlock();
  std::swap(mesh.tets(1, 5), mesh.tets(2, 5));
  try {
    FemModel model(mesh, diskMaterial(), {}, "disk.vtu");
    FAIL() << "an inverted tet was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disk.vtu: tet 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  }
  FemModelOptions nodal;
  nodal.volumetric = VolumetricFormulation::kNodal;
  EXPECT_THROW(FemModel(smallBlock(), std::make_shared<NeoHookeanMaterial>(1e6, 0.3), nodal, "m"), InputError);
  FemModelOptions bad_density;
  bad_density.density_kg_per_m3 = -1;
  EXPECT_THROW(FemModel(smallBlock(), diskMaterial(), bad_density, "m"), InputError);
  TetMesh out_of_range = smallBlock();
  out_of_range.tets(0, 0) = 10000;
  EXPECT_THROW(FemModel(out_of_range, diskMaterial(), {}, "m"), InputError);
}

TEST(FemAssembly, InvertedElementIsFlaggedNotHidden) {
  const FemModel model(smallBlock(), diskMaterial(), {}, "block");
  Eigen::VectorXd x = model.getRestPositions();
  // Push one node of tet 0 through its opposite face.
  const int node = model.getRestMesh().tets(0, 0);
  const Eigen::Vector3d centroid = (model.getRestMesh().nodes.col(model.getRestMesh().tets(1, 0)) +
                                    model.getRestMesh().nodes.col(model.getRestMesh().tets(2, 0)) +
                                    model.getRestMesh().nodes.col(model.getRestMesh().tets(3, 0))) / 3;
  x.segment<3>(3 * node) += 2.5 * (centroid - x.segment<3>(3 * node));
  FemData data(model);
  calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
  EXPECT_GE(data.first_invalid_element, 0);
  EXPECT_LE(data.element_J[data.first_invalid_element], 0);
}

}  // namespace
}  // namespace jawsim::fem
