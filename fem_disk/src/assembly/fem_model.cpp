#include "jawsim/fem_disk/assembly/fem_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/uncoupled_material.h"

namespace jawsim::fem {
namespace {

std::string tetWhere(const std::string& where, int e) { return where + ": tet " + std::to_string(e); }

// Below this relative volume (6√2 V / ℓ_max³) a tet counts as flat: its shape gradients, and
// so its stiffness, would be meaningless.
constexpr double kDegenerateRelativeVolume = 1e-8;

std::string formatValue(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void checkInputs(const TetMesh& mesh, const Material* material, const FemModelOptions& options,
                 const std::string& where) {
  JAWSIM_THROW_UNLESS(material != nullptr, where, "no material was given", "assign a material");
  JAWSIM_THROW_UNLESS(mesh.numTets() > 0 && mesh.numNodes() >= 4, where, "the mesh has no tetrahedra",
                      "give a tetrahedral mesh (or mesh the surface first: `jawsim mesh`)");
  JAWSIM_THROW_UNLESS(std::isfinite(options.density_kg_per_m3) && options.density_kg_per_m3 > 0,
                      where, "density " + formatValue(options.density_kg_per_m3) +
                                 " kg/m³ is not a positive finite number",
                      "give the density in kg/m³ (soft tissue: about 1000–1200)");
  JAWSIM_THROW_UNLESS(std::isfinite(options.rayleigh_mass_per_s) && options.rayleigh_mass_per_s >= 0 &&
                          std::isfinite(options.rayleigh_stiffness_s) && options.rayleigh_stiffness_s >= 0,
                      where, "Rayleigh damping coefficients must be finite and ≥ 0",
                      "give α [1/s] and β [s] ≥ 0");
  for (int n = 0; n < mesh.numNodes(); ++n) {
    JAWSIM_THROW_UNLESS(mesh.nodes.col(n).allFinite(), where + ": node " + std::to_string(n),
                        "the node's coordinates are not finite", "fix or remove the node");
  }
  for (int e = 0; e < mesh.numTets(); ++e) {
    for (int a = 0; a < 4; ++a) {
      const int n = mesh.tets(a, e);
      JAWSIM_THROW_UNLESS(n >= 0 && n < mesh.numNodes(), tetWhere(where, e),
                          "node index " + std::to_string(n) + " is outside 0.." +
                              std::to_string(mesh.numNodes() - 1),
                          "check the element's node list (indices are 0-based here)");
    }
  }
  if (options.volumetric == VolumetricFormulation::kNodal) {
    JAWSIM_THROW_UNLESS(dynamic_cast<const UncoupledMaterial*>(material) != nullptr, where,
                        "the nodal volumetric formulation needs an uncoupled material, not '" +
                            material->getName() + "'",
                        "use mooney-rivlin, or the element formulation");
  }
}

// Sorted, unique lists of neighbours (including the node itself).
using Adjacency = std::vector<std::vector<int>>;

void sortUnique(std::vector<int>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// Upper-triangular 3N×3N pattern with a full 3×3 block for every adjacent node pair.
SparseMatrix buildPattern(const Adjacency& adjacency) {
  const int num_nodes = static_cast<int>(adjacency.size());
  std::vector<int> outer(3 * num_nodes + 1, 0);
  std::vector<int> inner;
  for (int m = 0; m < num_nodes; ++m) {
    for (int k = 0; k < 3; ++k) {
      for (int n : adjacency[m]) {
        if (n > m) break;
        const int rows = (n < m) ? 3 : k + 1;
        for (int i = 0; i < rows; ++i) inner.push_back(3 * n + i);
      }
      outer[3 * m + k + 1] = static_cast<int>(inner.size());
    }
  }
  SparseMatrix pattern(3 * num_nodes, 3 * num_nodes);
  pattern.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern.innerIndexPtr());
  std::fill(pattern.valuePtr(), pattern.valuePtr() + inner.size(), 0.0);
  return pattern;
}


FemModel::AssemblySchedule splitForTwoThreads(const TetMesh& mesh) {
  const Eigen::Vector3d extent = mesh.nodes.rowwise().maxCoeff() - mesh.nodes.rowwise().minCoeff();
  Eigen::Index axis = 0;
  extent.maxCoeff(&axis);
  std::vector<double> coordinate(mesh.numNodes());
  for (int n = 0; n < mesh.numNodes(); ++n) coordinate[n] = mesh.nodes(axis, n);
  std::vector<double> sorted = coordinate;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  FemModel::AssemblySchedule schedule;
  for (int e = 0; e < mesh.numTets(); ++e) {
    int below = 0;
    for (int a = 0; a < 4; ++a) below += coordinate[mesh.tets(a, e)] < median ? 1 : 0;
    if (below == 4) {
      schedule.parts[0].push_back(e);
    } else if (below == 0) {
      schedule.parts[1].push_back(e);
    } else {
      schedule.separator.push_back(e);
    }
  }
  return schedule;
}

}  // namespace

int findUpperEntry(const SparseMatrix& upper, int row, int col) {
  JAWSIM_ASSERT(row <= col && upper.isCompressed());
  const int* begin = upper.innerIndexPtr() + upper.outerIndexPtr()[col];
  const int* end = upper.innerIndexPtr() + upper.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  JAWSIM_ASSERT(it != end && *it == row);
  return static_cast<int>(it - upper.innerIndexPtr());
}

FemModel::FemModel(TetMesh rest_mesh, std::shared_ptr<const Material> material,
                   FemModelOptions options, const std::string& where)
    : mesh_(std::move(rest_mesh)), material_(std::move(material)), options_(options) {
  checkInputs(mesh_, material_.get(), options_, where);
  const int num_nodes = mesh_.numNodes();
  const int num_elements = mesh_.numTets();

  // Rest shape data; an inverted or degenerate rest tet is an input error.
  grad_N_.resize(num_elements);
  rest_volume_.resize(num_elements);
  for (int e = 0; e < num_elements; ++e) {
    const auto node = [&](int a) { return mesh_.nodes.col(mesh_.tets(a, e)); };
    const double V = calcTetShapeGradients(node(0), node(1), node(2), node(3), &grad_N_[e]);
    // Relative volume q = 6√2 V / ℓ_max³ (1 for the regular tet): scale-free, so a sliver is
    // judged by its shape, not by the mesh's unit.
    double longest = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (node(a) - node(b)).norm());
    const double q = 6 * std::sqrt(2.0) * V / (longest * longest * longest);
    const std::string nodes = std::to_string(mesh_.tets(0, e)) + " " + std::to_string(mesh_.tets(1, e)) +
                              " " + std::to_string(mesh_.tets(2, e)) + " " + std::to_string(mesh_.tets(3, e));
    JAWSIM_THROW_UNLESS(q > -kDegenerateRelativeVolume, tetWhere(where, e),
                        "the tet (nodes " + nodes + ") is inverted: its rest volume is " + formatValue(V) + " m³ < 0",
                        "swap two of its nodes to make the orientation positive, or remesh");
    JAWSIM_THROW_UNLESS(q > kDegenerateRelativeVolume, tetWhere(where, e),
                        "the tet (nodes " + nodes + ") is degenerate: volume " + formatValue(V) +
                            " m³, " + formatValue(q) + " of a regular tet with its longest edge",
                        "remove the sliver or remesh with a quality bound (`jawsim mesh --min-ratio`)");
    rest_volume_[e] = V;
  }

  lumped_mass_ = Eigen::VectorXd::Zero(num_nodes);
  const double rho = options_.density_kg_per_m3;
  for (int e = 0; e < num_elements; ++e) {
    for (int a = 0; a < 4; ++a) lumped_mass_[mesh_.tets(a, e)] += rho * rest_volume_[e] / 4;
  }

  // Node adjacency through elements (the 1-ring), and, for the nodal formulation, the 2-ring
  // that its volumetric tangent couples.
  Adjacency node_elements(num_nodes);
  for (int e = 0; e < num_elements; ++e) {
    for (int a = 0; a < 4; ++a) node_elements[mesh_.tets(a, e)].push_back(e);
  }
  Adjacency ring1(num_nodes);
  for (int n = 0; n < num_nodes; ++n) {
    for (int e : node_elements[n]) {
      for (int a = 0; a < 4; ++a) ring1[n].push_back(mesh_.tets(a, e));
    }
    sortUnique(&ring1[n]);
  }
  const bool nodal = options_.volumetric == VolumetricFormulation::kNodal;
  Adjacency coupling = ring1;
  if (nodal) {
    for (int n = 0; n < num_nodes; ++n) {
      for (int p : ring1[n]) coupling[p].insert(coupling[p].end(), ring1[n].begin(), ring1[n].end());
    }
    for (auto& list : coupling) sortUnique(&list);
  }
  for (const std::vector<int>& group : options_.coupled_node_groups) {
    for (int n : group) {
      JAWSIM_THROW_UNLESS(n >= 0 && n < num_nodes, where,
                          "a coupled node group names node " + std::to_string(n) + " of a mesh of " +
                              std::to_string(num_nodes) + " nodes",
                          "use node indices of this mesh");
      coupling[n].insert(coupling[n].end(), group.begin(), group.end());
    }
  }
  if (!options_.coupled_node_groups.empty()) {
    for (auto& list : coupling) sortUnique(&list);
  }
  pattern_ = buildPattern(coupling);

  // Element scatter: the 78 upper-triangle entries of each 12×12 element matrix.
  scatter_.local.reserve(78 * static_cast<size_t>(num_elements));
  scatter_.dest.reserve(78 * static_cast<size_t>(num_elements));
  for (int e = 0; e < num_elements; ++e) {
    for (int r = 0; r < 12; ++r) {
      for (int c = 0; c < 12; ++c) {
        const int R = 3 * mesh_.tets(r / 3, e) + r % 3;
        const int C = 3 * mesh_.tets(c / 3, e) + c % 3;
        if (R > C) continue;
        // Element matrices are filled in their upper node blocks only (calcTetStiffnessUpper),
        // column-major: entry (row, col) with row/3 ≤ col/3 sits at col·12 + row.
        const bool upper_block = r / 3 <= c / 3;
        scatter_.local.push_back(upper_block ? c * 12 + r : r * 12 + c);
        scatter_.dest.push_back(findUpperEntry(pattern_, R, C));
      }
    }
  }
  schedule_ = splitForTwoThreads(mesh_);

  consistent_mass_ = pattern_;
  for (int e = 0; e < num_elements; ++e) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const int na = mesh_.tets(a, e), nb = mesh_.tets(b, e);
        if (na > nb) continue;
        const double m = rho * rest_volume_[e] / 20 * (a == b ? 2 : 1);
        for (int i = 0; i < 3; ++i) consistent_mass_.valuePtr()[findUpperEntry(pattern_, 3 * na + i, 3 * nb + i)] += m;
      }
    }
  }

  if (nodal) {
    nodal_.rest_nodal_volume = Eigen::VectorXd::Zero(num_nodes);
    nodal_.patch_start.assign(1, 0);
    nodal_.dest_start.assign(1, 0);
    nodal_.element_start.assign(1, 0);
    for (int n = 0; n < num_nodes; ++n) {
      const std::vector<int>& patch = ring1[n];
      nodal_.patch_nodes.insert(nodal_.patch_nodes.end(), patch.begin(), patch.end());
      nodal_.patch_start.push_back(static_cast<int>(nodal_.patch_nodes.size()));
      nodal_.elements.insert(nodal_.elements.end(), node_elements[n].begin(), node_elements[n].end());
      nodal_.element_start.push_back(static_cast<int>(nodal_.elements.size()));
      for (int e : node_elements[n]) nodal_.rest_nodal_volume[n] += rest_volume_[e] / 4;
      const int dofs = 3 * static_cast<int>(patch.size());
      for (int c = 0; c < dofs; ++c) {
        const int C = 3 * patch[c / 3] + c % 3;
        for (int q = 0; 3 * q <= c; ++q) {
          const int first = findUpperEntry(pattern_, 3 * patch[q], C);
          const int last_row = std::min(3 * q + 2, c);
          JAWSIM_ASSERT(findUpperEntry(pattern_, 3 * patch[q] + last_row - 3 * q, C) == first + last_row - 3 * q);
          nodal_.dest.push_back(first);
        }
      }
      nodal_.dest_start.push_back(static_cast<int>(nodal_.dest.size()));
    }
  }
}

Eigen::VectorXd FemModel::getRestPositions() const {
  return Eigen::Map<const Eigen::VectorXd>(mesh_.nodes.data(), mesh_.nodes.size());
}

}  // namespace jawsim::fem
