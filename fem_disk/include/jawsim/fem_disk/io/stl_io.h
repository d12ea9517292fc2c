#pragma once
/// @file
/// STL surface meshes, ASCII and binary.

#include <string>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// The two STL encodings.
enum class StlEncoding { kAscii, kBinary };

/// Reads an STL file, detecting the encoding: binary exactly when the file size is 84 + 50·n,
/// with n the triangle count stored at byte 80 (a binary header may itself start with "solid",
/// so the leading word alone is not trusted); otherwise ASCII (`solid` … `endsolid`).
/// STL stores each triangle's corners separately; corners with bit-identical coordinates are
/// merged into one vertex (−0 and +0 count as equal), numbered in order of first appearance.
/// The stored facet normals are ignored: orientation comes from the corner order.
/// Throws InputError naming the file and the line (ASCII) or the triangle (binary) for
/// truncated files, malformed numbers, non-finite coordinates or a loop without 3 vertices.
TriMesh readStl(const std::string& path);

/// Writes an STL file atomically (see AtomicFileWriter). Facet normals are computed from the
/// corner order (zero for degenerate triangles). Binary stores 32-bit floats, so coordinates are
/// rounded to float; ASCII writes `%.17g` and round-trips doubles exactly.
void writeStl(const TriMesh& mesh, const std::string& path,
              StlEncoding encoding = StlEncoding::kBinary);

}  // namespace jawsim::fem
