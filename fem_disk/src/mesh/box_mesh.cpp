#include "jawsim/fem_disk/mesh/box_mesh.h"

#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

TetMesh makeBoxTetMesh(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                       const Eigen::Vector3i& divisions) {
  std::ostringstream box;
  box << "lower (" << lower.transpose() << "), upper (" << upper.transpose() << "), divisions ("
      << divisions.transpose() << ")";
  JAWSIM_THROW_UNLESS(
      lower.allFinite() && upper.allFinite() && (lower.array() < upper.array()).all(),
      "makeBoxTetMesh", "the box is empty or not finite: " + box.str(),
      "give lower < upper in every coordinate");
  JAWSIM_THROW_UNLESS((divisions.array() >= 1).all(), "makeBoxTetMesh",
                      "every division must be at least 1: " + box.str(),
                      "give 1 or more hexahedra along each axis");
  // 6·nx·ny·nz overflows int long before the divisions look unreasonable (and even int64 for
  // divisions near INT_MAX): compare in double, which is exact far beyond the cap.
  const double tets_wanted = 6.0 * divisions.x() * divisions.y() * divisions.z();
  if (tets_wanted > static_cast<double>(kMaxBoxTets)) {
    std::ostringstream count;
    if (tets_wanted < 9e18) {
      count << static_cast<long long>(tets_wanted);
    } else {
      count << tets_wanted;
    }
    throw InputError("makeBoxTetMesh",
                     "the box would have 6·nx·ny·nz = " + count.str() + " tets, more than the " +
                         std::to_string(kMaxBoxTets) + " supported: " + box.str(),
                     "use fewer divisions");
  }
  const long long num_tets = 6LL * divisions.x() * divisions.y() * divisions.z();
  const int nx = divisions.x(), ny = divisions.y(), nz = divisions.z();
  auto nodeIndex = [nx, ny](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };

  TetMesh mesh;
  mesh.nodes.resize(3, (nx + 1LL) * (ny + 1LL) * (nz + 1LL));
  const Eigen::Vector3d size = upper - lower;
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        // Exact end points: the last layer is `upper`, not lower + n·(size/n).
        mesh.nodes.col(nodeIndex(i, j, k)) =
            Eigen::Vector3d(i == nx ? upper.x() : lower.x() + size.x() * i / nx,
                            j == ny ? upper.y() : lower.y() + size.y() * j / ny,
                            k == nz ? upper.z() : lower.z() + size.z() * k / nz);
      }
    }
  }
  // Each tet walks from corner (0,0,0) to (1,1,1) of its hex, one axis at a time, in the order
  // of a permutation of the axes; an odd permutation is mirrored, so its last two nodes are
  // swapped to keep the volume positive.
  static constexpr int kAxisOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                            {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  mesh.tets.resize(4, num_tets);
  int tet = 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (int order = 0; order < 6; ++order) {
          int corner[3] = {i, j, k};
          int nodes[4];
          nodes[0] = nodeIndex(corner[0], corner[1], corner[2]);
          for (int step = 0; step < 3; ++step) {
            ++corner[kAxisOrders[order][step]];
            nodes[step + 1] = nodeIndex(corner[0], corner[1], corner[2]);
          }
          if (order >= 3) std::swap(nodes[2], nodes[3]);
          for (int c = 0; c < 4; ++c) mesh.tets(c, tet) = nodes[c];
          ++tet;
        }
      }
    }
  }
  return mesh;
}

}  // namespace jawsim::fem
