#pragma once
/// @file
/// A massless point carried by a set of FEM nodes (ArtiSynth's PointFem3dAttachment created with
/// setFromNodes, as the lineage attaches its disk ligaments): P = Σ w_i x_i with Σ w_i = 1.
/// A force f applied at P is distributed to the nodes as f_i = w_i f (the transpose of the
/// position map, so the attachment does no work of its own: f·δP = Σ f_i·δx_i).
///
/// The lineage's weights are ArtiSynth InverseDistanceWeights(1, 1, normalised), re-projected so
/// that Σ w_i = 1 and Σ w_i x_i is the arithmetic mean of the nodes at load time; they are
/// listed in ../shared/anatomy/fem_jaw/model.yaml (`ligaments.list[*].node_weights`). Uniform
/// weights 1/n give the same point at load time but move differently once the disk deforms.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace jawsim::fem {

class DistributedAttachment {
 public:
  /// An attachment to `nodes` (0-based indices into a mesh of `num_mesh_nodes` nodes) with
  /// `weights` (one per node, finite, Σ within 1e-4 of 1; they are rescaled to sum to exactly 1,
  /// which removes the rounding of weights printed to 6 digits).
  /// @throws InputError(where + ": node k" or where, ...) for an empty set, an index outside
  /// [0, num_mesh_nodes), a repeated node, a size mismatch, a non-finite weight or a sum off 1.
  DistributedAttachment(std::vector<int> nodes, std::vector<double> weights, int num_mesh_nodes,
                        const std::string& where);

  /// The attachment with uniform weights 1/n (the arithmetic mean of the nodes).
  static DistributedAttachment makeUniform(std::vector<int> nodes, int num_mesh_nodes, const std::string& where);

  /// The attached nodes (mesh indices) and their weights (Σ = 1), in the given order.
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  const std::vector<int>& getNodes() const { return nodes_; }
  const std::vector<double>& getWeights() const { return weights_; }

  /// P = Σ w_i x_i [m] from the mesh's node positions `x` (3N, node-major).
  Eigen::Vector3d calcPosition(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// Ṗ = Σ w_i v_i [m/s] from the node velocities `v` (3N).
  Eigen::Vector3d calcVelocity(const Eigen::Ref<const Eigen::VectorXd>& v) const;
  /// Adds f_i = w_i f to the mesh force vector `node_forces` (3N) for a force f [N] at P.
  void addForceToNodes(const Eigen::Vector3d& force, Eigen::Ref<Eigen::VectorXd> node_forces) const;
  /// Gathers the attachment's nodes out of a mesh vector (3N) into a 3n vector (node k of the
  /// attachment at 3k).
  Eigen::VectorXd gather(const Eigen::Ref<const Eigen::VectorXd>& mesh_vector) const;

 private:
  std::vector<int> nodes_;
  std::vector<double> weights_;
  int num_mesh_nodes_;
};

}  // namespace jawsim::fem
