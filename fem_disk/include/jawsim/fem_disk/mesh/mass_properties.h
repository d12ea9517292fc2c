#pragma once
/// @file
/// Mass properties of solids bounded by closed triangle surfaces, and of rigid assemblies of
/// such solids: volume, centroid and inertia tensor for a uniform density.
///
/// The volume integrals ∫1, ∫x, ∫x², ∫xy … over the solid are turned into sums over the surface
/// triangles by the divergence theorem and evaluated exactly for each (flat) triangle with the
/// polynomial subexpressions of D. Eberly, "Polyhedral Mass Properties (Revisited)",
/// Geometric Tools (2002), itself a simplification of B. Mirtich, "Fast and Accurate
/// Computation of Polyhedral Mass Properties", J. Graphics Tools 1(2):31–50 (1996). The result
/// is exact (to rounding) for the polyhedron the triangles bound.
///
/// Inertia convention (as Simbody's and URDF's): I = ∫ ρ (|r|² 1 − r rᵀ) dV, so the products of
/// inertia are the negated integrals, Ixy = −∫ρ x y dV.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// The geometry of a solid of unit density: what the density multiplies.
struct SolidMassProperties {
  double volume = 0;                               ///< [L³], > 0
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< volume centroid [L]
  /// Inertia tensor about the centroid for density 1 [L⁵]; multiply by the density (or use
  /// getInertiaForMass) for the physical inertia.
  Eigen::Matrix3d unit_density_inertia = Eigen::Matrix3d::Zero();

  /// The inertia about the centroid [mass unit · L²] when the solid has mass `mass` spread
  /// uniformly (density = mass / volume).
  Eigen::Matrix3d getInertiaForMass(double mass) const { return unit_density_inertia * (mass / volume); }
};

/// Volume, centroid and unit-density inertia of the solid bounded by `closed_surface` (units of
/// the mesh: L). The integrals are taken about the vertex average to keep rounding small for a
/// solid far from the origin.
/// @param source names the mesh in error messages (its file, or what built it).
/// @throws InputError(source, ...) if the surface is not a closed, consistently oriented,
///         edge-manifold surface (requireClosedManifold), or its signed volume is not positive
///         (inward oriented: the fix is to reverse every triangle).
SolidMassProperties calcSolidMassProperties(const TriMesh& closed_surface, const std::string& source);

/// A rigid mass distribution: total mass, centre of mass and inertia about the centre of mass,
/// all in one frame (units: the caller's, e.g. kg, mm, kg·mm²).
struct RigidMass {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();
};

/// A solid's RigidMass for a given total mass (uniform density mass/volume).
RigidMass makeRigidMass(const SolidMassProperties& solid, double mass);

/// The inertia of `body` about `point` (same frame): the parallel axis theorem,
/// I_P = I_com + m (|d|² 1 − d dᵀ), d = com − point (Steiner).
Eigen::Matrix3d calcInertiaAboutPoint(const RigidMass& body, const Eigen::Vector3d& point);

/// The rigid union of several masses (e.g. the parts of a bone): total mass, mass-weighted
/// centre and the sum of the parts' inertias moved to the common centre (parallel axis).
/// Throws InputError("combineRigidMasses", ...) for no parts, a negative or non-finite mass, or
/// a total mass that is not positive.
RigidMass combineRigidMasses(const std::vector<RigidMass>& parts);

/// Principal moments (ascending) of a symmetric inertia tensor: its eigenvalues.
Eigen::Vector3d calcPrincipalMoments(const Eigen::Matrix3d& inertia);

/// The closed surface of the box centred at `center` with half side lengths `half_extents`
/// along the columns of the rotation `R` (box axes in the parent frame): 8 vertices, 12
/// triangles, outward oriented. Units are the caller's.
/// Throws InputError("makeBoxSurface", ...) unless every half extent is positive and finite
/// and R is a proper rotation (RᵀR = I to 1e-9, det R > 0).
TriMesh makeBoxSurface(const Eigen::Vector3d& center, const Eigen::Matrix3d& R,
                       const Eigen::Vector3d& half_extents);

}  // namespace jawsim::fem
