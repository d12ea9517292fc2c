// Scaling and rigid transforms: positions, invariants, refused arguments.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"

namespace jawsim::fem {
namespace {

TEST(MeshTransform, ScaleMultipliesPositionsAndVolumes) {
  TriMesh cube = test::makeUnitCubeSurface();
  scaleInPlace(cube, 1e-3);  // mm → m
  EXPECT_NEAR(calcSignedVolume(cube), 1e-9, 1e-24);
  EXPECT_EQ(cube.vertices.col(7), Eigen::Vector3d::Constant(1e-3));
  TetMesh box = makeBoxTetMesh({0, 0, 0}, {1, 2, 3}, {1, 1, 1});
  scaleInPlace(box, 2.0);
  EXPECT_NEAR(calcTetMeshVolume(box), 48.0, 1e-12);
}

TEST(MeshTransform, RotationAndTranslationKeepVolumeAndOrientation) {
  // The jaw data's file → world rotation (README of fem_jaw): axis-angle, −9.54211°.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(-9.54211 * M_PI / 180,
                        Eigen::Vector3d(0.975111, -0.20221, 0.0909384).normalized())
          .toRotationMatrix();
  const Eigen::Vector3d t(0, 7, -7);
  TriMesh cube = test::makeUnitCubeSurface();
  const TriMesh original = cube;
  transformInPlace(cube, R, t);
  for (int v = 0; v < 8; ++v) {
    EXPECT_TRUE(cube.vertices.col(v).isApprox(R * original.vertices.col(v) + t, 1e-15));
  }
  EXPECT_NEAR(calcSignedVolume(cube), 1.0, 1e-13);
  EXPECT_EQ(cube.triangles, original.triangles);
  TetMesh box = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  transformInPlace(box, R, t);
  requireValidTets(box, "rotated box");
  EXPECT_NEAR(calcTetMeshVolume(box), 1.0, 1e-13);
}

TEST(MeshTransform, NonRotationsAndBadFactorsAreRefused) {
  TriMesh cube = test::makeUnitCubeSurface();
  test::expectInputError([&] { scaleInPlace(cube, -1); }, {"scaleInPlace", "not positive"});
  TetMesh box = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  test::expectInputError([&] { scaleInPlace(box, 0); }, {"scaleInPlace"});
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
  test::expectInputError([&] { transformInPlace(cube, mirror, Eigen::Vector3d::Zero()); },
                         {"transformInPlace", "not a proper rotation", "det R = -1"});
  test::expectInputError(
      [&] { transformInPlace(box, 2 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()); },
      {"not a proper rotation"});
  test::expectInputError(
      [&] { transformInPlace(box, Eigen::Matrix3d::Identity(), Eigen::Vector3d(NAN, 0, 0)); },
      {"not finite"});
  EXPECT_EQ(cube.vertices, test::makeUnitCubeSurface().vertices);  // untouched by refusals
}

}  // namespace
}  // namespace jawsim::fem
