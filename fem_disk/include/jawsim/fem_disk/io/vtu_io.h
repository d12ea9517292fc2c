#pragma once
/// @file
/// VTK XML unstructured grids (`.vtu`), for ParaView: meshes with point and cell fields.

#include <string>
#include <vector>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// One named field on the points or the cells of a mesh.
struct FieldData {
  std::string name;        ///< shown in ParaView; unique within its point or cell section
  int num_components = 1;  ///< 1: scalar, 3: vector, 9: tensor (row-major), ...
  /// count × num_components values, point- or cell-major: value c of item i is
  /// values[i·num_components + c]. Units are the caller's (say them in the name, e.g. "u_m").
  std::vector<double> values;
};

/// The fields written with, or read from, a mesh.
struct VtuFields {
  std::vector<FieldData> point_data;  ///< one value set per node / vertex
  std::vector<FieldData> cell_data;   ///< one value set per tet / triangle
};

/// Writes a tet mesh (VTK_TETRA cells, type 10) and its fields as an ASCII VTK XML
/// UnstructuredGrid, with coordinates and values at full precision (`%.17g`), atomically (see
/// AtomicFileWriter). Throws InputError naming the file and the field if a field's value count is
/// not count × num_components, its name is empty or repeated, or num_components < 1.
void writeVtu(const std::string& path, const TetMesh& mesh, const VtuFields& fields = {});

/// Writes a triangle surface (VTK_TRIANGLE cells, type 5) and its fields; otherwise as above.
void writeVtu(const std::string& path, const TriMesh& mesh, const VtuFields& fields = {});

/// Reads a tet mesh, and optionally its point and cell fields, from a VTK XML UnstructuredGrid
/// with one piece. Data arrays may be ASCII or inline base64 (`format="binary"`, uncompressed,
/// UInt32 or UInt64 size header, little- or big-endian), of any VTK numeric type.
/// Every cell must be a linear tetrahedron (type 10); tets are taken as written (call
/// requireValidTets to check them).
/// Throws InputError("file:line", ...) for malformed XML, missing or inconsistent arrays,
/// indices out of range, non-finite coordinates, other cell types (naming the cell and the
/// type), and compressed or appended data (saying how to re-export the file).
TetMesh readVtu(const std::string& path, VtuFields* fields = nullptr);

/// Reads a triangle surface, and optionally its point and cell fields, as readVtu reads a tet
/// mesh (what writeVtu writes for a TriMesh, e.g. a run's cartilage frames): every cell must be
/// a linear triangle (type 5). Throws InputError like readVtu, naming other cell types.
TriMesh readSurfaceVtu(const std::string& path, VtuFields* fields = nullptr);

}  // namespace jawsim::fem
