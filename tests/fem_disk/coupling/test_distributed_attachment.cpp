// DistributedAttachment: the carried point and its velocity are the weighted node averages, the
// force distribution is the transpose of the position map (virtual work), bad input is named,
// and the lineage's weights reproduce the anterior_left particle of model.yaml on the real left
// disk (skipped without ../shared).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/coupling/distributed_attachment.h"
#include "jawsim/fem_disk/io/mesh_files.h"

namespace jawsim::fem {
namespace {

Eigen::VectorXd randomVector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

TEST(DistributedAttachment, PointVelocityAndForceAreTheWeightedMaps) {
  const int num_mesh_nodes = 10;
  const DistributedAttachment att({7, 2, 5}, {0.5, 0.3, 0.2}, num_mesh_nodes, "test");
  const Eigen::VectorXd x = randomVector(3 * num_mesh_nodes, 1);
  const Eigen::VectorXd v = randomVector(3 * num_mesh_nodes, 2);
  const Eigen::Vector3d expected = 0.5 * x.segment<3>(21) + 0.3 * x.segment<3>(6) + 0.2 * x.segment<3>(15);
  EXPECT_LT((att.calcPosition(x) - expected).norm(), 1e-15);
  EXPECT_LT((att.calcVelocity(v) - (0.5 * v.segment<3>(21) + 0.3 * v.segment<3>(6) + 0.2 * v.segment<3>(15))).norm(),
            1e-15);
  // Virtual work: f·δP = Σ f_i·δx_i for any δx.
  const Eigen::Vector3d f(1.5, -2.0, 0.25);
  Eigen::VectorXd node_forces = Eigen::VectorXd::Zero(3 * num_mesh_nodes);
  att.addForceToNodes(f, node_forces);
  EXPECT_NEAR(node_forces.segment<3>(21).x(), 0.75, 1e-15);
  const Eigen::VectorXd dx = randomVector(3 * num_mesh_nodes, 3);
  EXPECT_NEAR(f.dot(att.calcPosition(dx)), node_forces.dot(dx), 1e-14);
  EXPECT_NEAR((node_forces.reshaped(3, num_mesh_nodes).rowwise().sum() - f).norm(), 0, 1e-15);
  // gather picks the attachment's nodes in order.
  const Eigen::VectorXd local = att.gather(x);
  ASSERT_EQ(local.size(), 9);
  EXPECT_EQ(local.segment<3>(3), x.segment<3>(6));
}

TEST(DistributedAttachment, WeightsAreRenormalisedAndUniformIsTheMean) {
  const DistributedAttachment att({0, 1}, {0.500004, 0.5}, 2, "test");
  EXPECT_DOUBLE_EQ(att.getWeights()[0] + att.getWeights()[1], 1.0);
  const DistributedAttachment uniform = DistributedAttachment::makeUniform({0, 1, 2, 3}, 4, "test");
  const Eigen::VectorXd x = randomVector(12, 4);
  EXPECT_LT((uniform.calcPosition(x) - x.reshaped(3, 4).rowwise().mean()).norm(), 1e-15);
}

TEST(DistributedAttachment, BadInputIsNamed) {
  const auto message = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { DistributedAttachment({0, 12}, {0.5, 0.5}, 10, "anterior_left"); })
                .find("anterior_left: node 1: index 12 is outside the disk mesh's 10 nodes"),
            std::string::npos);
  EXPECT_NE(message([] { DistributedAttachment({1, 1}, {0.5, 0.5}, 10, "a"); }).find("listed twice"), std::string::npos);
  EXPECT_NE(message([] { DistributedAttachment({1, 2}, {0.5, 0.4}, 10, "a"); }).find("sum to"), std::string::npos);
  EXPECT_NE(message([] { DistributedAttachment({}, {}, 10, "a"); }).find("no nodes"), std::string::npos);
  EXPECT_NE(message([] { DistributedAttachment({1, 2}, {1.0}, 10, "a"); }).find("weights"), std::string::npos);
  EXPECT_NE(message([] { DistributedAttachment({-1}, {1.0}, 10, "a"); }).find("outside"), std::string::npos);
}

// model.yaml ligaments.list[anterior_left]: node weights and particle_world (mm, world frame).
TEST(DistributedAttachment, ReproducesTheLineageParticleOnTheRealLeftDisk) {
  const std::string dir = std::string(JAWSIM_SHARED_DIR) + "/anatomy/fem_jaw/";
  if (!std::filesystem::exists(dir + "disc_left.obj") || !std::filesystem::exists(dir + "attachment_left_ant.txt"))
    GTEST_SKIP() << "shared anatomical data not found under " << dir;
  const std::vector<int> yaml_nodes = {1674, 1551, 1987, 534, 1845, 1094, 2504, 794, 569, 1413,
                                       1862, 1773, 1755, 1962, 2275, 513, 1675, 1585, 581, 2020};
  const std::vector<double> yaml_weights = {0.049418, 0.04704, 0.048985, 0.045955, 0.05499, 0.059762, 0.057917,
                                            0.055241, 0.052049, 0.043797, 0.022952, 0.04328, 0.047388, 0.047759,
                                            0.057766, 0.054696, 0.054884, 0.049348, 0.058414, 0.048358};
  const Eigen::Vector3d particle_world_mm(55.350088, -11.363722, -2.577965);
  // The node list of the attachment file is the one model.yaml lists.
  std::ifstream file(dir + "attachment_left_ant.txt");
  std::vector<int> file_nodes;
  for (int node; file >> node;) file_nodes.push_back(node);
  ASSERT_EQ(file_nodes, yaml_nodes);

  TriMesh disk = readSurfaceMesh(dir + "disc_left.obj");  // mm, Amira file frame
  Eigen::Matrix3d amira;  // load_transforms.amira_rotation.matrix_row_major: p_world = R p_file
  amira << 0.999319842, 0.012346942, 0.034747747, -0.017803216, 0.986729769, 0.161392094, -0.032293938,
      -0.161900943, 0.986278453;
  disk.vertices = amira * disk.vertices;
  const Eigen::VectorXd x = disk.vertices.reshaped();
  const DistributedAttachment att(file_nodes, yaml_weights, disk.numVertices(), "anterior_left");
  EXPECT_LT((att.calcPosition(x) - particle_world_mm).norm(), 1e-3);
  // The lineage re-projects its weights onto the nodes' mean: uniform weights give the same point.
  const DistributedAttachment uniform = DistributedAttachment::makeUniform(file_nodes, disk.numVertices(), "u");
  EXPECT_LT((uniform.calcPosition(x) - particle_world_mm).norm(), 1e-3);
}

}  // namespace
}  // namespace jawsim::fem
