#pragma once
/// @file
/// Rigid transforms and uniform scaling of meshes in place (e.g. mm → m, file → world frame).
/// None of them changes the topology or the vertex order.

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Multiplies every vertex position by `factor` (e.g. 1e-3 for mm → m). Throws
/// InputError("scaleInPlace", ...) unless `factor` is finite and > 0 (a negative factor would
/// turn the surface inside out).
void scaleInPlace(TriMesh& mesh, double factor);

/// Multiplies every node position by `factor`; as above (a negative factor would invert
/// every tet).
void scaleInPlace(TetMesh& mesh, double factor);

/// x ← R·x + t for every vertex. R must be a proper rotation (RᵀR = I to 1e-6, det R > 0), so
/// that orientation, areas and volumes are kept; throws InputError("transformInPlace", ...)
/// otherwise, or for non-finite input.
void transformInPlace(TriMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// x ← R·x + t for every node; as above.
void transformInPlace(TetMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

}  // namespace jawsim::fem
