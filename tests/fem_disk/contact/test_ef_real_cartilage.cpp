// The four real cartilage shells of ../shared/anatomy/fem_jaw: face classification (articular
// face found, areas plausible, thickness ≈ 0.4 mm), and the disks' initial penetration against
// them — an independent check of the penetration measure against the data set's README (right
// disk: 73 nodes up to 0.17 mm inside its condylar cartilage; left disk clear by 0.02–0.03 mm).
// Also prints the time of one full contact evaluation of the left disk. Skipped without the data.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"

namespace jawsim::fem {
namespace {

// The data are in mm, in "Amira" file coordinates; the load-time rotation is rigid and common to
// disks and cartilage, so relative geometry (classification, penetration) is the same in file
// coordinates, which are used here after mm → m.
std::string dataPath(const std::string& file) { return std::string(JAWSIM_SHARED_DIR) + "/anatomy/fem_jaw/" + file; }

TriMesh readMetres(const std::string& file) {
  TriMesh mesh = readObj(dataPath(file));
  scaleInPlace(mesh, 1e-3);
  return mesh;
}

Eigen::Vector3d calcCentroid(const TriMesh& mesh) { return mesh.vertices.rowwise().mean(); }

struct Pairing {
  const char* cartilage;
  const char* disk;
  int expected_inside;            // nodes with d > 0 (README / model.yaml initial_overlap_check)
  double expected_extreme_mm;     // max depth if inside > 0, else min clearance
};

class RealCartilage : public ::testing::TestWithParam<Pairing> {
 protected:
  void SetUp() override {
    for (const char* f : {GetParam().cartilage, GetParam().disk}) {
      if (!std::filesystem::exists(dataPath(f))) GTEST_SKIP() << "shared anatomical data not found at " << dataPath(f);
    }
  }
};

TEST_P(RealCartilage, FacesAreClassifiedAndTheDiskPenetrationMatchesTheReadme) {
  const TriMesh shell = readMetres(GetParam().cartilage);
  const TriMesh disk = readMetres(GetParam().disk);
  const CartilageLayer layer = CartilageLayer::fromClosedShell(shell, disk.vertices, GetParam().cartilage);
  const double total = calcSurfaceArea(shell);
  std::printf("%s: articular %.1f mm², bone side %.1f mm², rim %.1f mm² (of %.1f); 2V/A %.4f mm, median ray %.4f mm\n",
              GetParam().cartilage, layer.getArticularArea() * 1e6, layer.getBoneSideArea() * 1e6,
              layer.getRimArea() * 1e6, total * 1e6, layer.getMeasuredThickness() * 1e3, layer.getRayThickness() * 1e3);
  EXPECT_NEAR(layer.getArticularArea() / layer.getBoneSideArea(), 1.0, 0.15);
  EXPECT_LT(layer.getRimArea(), 0.1 * total);
  EXPECT_NEAR(layer.getMeasuredThickness(), 0.395e-3, 0.01e-3);
  EXPECT_NEAR(layer.getRayThickness(), 0.4e-3, 0.05e-3);

  // The disk faces the articular face: its nodes lie within a fraction of a mm of it.
  ElasticFoundationParameters parameters;  // Sagl et al. 2019
  const ElasticFoundationLaw law(parameters);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(disk.vertices.data(), disk.vertices.size());
  const double deepest = requireNoDeepPenetration(layer, law, RigidPose(), x, GetParam().disk);
  EfContactOptions options;
  options.search_distance_m = 1e-3;
  EfContactData data;
  calcEfContact(layer, law, makeEfNodeSurface(disk), RigidPose(), x, Eigen::VectorXd(), RigidTwist(), options, &data);
  double closest_outside = std::numeric_limits<double>::infinity();
  double mean_depth = 0;
  for (size_t i = 0; i < data.penetration_m.size(); ++i) {
    if (data.penetration_m[i] <= 0) closest_outside = std::min(closest_outside, -data.penetration_m[i]);
    else mean_depth += data.penetration_m[i];
  }
  if (data.num_contacts > 0) mean_depth /= data.num_contacts;
  std::printf("%s vs %s: %d nodes inside, deepest %.4f mm, mean depth %.4f mm, closest outside %.4f mm\n",
              GetParam().disk, GetParam().cartilage, data.num_contacts, deepest * 1e3, mean_depth * 1e3,
              closest_outside * 1e3);
  if (GetParam().expected_inside > 0) {
    EXPECT_NEAR(data.num_contacts, GetParam().expected_inside, 0.1 * GetParam().expected_inside);
    EXPECT_NEAR(deepest * 1e3, GetParam().expected_extreme_mm, 0.01);
    EXPECT_NEAR(mean_depth * 1e3, 0.062, 0.01);
  } else {
    // The README's clearance is the smallest disk-vertex to cartilage-vertex distance; the distance
    // to the articular surface can only be smaller (and is what the EF law sees).
    double vertex_distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < disk.numVertices(); ++i) {
      vertex_distance = std::min(vertex_distance, (shell.vertices.colwise() - disk.vertices.col(i)).colwise().norm().minCoeff());
    }
    std::printf("  smallest vertex-to-vertex distance %.4f mm (README %.3f mm)\n", vertex_distance * 1e3,
                GetParam().expected_extreme_mm);
    EXPECT_EQ(data.num_contacts, 0);
    EXPECT_NEAR(vertex_distance * 1e3, GetParam().expected_extreme_mm, 0.0015);
    EXPECT_LE(closest_outside, vertex_distance);
    EXPECT_GT(closest_outside, 0.0);
  }
  EXPECT_NEAR(data.max_penetration_m, std::max(deepest, 0.0), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(
    FemJaw, RealCartilage,
    ::testing::Values(Pairing{"cartilage_mandible_left.obj", "disc_left.obj", 0, 0.019},
                      Pairing{"cartilage_skull_left.obj", "disc_left.obj", 0, 0.028},
                      Pairing{"cartilage_mandible_right.obj", "disc_right_v2.obj", 73, 0.168},
                      Pairing{"cartilage_skull_right.obj", "disc_right_v2.obj", 0, 0.030}),
    [](const ::testing::TestParamInfo<Pairing>& param_info) {
      std::string name = param_info.param.cartilage;
      name = name.substr(10, name.size() - 14);  // "mandible_left"
      return name;
    });

double readLoadAverage() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

TEST(RealCartilageTiming, OneFullContactEvaluationOfTheLeftDisk) {
  for (const char* f : {"cartilage_mandible_left.obj", "disc_left.obj"}) {
    if (!std::filesystem::exists(dataPath(f))) GTEST_SKIP() << "shared anatomical data not found";
  }
  const TriMesh shell = readMetres("cartilage_mandible_left.obj");
  const TriMesh disk = readMetres("disc_left.obj");
  const auto build_start = std::chrono::steady_clock::now();
  const CartilageLayer layer = CartilageLayer::fromClosedShell(shell, disk.vertices, "cartilage_mandible_left.obj");
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - build_start).count();
  const ElasticFoundationLaw law{ElasticFoundationParameters()};
  const EfNodeSurface nodes = makeEfNodeSurface(disk);
  // Press the condyle 0.15 mm towards the disk so that a realistic patch is in contact.
  RigidPose pose;
  pose.translation = 0.15e-3 * (calcCentroid(disk) - calcCentroid(shell)).normalized();
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(disk.vertices.data(), disk.vertices.size());
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(x.size(), 1e-3);
  EfContactData data;
  calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), EfContactOptions(), &data);  // first (cold) call
  const int repeats = 200;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), EfContactOptions(), &data);
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / repeats;
  const int warm_queries = data.num_queries;
  // Moving: the condyle oscillates by ±0.2 mm about the pressed pose at 10 mm/s (0.01 mm per 1 ms
  // step), so culled nodes keep coming back into reach.
  const Eigen::Vector3d approach = pose.translation.normalized();
  int moving_queries = 0;
  const auto moving_start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    RigidPose moved = pose;
    const int phase = k % 80;
    moved.translation += 0.01e-3 * (phase < 40 ? phase - 20 : 60 - phase) * approach;
    calcEfContact(layer, law, nodes, moved, x, v, RigidTwist(), EfContactOptions(), &data);
    moving_queries += data.num_queries;
  }
  const double moving_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - moving_start).count() / repeats;
  calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), EfContactOptions(), &data);
  EfContactOptions cold;
  cold.warm_start = false;
  const auto cold_start = std::chrono::steady_clock::now();
  for (int k = 0; k < 20; ++k) calcEfContact(layer, law, nodes, pose, x, v, RigidTwist(), cold, &data);
  const double cold_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - cold_start).count() / 20;
  std::printf("left disk (%d nodes) vs left condylar cartilage (%d articular triangles): layer build %.0f ms; "
              "one contact evaluation (query + force + Jacobians + damping) %.0f µs warm and static, %.0f µs warm and "
              "moving (%.0f queries per evaluation), %.0f µs without hints; "
              "%d contacts, %d of the nodes queried (the rest culled by motion), %.3f N, contact area %.2f mm², "
              "peak %.2f MPa; load average %.2f\n",
              nodes.numNodes(), layer.getArticularSurface().numTriangles(), build_ms, us, moving_us,
              static_cast<double>(moving_queries) / repeats, cold_us, data.num_contacts,
              warm_queries, data.total_normal_force_n, data.contact_area_m2 * 1e6, data.max_pressure_pa * 1e-6, readLoadAverage());
  EXPECT_GT(data.num_contacts, 50);
  EXPECT_LT(data.max_penetration_m, 0.4e-3);
}

}  // namespace
}  // namespace jawsim::fem
