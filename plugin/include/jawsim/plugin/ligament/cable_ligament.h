#pragma once
/// @file
/// CableLigament: a model::Ligament as a Simbody force element. The ligament follows a
/// SimTK::CablePath (frictionless, massless, uniform tension) from points[0] through the via
/// points (CableObstacle::ViaPoint, fixed eyelets) to points.back(), optionally over one
/// wrap cylinder (CableObstacle::Surface with ContactGeometry::Cylinder), and pulls with the
/// LigamentLaw tension F(l, l̇) through CablePath::applyBodyForces.
///
/// The wrap cylinder. Its axis is the z axis of the obstacle frame S, placed on its body by
/// X_BS (origin at the model's centre, z along the model's axis). It sits in the one path
/// segment (points[i], points[i+1]) whose straight line passes nearest the axis at the model's
/// initial pose, on the side that segment passes (the shorter wrap). The constructor gives
/// Simbody the 2-D tangent points and the arc's middle as contact-point hints and near point,
/// so the path initialises on that side.
///
/// Measured behaviour of the Debian Simbody 3.7 CablePath over a cylinder
/// (tests/plugin/ligament/test_cable_ligament.cpp; keep this list true):
///  - Accuracy: the path errors converge to ~1e-11, the length agrees with the closed form
///    (two tangents and a helix, cylinder_wrap_geometry.h) to ~6e-7 of the length for wrap arcs
///    of tens of degrees, and to ~1e-5 when the arc is short (line within R/10 of lift-off).
///  - Short arcs are fragile in dynamics: with a ~10° arc the path Newton "stalls" (path error
///    2e-3 left), the energy of a conservative rig jumps by 1e-3, and the run is ~150 times
///    slower. A deep wrap (~80°) conserves energy to 8e-8 over 1 s at RKM 1e-9. Place
///    wrap cylinders so the arc stays well away from zero.
///  - No lift-off: Simbody keeps a surface obstacle active whatever the geometry. When the
///    straight line between the cylinder's neighbours clears the cylinder, it follows a
///    "flipped" geodesic whose length counts negatively, so the reported length exceeds the
///    straight length (by 3 % when the line clears the axis by 1.5 R), and its continuation
///    breaks down when the line comes back onto the cylinder (lengths of 1 % of the true one).
///    Its own lift-off event (a witness on that geodesic length) disables the obstacle for
///    good, never touches down again, and leaves a State whose cache is out of date.
///    This class therefore supports only ligaments that stay wrapped:
///      - the constructor refuses (InputError) a cylinder that the initial straight path
///        misses, or a neighbour point inside the cylinder;
///      - every evaluation (force, length, tension, energy) checks the wrap clearance
///        R − (offset of the straight neighbour-to-neighbour line toward the wrap side) and
///        throws InputError naming the ligament once it is below −1e-6·R (lifted off).
///  - Output: the library prints its path-solver iterations to std::cout at every Position
///    realization of a path with a surface obstacle (several lines each), and a block per path
///    in realizeTopology; paths with via points only are quiet after topology.
///  - History: Simbody starts each path solve from the previous solution held in the State
///    (continuation), so a realization after a large jump in q may find another geodesic.
/// Paths with via points only are exact (sum of the segment lengths) and conserve energy.
///
/// Use in jawsim: JawSystem makes a CableLigament only for a ligament with a wrap cylinder;
/// via-point-only ligaments are SegmentedLigament (segmented_ligament.h), a pure function of
/// the state. Simbody refreshes the cable path's data in its integrators' step handling, so
/// scenario runs refuse a model with wrap cylinders under backward Euler (run/scenario_run.cpp).

#include <string>
#include <vector>

#include <Simbody.h>

#include "jawsim/plugin/ligament/ligament_law.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::ligament {

namespace internal {
class CableLigamentImpl;
}

/// A ligament along a Simbody cable path (see the file comment). A handle: copies refer to
/// the same force element, which the GeneralForceSubsystem owns.
class CableLigament : public SimTK::Force::Custom {
 public:
  /// Adds model.ligaments[ligament_index] to `forces`, its path to `cables`.
  /// @param mobilized_bodies the Simbody body of each model body (same indices as
  ///        model.bodies; the root's is Ground).
  /// @throws InputError if the law's parameters are out of range, the ligament has < 2 points,
  ///         a body index is out of range, or the wrap cylinder is invalid (radius ≤ 0, zero
  ///         axis, missed by the initial straight path, a neighbour point inside it).
  CableLigament(SimTK::GeneralForceSubsystem& forces, SimTK::CableTrackerSubsystem& cables,
                const model::JawModel& model, int ligament_index,
                const std::vector<SimTK::MobilizedBody>& mobilized_bodies);

  /// The model ligament's name.
  const std::string& getName() const;
  /// The tension law (stiffness, rest length, damping, toe strain).
  const LigamentLaw& getLaw() const;
  /// The Simbody cable path the ligament follows (for visualisation and diagnostics).
  const SimTK::CablePath& getCablePath() const;
  /// Whether the path goes over a wrap cylinder.
  bool hasWrapCylinder() const;
  /// Index i of the segment (points[i], points[i+1]) the cylinder sits in; −1 without one.
  int getWrapSegment() const;

  /// Path length l [m]; state realized to Position.
  double getLength(const SimTK::State& state) const;
  /// Lengthening speed l̇ [m/s]; state realized to Velocity.
  double getLengtheningSpeed(const SimTK::State& state) const;
  /// Tension F(l, l̇) ≥ 0 [N] of the ligament law; state realized to Velocity.
  double getTension(const SimTK::State& state) const;
  /// Wrap clearance [m]: R minus the offset of the straight line between the cylinder's
  /// neighbours toward the wrap side; > 0 while the cable is pressed onto the cylinder, 0 at
  /// lift-off. NaN without a cylinder. State realized to Position.
  double getWrapClearance(const SimTK::State& state) const;

 private:
  const internal::CableLigamentImpl& getImpl() const;
};

}  // namespace jawsim::plugin::ligament
