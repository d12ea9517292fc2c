#pragma once
/// @file
/// Icosphere surfaces, for tests and demos.

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// A closed sphere surface: an icosahedron whose triangles are each split into 4, `subdivisions`
/// times, with every vertex projected onto the sphere. 10·4ⁿ + 2 vertices and 20·4ⁿ triangles,
/// oriented outward (counter-clockwise seen from outside). The first 12 vertices are the
/// icosahedron's. Units are the caller's.
/// Throws InputError("makeIcosphere", ...) unless radius > 0 is finite, the centre is finite
/// and 0 ≤ subdivisions ≤ 8.
TriMesh makeIcosphere(double radius, int subdivisions,
                      const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

}  // namespace jawsim::fem
