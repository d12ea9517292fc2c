#include "jawsim/fem_disk/mesh/surface_extraction.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

// The faces of a tet (a, b, c, d) with positive orientation, each counter-clockwise seen from
// outside: the face opposite a is (b, c, d), opposite b is (a, d, c), and so on.
constexpr int kOutwardFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceKey {
  int sorted[3];
  bool operator==(const FaceKey& other) const {
    return sorted[0] == other.sorted[0] && sorted[1] == other.sorted[1] &&
           sorted[2] == other.sorted[2];
  }
};

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::uint64_t h = static_cast<std::uint32_t>(key.sorted[0]);
    h = h * 0x9E3779B97F4A7C15ULL + static_cast<std::uint32_t>(key.sorted[1]);
    h = h * 0x9E3779B97F4A7C15ULL + static_cast<std::uint32_t>(key.sorted[2]);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

ExtractedSurface extractSurface(const TetMesh& mesh) {
  const int num_nodes = mesh.numNodes();
  const int num_tets = mesh.numTets();
  for (int e = 0; e < num_tets; ++e) {
    for (int c = 0; c < 4; ++c) {
      const int node = mesh.tets(c, e);
      JAWSIM_THROW_UNLESS(node >= 0 && node < num_nodes, "tet mesh: tet " + std::to_string(e),
                          "node index " + std::to_string(node) + " is outside [0, " +
                              std::to_string(num_nodes) + ")",
                          "correct the connectivity");
    }
  }
  // For every face: how many tets use it, and the first use (tet·4 + local face).
  struct FaceUse {
    int first_use;
    int count;
  };
  std::unordered_map<FaceKey, FaceUse, FaceKeyHash> faces;
  faces.reserve(static_cast<std::size_t>(num_tets) * 3);
  for (int e = 0; e < num_tets; ++e) {
    for (int f = 0; f < 4; ++f) {
      FaceKey key{{mesh.tets(kOutwardFaces[f][0], e), mesh.tets(kOutwardFaces[f][1], e),
                   mesh.tets(kOutwardFaces[f][2], e)}};
      std::sort(key.sorted, key.sorted + 3);
      const auto [it, inserted] = faces.try_emplace(key, FaceUse{4 * e + f, 0});
      if (++it->second.count > 2) {
        throw InputError("tet mesh: face (" + std::to_string(key.sorted[0]) + ", " +
                             std::to_string(key.sorted[1]) + ", " + std::to_string(key.sorted[2]) + ")",
                         "the face is shared by 3 or more tets (tets " +
                             std::to_string(it->second.first_use / 4) + ", " + std::to_string(e) +
                             ", ...)",
                         "give a conforming mesh in which each face joins at most two tets");
      }
      static_cast<void>(inserted);
    }
  }
  // Boundary faces, in (tet, local face) order.
  std::vector<int> boundary_uses;
  for (const auto& [key, use] : faces) {
    if (use.count == 1) boundary_uses.push_back(use.first_use);
  }
  std::sort(boundary_uses.begin(), boundary_uses.end());

  ExtractedSurface result;
  std::vector<int> surface_index_of_node(static_cast<std::size_t>(num_nodes), -1);
  for (int use : boundary_uses) {
    for (int k = 0; k < 3; ++k) surface_index_of_node[mesh.tets(kOutwardFaces[use % 4][k], use / 4)] = 0;
  }
  for (int node = 0; node < num_nodes; ++node) {
    if (surface_index_of_node[node] < 0) continue;
    surface_index_of_node[node] = static_cast<int>(result.surface_to_node.size());
    result.surface_to_node.push_back(node);
  }
  result.surface.vertices.resize(3, static_cast<Eigen::Index>(result.surface_to_node.size()));
  for (std::size_t k = 0; k < result.surface_to_node.size(); ++k) {
    result.surface.vertices.col(static_cast<Eigen::Index>(k)) = mesh.nodes.col(result.surface_to_node[k]);
  }
  result.surface.triangles.resize(3, static_cast<Eigen::Index>(boundary_uses.size()));
  for (std::size_t t = 0; t < boundary_uses.size(); ++t) {
    const int tet = boundary_uses[t] / 4;
    const int face = boundary_uses[t] % 4;
    for (int k = 0; k < 3; ++k) {
      result.surface.triangles(k, static_cast<Eigen::Index>(t)) =
          surface_index_of_node[mesh.tets(kOutwardFaces[face][k], tet)];
    }
  }
  return result;
}

}  // namespace jawsim::fem
