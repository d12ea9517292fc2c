#pragma once
/// @file
/// TmjSphereMeshContact: the rigid TMJ of one model::TmjContact as a Simbody force element.
/// The condyle is a sphere (centre C fixed on the mandible, radius R); the articular surface
/// (fossa and eminence) is a triangle mesh fixed to the surface body (the skull), whose
/// normals point into the joint space, toward the condyle.
///
/// Model: a distributed, elastic-foundation-like contact. Every triangle t of the mesh (in the
/// surface body frame B; centroid g_t, area A_t, unit face normal n_t, computed once) with
///   r_t = C − g_t,  d_t = |r_t|,  δ_t = R − d_t,  u_t = r_t/d_t,
/// contributes when δ_t > 0 (its centroid is inside the sphere) and r_t·n_t > 0 (C is in front
/// of it) the force A_t·p(δ_t, δ̇_t)·u_t on the mandible, with δ̇_t = −u_t·(v_C − v_S(C))
/// (v_S(C): the surface body's material point at C; the surface's rotation adds nothing along
/// u_t because ω × (g_t − C) ⊥ u_t, so this is the exact rate of δ_t). p is the model's
/// PenaltyLaw read as a PRESSURE law, p = k·δ^e·(1 + 1.5·c·δ̇) ≥ 0 with k in Pa/m^e
/// (Hunt & Crossley 1975 per unit area; the elastic foundation of Johnson 1985, §5.9, with a
/// penetration measured radially). The total F = Σ_t A_t·p_t·u_t acts at C on the mandible and
/// −F on the surface body at the same spatial point: every contribution's line passes through C,
/// so the sphere feels no moment about its centre (frictionless), and momentum is conserved.
/// The potential energy is V = Σ_t A_t·k·δ_t^(e+1)/(e+1), and with c = 0, F = −∂V/∂C.
///
/// Why distributed: the previous single closest point jumps from one side of a concave fossa
/// to the other when C crosses the mesh's medial axis (equidistant from the posterior slope and
/// the eminence), and so does the force; that discontinuity stalled the implicit integrator.
/// Here a triangle enters or leaves the sum only where δ_t = 0, where its term A_t·k·δ_t^e·(…)
/// vanishes, so F is a continuous (Lipschitz; for e > 1 continuously differentiable) function of
/// the configuration. The one remaining switch is the front-side test: it changes a term only
/// where C crosses the plane of a triangle whose centroid is inside the sphere, i.e. when the
/// sphere is pushed through the surface (reported by `center_behind_surface`). In a concave
/// region (the fossa) C is in front of every nearby triangle; on a convex bump of curvature
/// radius ρ it needs a penetration above R − (√(ρ² + R²) − ρ) (≥ 0.59 R for ρ ≥ R), far beyond
/// the sub-millimetre penetrations of a joint.
///
/// Quadrature: F is the one-point (centroid) rule for ∫ p(δ(x)) u(x) dA over the part of the
/// surface inside the sphere, and V likewise. Inside the contact patch the integrand is smooth
/// (δ has curvature 1/d ≈ 1/R), and the triangles the patch boundary cuts are counted whole or
/// not at all by their centroid; both give a relative error O((h/a)²) for triangles of size h and
/// a contact patch of radius a ≈ √(2·R·δ) (on a plane, exactly √(2Rδ − δ²)). So the mesh must
/// be fine relative to the contact patch, not to the sphere: a few triangles across a gives
/// errors of tens of percent, ten across about a percent. On a plane the exact integral is
///   F = 2π·k·(R − δ)·δ^(e+1)/(e+1),   i.e. F = π·k·(R − δ)·δ² ≈ π·k·R·δ² for e = 1,
/// the closed form the tests converge to.
///
/// Finding the triangles: fem_disk's TriangleBvh::findTrianglesWithin(C, R) returns every
/// triangle with a point within R of C (a superset of those whose centroid is inside), so the
/// rest of the mesh costs nothing and a sphere farther than R from the mesh costs one box test.
/// The per-state results live in a lazy Position-stage cache entry, with the query's scratch
/// vector, so repeated evaluations allocate nothing once the vectors have grown.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/plugin/contact/penalty_law.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::contact {

namespace internal {
class TmjSphereMeshContactImpl;
}

/// Position-level geometry of the contact, in the surface body frame B (metres).
struct TmjContactGeometry {
  bool in_contact = false;             ///< some triangle contributes (num_contact_triangles > 0)
  /// Some triangle with its centroid inside the sphere has C behind its plane (r_t·n_t ≤ 0) and
  /// was left out: the sphere has been pushed through (part of) the surface.
  bool center_behind_surface = false;
  int triangle = -1;                   ///< the deepest contributing triangle, −1 when none
  int num_contact_triangles = 0;       ///< triangles in the sum
  double contact_area_m2 = 0;          ///< Σ A_t over the contributing triangles [m²]
  /// The largest δ_t = R − d_t over the triangles within R of C that C is in front of: > 0 in
  /// contact, ≤ 0 when near but clear, −∞ when no such triangle.
  /// It is the centroid penetration, which on a mesh coarse relative to the contact patch is
  /// below the geometric penetration R − dist(C, mesh).
  double penetration_m = 0;
  double potential_energy_J = 0;       ///< V = Σ A_t·k·δ_t^(e+1)/(e+1)
  Eigen::Vector3d p_B_center_m = Eigen::Vector3d::Zero();   ///< C
  Eigen::Vector3d p_B_closest_m = Eigen::Vector3d::Zero();  ///< centroid of `triangle` (0 if none)
  /// The elastic force on the mandible Σ A_t·k·δ_t^e·u_t [N] (no dissipation), in B.
  Eigen::Vector3d elastic_force_B_N = Eigen::Vector3d::Zero();
  /// Unit direction of elastic_force_B_N (zero without contact); calcKinematics replaces it by
  /// that of the total force, F/|F|, where F ≠ 0.
  Eigen::Vector3d direction_B = Eigen::Vector3d::Zero();
};

/// Contact state with forces, in G.
struct TmjContactKinematics {
  TmjContactGeometry geometry;                  ///< direction_B = F/|F| (see there)
  /// −(F/|F|)·(v_C − v_S(C)): the approach rate along the total force [m/s] (0 without contact).
  double penetration_rate_m_per_s = 0;
  double normal_force_N = 0;                    ///< |F| ≥ 0
  SimTK::Vec3 force_on_mandible_G_N{0};         ///< F in G (the skull gets the opposite)
  SimTK::Vec3 p_G_contact_m{0};                 ///< C in G, where F acts (0 without contact)
};

/// A rigid TMJ (see the file comment). A handle: copies refer to the same force element.
class TmjSphereMeshContact : public SimTK::Force::Custom {
 public:
  /// Adds model.tmj_contacts[index] to `forces`; builds the mesh's BVH and each triangle's
  /// centroid, area and unit normal (degenerate triangles get area 0 and never contribute).
  /// @param mobilized_bodies the Simbody body of each model body (indices of model.bodies).
  /// @throws InputError for a bad index or body, R ≤ 0, invalid penalty parameters, or a mesh
  ///         TriangleBvh refuses.
  TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces, const model::JawModel& model,
                       int index, const std::vector<SimTK::MobilizedBody>& mobilized_bodies);
  /// The same contact law for model.tooth_contacts[index]: a tooth's sphere against the
  /// opposing surface (point-against-mesh teeth contact).
  static TmjSphereMeshContact makeToothContact(SimTK::GeneralForceSubsystem& forces,
                                               const model::JawModel& model, int index,
                                               const std::vector<SimTK::MobilizedBody>& mobilized_bodies);
  TmjSphereMeshContact() = default;

  /// The model element's name (a TMJ contact's or a tooth contact's).
  const std::string& getName() const;
  /// The Hunt–Crossley law, used as a pressure law: calcForce returns p [Pa] for k in Pa/m^e,
  /// calcPotentialEnergy an energy per area [J/m²].
  const PenaltyLaw& getLaw() const;

  /// The geometry (cached at Position stage); state realized to Position.
  const TmjContactGeometry& getGeometry(const SimTK::State& state) const;
  /// Penetration [m]: the largest δ_t (≤ 0 when clear, −∞ with no triangle near); state
  /// realized to Position.
  double getPenetration(const SimTK::State& state) const;
  /// F, the force on the mandible in G [N] (the skull gets −F); state realized to Velocity.
  SimTK::Vec3 getForceOnMandibleInGround(const SimTK::State& state) const;
  /// The point where F acts, C in G [m] (zero vector when not in contact); state realized to
  /// Position.
  SimTK::Vec3 getContactPointInGround(const SimTK::State& state) const;
  /// Everything at once; state realized to Velocity.
  TmjContactKinematics calcKinematics(const SimTK::State& state) const;

 private:
  TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces, internal::TmjSphereMeshContactImpl* implementation);
  const internal::TmjSphereMeshContactImpl& getImpl() const;
};

}  // namespace jawsim::plugin::contact
