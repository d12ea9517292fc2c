#include "jawsim/fem_disk/post/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

constexpr double kRadiansToDegrees = 180.0 / 3.14159265358979323846;

// Interior dihedral angle at edge (i, j) of the tet, between the faces (i, j, k) and (i, j, l).
double calcDihedralAngleRadians(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                                const Eigen::Vector3d& xk, const Eigen::Vector3d& xl) {
  const Eigen::Vector3d edge = xj - xi;
  const Eigen::Vector3d normal_k = edge.cross(xk - xi);
  const Eigen::Vector3d normal_l = edge.cross(xl - xi);
  return std::atan2(normal_k.cross(normal_l).norm(), normal_k.dot(normal_l));
}

// Throws unless every node of tet e exists and is finite.
void checkTet(const TetMesh& mesh, int e, const char* where) {
  for (int k = 0; k < 4; ++k) {
    const int n = mesh.tets(k, e);
    if (n < 0 || n >= mesh.numNodes()) {
      std::ostringstream location;
      location << where << ": tet " << e;
      throw InputError(location.str(),
                       "refers to node " + std::to_string(n) + " but the mesh has " +
                           std::to_string(mesh.numNodes()) + " nodes",
                       "use 0-based node indices below the node count");
    }
    if (!mesh.nodes.col(n).allFinite()) {
      std::ostringstream location;
      location << where << ": tet " << e << ", node " << n;
      throw InputError(location.str(), "the node has a non-finite coordinate",
                       "give every node finite coordinates");
    }
  }
}

}  // namespace

TetQuality calcTetQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                          const Eigen::Vector3d& d) {
  JAWSIM_THROW_UNLESS(a.allFinite() && b.allFinite() && c.allFinite() && d.allFinite(), "calcTetQuality",
                      "a vertex has a non-finite coordinate", "pass finite vertex positions");
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double six_volume = u.dot(v.cross(w));

  TetQuality quality{};
  quality.volume = six_volume / 6.0;

  const double shortest_edge = std::sqrt(std::min({u.squaredNorm(), v.squaredNorm(), w.squaredNorm(),
                                                   (c - b).squaredNorm(), (d - b).squaredNorm(),
                                                   (d - c).squaredNorm()}));
  if (six_volume != 0.0 && shortest_edge > 0.0) {
    const Eigen::Vector3d circumcenter_offset =
        (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u) + w.squaredNorm() * u.cross(v)) /
        (2.0 * six_volume);
    quality.radius_edge_ratio = circumcenter_offset.norm() / shortest_edge;
  } else {
    quality.radius_edge_ratio = std::numeric_limits<double>::infinity();
  }

  // The six edges with the two vertices opposite each.
  const double angles[6] = {
      calcDihedralAngleRadians(a, b, c, d), calcDihedralAngleRadians(a, c, b, d),
      calcDihedralAngleRadians(a, d, b, c), calcDihedralAngleRadians(b, c, a, d),
      calcDihedralAngleRadians(b, d, a, c), calcDihedralAngleRadians(c, d, a, b)};
  quality.min_dihedral_deg = *std::min_element(angles, angles + 6) * kRadiansToDegrees;
  quality.max_dihedral_deg = *std::max_element(angles, angles + 6) * kRadiansToDegrees;
  return quality;
}

MeshQualityReport calcMeshQuality(const TetMesh& mesh) {
  JAWSIM_THROW_UNLESS(mesh.numTets() > 0, "calcMeshQuality", "the mesh has no tets",
                      "pass a tet mesh with at least one tet");
  MeshQualityReport report{};
  report.tets = mesh.numTets();
  const double inf = std::numeric_limits<double>::infinity();
  for (QualityStats* stats : {&report.radius_edge_ratio, &report.min_dihedral_deg, &report.max_dihedral_deg}) {
    *stats = {inf, -inf, 0.0};
  }
  auto accumulate = [](QualityStats& stats, double value) {
    stats.min = std::min(stats.min, value);
    stats.max = std::max(stats.max, value);
    stats.mean += value;  // the sum until divided below
  };
  for (int e = 0; e < mesh.numTets(); ++e) {
    checkTet(mesh, e, "calcMeshQuality");
    const TetQuality q = calcTetQuality(mesh.nodes.col(mesh.tets(0, e)), mesh.nodes.col(mesh.tets(1, e)),
                                        mesh.nodes.col(mesh.tets(2, e)), mesh.nodes.col(mesh.tets(3, e)));
    accumulate(report.radius_edge_ratio, q.radius_edge_ratio);
    accumulate(report.min_dihedral_deg, q.min_dihedral_deg);
    accumulate(report.max_dihedral_deg, q.max_dihedral_deg);
    report.volume += q.volume;
    if (!(q.volume > 0.0)) ++report.non_positive_volume_tets;
  }
  for (QualityStats* stats : {&report.radius_edge_ratio, &report.min_dihedral_deg, &report.max_dihedral_deg}) {
    stats->mean /= report.tets;
  }
  return report;
}

Eigen::VectorXd calcTetVolumes(const TetMesh& mesh) {
  Eigen::VectorXd volumes(mesh.numTets());
  for (int e = 0; e < mesh.numTets(); ++e) {
    checkTet(mesh, e, "calcTetVolumes");
    const Eigen::Vector3d a = mesh.nodes.col(mesh.tets(0, e));
    volumes[e] = (mesh.nodes.col(mesh.tets(1, e)) - a)
                     .dot((mesh.nodes.col(mesh.tets(2, e)) - a).cross(mesh.nodes.col(mesh.tets(3, e)) - a)) /
                 6.0;
  }
  return volumes;
}

}  // namespace jawsim::fem
