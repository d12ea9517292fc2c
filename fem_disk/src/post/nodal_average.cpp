#include "jawsim/fem_disk/post/nodal_average.h"

#include <cmath>
#include <string>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

Eigen::MatrixXd averageElementComponentsToNodes(const TetMesh& mesh, const Eigen::MatrixXd& element_values,
                                                const Eigen::VectorXd& element_weights) {
  const char* where = "averageElementsToNodes";
  const int tet_count = mesh.numTets();
  const int node_count = mesh.numNodes();
  JAWSIM_THROW_UNLESS(element_values.cols() == tet_count, where,
                      "element_values has " + std::to_string(element_values.cols()) +
                          " columns (elements) but the mesh has " + std::to_string(tet_count) + " tets",
                      "pass one value (column) per tet");
  JAWSIM_THROW_UNLESS(element_weights.size() == tet_count, where,
                      "element_weights has " + std::to_string(element_weights.size()) +
                          " entries but the mesh has " + std::to_string(tet_count) + " tets",
                      "pass one weight per tet (e.g. the rest volumes)");

  Eigen::MatrixXd weighted_sum = Eigen::MatrixXd::Zero(element_values.rows(), node_count);
  Eigen::VectorXd weight_sum = Eigen::VectorXd::Zero(node_count);
  for (int e = 0; e < tet_count; ++e) {
    // Built only on failure: this loop runs over every tet of every output frame.
    auto element = [&]() { return std::string(where) + ": tet " + std::to_string(e); };
    const double weight = element_weights[e];
    JAWSIM_THROW_UNLESS(std::isfinite(weight) && weight >= 0.0, element(),
                        "its weight " + std::to_string(weight) + " is negative or not finite",
                        "pass finite weights ≥ 0 (e.g. the rest volumes)");
    JAWSIM_THROW_UNLESS(element_values.col(e).allFinite(), element(), "its value is not finite",
                        "check the element: its stress has diverged or it has inverted");
    for (int k = 0; k < 4; ++k) {
      const int n = mesh.tets(k, e);
      JAWSIM_THROW_UNLESS(n >= 0 && n < node_count, element(),
                          "refers to node " + std::to_string(n) + " but the mesh has " +
                              std::to_string(node_count) + " nodes",
                          "use 0-based node indices below the node count");
      weighted_sum.col(n) += weight * element_values.col(e);
      weight_sum[n] += weight;
    }
  }
  for (int n = 0; n < node_count; ++n) {
    if (weight_sum[n] > 0.0) weighted_sum.col(n) /= weight_sum[n];
  }
  return weighted_sum;
}

std::vector<Eigen::Matrix3d> averageStressesToNodes(const TetMesh& mesh,
                                                    const std::vector<Eigen::Matrix3d>& element_stresses) {
  // The six components xx yy zz xy yz zx of the symmetric parts.
  Eigen::MatrixXd components(6, static_cast<Eigen::Index>(element_stresses.size()));
  for (size_t e = 0; e < element_stresses.size(); ++e) {
    const Eigen::Matrix3d s = 0.5 * (element_stresses[e] + element_stresses[e].transpose());
    components.col(static_cast<Eigen::Index>(e)) << s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(1, 2), s(2, 0);
  }
  const Eigen::MatrixXd nodal =
      averageElementComponentsToNodes(mesh, components, Eigen::VectorXd::Ones(components.cols()));
  std::vector<Eigen::Matrix3d> stresses(static_cast<size_t>(mesh.numNodes()));
  for (int n = 0; n < mesh.numNodes(); ++n) {
    const auto c = nodal.col(n);
    stresses[n] << c[0], c[3], c[5], c[3], c[1], c[4], c[5], c[4], c[2];
  }
  return stresses;
}

Eigen::VectorXd averageElementsToNodes(const TetMesh& mesh, const Eigen::VectorXd& element_values,
                                       const Eigen::VectorXd& element_weights) {
  const Eigen::MatrixXd row = element_values.transpose();
  return averageElementComponentsToNodes(mesh, row, element_weights).row(0).transpose();
}

}  // namespace jawsim::fem
