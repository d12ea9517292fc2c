// Element-to-node averaging: constant fields stay constant; weights act as worked out by hand.

#include <gtest/gtest.h>

#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/post/mesh_quality.h"
#include "jawsim/fem_disk/post/nodal_average.h"

namespace jawsim::fem {
namespace {

// Two tets sharing the face (0, 1, 2): apex 3 above, apex 4 (farther) below; node 5 unused.
TetMesh makeTwoTets() {
  TetMesh mesh;
  mesh.nodes.resize(3, 6);
  mesh.nodes.col(0) << 0, 0, 0;
  mesh.nodes.col(1) << 1, 0, 0;
  mesh.nodes.col(2) << 0, 1, 0;
  mesh.nodes.col(3) << 0, 0, 1;
  mesh.nodes.col(4) << 0, 0, -3;
  mesh.nodes.col(5) << 9, 9, 9;
  mesh.tets.resize(4, 2);
  mesh.tets.col(0) << 0, 1, 2, 3;
  mesh.tets.col(1) << 0, 2, 1, 4;
  return mesh;
}

TEST(NodalAverage, ConstantFieldStaysConstantAtUsedNodes) {
  const TetMesh mesh = makeTwoTets();
  const Eigen::VectorXd volumes = calcTetVolumes(mesh);
  ASSERT_GT(volumes.minCoeff(), 0.0);
  const Eigen::VectorXd nodal = averageElementsToNodes(mesh, Eigen::VectorXd::Constant(2, 4.5), volumes);
  ASSERT_EQ(nodal.size(), 6);
  for (int n = 0; n < 5; ++n) EXPECT_NEAR(nodal[n], 4.5, 1e-15) << "node " << n;
  EXPECT_EQ(nodal[5], 0.0);  // no element: 0 by definition
}

TEST(NodalAverage, VolumeWeightingByHand) {
  // Volumes 1/6 and 3/6; values 1 and 5. Shared nodes 0, 1, 2: (1·1/6 + 5·3/6) / (4/6) = 4.
  // Node 3 only sees tet 0 (value 1), node 4 only tet 1 (value 5).
  const TetMesh mesh = makeTwoTets();
  const Eigen::VectorXd volumes = calcTetVolumes(mesh);
  EXPECT_NEAR(volumes[0], 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(volumes[1], 3.0 / 6.0, 1e-15);
  const Eigen::VectorXd nodal = averageElementsToNodes(mesh, Eigen::Vector2d(1.0, 5.0), volumes);
  for (int n = 0; n < 3; ++n) EXPECT_NEAR(nodal[n], 4.0, 1e-15) << "node " << n;
  EXPECT_NEAR(nodal[3], 1.0, 1e-15);
  EXPECT_NEAR(nodal[4], 5.0, 1e-15);
  // Equal weights give the plain mean 3 at the shared nodes; zero weight on tet 1 ignores it.
  EXPECT_NEAR(averageElementsToNodes(mesh, Eigen::Vector2d(1.0, 5.0), Eigen::Vector2d(1.0, 1.0))[0], 3.0, 1e-15);
  const Eigen::VectorXd ignore_second = averageElementsToNodes(mesh, Eigen::Vector2d(1.0, 5.0), Eigen::Vector2d(2.0, 0.0));
  EXPECT_NEAR(ignore_second[0], 1.0, 1e-15);
  EXPECT_EQ(ignore_second[4], 0.0);  // all its weights are 0
}

// ArtiSynth's nodal stress: the plain mean of the tets' symmetric stresses, whatever their volumes.
TEST(NodalAverage, StressesAverageAsArtiSynthsNodesDo) {
  const TetMesh mesh = makeTwoTets();
  Eigen::Matrix3d first, second;
  first << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  second << -3, 0, 1, 4, 2, 0, -1, 0, 8;  // unsymmetric: its symmetric part counts
  const Eigen::Matrix3d second_symmetric = 0.5 * (second + second.transpose());
  const std::vector<Eigen::Matrix3d> nodal = averageStressesToNodes(mesh, {first, second});
  ASSERT_EQ(nodal.size(), 6u);
  for (int n = 0; n < 3; ++n) EXPECT_LT((nodal[n] - 0.5 * (first + second_symmetric)).norm(), 1e-15) << n;
  EXPECT_LT((nodal[3] - first).norm(), 1e-15);
  EXPECT_LT((nodal[4] - second_symmetric).norm(), 1e-15);
  EXPECT_EQ(nodal[5], Eigen::Matrix3d::Zero());
}

TEST(NodalAverage, MultiComponentFieldsAverageEachRow) {
  const TetMesh mesh = makeTwoTets();
  Eigen::MatrixXd values(3, 2);
  values << 1, 5,   //
      -2, 2,        //
      10, 10;
  const Eigen::MatrixXd nodal = averageElementComponentsToNodes(mesh, values, calcTetVolumes(mesh));
  ASSERT_EQ(nodal.rows(), 3);
  ASSERT_EQ(nodal.cols(), 6);
  EXPECT_NEAR(nodal(0, 1), 4.0, 1e-15);
  EXPECT_NEAR(nodal(1, 1), (-2.0 / 6 + 2.0 * 3 / 6) / (4.0 / 6), 1e-15);
  EXPECT_NEAR(nodal(2, 2), 10.0, 1e-15);
  EXPECT_NEAR(nodal(1, 4), 2.0, 1e-15);
}

TEST(NodalAverage, BadInputIsAnInputError) {
  const TetMesh mesh = makeTwoTets();
  const Eigen::Vector2d ones(1, 1);
  EXPECT_THROW(averageElementsToNodes(mesh, Eigen::Vector3d(1, 2, 3), ones), InputError);
  EXPECT_THROW(averageElementsToNodes(mesh, ones, Eigen::Vector3d(1, 2, 3)), InputError);
  EXPECT_THROW(averageElementsToNodes(mesh, ones, Eigen::Vector2d(1, -1)), InputError);
  EXPECT_THROW(averageElementsToNodes(mesh, Eigen::Vector2d(1, std::numeric_limits<double>::quiet_NaN()), ones),
               InputError);
  TetMesh bad = mesh;
  bad.tets(3, 1) = 6;
  EXPECT_THROW(averageElementsToNodes(bad, ones, ones), InputError);
}

}  // namespace
}  // namespace jawsim::fem
