#pragma once
/// @file
/// TetGen's `.node`, `.ele` and `.face` files (https://wias-berlin.de/software/tetgen/fformats.html).

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Reads `base_path + ".node"` and `base_path + ".ele"`.
///  - `.node`: `<#points> 3 <#attributes> <0|1 boundary marker>`, then `<index> x y z [attributes]
///    [marker]`; the first point's index (0 or 1) sets the numbering of both files, and indices
///    must then run consecutively;
///  - `.ele`: `<#tets> 4 <#attributes>`, then `<index> n1 n2 n3 n4 [attributes]` (10-node tets
///    are refused);
///  - `#` starts a comment; blank lines are skipped; attributes and markers are ignored.
/// Node k of the result is the k-th point of the file. Tets are taken as written (TetGen writes
/// positively oriented tets); call requireValidTets to check them.
/// Throws InputError("file:line", ...) for missing files, malformed or truncated files and
/// node indices out of range.
TetMesh readTetgen(const std::string& base_path);

/// Reads a TetGen `.face` file (`<#faces> <0|1 marker>`, then `<index> a b c [marker]`).
/// The triangles' indices are converted to 0-based by subtracting `first_index` (the first
/// point index of the matching `.node` file: 0 or 1). The result holds the triangles only:
/// `vertices` is left empty, because the corners are nodes of the tet mesh; set
/// `vertices = tet_mesh.nodes` to use it as a surface. Orientation is TetGen's.
/// Throws InputError("file:line", ...) for malformed or truncated files or negative indices.
TriMesh readTetgenFace(const std::string& face_path, int first_index);

/// Writes `base_path + ".node"` and `base_path + ".ele"`, 0-based, coordinates `%.17g`,
/// each file atomically (see AtomicFileWriter).
void writeTetgen(const TetMesh& mesh, const std::string& base_path);

}  // namespace jawsim::fem
