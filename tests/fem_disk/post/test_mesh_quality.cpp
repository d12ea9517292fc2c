// Tet quality on hand-built tets with values worked out by hand, and the mesh statistics.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/post/mesh_quality.h"

namespace jawsim::fem {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Regular tet with edge 2√2, positively oriented: volume (2√2)³ / (6√2) = 8/3.
const Eigen::Vector3d kRegular[4] = {{1, 1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, 1}};

TetQuality calcQuality(const Eigen::Vector3d (&x)[4]) { return calcTetQuality(x[0], x[1], x[2], x[3]); }

TEST(MeshQuality, RegularTetHasRatioRootSixOverFourAndAllDihedralsAcosOneThird) {
  const TetQuality q = calcQuality(kRegular);
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(6.0) / 4.0, 1e-14);
  EXPECT_NEAR(q.min_dihedral_deg, std::acos(1.0 / 3.0) * kDegrees, 1e-12);
  EXPECT_NEAR(q.max_dihedral_deg, 70.52877936550931, 1e-12);
  EXPECT_NEAR(q.volume, 8.0 / 3.0, 1e-14);
  // The same tet inverted: same shape measures, negative volume.
  const TetQuality inverted = calcTetQuality(kRegular[1], kRegular[0], kRegular[2], kRegular[3]);
  EXPECT_NEAR(inverted.radius_edge_ratio, q.radius_edge_ratio, 1e-14);
  EXPECT_NEAR(inverted.max_dihedral_deg, q.max_dihedral_deg, 1e-12);
  EXPECT_NEAR(inverted.volume, -8.0 / 3.0, 1e-14);
}

TEST(MeshQuality, RightCornerTetByHand) {
  // (0, e1, e2, e3): circumcentre (½, ½, ½), so R = √3/2; shortest edges 1 → ratio √3/2.
  // Dihedrals: 90° at the three axis edges (coordinate planes meet), acos(1/√3) = 54.7356° at
  // the three edges of the slanted face (its normal (1,1,1)/√3 against an axis normal).
  const TetQuality q = calcTetQuality({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(q.max_dihedral_deg, 90.0, 1e-12);
  EXPECT_NEAR(q.min_dihedral_deg, std::acos(1.0 / std::sqrt(3.0)) * kDegrees, 1e-12);
  EXPECT_NEAR(q.min_dihedral_deg, 54.73561031724535, 1e-12);
  EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-16);
}

TEST(MeshQuality, CapHasALargeRatioAndExtremeAngles) {
  // Unit equilateral base (circumradius r = 1/√3, inradius r/2) and the apex ε above its centre.
  // Circumsphere: R = (r² + ε²) / (2ε); shortest edge: apex to a base corner, √(r² + ε²).
  // Smallest dihedral at the base edges: atan(ε / (r/2)).
  const double epsilon = 0.01, r = 1.0 / std::sqrt(3.0);
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0) / 2.0, 0);
  const Eigen::Vector3d apex = (a + b + c) / 3.0 + Eigen::Vector3d(0, 0, epsilon);
  const TetQuality q = calcTetQuality(a, b, c, apex);
  EXPECT_NEAR(q.radius_edge_ratio, (r * r + epsilon * epsilon) / (2 * epsilon) / std::sqrt(r * r + epsilon * epsilon),
              1e-10);
  EXPECT_GT(q.radius_edge_ratio, 25.0);
  EXPECT_NEAR(q.min_dihedral_deg, std::atan(epsilon / (r / 2.0)) * kDegrees, 1e-10);
  EXPECT_GT(q.max_dihedral_deg, 170.0);
}

// Dihedral angle at edge (i, j) from the projections of the two other vertices onto the plane
// normal to the edge (a different construction from the library's cross products).
double calcDihedralByProjection(const Eigen::Vector3d& i, const Eigen::Vector3d& j, const Eigen::Vector3d& k,
                                const Eigen::Vector3d& l) {
  const Eigen::Vector3d e = (j - i).normalized();
  const Eigen::Vector3d pk = (k - i) - (k - i).dot(e) * e;
  const Eigen::Vector3d pl = (l - i) - (l - i).dot(e) * e;
  return std::acos(pk.dot(pl) / (pk.norm() * pl.norm())) * kDegrees;
}

TEST(MeshQuality, SliverHasExtremeAnglesButAModestRatio) {
  // Two diagonals of the unit square, one lifted by h: the four points lie near one circle.
  // Circumcentre (½, ½, h/2): R = √(½ + h²/4); shortest edge √(1 + h²). As h → 0 the ratio
  // tends to 1/√2 ≈ 0.707 although the tet is flat — why the dihedral angles are reported too.
  // The largest dihedral is at the diagonals (a, b) and (c, d): the projections of c and d
  // normal to ab are (½, −½, h) and (−½, ½, h), so cos θ = (h² − ½) / (h² + ½). The four other
  // edges share the smallest angle by symmetry.
  const double h = 0.02;
  const Eigen::Vector3d a(0, 0, 0), b(1, 1, 0), c(1, 0, h), d(0, 1, h);
  const TetQuality q = calcTetQuality(a, b, c, d);
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(0.5 + h * h / 4) / std::sqrt(1 + h * h), 1e-12);
  EXPECT_LT(q.radius_edge_ratio, 0.75);
  EXPECT_NEAR(q.max_dihedral_deg, std::acos((h * h - 0.5) / (h * h + 0.5)) * kDegrees, 1e-9);
  EXPECT_NEAR(q.min_dihedral_deg, calcDihedralByProjection(a, c, b, d), 1e-9);
  EXPECT_GT(q.max_dihedral_deg, 176.0);
  EXPECT_LT(q.min_dihedral_deg, 3.0);
  EXPECT_GT(std::abs(q.volume), 0.0);
}

TEST(MeshQuality, FlatAndCollapsedTetsGiveAnInfiniteRatioNotACrash) {
  const TetQuality flat = calcTetQuality({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});
  EXPECT_TRUE(std::isinf(flat.radius_edge_ratio));
  EXPECT_EQ(flat.volume, 0.0);
  EXPECT_NEAR(flat.max_dihedral_deg, 180.0, 1e-12);
  const Eigen::Vector3d p(1, 2, 3);
  const TetQuality collapsed = calcTetQuality(p, p, p, p);
  EXPECT_TRUE(std::isinf(collapsed.radius_edge_ratio));
  EXPECT_FALSE(std::isnan(collapsed.min_dihedral_deg));
  EXPECT_THROW(calcTetQuality(p, p, p, Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())), InputError);
}

TEST(MeshQuality, MeshStatisticsAggregateTheTets) {
  // Tets: the regular one (nodes 0-3), the unit corner (4-7), the corner scaled by 2 (8-11)
  // and an inverted copy of the unit corner.
  TetMesh mesh;
  mesh.nodes.resize(3, 12);
  for (int k = 0; k < 4; ++k) mesh.nodes.col(k) = kRegular[k];
  const Eigen::Vector3d corner[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 4; ++k) {
    mesh.nodes.col(4 + k) = corner[k] + Eigen::Vector3d(5, 0, 0);
    mesh.nodes.col(8 + k) = 2 * corner[k] + Eigen::Vector3d(0, 5, 0);
  }
  mesh.tets.resize(4, 4);
  mesh.tets.col(0) << 0, 1, 2, 3;
  mesh.tets.col(1) << 4, 5, 6, 7;
  mesh.tets.col(2) << 8, 9, 10, 11;
  mesh.tets.col(3) << 5, 4, 6, 7;
  const MeshQualityReport report = calcMeshQuality(mesh);
  const double regular_ratio = std::sqrt(6.0) / 4.0, corner_ratio = std::sqrt(3.0) / 2.0;
  const double regular_angle = std::acos(1.0 / 3.0) * kDegrees;
  const double corner_min = std::acos(1.0 / std::sqrt(3.0)) * kDegrees;
  EXPECT_EQ(report.tets, 4);
  EXPECT_NEAR(report.radius_edge_ratio.min, regular_ratio, 1e-14);
  EXPECT_NEAR(report.radius_edge_ratio.max, corner_ratio, 1e-14);
  EXPECT_NEAR(report.radius_edge_ratio.mean, (regular_ratio + 3 * corner_ratio) / 4, 1e-14);
  EXPECT_NEAR(report.min_dihedral_deg.min, corner_min, 1e-12);
  EXPECT_NEAR(report.min_dihedral_deg.max, regular_angle, 1e-12);
  EXPECT_NEAR(report.min_dihedral_deg.mean, (regular_angle + 3 * corner_min) / 4, 1e-12);
  EXPECT_NEAR(report.max_dihedral_deg.min, regular_angle, 1e-12);
  EXPECT_NEAR(report.max_dihedral_deg.max, 90.0, 1e-12);
  EXPECT_NEAR(report.max_dihedral_deg.mean, (regular_angle + 3 * 90.0) / 4, 1e-12);
  EXPECT_NEAR(report.volume, 8.0 / 3.0 + 1.0 / 6.0 + 8.0 / 6.0 - 1.0 / 6.0, 1e-14);
  EXPECT_EQ(report.non_positive_volume_tets, 1);

  const Eigen::VectorXd volumes = calcTetVolumes(mesh);
  ASSERT_EQ(volumes.size(), 4);
  EXPECT_NEAR(volumes[2], 8.0 / 6.0, 1e-14);
  EXPECT_NEAR(volumes[3], -1.0 / 6.0, 1e-15);
}

TEST(MeshQuality, BadMeshesAreInputErrors) {
  EXPECT_THROW(calcMeshQuality(TetMesh{}), InputError);
  TetMesh mesh;
  mesh.nodes = Eigen::Matrix3Xd::Identity(3, 4);
  mesh.tets = Eigen::Matrix4Xi(4, 1);
  mesh.tets << 0, 1, 2, 4;
  EXPECT_THROW(calcMeshQuality(mesh), InputError);
  EXPECT_THROW(calcTetVolumes(mesh), InputError);
  mesh.tets << 0, 1, 2, 3;
  mesh.nodes(0, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    calcMeshQuality(mesh);
    ADD_FAILURE() << "a NaN node was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("tet 0, node 2"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace jawsim::fem
