#pragma once
/// @file
/// Tetrahedron quality measures, as TetGen reports them and as the paper reports its disk
/// meshes (mean radius-edge ratio, mean maximum dihedral angle).
///
/// Radius-edge ratio ρ = R / l_min, R the circumradius and l_min the shortest edge (Shewchuk,
/// "Tetrahedral mesh generation by Delaunay refinement", SoCG 1998; TetGen's `-q` bound). The
/// regular tet has the smallest possible value, √6/4 ≈ 0.612. Large ρ flags needles and caps, but
/// NOT slivers (four nearly coplanar points near a circle keep ρ ≈ 0.7): use the dihedral angles
/// for those. Dihedral angles are the interior angles between the two faces at each of the six
/// edges; 70.53° (acos 1/3) for all six in the regular tet, → 0° and → 180° for flat tets.

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace jawsim::fem {

/// Quality of one tet.
struct TetQuality {
  double radius_edge_ratio;  ///< R / l_min (dimensionless); +∞ for a flat or collapsed tet.
  double min_dihedral_deg;   ///< smallest of the 6 dihedral angles [degrees].
  double max_dihedral_deg;   ///< largest of the 6 dihedral angles [degrees].
  double volume;             ///< signed volume (b−a)·((c−a)×(d−a))/6, cube of the input unit.
};

/// Quality of the tet (a, b, c, d). Dihedral angle at edge (i, j) with opposite vertices k, l:
/// the angle between n_k = e × (x_k − x_i) and n_l = e × (x_l − x_i), e = x_j − x_i, computed as
/// atan2(|n_k × n_l|, n_k · n_l), which stays accurate near 0° and 180° where acos does not.
/// Circumradius from the closed form R = |‖u‖²(v×w) + ‖v‖²(w×u) + ‖w‖²(u×v)| / (2 |u·(v×w)|)
/// with u, v, w the edges from a. The angles and R do not depend on the orientation; an
/// inverted tet shows only as a negative volume. A zero-volume tet gives ρ = +∞ (its angles are
/// still computed; an edge of zero length contributes 0°).
/// @throws InputError if a coordinate is not finite.
TetQuality calcTetQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                          const Eigen::Vector3d& d);

/// Minimum, maximum and arithmetic mean (each tet counts once, as TetGen and the paper report).
struct QualityStats {
  double min;
  double max;
  double mean;
};

/// Quality over a whole mesh.
struct MeshQualityReport {
  int tets;                          ///< number of tets measured.
  QualityStats radius_edge_ratio;    ///< of each tet's R / l_min.
  QualityStats min_dihedral_deg;     ///< of each tet's smallest dihedral angle [degrees].
  QualityStats max_dihedral_deg;     ///< of each tet's largest dihedral angle [degrees].
  double volume;                     ///< sum of the signed tet volumes (cube of the mesh unit).
  int non_positive_volume_tets;      ///< tets with volume ≤ 0 (inverted or flat).
};

/// Quality statistics of every tet of `mesh` (see calcTetQuality). A single flat tet makes
/// the ratio's max and mean +∞, on purpose: it must not be averaged away.
/// @throws InputError if the mesh has no tets, a tet refers to a missing node, or a node used
///         by a tet has a non-finite coordinate (naming the tet and node).
MeshQualityReport calcMeshQuality(const TetMesh& mesh);

/// Signed volume of every tet [cube of the mesh unit], e.g. as weights for
/// averageElementsToNodes. @throws InputError like calcMeshQuality (an empty mesh is allowed).
Eigen::VectorXd calcTetVolumes(const TetMesh& mesh);

}  // namespace jawsim::fem
