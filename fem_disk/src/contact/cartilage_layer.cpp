#include "jawsim/fem_disk/contact/cartilage_layer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"

namespace jawsim::fem {

namespace {

// Through-thickness ray: hit within this many nominal thicknesses, on a triangle whose normal has
// a cosine ≤ kOppositeCosine with the source triangle's.
constexpr double kMaxRayThicknesses = 4.0;
constexpr double kOppositeCosine = -0.5;
// Face triangles are connected across an edge only where their normals differ by less than 90°:
// where the faces meet at a tapered (knife) edge, the crease separates them.
constexpr double kSmoothCosine = 0.0;
// A component whose ray partners lie in itself for more than this fraction of its rays means the
// two faces are connected: refuse.
constexpr double kMaxSelfPairing = 0.02;

Eigen::Vector3d corner(const TriMesh& m, int t, int k) { return m.vertices.col(m.triangles(k, t)); }

Eigen::Vector3d calcAreaVector(const TriMesh& m, int t) {
  return 0.5 * (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0));
}

// For every (triangle, edge k) the neighbouring triangle across it, or −1 (boundary). Assumes an
// edge-manifold surface (checked by the callers).
std::vector<int> buildEdgeNeighbours(const TriMesh& m) {
  struct Use {
    int low, high, slot;
  };
  std::vector<Use> uses;
  uses.reserve(3 * static_cast<size_t>(m.numTriangles()));
  for (int t = 0; t < m.numTriangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles(k, t), b = m.triangles((k + 1) % 3, t);
      uses.push_back({std::min(a, b), std::max(a, b), 3 * t + k});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return x.low != y.low ? x.low < y.low : (x.high != y.high ? x.high < y.high : x.slot < y.slot);
  });
  std::vector<int> neighbour(uses.size(), -1);
  for (size_t i = 0; i + 1 < uses.size(); ++i) {
    if (uses[i].low == uses[i + 1].low && uses[i].high == uses[i + 1].high) {
      neighbour[static_cast<size_t>(uses[i].slot)] = uses[i + 1].slot / 3;
      neighbour[static_cast<size_t>(uses[i + 1].slot)] = uses[i].slot / 3;
      ++i;
    }
  }
  return neighbour;
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

// The ray c + s·dir (s > 0) from a point on the shell, by sphere tracing on the shell's BVH:
// the distance to the surface bounds an empty ball, so stepping by it never skips a crossing.
struct RayHit {
  int triangle = -1;
  double length = 0;
};
RayHit traceRay(const TriangleBvh& bvh, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                double max_length, double start, double tolerance, int own_triangle) {
  double s = start;
  int hint = own_triangle;
  for (int iteration = 0; iteration < 200 && s <= max_length; ++iteration) {
    const TriangleBvh::ClosestPoint cp = bvh.findClosestPoint(origin + s * dir, hint);
    if (cp.distance < tolerance) return {cp.triangle, s};
    hint = cp.triangle;
    s += cp.distance;
  }
  return {};
}

}  // namespace

CartilageLayer::CartilageLayer(TriMesh articular, std::string source)
    : source_(std::move(source)), articular_(std::move(articular)), bvh_(articular_) {
  computeNormals();
}

void CartilageLayer::computeNormals() {
  const int num_triangles = articular_.numTriangles();
  const int num_vertices = articular_.numVertices();
  triangle_normals_.resize(3, num_triangles);
  vertex_normals_ = Eigen::Matrix3Xd::Zero(3, num_vertices);
  edge_normals_.resize(3, 3 * num_triangles);
  boundary_edge_.assign(3 * static_cast<size_t>(num_triangles), 0);
  boundary_vertex_.assign(static_cast<size_t>(num_vertices), 0);
  articular_area_ = 0;
  for (int t = 0; t < num_triangles; ++t) {
    const Eigen::Vector3d area_vector = calcAreaVector(articular_, t);
    articular_area_ += area_vector.norm();
    triangle_normals_.col(t) = area_vector.normalized();
    for (int k = 0; k < 3; ++k) {  // angle-weighted vertex pseudo-normals
      const Eigen::Vector3d e1 = corner(articular_, t, (k + 1) % 3) - corner(articular_, t, k);
      const Eigen::Vector3d e2 = corner(articular_, t, (k + 2) % 3) - corner(articular_, t, k);
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      vertex_normals_.col(articular_.triangles(k, t)) += angle * triangle_normals_.col(t);
    }
  }
  for (int v = 0; v < num_vertices; ++v) {
    const double norm = vertex_normals_.col(v).norm();
    if (norm > 0) vertex_normals_.col(v) /= norm;
  }
  const std::vector<int> neighbour = buildEdgeNeighbours(articular_);
  for (int t = 0; t < num_triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int other = neighbour[static_cast<size_t>(3 * t + k)];
      if (other < 0) {
        edge_normals_.col(3 * t + k) = triangle_normals_.col(t);
        boundary_edge_[static_cast<size_t>(3 * t + k)] = 1;
        boundary_vertex_[static_cast<size_t>(articular_.triangles(k, t))] = 1;
        boundary_vertex_[static_cast<size_t>(articular_.triangles((k + 1) % 3, t))] = 1;
      } else {
        edge_normals_.col(3 * t + k) = (triangle_normals_.col(t) + triangle_normals_.col(other)).normalized();
      }
    }
  }
}

CartilageLayer CartilageLayer::fromArticularSurface(const TriMesh& surface, double thickness,
                                                    const std::string& source) {
  JAWSIM_THROW_UNLESS(std::isfinite(thickness) && thickness > 0, source,
                      "the layer thickness " + std::to_string(thickness) + " is not positive and finite",
                      "give the EF layer thickness h > 0 in the surface's units");
  JAWSIM_THROW_UNLESS(surface.numTriangles() > 0, source, "the articular surface has no triangles",
                      "give a non-empty surface");
  const SurfaceReport report = checkSurface(surface);  // throws for indices out of range
  JAWSIM_THROW_UNLESS(surface.vertices.allFinite(), source, "a vertex coordinate is not finite",
                      "repair the mesh");
  JAWSIM_THROW_UNLESS(report.nonmanifold_edges == 0 && report.inconsistently_oriented_edges == 0 &&
                          report.degenerate_triangles == 0,
                      source,
                      "the articular surface has " + std::to_string(report.nonmanifold_edges) +
                          " non-manifold edges, " + std::to_string(report.inconsistently_oriented_edges) +
                          " inconsistently oriented edges and " +
                          std::to_string(report.degenerate_triangles) + " degenerate triangles",
                      "give an edge-manifold, consistently oriented surface without degenerate triangles");
  CartilageLayer layer(surface, source);
  layer.thickness_ = thickness;
  layer.ray_thickness_ = thickness;
  layer.articular_to_shell_.resize(static_cast<size_t>(surface.numTriangles()));
  std::iota(layer.articular_to_shell_.begin(), layer.articular_to_shell_.end(), 0);
  return layer;
}

CartilageLayer CartilageLayer::fromClosedShell(const TriMesh& shell, const Eigen::Matrix3Xd& joint_side_points,
                                               const std::string& source) {
  JAWSIM_THROW_UNLESS(joint_side_points.cols() > 0 && joint_side_points.allFinite(), source,
                      "the joint-side points are missing or not finite",
                      "give finite points on the joint side of the layer (e.g. the surface nodes of the disk it touches)");
  JAWSIM_THROW_UNLESS(shell.vertices.allFinite(), source, "a vertex coordinate is not finite",
                      "repair the mesh");
  requireClosedManifold(shell, source);
  const double volume = calcSignedVolume(shell);
  const double area = calcSurfaceArea(shell);
  JAWSIM_THROW_UNLESS(volume > 0, source,
                      "the shell encloses a non-positive volume (" + std::to_string(volume) +
                          "): its triangles are oriented inwards",
                      "reverse the winding of every triangle (normals must point out of the cartilage)");
  const double nominal_thickness = 2 * volume / area;
  const int num_triangles = shell.numTriangles();

  // 1–2. Through-thickness rays.
  const TriangleBvh shell_bvh(shell);
  Eigen::Matrix3Xd normals(3, num_triangles);
  std::vector<double> areas(static_cast<size_t>(num_triangles));
  for (int t = 0; t < num_triangles; ++t) {
    const Eigen::Vector3d av = calcAreaVector(shell, t);
    areas[static_cast<size_t>(t)] = av.norm();
    normals.col(t) = av.normalized();
  }
  std::vector<int> partner(static_cast<size_t>(num_triangles), -1);
  std::vector<double> ray_length(static_cast<size_t>(num_triangles), 0.0);
  for (int t = 0; t < num_triangles; ++t) {
    const Eigen::Vector3d centroid = (corner(shell, t, 0) + corner(shell, t, 1) + corner(shell, t, 2)) / 3;
    const RayHit hit = traceRay(shell_bvh, centroid, -normals.col(t), kMaxRayThicknesses * nominal_thickness,
                                1e-3 * nominal_thickness, 1e-4 * nominal_thickness, t);
    if (hit.triangle >= 0 && hit.triangle != t &&
        normals.col(t).dot(normals.col(hit.triangle)) <= kOppositeCosine) {
      partner[static_cast<size_t>(t)] = hit.triangle;
      ray_length[static_cast<size_t>(t)] = hit.length;
    }
  }

  // 3. Edge-connected components of the face triangles.
  const std::vector<int> neighbour = buildEdgeNeighbours(shell);
  std::vector<int> parent(static_cast<size_t>(num_triangles));
  std::iota(parent.begin(), parent.end(), 0);
  for (int t = 0; t < num_triangles; ++t) {
    if (partner[static_cast<size_t>(t)] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int other = neighbour[static_cast<size_t>(3 * t + k)];
      if (other >= 0 && partner[static_cast<size_t>(other)] >= 0 &&
          normals.col(t).dot(normals.col(other)) > kSmoothCosine) {
        parent[static_cast<size_t>(findRoot(parent, t))] = findRoot(parent, other);
      }
    }
  }
  std::vector<int> component(static_cast<size_t>(num_triangles), -1);
  std::vector<int> root_to_component(static_cast<size_t>(num_triangles), -1);
  std::vector<double> component_area;
  for (int t = 0; t < num_triangles; ++t) {
    if (partner[static_cast<size_t>(t)] < 0) continue;
    const int root = findRoot(parent, t);
    int& c = root_to_component[static_cast<size_t>(root)];
    if (c < 0) {
      c = static_cast<int>(component_area.size());
      component_area.push_back(0.0);
    }
    component[static_cast<size_t>(t)] = c;
    component_area[static_cast<size_t>(c)] += areas[static_cast<size_t>(t)];
  }
  const int num_components = static_cast<int>(component_area.size());
  JAWSIM_THROW_UNLESS(num_components >= 2, source,
                      "no two opposite faces were found (" + std::to_string(num_components) +
                          " face component(s); nominal thickness 2V/A = " + std::to_string(nominal_thickness) +
                          ")",
                      "give a closed thin shell (the cartilage layer with its articular and bone-side faces), "
                      "or build the layer from its articular surface and a thickness");
  // Pair counts between components, and self-pairing.
  std::vector<std::vector<std::pair<int, double>>> pairs(static_cast<size_t>(num_components));
  std::vector<double> self_pairs(static_cast<size_t>(num_components), 0.0), all_pairs(static_cast<size_t>(num_components), 0.0);
  for (int t = 0; t < num_triangles; ++t) {
    const int c = component[static_cast<size_t>(t)];
    if (c < 0) continue;
    const int d = component[static_cast<size_t>(partner[static_cast<size_t>(t)])];
    if (d < 0) continue;  // partner is rim
    all_pairs[static_cast<size_t>(c)] += 1;
    if (d == c) {
      self_pairs[static_cast<size_t>(c)] += 1;
      continue;
    }
    pairs[static_cast<size_t>(c)].push_back({d, areas[static_cast<size_t>(t)]});
    pairs[static_cast<size_t>(d)].push_back({c, areas[static_cast<size_t>(t)]});
  }
  for (int c = 0; c < num_components; ++c) {
    if (self_pairs[static_cast<size_t>(c)] > kMaxSelfPairing * all_pairs[static_cast<size_t>(c)] &&
        component_area[static_cast<size_t>(c)] > 0.05 * area) {
      std::ostringstream os;
      os << "the articular and bone-side faces are connected: " << self_pairs[static_cast<size_t>(c)] << " of "
         << all_pairs[static_cast<size_t>(c)] << " through-thickness rays of one face component (area "
         << component_area[static_cast<size_t>(c)] << ") end on the same component";
      throw InputError(source, os.str(),
                       "check that the shell is a thin layer with a distinct rim, or build the layer from its "
                       "articular surface and a thickness");
    }
  }
  // 2-colour the components through their pairs, largest first.
  std::vector<int> order(static_cast<size_t>(num_components));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return component_area[static_cast<size_t>(a)] > component_area[static_cast<size_t>(b)];
  });
  std::vector<int> colour(static_cast<size_t>(num_components), -1);
  colour[static_cast<size_t>(order[0])] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int c : order) {
      if (colour[static_cast<size_t>(c)] >= 0) continue;
      double weight[2] = {0, 0};
      for (const auto& [d, w] : pairs[static_cast<size_t>(c)]) {
        if (colour[static_cast<size_t>(d)] >= 0) weight[colour[static_cast<size_t>(d)]] += w;
      }
      if (weight[0] + weight[1] > 0) {
        colour[static_cast<size_t>(c)] = weight[0] >= weight[1] ? 1 : 0;
        changed = true;
      }
    }
  }
  // 4. Which colour faces the joint space: every joint-side point votes for the colour of the
  // shell triangle nearest to it, if it lies on that triangle's outer side (points inside the
  // shell's material do not vote); the majority is the articular face.
  double colour_area[2] = {0, 0};
  for (int t = 0; t < num_triangles; ++t) {
    const int c = component[static_cast<size_t>(t)];
    if (c >= 0 && colour[static_cast<size_t>(c)] >= 0) colour_area[colour[static_cast<size_t>(c)]] += areas[static_cast<size_t>(t)];
  }
  JAWSIM_THROW_UNLESS(colour_area[1] > 0, source, "only one face of the shell was found",
                      "give a closed thin shell with an articular and a bone-side face");
  int votes[2] = {0, 0};
  int hint = -1;
  for (Eigen::Index k = 0; k < joint_side_points.cols(); ++k) {
    const TriangleBvh::ClosestPoint nearest = shell_bvh.findClosestPoint(joint_side_points.col(k), hint);
    hint = nearest.triangle;
    const int c = component[static_cast<size_t>(nearest.triangle)];
    if (c < 0 || colour[static_cast<size_t>(c)] < 0) continue;  // nearest to the rim: no vote
    if ((joint_side_points.col(k) - nearest.point).dot(normals.col(nearest.triangle)) <= 0) continue;
    ++votes[colour[static_cast<size_t>(c)]];
  }
  JAWSIM_THROW_UNLESS(votes[0] + votes[1] > 0, source,
                      "none of the " + std::to_string(joint_side_points.cols()) +
                          " joint-side points lies outside the shell near one of its faces",
                      "give points on the joint side of the layer (e.g. the surface nodes of the disk it touches)");
  const int articular_colour = votes[0] >= votes[1] ? 0 : 1;

  // Assemble the classification and the articular mesh.
  std::vector<CartilageFace> faces(static_cast<size_t>(num_triangles), CartilageFace::kRim);
  std::vector<int> articular_to_shell;
  std::vector<double> articular_rays;
  double bone_side_area = 0, rim_area = 0;
  for (int t = 0; t < num_triangles; ++t) {
    const int c = component[static_cast<size_t>(t)];
    const int k = c < 0 ? -1 : colour[static_cast<size_t>(c)];
    if (k == articular_colour) {
      faces[static_cast<size_t>(t)] = CartilageFace::kArticular;
      articular_to_shell.push_back(t);
      articular_rays.push_back(ray_length[static_cast<size_t>(t)]);
    } else if (k >= 0) {
      faces[static_cast<size_t>(t)] = CartilageFace::kBoneSide;
      bone_side_area += areas[static_cast<size_t>(t)];
    } else {
      rim_area += areas[static_cast<size_t>(t)];
    }
  }
  TriMesh articular;
  std::vector<int> shell_to_articular(static_cast<size_t>(shell.numVertices()), -1);
  int num_vertices = 0;
  for (int t : articular_to_shell) {
    for (int k = 0; k < 3; ++k) {
      int& v = shell_to_articular[static_cast<size_t>(shell.triangles(k, t))];
      if (v < 0) v = num_vertices++;
    }
  }
  articular.vertices.resize(3, num_vertices);
  for (int v = 0; v < shell.numVertices(); ++v) {
    if (shell_to_articular[static_cast<size_t>(v)] >= 0) articular.vertices.col(shell_to_articular[static_cast<size_t>(v)]) = shell.vertices.col(v);
  }
  articular.triangles.resize(3, static_cast<Eigen::Index>(articular_to_shell.size()));
  for (size_t i = 0; i < articular_to_shell.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      articular.triangles(k, static_cast<Eigen::Index>(i)) = shell_to_articular[static_cast<size_t>(shell.triangles(k, articular_to_shell[i]))];
    }
  }
  CartilageLayer layer(std::move(articular), source);
  layer.thickness_ = nominal_thickness;
  std::nth_element(articular_rays.begin(), articular_rays.begin() + static_cast<std::ptrdiff_t>(articular_rays.size() / 2),
                   articular_rays.end());
  layer.ray_thickness_ = articular_rays[articular_rays.size() / 2];
  layer.shell_faces_ = std::move(faces);
  layer.articular_to_shell_ = std::move(articular_to_shell);
  layer.bone_side_area_ = bone_side_area;
  layer.rim_area_ = rim_area;
  return layer;
}

}  // namespace jawsim::fem
