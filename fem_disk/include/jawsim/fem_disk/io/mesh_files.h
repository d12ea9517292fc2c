#pragma once
/// @file
/// Mesh reading and writing by file extension, for command-line tools and model files.

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Reads a tet mesh, choosing the format by the (case-insensitive) extension:
/// `.vtu` (readVtu), `.inp` (readAbaqusInp), `.node` or `.ele` (readTetgen of the base name,
/// which reads both files). Fields in a .vtu file are ignored. Tets are taken as written: call
/// requireValidTets to check them. Throws InputError naming the path for an unknown
/// extension (listing the supported ones), or what the reader throws.
TetMesh readTetMesh(const std::string& path);

/// Writes a tet mesh by extension: `.vtu`, `.inp`, or `.node`/`.ele` (writeTetgen of the base
/// name: both files). Throws InputError for an unknown extension.
void writeTetMesh(const TetMesh& mesh, const std::string& path);

/// Reads a triangle surface by extension: `.obj` (readObj) or `.stl` (readStl).
/// Throws InputError for an unknown extension, or what the reader throws.
TriMesh readSurfaceMesh(const std::string& path);

/// Writes a triangle surface by extension: `.obj`, `.stl` (binary, float precision) or `.vtu`
/// (for viewing). Throws InputError for an unknown extension.
void writeSurfaceMesh(const TriMesh& mesh, const std::string& path);

}  // namespace jawsim::fem
