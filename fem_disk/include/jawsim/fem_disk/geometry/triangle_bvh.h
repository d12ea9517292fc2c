#pragma once
/// @file
/// Bounding-volume hierarchy (axis-aligned boxes) over the triangles of a surface, for exact
/// closest-point queries: the proximity queries of the elastic-foundation contact (thousands of
/// disk nodes against a cartilage surface every step) and the sampled surface distances of
/// post-processing.
///
/// Construction: top-down, binned surface-area heuristic (SAH) over triangle centroids
/// (16 bins on each axis; Wald 2007, "On fast construction of SAH-based bounding volume
/// hierarchies"), leaves of at most 4 triangles, falling back to a median split deep in the tree
/// so that the depth stays bounded. Nodes are stored depth-first in one flat array (the left
/// child follows its parent), and the triangles' corner positions are copied into leaf order,
/// so a query walks contiguous memory.
///
/// Query: best-first depth-first descent (nearer child first) with an explicit fixed-size stack;
/// a box is skipped when its distance exceeds the best found so far. Exact: the answer is the
/// closest triangle of the mesh (Ericson 2004, §5.1.5 per triangle). A query allocates nothing and
/// the tree is immutable, so concurrent queries from several threads are safe.

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/geometry/closest_point_triangle.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// An immutable AABB tree over the triangles of a TriMesh (see the file comment).
class TriangleBvh {
 public:
  /// Builds the tree. The mesh is copied (positions in leaf order), so it may be destroyed
  /// afterwards; a TriangleBvh never refers back to it. Cost O(T log T).
  /// @throws InputError if the mesh has no triangles, a triangle refers to a vertex that does
  ///         not exist, or a vertex used by a triangle has a non-finite coordinate. Degenerate
  ///         (zero-area) triangles are accepted; their closest points lie on their edges.
  explicit TriangleBvh(const TriMesh& mesh);

  /// The answer to a closest-point query.
  struct ClosestPoint {
    /// Index of the closest triangle in the mesh, or −1 when no triangle is within the
    /// query's max_distance (then point and barycentric are NaN and distance is +∞).
    int triangle = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    /// (u, v, w) for the triangle's vertices in mesh order: point = u x0 + v x1 + w x2.
    Eigen::Vector3d barycentric =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    /// Euclidean distance from the query to `point`, in mesh units.
    double distance = std::numeric_limits<double>::infinity();
    /// Where on the triangle the point lies (vertex, edge or interior); with the barycentrics
    /// this tells the contact code whether the face normal applies.
    TriangleFeature feature = TriangleFeature::kFace;
  };

  /// The closest point of the surface to `query` (mesh units).
  /// @param hint_triangle a triangle likely to be near (typically the previous query's answer
  ///        for the same node or a neighbouring sample): its distance bounds the search radius
  ///        before the descent starts, which prunes most of the tree. −1 for none. The hint only
  ///        speeds the search up; the answer is the same with or without it (ties between
  ///        equidistant triangles may resolve differently).
  /// @param max_distance only triangles at distance ≤ max_distance are considered; if there is
  ///        none, the result has triangle = −1. Use it when only near contacts matter (e.g. the
  ///        EF layer thickness): it prunes the search further.
  /// @throws InputError if query is not finite, hint_triangle is not −1 and not a triangle
  ///         index, or max_distance is NaN or negative.
  ClosestPoint findClosestPoint(const Eigen::Vector3d& query, int hint_triangle = -1,
                                double max_distance = std::numeric_limits<double>::infinity()) const;

  /// Every triangle with some point at distance ≤ `radius` from `query` (mesh units): the
  /// triangles a sphere of that radius touches or overlaps, e.g. the candidates of a distributed
  /// (elastic-foundation-like) contact. Exact: the same box-distance pruning as
  /// findClosestPoint with the fixed bound `radius`, then the exact point–triangle distance
  /// (Ericson 2004, §5.1.5) of each triangle in a surviving leaf.
  /// @param triangles cleared, then filled with the mesh indices of those triangles in
  ///        ascending order (so the result does not depend on the tree's layout). Nothing is
  ///        allocated when its capacity already suffices (keep one vector per caller and reuse
  ///        it); at most numTriangles() entries.
  /// @throws InputError if query is not finite, radius is NaN or negative, or triangles is null.
  void findTrianglesWithin(const Eigen::Vector3d& query, double radius, std::vector<int>* triangles) const;

  int numTriangles() const { return static_cast<int>(leaf_to_mesh_triangle_.size()); }
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  /// Number of node levels from the root (1 for a single leaf).
  int getDepth() const { return depth_; }
  /// Corners of the (exact) box around the whole surface, in mesh units.
  const Eigen::Vector3d& getBoundsMin() const { return bounds_min_; }
  const Eigen::Vector3d& getBoundsMax() const { return bounds_max_; }

  /// The deepest tree a query can walk (its stack size); construction guarantees it.
  static constexpr int kMaxDepth = 96;

 private:
  // A node's box and either its triangles (leaf: count > 0, triangles [first, first + count)
  // in leaf order) or its children (internal: count == 0, left child = this index + 1, right
  // child = first). The box is stored in float, rounded outwards, so that it still encloses its
  // triangles (pruning stays exact) while a node takes 32 bytes, half a cache line: queries
  // from scattered points are bound by memory traffic, not arithmetic.
  struct alignas(32) Node {
    float lo[3];
    float hi[3];
    int first;
    int count;
  };
  // A triangle's corners in mesh vertex order, stored by leaf order.
  struct Corners {
    Eigen::Vector3d a, b, c;
  };
  struct BuildItem;

  int buildNode(std::vector<BuildItem>& items, int begin, int end, int level);
  static double calcBoxDistanceSquared(const Node& node, const Eigen::Vector3d& query);

  std::vector<Node> nodes_;
  std::vector<Corners> corners_;               // by leaf order
  std::vector<int> leaf_to_mesh_triangle_;     // leaf order → mesh triangle index
  std::vector<int> mesh_triangle_to_leaf_;     // mesh triangle index → leaf order
  Eigen::Vector3d bounds_min_, bounds_max_;
  int depth_ = 0;
};

}  // namespace jawsim::fem
