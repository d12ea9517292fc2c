#pragma once
/// @file
/// Topological and geometric checks of triangle surfaces and tet meshes, with the volumes and
/// areas they rest on. Used before meshing (TetGen needs a closed manifold) and on every tet
/// mesh read from a file (FEM needs positive, non-degenerate tets).

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// The edge and triangle statistics of a triangle surface.
struct SurfaceReport {
  int boundary_edges = 0;     ///< edges used by exactly one triangle (holes)
  int nonmanifold_edges = 0;  ///< edges used by three or more triangles
  /// edges used by exactly two triangles that traverse them in the same direction (one of the
  /// two triangles is flipped relative to the other)
  int inconsistently_oriented_edges = 0;
  /// triangles with a repeated vertex index or with area ≤ 1e-12 × (longest edge)²
  int degenerate_triangles = 0;
  int components = 0;  ///< connected pieces, triangles connected through shared edges
  double signed_volume = 0;  ///< calcSignedVolume, in the surface's units³
  double area = 0;           ///< calcSurfaceArea, in the surface's units²

  /// True when the surface is closed (no boundary edges), edge-manifold, consistently oriented,
  /// free of degenerate triangles and not empty: what TetGen needs for a volume mesh.
  /// (Outward orientation is a separate question: signed_volume > 0.)
  bool isClosedManifold() const;
};

/// Counts boundary, non-manifold and inconsistently oriented edges, degenerate triangles and
/// components, and computes the signed volume and area. O(T log T).
/// Throws InputError("surface: triangle t", ...) for a vertex index out of range.
SurfaceReport checkSurface(const TriMesh& surface);

/// Signed volume enclosed by the surface (divergence theorem, Σ a·(b×c)/6, taken about the
/// vertex centroid for accuracy); positive when the triangles are counter-clockwise seen from
/// outside. Exact for a closed surface; for an open one it depends on that reference point.
double calcSignedVolume(const TriMesh& surface);

/// Total area of the triangles, in the surface's units².
double calcSurfaceArea(const TriMesh& surface);

/// Throws InputError(where, ...) unless checkSurface(surface).isClosedManifold(). The message
/// gives the counts of every defect, names the first offending edge (its two 0-based vertex
/// indices and the triangles using it) or degenerate triangle, and says how to repair it.
void requireClosedManifold(const TriMesh& surface, const std::string& where);

/// Signed volume of tet `tet`: (x_b − x_a)·((x_c − x_a)×(x_d − x_a))/6, positive for jawsim's
/// orientation convention, in the mesh's units³. `tet` and its node indices must be in range
/// (a bug otherwise: std::logic_error).
double calcTetSignedVolume(const TetMesh& mesh, int tet);

/// Sum of the signed tet volumes, in the mesh's units³.
double calcTetMeshVolume(const TetMesh& mesh);

/// Relative volume below which a tet counts as degenerate: |volume| ≤ this × (longest edge)³.
/// (A regular tet has volume ≈ 0.118 × edge³; rounding alone gives about 1e-14.)
constexpr double kDegenerateTetRelativeVolume = 1e-10;

/// Checks that a tet mesh can be used for FEM. Throws InputError(where + ": node k" or
/// where + ": tet t", ...) naming the first problem and counting all of its kind:
///  - no tets at all;
///  - a non-finite node coordinate;
///  - a node index out of range [0, N);
///  - an inverted tet (signed volume < 0), with its node ids, volume and the fix (swap two
///    nodes — when every tet is inverted, the file uses the opposite orientation convention);
///  - a degenerate tet (a repeated node, or |volume| ≤ kDegenerateTetRelativeVolume × edge³).
/// Unreferenced nodes are allowed (no error, no warning).
void requireValidTets(const TetMesh& mesh, const std::string& where);

}  // namespace jawsim::fem
