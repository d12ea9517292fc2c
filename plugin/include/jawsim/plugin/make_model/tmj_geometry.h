#pragma once
/// @file
/// The parametric TMJ of one side: the condyle's articular surface (an ellipsoidal cap), the
/// glenoid fossa and articular eminence (a surface swept mediolaterally from a sagittal profile)
/// and a biconcave disk between them, all built from a few published figures (issue 5):
/// condyle about 20 mm mediolateral × 8–10 mm anteroposterior, eminence posterior slope
/// 35–45° and height about 7 mm, disk posterior band about 3 mm, intermediate zone about 1 mm,
/// anterior band about 2 mm thick, cartilage layers 0.4 mm.
///
/// Local frame of a joint: origin at the top of the condyle's articular surface, axes of the world
/// (skull) frame G: u = x (mediolateral), v = y (posterior +), w = z (superior). Lengths in mm.
///
/// Construction (docs in models/README.md):
///  - condyle: the cap ϑ ≤ ϑmax of the ellipsoid with semi-axes (A, B, C) = (width/2, depth/2,
///    height) centred at (0, 0, −C), its normals outward (into the joint);
///  - fossa: w = F(v) − D(u) for |u| ≤ fossa half width. F, the midline's sagittal profile, has
///    its roof (highest point) at v = v_r and falls anteriorly by the eminence height H along a
///    slope that rises linearly from 0 over a1, stays at the eminence slope θ, and falls back to 0
///    over a2 (so θ is the steepest angle of the posterior slope and H the roof-to-crest drop),
///    then stays at the crest level; posteriorly it falls as the postglenoid process. D is the
///    mediolateral dome, D(u) = C_f (1 − √(1 − (u/A_f)²)) with A_f = A + 3.5 mm and
///    C_f = C + 3 mm, close to the condyle's own mediolateral section offset by the joint space,
///    so the fossa arches over the condyle's medial and lateral poles (inclined 23-30° over them)
///    and the eminence is a saddle (convex anteroposteriorly, concave mediolaterally). Normals
///    point down, into the joint;
///  - disk: over an elliptic footprint under the fossa, its top is the fossa offset by the
///    clearance c along the fossa's normal; its bottom lies below the top along that normal by a
///    thickness T(u, v): the designed band thickness t(v) (the three bands, cosine interpolation,
///    flat at each band), clamped to the joint space where t(v) would reach into the condyle (the
///    distance along the normal from the top to the condyle offset by c, the ellipsoid with
///    semi-axes A + c, B + c, C + c), so the lower face sits on the condyle there; fading back to
///    t(v) over 0.3 mm of wider joint space. (Filling wider joint space as well was measured to make
///    the opening fail earlier.) The fossa's roof height and its anteroposterior position over the
///    condyle are solved so that the joint space is the posterior band under the roof and the
///    intermediate zone at its thinnest point between the bands. The rim is
///    rounded symmetrically (top and bottom meet at the mid-thickness along a quarter ellipse over
///    the outer 15 % of the footprint), so its nose is as thick as the joint space there;
///  - the articular surfaces ARE the cartilage layers' articular faces; the layers (thickness h)
///    lie behind them, on the bone side.

#include <string>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::plugin::make_model {

/// The figures a parametric TMJ is built from [mm, degrees]. Checked by validateTmjShape.
struct TmjShapeOptions {
  double eminence_slope_deg = 40.0;      ///< steepest angle of the eminence's posterior slope (20–50°)
  double eminence_height_mm = 7.0;       ///< fossa roof to eminence crest
  double disk_posterior_band_mm = 3.0;
  double disk_intermediate_mm = 1.0;
  double disk_anterior_band_mm = 2.0;
  double cartilage_thickness_mm = 0.4;   ///< h of both EF layers
  double clearance_mm = 0.04;            ///< disk to each articular face at the start
  double condyle_width_mm = 20.0;        ///< mediolateral extent 2A
  double condyle_depth_mm = 9.0;         ///< anteroposterior extent 2B
  double condyle_height_mm = 4.0;        ///< vertical semi-axis C
  double disk_spacing_mm = 0.53;         ///< disk surface mesh spacing (sets the tet count)
  double surface_spacing_mm = 0.4;       ///< fossa and condyle mesh spacing
};

/// Checks the options; throws fem::InputError naming the option (`--eminence-slope-deg`, …) and
/// the fix for a non-finite or out-of-range value, or a disk that would not be biconcave.
void validateTmjShape(const TmjShapeOptions& options);

/// The fossa and eminence surface in the local frame [mm]: w = height(u, v) = F(v) − D(u), the
/// sagittal profile F (the midline, u = 0) less the mediolateral dome D.
class FossaProfile {
 public:
  FossaProfile() = default;
  FossaProfile(const TmjShapeOptions& options, double roof_v_mm, double roof_w_mm);
  double height(double v) const;   ///< w of the fossa on the midline (u = 0) at v: F(v)
  double slope(double v) const;    ///< dF/dv
  double height(double u, double v) const;       ///< w of the fossa at (u, v): F(v) − D(u)
  double calcDomeDrop(double u) const;           ///< D(u) ≥ 0, the mediolateral dome's drop at u
  double calcDomeSlope(double u) const;          ///< dD/du
  /// The fossa's unit normal at (u, v), pointing down into the joint.
  Eigen::Vector3d calcNormalDown(double u, double v) const;
  double getDomeHalfWidth() const { return dome_half_width_; }  ///< A_f [mm]
  double getRoofV() const { return roof_v_; }
  double getRoofW() const { return roof_w_; }
  double getCrestV() const { return roof_v_ - anterior_length_; }  ///< where the slope ends
  void setRoofW(double w) { roof_w_ = w; }

 private:
  struct Ramp {  // slope rises over a1, holds over m, falls over a2: total drop = tan·(a1/2 + m + a2/2)
    double tan_angle = 0, a1 = 0, m = 0, a2 = 0;
    double drop(double s) const;
    double dropRate(double s) const;
  };
  static Ramp makeRamp(double angle_deg, double height, double a1, double a2);
  double roof_v_ = 0, roof_w_ = 0, anterior_length_ = 0;
  double dome_half_width_ = 1e9, dome_depth_ = 0;  // A_f, C_f
  Ramp anterior_, posterior_;
};

/// One joint, built and placed in G.
struct TmjGeometry {
  std::string side;                       ///< "left" or "right"
  Eigen::Vector3d origin_G_mm;            ///< the local frame's origin: the condyle top
  fem::TriMesh condyle_G_mm;              ///< articular face of the condylar layer, normals into the joint
  fem::TriMesh fossa_G_mm;                ///< articular face of the fossa layer, normals into the joint
  fem::TriMesh disk_G_mm;                 ///< closed, outward; top vertices, then bottom ones
  Eigen::Vector3d condyle_center_G_mm;    ///< ellipsoid centre (0, 0, −C) local
  double posterior_band_v_mm = 0, intermediate_v_mm = 0, anterior_band_v_mm = 0;  ///< local v of the bands
  double disk_front_v_mm = 0, disk_back_v_mm = 0, disk_half_width_mm = 0;
  FossaProfile profile;                   ///< local frame, after placement
  double min_vertical_gap_condyle_mm = 0; ///< disk bottom above the condyle cap, least (≈ clearance)
};

/// Builds the joint whose condyle top is `condyle_top_G_mm` (see the file comment).
/// @throws fem::InputError (via validateTmjShape) for bad options.
TmjGeometry buildTmjGeometry(const std::string& side, const Eigen::Vector3d& condyle_top_G_mm,
                             const TmjShapeOptions& options);

}  // namespace jawsim::plugin::make_model
