#include "jawsim/fem_disk/coupling/distributed_attachment.h"

#include <cmath>
#include <unordered_set>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

DistributedAttachment::DistributedAttachment(std::vector<int> nodes, std::vector<double> weights,
                                             int num_mesh_nodes, const std::string& where)
    : nodes_(std::move(nodes)), weights_(std::move(weights)), num_mesh_nodes_(num_mesh_nodes) {
  JAWSIM_THROW_UNLESS(!nodes_.empty(), where, "the attachment has no nodes", "list at least one disk node");
  JAWSIM_THROW_UNLESS(weights_.size() == nodes_.size(), where,
                      "there are " + std::to_string(nodes_.size()) + " nodes but " +
                          std::to_string(weights_.size()) + " weights",
                      "give one weight per node");
  std::unordered_set<int> seen;
  double sum = 0;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const std::string at = where + ": node " + std::to_string(k);
    const int node = nodes_[k];
    JAWSIM_THROW_UNLESS(node >= 0 && node < num_mesh_nodes, at,
                        "index " + std::to_string(node) + " is outside the disk mesh's " +
                            std::to_string(num_mesh_nodes) + " nodes",
                        "use 0-based node indices of the disk mesh (OBJ vertex order)");
    JAWSIM_THROW_UNLESS(seen.insert(node).second, at, "node " + std::to_string(node) + " is listed twice",
                        "list each node once");
    JAWSIM_THROW_UNLESS(std::isfinite(weights_[k]), at, "its weight is not finite", "give finite weights");
    sum += weights_[k];
  }
  JAWSIM_THROW_UNLESS(std::abs(sum - 1.0) <= 1e-4, where,
                      "the weights sum to " + std::to_string(sum) + ", not 1",
                      "normalise the weights so that they sum to 1");
  for (double& w : weights_) w /= sum;
}

DistributedAttachment DistributedAttachment::makeUniform(std::vector<int> nodes, int num_mesh_nodes,
                                                         const std::string& where) {
  const size_t n = nodes.size();
  std::vector<double> weights(n, n > 0 ? 1.0 / static_cast<double>(n) : 0.0);
  return DistributedAttachment(std::move(nodes), std::move(weights), num_mesh_nodes, where);
}

Eigen::Vector3d DistributedAttachment::calcPosition(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  JAWSIM_ASSERT(x.size() == 3 * num_mesh_nodes_);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < nodes_.size(); ++k) p += weights_[k] * x.segment<3>(3 * nodes_[k]);
  return p;
}

Eigen::Vector3d DistributedAttachment::calcVelocity(const Eigen::Ref<const Eigen::VectorXd>& v) const {
  return calcPosition(v);  // the same linear map
}

void DistributedAttachment::addForceToNodes(const Eigen::Vector3d& force,
                                            Eigen::Ref<Eigen::VectorXd> node_forces) const {
  JAWSIM_ASSERT(node_forces.size() == 3 * num_mesh_nodes_);
  for (size_t k = 0; k < nodes_.size(); ++k) node_forces.segment<3>(3 * nodes_[k]) += weights_[k] * force;
}

Eigen::VectorXd DistributedAttachment::gather(const Eigen::Ref<const Eigen::VectorXd>& mesh_vector) const {
  JAWSIM_ASSERT(mesh_vector.size() == 3 * num_mesh_nodes_);
  Eigen::VectorXd out(3 * nodes_.size());
  for (size_t k = 0; k < nodes_.size(); ++k) out.segment<3>(3 * k) = mesh_vector.segment<3>(3 * nodes_[k]);
  return out;
}

}  // namespace jawsim::fem
