#include "jawsim/fem_disk/post/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

constexpr double kMaxSamples = 1e9;

void checkSampledMesh(const TriMesh& mesh) {
  const char* where = "calcOneSidedDistance: the sampled ('from') mesh";
  JAWSIM_THROW_UNLESS(mesh.numTriangles() > 0, where, "has no triangles",
                      "pass a surface mesh with at least one triangle");
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(k, t);
      if (v < 0 || v >= mesh.numVertices()) {
        throw InputError(std::string(where) + ", triangle " + std::to_string(t),
                         "refers to vertex " + std::to_string(v) + " but the mesh has " +
                             std::to_string(mesh.numVertices()) + " vertices",
                         "use 0-based vertex indices below the vertex count");
      }
      if (!mesh.vertices.col(v).allFinite()) {
        throw InputError(std::string(where) + ", triangle " + std::to_string(t) + ", vertex " + std::to_string(v),
                         "the vertex has a non-finite coordinate", "give every vertex finite coordinates");
      }
    }
  }
}

// Sorted (low, high) vertex pairs of the distinct edges.
std::vector<std::pair<int, int>> collectEdges(const TriMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<size_t>(3 * mesh.numTriangles()));
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int p = mesh.triangles(k, t), q = mesh.triangles((k + 1) % 3, t);
      edges.emplace_back(std::min(p, q), std::max(p, q));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Number of equal parts for a length at the given spacing (at least 1; 1 for spacing ≤ 0).
double countDivisions(double length, double spacing) {
  if (!(spacing > 0.0)) return 1.0;
  return std::max(1.0, std::ceil(length / spacing));
}

// Neumaier's compensated sum: the means add up to millions of samples, and plain summation
// would lose digits that the exact closed-form checks (parallel planes) can see.
class CompensatedSum {
 public:
  void add(double value) {
    const double t = sum_ + value;
    compensation_ += std::abs(sum_) >= std::abs(value) ? (sum_ - t) + value : (value - t) + sum_;
    sum_ = t;
  }
  double get() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0, compensation_ = 0.0;
};

// Accumulates the statistics of the distances at the samples.
class DistanceAccumulator {
 public:
  explicit DistanceAccumulator(const TriangleBvh& to) : to_(to) {}

  void addSample(const Eigen::Vector3d& point, double area_weight) {
    const TriangleBvh::ClosestPoint closest = to_.findClosestPoint(point, hint_);
    hint_ = closest.triangle;
    const double d = closest.distance;
    min_ = std::min(min_, d);
    max_ = std::max(max_, d);
    ++samples_;
    sum_.add(d);
    sum_squares_.add(d * d);
    if (area_weight >= 0.0) {  // a face sample
      weighted_sum_.add(area_weight * d);
      weighted_sum_squares_.add(area_weight * d * d);
      total_weight_.add(area_weight);
    }
  }

  DistanceStats getStats() const {
    DistanceStats stats{};
    stats.min = min_;
    stats.max = max_;
    stats.samples = static_cast<int>(samples_);
    const double total_weight = total_weight_.get();
    if (total_weight > 0.0) {
      stats.mean = weighted_sum_.get() / total_weight;
      stats.rms = std::sqrt(weighted_sum_squares_.get() / total_weight);
    } else {
      stats.mean = sum_.get() / static_cast<double>(samples_);
      stats.rms = std::sqrt(sum_squares_.get() / static_cast<double>(samples_));
    }
    return stats;
  }

 private:
  const TriangleBvh& to_;
  int hint_ = -1;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = 0.0;
  long long samples_ = 0;
  CompensatedSum sum_, sum_squares_;
  CompensatedSum weighted_sum_, weighted_sum_squares_, total_weight_;
};

// The BVH of a target mesh, with its input errors saying which mesh of the call was wrong.
TriangleBvh buildTargetBvh(const TriMesh& mesh, const char* which) {
  try {
    return TriangleBvh(mesh);
  } catch (const InputError& error) {
    throw InputError(std::string(which) + " (" + error.where() + ")", error.problem(), error.fix());
  }
}

}  // namespace

DistanceStats calcOneSidedDistance(const TriMesh& from, const TriangleBvh& to,
                                   const SurfaceSamplingOptions& options) {
  checkSampledMesh(from);
  JAWSIM_THROW_UNLESS(options.vertices || options.edges || options.faces,
                      "calcOneSidedDistance: SurfaceSamplingOptions", "every kind of sample is switched off",
                      "enable vertices, edges or faces");
  JAWSIM_THROW_UNLESS(!std::isnan(options.target_spacing), "calcOneSidedDistance: SurfaceSamplingOptions",
                      "target_spacing is NaN", "pass a spacing > 0, or ≤ 0 for the default");

  const std::vector<std::pair<int, int>> edges = collectEdges(from);
  double spacing = options.target_spacing;
  if (!(spacing > 0.0)) {
    double total_length = 0.0;
    for (const auto& [p, q] : edges) total_length += (from.vertices.col(p) - from.vertices.col(q)).norm();
    spacing = total_length / static_cast<double>(edges.size()) / 4.0;  // 0 for a collapsed mesh
  }

  auto longest_edge = [&](int t) {
    const Eigen::Vector3d a = from.vertices.col(from.triangles(0, t));
    const Eigen::Vector3d b = from.vertices.col(from.triangles(1, t));
    const Eigen::Vector3d c = from.vertices.col(from.triangles(2, t));
    return std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
  };
  auto edge_length = [&](const std::pair<int, int>& e) {
    return (from.vertices.col(e.first) - from.vertices.col(e.second)).norm();
  };

  // Count first, so that a spacing far too fine is refused before hours of work.
  std::vector<char> vertex_used(static_cast<size_t>(from.numVertices()), 0);
  for (int t = 0; t < from.numTriangles(); ++t) {
    for (int k = 0; k < 3; ++k) vertex_used[static_cast<size_t>(from.triangles(k, t))] = 1;
  }
  double planned = 0.0;
  if (options.vertices) planned += static_cast<double>(std::count(vertex_used.begin(), vertex_used.end(), 1));
  if (options.edges) {
    for (const auto& e : edges) planned += countDivisions(edge_length(e), spacing) - 1.0;
  }
  if (options.faces) {
    for (int t = 0; t < from.numTriangles(); ++t) {
      const double n = countDivisions(longest_edge(t), spacing);
      planned += n * n;
    }
  }
  if (planned > kMaxSamples) {
    std::ostringstream problem;
    problem << "the spacing " << spacing << " needs " << planned << " samples (at most " << kMaxSamples
            << ")";
    throw InputError("calcOneSidedDistance: SurfaceSamplingOptions", problem.str(),
                     "increase target_spacing");
  }
  // Only edges can reach this without any sample (a single-edge-division mesh with vertices and
  // faces off); report it rather than return empty statistics.
  JAWSIM_THROW_UNLESS(planned > 0.0, "calcOneSidedDistance: SurfaceSamplingOptions",
                      "the options give no sample on this mesh (its edges are shorter than the spacing)",
                      "enable vertex or face samples, or use a smaller target_spacing");

  DistanceAccumulator accumulator(to);
  constexpr double kNotAFaceSample = -1.0;
  if (options.vertices) {
    for (int v = 0; v < from.numVertices(); ++v) {
      if (vertex_used[static_cast<size_t>(v)]) accumulator.addSample(from.vertices.col(v), kNotAFaceSample);
    }
  }
  if (options.edges) {
    for (const auto& e : edges) {
      const int n = static_cast<int>(countDivisions(edge_length(e), spacing));
      const Eigen::Vector3d p = from.vertices.col(e.first);
      const Eigen::Vector3d q = from.vertices.col(e.second);
      for (int k = 1; k < n; ++k) {
        const double t = static_cast<double>(k) / n;
        accumulator.addSample((1.0 - t) * p + t * q, kNotAFaceSample);
      }
    }
  }
  if (options.faces) {
    for (int t = 0; t < from.numTriangles(); ++t) {
      const Eigen::Vector3d a = from.vertices.col(from.triangles(0, t));
      const Eigen::Vector3d ab = from.vertices.col(from.triangles(1, t)) - a;
      const Eigen::Vector3d ac = from.vertices.col(from.triangles(2, t)) - a;
      const int n = static_cast<int>(countDivisions(longest_edge(t), spacing));
      const double weight = 0.5 * ab.cross(ac).norm() / (static_cast<double>(n) * n);
      // Grid cell (i, j) along (ab, ac): the "upright" sub-triangle has its centroid at
      // (i + 1/3, j + 1/3) / n, the inverted one (when i + j ≤ n − 2) at (i + 2/3, j + 2/3) / n.
      for (int i = 0; i < n; ++i) {
        for (int j = 0; i + j < n; ++j) {
          accumulator.addSample(a + ((i + 1.0 / 3.0) * ab + (j + 1.0 / 3.0) * ac) / n, weight);
          if (i + j <= n - 2) accumulator.addSample(a + ((i + 2.0 / 3.0) * ab + (j + 2.0 / 3.0) * ac) / n, weight);
        }
      }
    }
  }
  return accumulator.getStats();
}

DistanceStats calcOneSidedDistance(const TriMesh& from, const TriMesh& to, const SurfaceSamplingOptions& options) {
  checkSampledMesh(from);  // before the BVH, so that a bad 'from' is reported as such
  return calcOneSidedDistance(from, buildTargetBvh(to, "calcOneSidedDistance: the target ('to') mesh"),
                              options);
}

HausdorffReport calcHausdorffDistance(const TriMesh& a, const TriMesh& b, const SurfaceSamplingOptions& options) {
  const TriangleBvh bvh_a = buildTargetBvh(a, "calcHausdorffDistance: mesh a");
  const TriangleBvh bvh_b = buildTargetBvh(b, "calcHausdorffDistance: mesh b");
  HausdorffReport report{};
  report.a_to_b = calcOneSidedDistance(a, bvh_b, options);
  report.b_to_a = calcOneSidedDistance(b, bvh_a, options);
  report.hausdorff = std::max(report.a_to_b.max, report.b_to_a.max);
  return report;
}

}  // namespace jawsim::fem
