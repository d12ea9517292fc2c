#pragma once
/// @file
/// Structured tet meshes of axis-aligned boxes, for tests, verification problems and demos.

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// The most tets makeBoxTetMesh generates (6·nx·ny·nz): 2·10⁷ tets are ~1 GB of mesh and far
/// beyond what the solvers handle; the cap also keeps every node and tet index inside an int.
inline constexpr long long kMaxBoxTets = 20'000'000;

/// A box [lower, upper] divided into divisions.x × divisions.y × divisions.z hexahedra, each
/// split into 6 positively oriented tets along its main diagonal (Kuhn/Freudenthal split: every
/// hex is split the same way, so the mesh is conforming across hexes).
/// Node (i, j, k) of the grid (i along x) has index i + (nx+1)·(j + (ny+1)·k) and position
/// lower + (i/nx, j/ny, k/nz) ⊙ (upper − lower). Units are the caller's.
/// Throws InputError("makeBoxTetMesh", ...) unless lower < upper component-wise, both finite,
/// every division ≥ 1, and 6·nx·ny·nz ≤ kMaxBoxTets (computed without overflow).
TetMesh makeBoxTetMesh(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                       const Eigen::Vector3i& divisions);

}  // namespace jawsim::fem
