#pragma once
/// @file
/// Structured tet meshes of axis-aligned boxes, for tests, verification problems and demos.

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// A box [lower, upper] divided into divisions.x × divisions.y × divisions.z hexahedra, each
/// split into 6 positively oriented tets along its main diagonal (Kuhn/Freudenthal split: every
/// hex is split the same way, so the mesh is conforming across hexes).
/// Node (i, j, k) of the grid (i along x) has index i + (nx+1)·(j + (ny+1)·k) and position
/// lower + (i/nx, j/ny, k/nz) ⊙ (upper − lower). Units are the caller's.
/// Throws InputError("makeBoxTetMesh", ...) unless lower < upper component-wise, both finite,
/// and every division ≥ 1.
TetMesh makeBoxTetMesh(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                       const Eigen::Vector3i& divisions);

}  // namespace jawsim::fem
