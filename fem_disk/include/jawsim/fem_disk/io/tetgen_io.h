#pragma once
/// @file
/// TetGen's `.node`, `.ele` and `.face` files
/// (https://wias-berlin.de/software/tetgen/fformats.html).

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// readTetgenFace's `num_nodes` when the node count is not known (no upper bound is checked).
inline constexpr long long kUnknownNodeCount = -1;

/// Reads `base_path + ".node"` and `base_path + ".ele"`.
///  - `.node`: `<#points> 3 <#attributes> <0|1 boundary marker>`, then `<index> x y z [attributes]
///    [marker]`; the first point's index (0 or 1) sets the numbering of both files, and indices
///    must then run consecutively;
///  - `.ele`: `<#tets> 4 <#attributes>`, then `<index> n1 n2 n3 n4 [attributes]` (10-node tets
///    are refused);
///  - `#` starts a comment; blank lines are skipped; attributes and markers are ignored.
/// Node k of the result is the k-th point of the file. Tets are taken as written (TetGen writes
/// positively oriented tets); call requireValidTets to check them.
/// Throws InputError("file:line", ...) for missing files, malformed or truncated files, header
/// counts above INT_MAX, and node indices out of range. Memory is allocated for at most as many
/// entries as the file has lines left, so a corrupt count (1e9 in a small file) is reported as a
/// truncated file, not as std::bad_alloc.
TetMesh readTetgen(const std::string& base_path);

/// Reads a TetGen `.face` file (`<#faces> <0|1 marker>`, then `<index> a b c [marker]`).
/// The triangles' indices are converted to 0-based by subtracting `first_index` (the first
/// point index of the matching `.node` file: 0 or 1). The result holds the triangles only:
/// `vertices` is left empty, because the corners are nodes of the tet mesh; set
/// `vertices = tet_mesh.nodes` to use it as a surface. Orientation is TetGen's.
/// `num_nodes` is the number of points of the matching `.node` file (`TetMesh::numNodes()`):
/// a corner outside [first_index, first_index + num_nodes) is refused. Pass kUnknownNodeCount
/// (the default) to check only the lower bound.
/// Throws InputError("file:line", ...) for malformed or truncated files (as readTetgen: counts
/// above INT_MAX are refused, memory is bounded by the file's lines), or node indices out of
/// range.
TriMesh readTetgenFace(const std::string& face_path, int first_index,
                       long long num_nodes = kUnknownNodeCount);

/// Writes `base_path + ".node"` and `base_path + ".ele"`, 0-based, coordinates `%.17g`,
/// each file atomically (see AtomicFileWriter).
void writeTetgen(const TetMesh& mesh, const std::string& base_path);

}  // namespace jawsim::fem
