#include "jawsim/fem_disk/geometry/triangle_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

constexpr int kBinCount = 16;
// Below this many triangles a node always becomes a leaf; up to kMaxLeafSize it becomes one
// when the SAH finds no cheaper split. Small leaves suit closest-point queries, where a box
// test costs about a tenth of a triangle test.
constexpr int kMinSplitSize = 3;
constexpr int kMaxLeafSize = 4;
// From this level on, nodes are split at the median, which halves the count each level, so
// the depth stays below kMedianLevel + 32 ≤ kMaxDepth for any int triangle count.
constexpr int kMedianLevel = 48;
static_assert(kMedianLevel + 33 <= TriangleBvh::kMaxDepth, "query stack too small for the tree");

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  void grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Box& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
  bool isEmpty() const { return !(lo[0] <= hi[0]); }
  double calcSurfaceArea() const {
    if (isEmpty()) return 0.0;
    const Eigen::Vector3d e = hi - lo;
    return 2.0 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
  }
};

// The largest float ≤ x, and the smallest float ≥ x (saturating at ±∞ beyond float range), so
// that a float box around double coordinates never shrinks.
float roundDownToFloat(double x) {
  if (x > std::numeric_limits<float>::max()) return std::numeric_limits<float>::max();
  if (x < -std::numeric_limits<float>::max()) return -std::numeric_limits<float>::infinity();
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float roundUpToFloat(double x) {
  if (x < -std::numeric_limits<float>::max()) return -std::numeric_limits<float>::max();
  if (x > std::numeric_limits<float>::max()) return std::numeric_limits<float>::infinity();
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

std::string describeTriangle(int triangle) {
  std::ostringstream os;
  os << "TriangleBvh: triangle " << triangle;
  return os.str();
}

}  // namespace

struct TriangleBvh::BuildItem {
  Box box;
  Eigen::Vector3d centroid;
  int triangle;
};

TriangleBvh::TriangleBvh(const TriMesh& mesh) {
  const int triangle_count = mesh.numTriangles();
  const int vertex_count = mesh.numVertices();
  JAWSIM_THROW_UNLESS(triangle_count > 0, "TriangleBvh", "the mesh has no triangles",
                      "pass a surface mesh with at least one triangle");

  std::vector<BuildItem> items(static_cast<size_t>(triangle_count));
  for (int t = 0; t < triangle_count; ++t) {
    BuildItem& item = items[static_cast<size_t>(t)];
    item.triangle = t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(k, t);
      if (v < 0 || v >= vertex_count) {
        std::ostringstream problem;
        problem << "refers to vertex " << v << " but the mesh has " << vertex_count << " vertices";
        throw InputError(describeTriangle(t), problem.str(),
                         "use 0-based vertex indices below the vertex count");
      }
      const Eigen::Vector3d x = mesh.vertices.col(v);
      if (!x.allFinite()) {
        std::ostringstream problem;
        problem << "vertex " << v << " has a non-finite coordinate (" << x.transpose() << ")";
        throw InputError(describeTriangle(t), problem.str(), "give every vertex finite coordinates");
      }
      item.box.grow(x);
    }
    item.centroid = (mesh.vertices.col(mesh.triangles(0, t)) + mesh.vertices.col(mesh.triangles(1, t)) +
                     mesh.vertices.col(mesh.triangles(2, t))) /
                    3.0;
  }

  nodes_.reserve(static_cast<size_t>(2 * triangle_count));
  corners_.reserve(static_cast<size_t>(triangle_count));
  leaf_to_mesh_triangle_.reserve(static_cast<size_t>(triangle_count));
  buildNode(items, 0, triangle_count, 0);
  JAWSIM_ASSERT(depth_ <= kMaxDepth);
  JAWSIM_ASSERT(static_cast<int>(leaf_to_mesh_triangle_.size()) == triangle_count);

  for (const int t : leaf_to_mesh_triangle_) {
    corners_.push_back({mesh.vertices.col(mesh.triangles(0, t)), mesh.vertices.col(mesh.triangles(1, t)),
                        mesh.vertices.col(mesh.triangles(2, t))});
  }
  mesh_triangle_to_leaf_.assign(static_cast<size_t>(triangle_count), -1);
  for (int leaf = 0; leaf < triangle_count; ++leaf) {
    mesh_triangle_to_leaf_[static_cast<size_t>(leaf_to_mesh_triangle_[static_cast<size_t>(leaf)])] =
        leaf;
  }
}

int TriangleBvh::buildNode(std::vector<BuildItem>& items, int begin, int end, int level) {
  const int node_index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  depth_ = std::max(depth_, level + 1);

  Box bounds, centroid_bounds;
  for (int i = begin; i < end; ++i) {
    bounds.grow(items[static_cast<size_t>(i)].box);
    centroid_bounds.grow(items[static_cast<size_t>(i)].centroid);
  }
  if (node_index == 0) {
    bounds_min_ = bounds.lo;
    bounds_max_ = bounds.hi;
  }
  for (int k = 0; k < 3; ++k) {
    nodes_[static_cast<size_t>(node_index)].lo[k] = roundDownToFloat(bounds.lo[k]);
    nodes_[static_cast<size_t>(node_index)].hi[k] = roundUpToFloat(bounds.hi[k]);
  }

  const int count = end - begin;
  auto make_leaf = [&]() {
    Node& node = nodes_[static_cast<size_t>(node_index)];
    node.first = static_cast<int>(leaf_to_mesh_triangle_.size());
    node.count = count;
    for (int i = begin; i < end; ++i) {
      leaf_to_mesh_triangle_.push_back(items[static_cast<size_t>(i)].triangle);
    }
    return node_index;
  };
  if (count < kMinSplitSize) return make_leaf();

  const Eigen::Vector3d centroid_extent = centroid_bounds.hi - centroid_bounds.lo;
  int mid = begin;
  if (level < kMedianLevel) {
    // Binned SAH: cost of a split = A_left n_left + A_right n_right (+ one traversal, A_parent),
    // against n A_parent for a leaf; all relative to the parent's area, which cancels.
    const double parent_area = bounds.calcSurfaceArea();
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_bin = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(centroid_extent[axis] > 0.0)) continue;
      const double bin_scale = kBinCount / centroid_extent[axis];
      std::array<Box, kBinCount> bin_boxes;
      std::array<int, kBinCount> bin_counts{};
      for (int i = begin; i < end; ++i) {
        const BuildItem& item = items[static_cast<size_t>(i)];
        const int bin = std::min(
            kBinCount - 1, static_cast<int>((item.centroid[axis] - centroid_bounds.lo[axis]) * bin_scale));
        bin_boxes[static_cast<size_t>(bin)].grow(item.box);
        ++bin_counts[static_cast<size_t>(bin)];
      }
      std::array<double, kBinCount> right_cost{};  // right_cost[b]: bins b..end
      Box right_box;
      int right_count = 0;
      for (int b = kBinCount - 1; b > 0; --b) {
        right_box.grow(bin_boxes[static_cast<size_t>(b)]);
        right_count += bin_counts[static_cast<size_t>(b)];
        right_cost[static_cast<size_t>(b)] = right_count == 0 ? -1.0 : right_box.calcSurfaceArea() * right_count;
      }
      Box left_box;
      int left_count = 0;
      for (int b = 0; b < kBinCount - 1; ++b) {  // split between bin b and b + 1
        left_box.grow(bin_boxes[static_cast<size_t>(b)]);
        left_count += bin_counts[static_cast<size_t>(b)];
        const double right = right_cost[static_cast<size_t>(b + 1)];
        if (left_count == 0 || right < 0.0) continue;
        const double cost = parent_area + left_box.calcSurfaceArea() * left_count + right;
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_bin = b;
        }
      }
    }
    if (best_axis >= 0 && !(count <= kMaxLeafSize && best_cost >= count * parent_area)) {
      const double lo = centroid_bounds.lo[best_axis];
      const double bin_scale = kBinCount / centroid_extent[best_axis];
      const auto split = std::partition(
          items.begin() + begin, items.begin() + end, [&](const BuildItem& item) {
            return std::min(kBinCount - 1, static_cast<int>((item.centroid[best_axis] - lo) * bin_scale)) <=
                   best_bin;
          });
      mid = static_cast<int>(split - items.begin());
    } else if (count <= kMaxLeafSize) {
      return make_leaf();
    }
  } else if (count <= kMaxLeafSize) {
    return make_leaf();
  }

  if (mid <= begin || mid >= end) {
    // Median split on the widest centroid axis (also when all centroids coincide: then any
    // halving is as good as another).
    int axis = 0;
    centroid_extent.maxCoeff(&axis);
    mid = begin + count / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                     [axis](const BuildItem& p, const BuildItem& q) {
                       return p.centroid[axis] < q.centroid[axis];
                     });
  }

  const int left = buildNode(items, begin, mid, level + 1);
  JAWSIM_ASSERT(left == node_index + 1);
  const int right = buildNode(items, mid, end, level + 1);
  nodes_[static_cast<size_t>(node_index)].first = right;
  nodes_[static_cast<size_t>(node_index)].count = 0;
  return node_index;
}

double TriangleBvh::calcBoxDistanceSquared(const Node& node, const Eigen::Vector3d& query) {
  double distance_squared = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = static_cast<double>(node.lo[k]) - query[k];
    const double above = query[k] - static_cast<double>(node.hi[k]);
    const double gap = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
    distance_squared += gap * gap;
  }
  return distance_squared;
}

TriangleBvh::ClosestPoint TriangleBvh::findClosestPoint(const Eigen::Vector3d& query, int hint_triangle,
                                                        double max_distance) const {
  JAWSIM_THROW_UNLESS(query.allFinite(), "TriangleBvh::findClosestPoint",
                      "the query point is not finite", "pass a point with finite coordinates");
  JAWSIM_THROW_UNLESS(hint_triangle >= -1 && hint_triangle < numTriangles(),
                      "TriangleBvh::findClosestPoint",
                      "hint_triangle " + std::to_string(hint_triangle) + " is not a triangle of the mesh (" +
                          std::to_string(numTriangles()) + " triangles)",
                      "pass −1 or a triangle index returned by an earlier query");
  JAWSIM_THROW_UNLESS(max_distance >= 0.0, "TriangleBvh::findClosestPoint",
                      "max_distance is negative or NaN", "pass a distance ≥ 0 (or +∞ for no limit)");

  // Everything is compared in squared distance; the square root is taken once at the end.
  double best_distance_squared = max_distance * max_distance;
  int best_leaf = -1;
  TriangleClosestPoint best{};

  auto visit_triangle = [&](int leaf) {
    const Corners& t = corners_[static_cast<size_t>(leaf)];
    const TriangleClosestPoint candidate = calcClosestPointOnTriangle(query, t.a, t.b, t.c);
    const double distance_squared = (query - candidate.point).squaredNorm();
    // ≤ only while nothing is found, so that a triangle exactly at max_distance counts.
    if (distance_squared < best_distance_squared ||
        (best_leaf < 0 && distance_squared <= best_distance_squared)) {
      best_distance_squared = distance_squared;
      best_leaf = leaf;
      best = candidate;
    }
  };

  if (hint_triangle >= 0) visit_triangle(mesh_triangle_to_leaf_[static_cast<size_t>(hint_triangle)]);

  struct PendingNode {
    int node;
    double distance_squared;
  };
  std::array<PendingNode, kMaxDepth> stack;
  int stack_size = 0;
  int node_index = calcBoxDistanceSquared(nodes_[0], query) <= best_distance_squared ? 0 : -1;
  while (node_index >= 0) {
    const Node& node = nodes_[static_cast<size_t>(node_index)];
    node_index = -1;
    if (node.count > 0) {
      for (int leaf = node.first; leaf < node.first + node.count; ++leaf) visit_triangle(leaf);
    } else {
      const int left = static_cast<int>(&node - nodes_.data()) + 1;
      const int right = node.first;
      const double left_distance = calcBoxDistanceSquared(nodes_[static_cast<size_t>(left)], query);
      const double right_distance = calcBoxDistanceSquared(nodes_[static_cast<size_t>(right)], query);
      const bool left_first = left_distance <= right_distance;
      const int near = left_first ? left : right;
      const int far = left_first ? right : left;
      const double near_distance = left_first ? left_distance : right_distance;
      const double far_distance = left_first ? right_distance : left_distance;
      if (far_distance <= best_distance_squared) stack[static_cast<size_t>(stack_size++)] = {far, far_distance};
      if (near_distance <= best_distance_squared) node_index = near;
    }
    // Pop the next subtree that can still hold something closer.
    while (node_index < 0 && stack_size > 0) {
      const PendingNode& pending = stack[static_cast<size_t>(--stack_size)];
      if (pending.distance_squared <= best_distance_squared) node_index = pending.node;
    }
  }

  ClosestPoint result;
  if (best_leaf < 0) return result;
  result.triangle = leaf_to_mesh_triangle_[static_cast<size_t>(best_leaf)];
  result.point = best.point;
  result.barycentric = best.barycentric;
  result.distance = std::sqrt(best_distance_squared);
  result.feature = best.feature;
  return result;
}

void TriangleBvh::findTrianglesWithin(const Eigen::Vector3d& query, double radius,
                                      std::vector<int>* triangles) const {
  JAWSIM_THROW_UNLESS(query.allFinite(), "TriangleBvh::findTrianglesWithin",
                      "the query point is not finite", "pass a point with finite coordinates");
  JAWSIM_THROW_UNLESS(radius >= 0.0, "TriangleBvh::findTrianglesWithin", "radius is negative or NaN",
                      "pass a radius ≥ 0 (+∞ returns every triangle)");
  JAWSIM_THROW_UNLESS(triangles != nullptr, "TriangleBvh::findTrianglesWithin",
                      "the output vector is null", "pass the address of a std::vector<int>");
  triangles->clear();
  const double radius_squared = radius * radius;
  // The bound is fixed, so the visiting order does not matter: a plain depth-first walk with
  // the same fixed-size stack as findClosestPoint (one pending subtree per level at most).
  std::array<int, kMaxDepth> stack;
  int stack_size = 0;
  int node_index = calcBoxDistanceSquared(nodes_[0], query) <= radius_squared ? 0 : -1;
  while (node_index >= 0) {
    const Node& node = nodes_[static_cast<size_t>(node_index)];
    node_index = -1;
    if (node.count > 0) {
      for (int leaf = node.first; leaf < node.first + node.count; ++leaf) {
        const Corners& t = corners_[static_cast<size_t>(leaf)];
        const TriangleClosestPoint candidate = calcClosestPointOnTriangle(query, t.a, t.b, t.c);
        if ((query - candidate.point).squaredNorm() <= radius_squared) {
          triangles->push_back(leaf_to_mesh_triangle_[static_cast<size_t>(leaf)]);
        }
      }
    } else {
      const int left = static_cast<int>(&node - nodes_.data()) + 1;
      const int right = node.first;
      const bool left_in = calcBoxDistanceSquared(nodes_[static_cast<size_t>(left)], query) <= radius_squared;
      const bool right_in = calcBoxDistanceSquared(nodes_[static_cast<size_t>(right)], query) <= radius_squared;
      if (left_in && right_in) stack[static_cast<size_t>(stack_size++)] = right;
      if (left_in) node_index = left;
      else if (right_in) node_index = right;
    }
    if (node_index < 0 && stack_size > 0) node_index = stack[static_cast<size_t>(--stack_size)];
  }
  std::sort(triangles->begin(), triangles->end());
}

}  // namespace jawsim::fem
