#pragma once
/// @file
/// Wavefront OBJ surface meshes (the format of the ArtiSynth jaw data).

#include <string>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Reads the vertices and faces of an OBJ file, in file order (vertex k is the k-th `v` line, so
/// indices given against the file, e.g. ligament attachments, address the mesh directly).
///  - `v x y z [w]` lines give vertices (an optional 4th value is ignored);
///  - `f` lines accept `a`, `a/b`, `a//c` and `a/b/c` references, 1-based, or negative
///    (relative to the vertices read so far); polygons are fan-triangulated (v0, vi, vi+1);
///  - `vn`, `vt`, `vp`, `g`, `o`, `s`, `usemtl`, `mtllib` and `#` comments are ignored; a line
///    ending in `\` continues on the next; CRLF line endings are tolerated.
/// Units are the file's (the jaw data are in mm).
/// Throws InputError("path:line", ...) for a missing file, malformed numbers, an index out of
/// range, a face with fewer than 3 vertices, unsupported elements (`l`, `p`, curves), or a file
/// without faces.
TriMesh readObj(const std::string& path);

/// Writes `v` and `f` lines (1-based, full double precision `%.17g`, so reading it back gives
/// bit-identical coordinates), atomically (see AtomicFileWriter).
void writeObj(const TriMesh& mesh, const std::string& path);

}  // namespace jawsim::fem
