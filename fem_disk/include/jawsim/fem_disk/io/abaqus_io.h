#pragma once
/// @file
/// Abaqus input files (`.inp`): the nodes and the linear tetrahedra (C3D4) of a mesh.

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// Reads the `*NODE` and `*ELEMENT, TYPE=C3D4` blocks of an Abaqus input file.
///  - Keywords and parameters are case-insensitive; `**` lines are comments; every other
///    keyword (`*HEADING`, `*NSET`, `*MATERIAL`, …) is skipped together with its data lines.
///  - Node ids are arbitrary positive integers: nodes are numbered 0, 1, … in order of
///    appearance and the element connectivity is remapped accordingly. Elements may come
///    before the nodes they use.
///  - A keyword line ending in ',' continues on the next line; an element's data may continue
///    over several lines (each ending in ',').
///  - C3D4H (hybrid, same connectivity) is accepted as C3D4.
/// Tets are taken as written (Abaqus C3D4 ordering equals jawsim's positive orientation);
/// call requireValidTets to check them.
/// Throws InputError("file:line", ...) for a missing file, malformed numbers, an element type
/// other than C3D4 (naming the type), duplicate node ids, elements referring to undefined
/// nodes, `*INCLUDE`, or a file without C3D4 elements.
TetMesh readAbaqusInp(const std::string& path);

/// Writes `*HEADING`, `*NODE` (ids 1..N, `%.17g`) and `*ELEMENT, TYPE=C3D4, ELSET=EALL`
/// (ids 1..E), atomically (see AtomicFileWriter).
void writeAbaqusInp(const TetMesh& mesh, const std::string& path);

}  // namespace jawsim::fem
