#pragma once
/// @file
/// TmjSphereMeshContact: the rigid TMJ of one model::TmjContact as a Simbody force element.
/// The condyle is a sphere (centre C fixed on the mandible, radius R); the articular surface
/// (fossa and eminence) is a triangle mesh fixed to the surface body (the skull), whose
/// normals point into the joint space, toward the condyle.
///
/// Geometry, in the surface body frame B, at Position stage (cached):
///  - x = the closest point of the mesh to C, from fem_disk's TriangleBvh with
///    max_distance = R: only triangles within R of C can touch the sphere, so the rest of the
///    mesh costs nothing, and a sphere farther than R from the mesh costs one box test.
///    No warm-start hint is used: the hint can change which of two equidistant triangles
///    answers, and the force element must be a pure function of the state.
///  - C is in front of the surface when (C − x)·n > 0, with n the angle-weighted
///    pseudo-normal of the feature x lies on (the face normal inside a triangle, the sum of the
///    two face normals on an edge, the angle-weighted vertex normal at a vertex; Bærentzen &
///    Aanæs 2005, IEEE TVCG 11:243): a sign test that stays right on edges and at vertices.
///  - distance d = |C − x| (= n·(C − x) inside a face, the brief's signed distance along the
///    face normal), penetration δ = R − d when C is in front, and no contact when C is behind
///    the surface (the sphere has passed through it: outside the model's range, reported by
///    `center_behind_surface`).
///  - direction u = (C − x)/d, the direction from the closest point to the centre. Chosen over
///    the face normal because it is smooth: the distance to the mesh is C¹ away from its medial
///    axis with gradient u, so the force is continuous when the closest point moves across an
///    edge or vertex (the face normal jumps there), and the contact is conservative
///    (force = −∇V). Inside a face u is the face normal.
/// Force: the PenaltyLaw f(δ, δ̇) ≥ 0 with δ̇ = −u·(v_C − v_S(C)) (v_S(C): the skull's material
/// point at C), applied as +f·u on the mandible and −f·u on the surface body at the same
/// contact point, midway between x and the sphere's deepest point C − R·u. The force line
/// passes through C, so the sphere feels no moment about its centre (frictionless).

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
  bool in_contact = false;            ///< δ > 0 with C in front of the surface
  bool center_behind_surface = false; ///< C within R of the mesh but behind it (no force)
  int triangle = -1;                  ///< closest triangle, −1 when none within R
  double penetration_m = 0;           ///< δ = R − d (≤ 0 when not in contact; −∞ without triangle)
  Eigen::Vector3d p_B_center_m = Eigen::Vector3d::Zero();   ///< C
  Eigen::Vector3d p_B_closest_m = Eigen::Vector3d::Zero();  ///< x
  Eigen::Vector3d direction_B = Eigen::Vector3d::Zero();    ///< u (zero without contact)
};

/// Contact state with forces, in G.
struct TmjContactKinematics {
  TmjContactGeometry geometry;
  double penetration_rate_m_per_s = 0;          ///< δ̇
  double normal_force_N = 0;                    ///< f ≥ 0
  SimTK::Vec3 force_on_mandible_G_N{0};         ///< f·u in G (the skull gets the opposite)
  SimTK::Vec3 p_G_contact_m{0};                 ///< the contact point in G (NaN-free; 0 if none)
};

/// A rigid TMJ (see the file comment). A handle: copies refer to the same force element.
class TmjSphereMeshContact : public SimTK::Force::Custom {
 public:
  /// Adds model.tmj_contacts[index] to `forces`; builds the mesh's BVH and pseudo-normals.
  /// @param mobilized_bodies the Simbody body of each model body (indices of model.bodies).
  /// @throws InputError for a bad index or body, R ≤ 0, invalid penalty parameters, or a mesh
  ///         TriangleBvh refuses.
  TmjSphereMeshContact(SimTK::GeneralForceSubsystem& forces, const model::JawModel& model,
                       int index, const std::vector<SimTK::MobilizedBody>& mobilized_bodies);

  /// The model TMJ contact's name.
  const std::string& getName() const;
  /// The Hunt–Crossley penalty law of the contact.
  const PenaltyLaw& getLaw() const;

  /// The geometry (cached at Position stage); state realized to Position.
  const TmjContactGeometry& getGeometry(const SimTK::State& state) const;
  /// Penetration δ [m] (≤ 0 when clear); state realized to Position.
  double getPenetration(const SimTK::State& state) const;
  /// Force on the mandible in G [N] (the skull gets the opposite); state realized to Velocity.
  SimTK::Vec3 getForceOnMandibleInGround(const SimTK::State& state) const;
  /// The contact point in G [m] (zero vector when not in contact); state realized to Position.
  SimTK::Vec3 getContactPointInGround(const SimTK::State& state) const;
  /// Everything at once; state realized to Velocity.
  TmjContactKinematics calcKinematics(const SimTK::State& state) const;

 private:
  const internal::TmjSphereMeshContactImpl& getImpl() const;
};

}  // namespace jawsim::plugin::contact
