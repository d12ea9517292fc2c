#include "jawsim/plugin/make_model/tmj_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::make_model {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

/// Fixed shape choices (documented in models/README.md).
constexpr double kRoofBehindCondyleTop_mm = 2.0;  ///< fossa roof posterior of the condyle top
constexpr double kRoofRamp_mm = 4.0;              ///< a1: slope 0 → θ from the roof
constexpr double kCrestRamp_mm = 2.0;             ///< a2: slope θ → 0 into the crest
constexpr double kPostglenoidSlope_deg = 50.0;    ///< postglenoid process
constexpr double kPostglenoidHeight_mm = 5.0;
constexpr double kFossaBehindRoof_mm = 8.0;       ///< fossa mesh extent posterior of the roof
constexpr double kFossaBeyondCrest_mm = 8.0;      ///< … and anterior of the crest (the opening path)
constexpr double kFossaMarginMl_mm = 2.5;         ///< fossa half width = condyle half width + this
constexpr double kDomeMarginMl_mm = 3.5;          ///< A_f = A + this: the dome's mediolateral semi-axis
constexpr double kDomeDepthOverCondyle_mm = 3.0;  ///< C_f = C + this: the dome's depth
constexpr double kDiskWiderMl_mm = 0.0;           ///< disk half width = condyle half width + this
constexpr double kFillBeyondBand_mm = 0.0;        ///< the disk fills joint space up to t(v) + this …
// (filling wider joint space, 1 mm / 2 mm or 0.3 / 0.8 mm, was measured to fail the opening
// earlier: a conforming lower face chatters against the rotating condyle; models/README.md)
constexpr double kFadeBeyondBand_mm = 0.3;        ///< … and keeps t(v) where it is wider than t(v) + this
// Disk bands relative to the roof (local v): the posterior band under the roof, the anterior band
// on the eminence's slope in front of the condyle; the intermediate zone is where the filled joint
// space between them is thinnest (solved).
constexpr double kPosteriorBandFromRoof_mm = -0.5;
constexpr double kAnteriorBandFromRoof_mm = -8.0;
constexpr double kDiskBackFromRoof_mm = 2.5;
constexpr double kDiskFrontFromRoof_mm = -10.5;
constexpr double kRimStart = 0.85;            ///< the rim rounds off over the outer 15 % of the footprint
constexpr double kCondyleCapAngle_deg = 80.0; ///< ϑmax of the condyle cap

void requireFinitePositive(double value, const char* option, const std::string& fix) {
  if (!(std::isfinite(value) && value > 0)) {
    throw fem::InputError("jawsim make-model parametric", std::string(option) + " is " + std::to_string(value) +
                                                              "; it must be a positive number",
                          fix);
  }
}

/// Triangles between two rings of points around a common centre, given their parameter-plane
/// angles (increasing, in [0, 2π)); `inner` may have one point (a fan). Appends vertex-index
/// triples; orientation is fixed later.
void zipRings(const std::vector<int>& inner, const std::vector<double>& inner_angle, const std::vector<int>& outer,
              const std::vector<double>& outer_angle, std::vector<Eigen::Vector3i>* triangles) {
  const int na = static_cast<int>(inner.size()), nb = static_cast<int>(outer.size());
  if (na == 1) {
    for (int j = 0; j < nb; ++j) triangles->emplace_back(inner[0], outer[j], outer[(j + 1) % nb]);
    return;
  }
  int i = 0, j = 0;
  while (i < na || j < nb) {
    const double next_a = i < na ? inner_angle[(i + 1) % na] + (i + 1 >= na ? 2 * kPi : 0) : 1e9;
    const double next_b = j < nb ? outer_angle[(j + 1) % nb] + (j + 1 >= nb ? 2 * kPi : 0) : 1e9;
    if (next_b <= next_a) {
      triangles->emplace_back(inner[i % na], outer[j % nb], outer[(j + 1) % nb]);
      ++j;
    } else {
      triangles->emplace_back(inner[i % na], outer[j % nb], inner[(i + 1) % na]);
      ++i;
    }
  }
}

/// A polar-ring layout: ring 0 is the centre; ring k has its points at angles 2π i / n_k.
struct Rings {
  std::vector<std::vector<int>> index;     ///< vertex index per ring point
  std::vector<std::vector<double>> angle;  ///< parameter angle per ring point
};

int pointsOnRing(double radius_fraction, int full) {
  return std::max(6, static_cast<int>(std::lround(full * radius_fraction)));
}

fem::TriMesh toMesh(const std::vector<Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
  fem::TriMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t k = 0; k < vertices.size(); ++k) mesh.vertices.col(static_cast<Eigen::Index>(k)) = vertices[k];
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t k = 0; k < triangles.size(); ++k) mesh.triangles.col(static_cast<Eigen::Index>(k)) = triangles[k];
  return mesh;
}

/// Orients each triangle so that its signed area in the 2D parameter plane has sign `sign`.
void orient(const std::vector<Vector2d>& param, double sign, std::vector<Eigen::Vector3i>* triangles) {
  for (Eigen::Vector3i& t : *triangles) {
    const Vector2d a = param[t[1]] - param[t[0]], b = param[t[2]] - param[t[0]];
    if ((a.x() * b.y() - a.y() * b.x()) * sign < 0) std::swap(t[1], t[2]);
  }
}

/// Cosine interpolation through (v_k, t_k), flat at each knot and constant outside them; knots
/// sorted by decreasing v.
double bandThickness(double v, const double (&knot_v)[3], const double (&knot_t)[3]) {
  if (v >= knot_v[0]) return knot_t[0];
  if (v <= knot_v[2]) return knot_t[2];
  const int k = v >= knot_v[1] ? 0 : 1;
  const double s = (knot_v[k] - v) / (knot_v[k] - knot_v[k + 1]);
  return knot_t[k] + (knot_t[k + 1] - knot_t[k]) * (1 - std::cos(kPi * s)) / 2;
}

}  // namespace

void validateTmjShape(const TmjShapeOptions& o) {
  requireFinitePositive(o.eminence_height_mm, "--eminence-height-mm", "give the eminence height in mm (about 7)");
  if (!(std::isfinite(o.eminence_slope_deg) && o.eminence_slope_deg >= 20 && o.eminence_slope_deg <= 50)) {
    throw fem::InputError("jawsim make-model parametric",
                          "--eminence-slope-deg is " + std::to_string(o.eminence_slope_deg) +
                              "; the generator builds slopes from 20 to 50 degrees",
                          "give the eminence's posterior slope in degrees, 20 to 50 (about 35-45 in adults)");
  }
  requireFinitePositive(o.disk_posterior_band_mm, "--disk-posterior-band-mm", "give a thickness in mm (about 3)");
  requireFinitePositive(o.disk_intermediate_mm, "--disk-intermediate-mm", "give a thickness in mm (about 1)");
  requireFinitePositive(o.disk_anterior_band_mm, "--disk-anterior-band-mm", "give a thickness in mm (about 2)");
  requireFinitePositive(o.cartilage_thickness_mm, "--cartilage-thickness-mm", "give a thickness in mm (about 0.4)");
  requireFinitePositive(o.clearance_mm, "clearance", "give a clearance in mm (0.02-0.05)");
  requireFinitePositive(o.disk_spacing_mm, "disk spacing", "give a spacing in mm");
  requireFinitePositive(o.surface_spacing_mm, "surface spacing", "give a spacing in mm");
  if (o.disk_intermediate_mm >= std::min(o.disk_posterior_band_mm, o.disk_anterior_band_mm)) {
    throw fem::InputError("jawsim make-model parametric",
                          "--disk-intermediate-mm (" + std::to_string(o.disk_intermediate_mm) +
                              " mm) is not thinner than both bands (posterior " +
                              std::to_string(o.disk_posterior_band_mm) + " mm, anterior " +
                              std::to_string(o.disk_anterior_band_mm) + " mm): the disk would not be biconcave",
                          "give an intermediate zone thinner than both bands (about 1 mm against 3 and 2)");
  }
  const double largest = std::max(o.disk_posterior_band_mm, o.disk_anterior_band_mm);
  if (largest + 2 * o.clearance_mm >= o.eminence_height_mm) {
    throw fem::InputError("jawsim make-model parametric",
                          "the disk's thickest band (" + std::to_string(largest) +
                              " mm) does not fit in the joint space under an eminence of height " +
                              std::to_string(o.eminence_height_mm) + " mm (--eminence-height-mm)",
                          "give thinner bands (--disk-posterior-band-mm, --disk-anterior-band-mm) or a higher "
                          "eminence");
  }
  // The disk's bottom is the fossa offset by the thickness: it folds where a band is thicker than
  // the fossa's radius of curvature at the roof, a1 / tan(slope) (the postglenoid side: a1 / tan 50°).
  const double roof_radius = kRoofRamp_mm / std::tan(std::max(o.eminence_slope_deg, kPostglenoidSlope_deg) * kPi / 180);
  if (o.disk_posterior_band_mm >= roof_radius) {
    throw fem::InputError("jawsim make-model parametric",
                          "--disk-posterior-band-mm (" + std::to_string(o.disk_posterior_band_mm) +
                              " mm) is not less than the fossa roof's radius of curvature (" +
                              std::to_string(roof_radius) + " mm): the disk's lower face would fold",
                          "give a thinner posterior band (about 3 mm)");
  }
  if (o.disk_spacing_mm > 1.5 || o.disk_spacing_mm < 0.1) {
    throw fem::InputError("jawsim make-model parametric",
                          "the disk surface spacing " + std::to_string(o.disk_spacing_mm) + " mm is outside 0.1-1.5 mm",
                          "give a spacing from 0.1 to 1.5 mm");
  }
}

// --- the fossa profile -------------------------------------------------------------------------

FossaProfile::Ramp FossaProfile::makeRamp(double angle_deg, double height, double a1, double a2) {
  Ramp ramp;
  ramp.tan_angle = std::tan(angle_deg * kPi / 180);
  const double run = height / ramp.tan_angle;  // a1/2 + m + a2/2
  if (run < (a1 + a2) / 2) {                   // too short for the ramps: shrink them, m = 0
    const double k = run / ((a1 + a2) / 2);
    a1 *= k;
    a2 *= k;
  }
  ramp.a1 = a1;
  ramp.a2 = a2;
  ramp.m = run - (a1 + a2) / 2;
  return ramp;
}

double FossaProfile::Ramp::dropRate(double s) const {
  if (s <= 0) return 0;
  if (s < a1) return tan_angle * s / a1;
  if (s < a1 + m) return tan_angle;
  const double r = s - a1 - m;
  if (r < a2) return tan_angle * (1 - r / a2);
  return 0;
}

double FossaProfile::Ramp::drop(double s) const {
  if (s <= 0) return 0;
  if (s < a1) return tan_angle * s * s / (2 * a1);
  double d = tan_angle * a1 / 2;
  if (s < a1 + m) return d + tan_angle * (s - a1);
  d += tan_angle * m;
  const double r = std::min(s - a1 - m, a2);
  return d + tan_angle * (r - r * r / (2 * a2));
}

FossaProfile::FossaProfile(const TmjShapeOptions& o, double roof_v_mm, double roof_w_mm)
    : roof_v_(roof_v_mm), roof_w_(roof_w_mm) {
  anterior_ = makeRamp(o.eminence_slope_deg, o.eminence_height_mm, kRoofRamp_mm, kCrestRamp_mm);
  anterior_length_ = anterior_.a1 + anterior_.m + anterior_.a2;
  posterior_ = makeRamp(kPostglenoidSlope_deg, kPostglenoidHeight_mm, kRoofRamp_mm, kCrestRamp_mm);
  dome_half_width_ = o.condyle_width_mm / 2 + kDomeMarginMl_mm;
  dome_depth_ = o.condyle_height_mm + kDomeDepthOverCondyle_mm;
}

double FossaProfile::calcDomeDrop(double u) const {
  const double x = std::min(std::abs(u) / dome_half_width_, 0.999);
  return dome_depth_ * (1 - std::sqrt(1 - x * x));
}

double FossaProfile::calcDomeSlope(double u) const {
  const double x = std::min(std::abs(u) / dome_half_width_, 0.999);
  const double magnitude = dome_depth_ * x / (dome_half_width_ * std::sqrt(1 - x * x));
  return u < 0 ? -magnitude : magnitude;
}

double FossaProfile::height(double u, double v) const { return height(v) - calcDomeDrop(u); }

Eigen::Vector3d FossaProfile::calcNormalDown(double u, double v) const {
  // w = F(v) − D(u): an upward normal is (D'(u), −F'(v), 1); down is its negative.
  return Eigen::Vector3d(-calcDomeSlope(u), slope(v), -1).normalized();
}

double FossaProfile::height(double v) const {
  return v < roof_v_ ? roof_w_ - anterior_.drop(roof_v_ - v) : roof_w_ - posterior_.drop(v - roof_v_);
}

double FossaProfile::slope(double v) const {
  return v < roof_v_ ? anterior_.dropRate(roof_v_ - v) : -posterior_.dropRate(v - roof_v_);
}

// --- the joint ---------------------------------------------------------------------------------

TmjGeometry buildTmjGeometry(const std::string& side, const Vector3d& top_G, const TmjShapeOptions& o) {
  validateTmjShape(o);
  TmjGeometry g;
  g.side = side;
  g.origin_G_mm = top_G;
  const double A = o.condyle_width_mm / 2, B = o.condyle_depth_mm / 2, C = o.condyle_height_mm;
  g.condyle_center_G_mm = top_G + Vector3d(0, 0, -C);
  const double cap = kCondyleCapAngle_deg * kPi / 180;
  // The condyle surface height above which a point is outside the cap (local; −∞ off the cap).
  const auto condyleHeight = [&](double u, double v) {
    const double q = 1 - (u / A) * (u / A) - (v / B) * (v / B);
    if (q < std::cos(cap) * std::cos(cap)) return -std::numeric_limits<double>::infinity();  // off the cap
    return -C + C * std::sqrt(q);
  };

  // --- condyle: the ellipsoid cap, rings of polar angle ϑ -----------------------------------
  {
    std::vector<Vector3d> vertices;
    std::vector<Vector2d> param;
    std::vector<Eigen::Vector3i> triangles;
    const double mean_semi = (A + B) / 2;
    const int rings = std::max(4, static_cast<int>(std::ceil(cap * mean_semi / o.surface_spacing_mm)));
    const int full = std::max(12, static_cast<int>(std::ceil(2 * kPi * std::sqrt((A * A + B * B) / 2) *
                                                             std::sin(cap) / o.surface_spacing_mm)));
    Rings r;
    vertices.push_back(Vector3d(0, 0, 0));
    param.push_back(Vector2d::Zero());
    r.index.push_back({0});
    r.angle.push_back({0});
    for (int k = 1; k <= rings; ++k) {
      const double theta = cap * k / rings;
      const int n = pointsOnRing(std::sin(theta) / std::sin(cap), full);
      std::vector<int> index;
      std::vector<double> angle;
      for (int i = 0; i < n; ++i) {
        const double phi = 2 * kPi * i / n;
        index.push_back(static_cast<int>(vertices.size()));
        angle.push_back(phi);
        vertices.push_back(Vector3d(A * std::sin(theta) * std::cos(phi), B * std::sin(theta) * std::sin(phi),
                                    -C + C * std::cos(theta)));
        param.push_back(Vector2d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi)));
      }
      zipRings(r.index.back(), r.angle.back(), index, angle, &triangles);
      r.index.push_back(index);
      r.angle.push_back(angle);
    }
    orient(param, +1, &triangles);  // seen from above: counter-clockwise, normals up and out
    for (Vector3d& p : vertices) p += top_G;
    g.condyle_G_mm = toMesh(vertices, triangles);
  }

  // --- the joint space: the distance along the fossa's normal from the disk's top to the
  // condyle offset by c (the ellipsoid A + c, B + c, C + c; the cap only), +∞ where the ray misses.
  const double Ac = A + o.clearance_mm, Bc = B + o.clearance_mm, Cc = C + o.clearance_mm;
  const double cap_cos = std::cos(cap);
  const auto calcFill = [&](const Vector3d& from, const Vector3d& direction) {
    const Vector3d scale(1 / Ac, 1 / Bc, 1 / Cc);
    const Vector3d P = (from - Vector3d(0, 0, -C)).cwiseProduct(scale), D = direction.cwiseProduct(scale);
    const double a = D.squaredNorm(), b = P.dot(D), c = P.squaredNorm() - 1;
    if (c <= 0) return 0.0;  // the top is inside the condyle: no joint space
    const double discriminant = b * b - a * c;
    if (discriminant < 0) return std::numeric_limits<double>::infinity();
    const double t = (-b - std::sqrt(discriminant)) / a;
    if (t < 0) return std::numeric_limits<double>::infinity();
    const Vector3d hit = P + t * D;  // on the unit sphere: hit.z() = cos ϑ
    return hit.z() >= cap_cos ? t : std::numeric_limits<double>::infinity();
  };
  // The disk's top at a footprint point (u, v): the fossa offset by c along its normal.
  const auto topAt = [&](const FossaProfile& p, double u, double v) {
    return Vector3d(Vector3d(u, v, p.height(u, v)) + o.clearance_mm * p.calcNormalDown(u, v));
  };
  const auto fillAt = [&](const FossaProfile& p, double u, double v) {
    return calcFill(topAt(p, u, v), p.calcNormalDown(u, v));
  };

  // --- the fossa's placement over the condyle: the roof height R makes the filled thickness under
  // the posterior band the posterior band's; the roof's anteroposterior position makes the least
  // filled thickness between the bands the intermediate zone's (both by bisection).
  const auto solveRoofHeight = [&](double roof_v) {
    FossaProfile p(o, roof_v, 0.0);
    double lo = 0, hi = 30;
    for (int k = 0; k < 100; ++k) {
      p.setRoofW((lo + hi) / 2);
      (fillAt(p, 0, roof_v + kPosteriorBandFromRoof_mm) < o.disk_posterior_band_mm ? lo : hi) = (lo + hi) / 2;
    }
    p.setRoofW((lo + hi) / 2);
    return p;
  };
  struct Thinnest {
    double v = 0, thickness = std::numeric_limits<double>::infinity();
  };
  const auto findThinnest = [&](const FossaProfile& p) {
    Thinnest thinnest;
    const double from = p.getRoofV() + kPosteriorBandFromRoof_mm, to = p.getRoofV() + kAnteriorBandFromRoof_mm;
    for (double v = from; v >= to; v -= 0.005) {
      const double t = fillAt(p, 0, v);
      if (t < thinnest.thickness) thinnest = {v, t};
    }
    return thinnest;
  };
  double back = 6.0, front = -2.0;  // roof v: posterior (a thinner intermediate zone) … anterior
  if (!(findThinnest(solveRoofHeight(back)).thickness < o.disk_intermediate_mm &&
        findThinnest(solveRoofHeight(front)).thickness > o.disk_intermediate_mm)) {
    throw fem::InputError("jawsim make-model parametric",
                          "no fossa position over the condyle gives a filled joint space with a posterior band of " +
                              std::to_string(o.disk_posterior_band_mm) + " mm and an intermediate zone of " +
                              std::to_string(o.disk_intermediate_mm) + " mm (--disk-posterior-band-mm, "
                              "--disk-intermediate-mm) under this eminence",
                          "give band figures nearer the defaults (posterior 3, intermediate 1 mm) or change "
                          "--eminence-slope-deg / --eminence-height-mm");
  }
  for (int k = 0; k < 40; ++k) {
    const double mid = (back + front) / 2;
    (findThinnest(solveRoofHeight(mid)).thickness < o.disk_intermediate_mm ? back : front) = mid;
  }
  const FossaProfile profile = solveRoofHeight((back + front) / 2);
  const double roof = profile.getRoofV();
  const Thinnest thinnest = findThinnest(profile);
  g.posterior_band_v_mm = roof + kPosteriorBandFromRoof_mm;
  g.intermediate_v_mm = thinnest.v;
  g.anterior_band_v_mm = roof + kAnteriorBandFromRoof_mm;
  if (!(g.intermediate_v_mm < g.posterior_band_v_mm - 0.5 && g.intermediate_v_mm > g.anterior_band_v_mm + 0.5)) {
    throw fem::InputError("jawsim make-model parametric",
                          "the thinnest point of the filled joint space lies at a band, not between them: the disk "
                          "would not be biconcave",
                          "give band figures nearer the defaults (posterior 3, intermediate 1, anterior 2 mm)");
  }
  g.disk_back_v_mm = roof + kDiskBackFromRoof_mm;
  g.disk_front_v_mm = roof + kDiskFrontFromRoof_mm;
  g.disk_half_width_mm = A + kDiskWiderMl_mm;
  const double knot_v[3] = {g.posterior_band_v_mm, g.intermediate_v_mm, g.anterior_band_v_mm};
  const double knot_t[3] = {o.disk_posterior_band_mm, o.disk_intermediate_mm, o.disk_anterior_band_mm};
  // The disk's thickness at (u, v): the filled joint space, fading to the band profile t(v).
  const auto thicknessAt = [&](double u, double v) {
    const double designed = bandThickness(v, knot_v, knot_t), fill = fillAt(profile, u, v);
    if (!std::isfinite(fill)) return designed;
    const double s = std::clamp((fill - designed - kFillBeyondBand_mm) / (kFadeBeyondBand_mm - kFillBeyondBand_mm), 0.0, 1.0);
    const double w = 1 - s * s * (3 - 2 * s);  // smoothstep: 1 → fill, 0 → designed
    return std::min(fill, designed + w * (fill - designed));
  };

  // --- disk: rings over the elliptic footprint, top and bottom --------------------------------
  std::vector<Vector3d> disk;
  std::vector<Vector2d> param;
  std::vector<Eigen::Vector3i> top_triangles, bottom_triangles;
  const double v0 = (g.disk_back_v_mm + g.disk_front_v_mm) / 2, Bd = (g.disk_back_v_mm - g.disk_front_v_mm) / 2;
  const double Wd = g.disk_half_width_mm;
  const int full = std::max(24, static_cast<int>(std::ceil(kPi * (Wd + Bd) / o.disk_spacing_mm)));
  const int inner_rings = std::max(3, static_cast<int>(std::ceil(kRimStart * (Wd + Bd) / 2 / o.disk_spacing_mm)));
  const int rim_rings = std::max(3, static_cast<int>(std::ceil(kPi / 2 * (1 - kRimStart) * (Wd + Bd) / 2 /
                                                                o.disk_spacing_mm)));
  struct RingSpec {
    double rho, taper;
  };
  std::vector<RingSpec> specs;
  for (int k = 1; k <= inner_rings; ++k) specs.push_back({kRimStart * k / inner_rings, 1.0});
  for (int j = 1; j <= rim_rings; ++j) {
    const double psi = kPi / 2 * j / rim_rings;
    specs.push_back({kRimStart + (1 - kRimStart) * std::sin(psi), j == rim_rings ? 0.0 : std::cos(psi)});
  }
  // A disk surface point over the footprint point (rho, phi): the top (pass 0) or the bottom
  // (pass 1), the rim rounded symmetrically about the mid-thickness by the taper τ.
  const auto diskPoint = [&](double rho, double phi, double taper, int pass) {
    const double u = Wd * rho * std::cos(phi), v = v0 + Bd * rho * std::sin(phi);
    const double T = thicknessAt(u, v);
    const double along = pass == 0 ? T * (1 - taper) / 2 : T * (1 + taper) / 2;
    return Vector3d(topAt(profile, u, v) + along * profile.calcNormalDown(u, v));
  };
  Rings top, bottom;
  for (int pass = 0; pass < 2; ++pass) {  // 0: top, 1: bottom
    Rings& r = pass == 0 ? top : bottom;
    const int centre = static_cast<int>(disk.size());
    disk.push_back(diskPoint(0, 0, 1.0, pass));
    param.push_back(Vector2d::Zero());
    r.index.push_back({centre});
    r.angle.push_back({0});
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const bool rim = k + 1 == specs.size();
      const int n = pointsOnRing(specs[k].rho, full);
      std::vector<int> index;
      std::vector<double> angle;
      for (int i = 0; i < n; ++i) {
        const double phi = 2 * kPi * i / n;
        angle.push_back(phi);
        if (pass == 1 && rim) {
          index.push_back(top.index.back()[i]);  // shared rim
          continue;
        }
        index.push_back(static_cast<int>(disk.size()));
        disk.push_back(diskPoint(specs[k].rho, phi, specs[k].taper, pass));
        param.push_back(Vector2d(specs[k].rho * std::cos(phi), specs[k].rho * std::sin(phi)));
      }
      zipRings(r.index.back(), r.angle.back(), index, angle, pass == 0 ? &top_triangles : &bottom_triangles);
      r.index.push_back(index);
      r.angle.push_back(angle);
    }
  }
  orient(param, +1, &top_triangles);     // top: normals up (out of the disk)
  orient(param, -1, &bottom_triangles);  // bottom: normals down
  std::vector<Eigen::Vector3i> triangles = top_triangles;
  triangles.insert(triangles.end(), bottom_triangles.begin(), bottom_triangles.end());

  // --- the disk bottom's least vertical gap above the condyle cap (≈ c) -----------------------
  g.min_vertical_gap_condyle_mm = std::numeric_limits<double>::infinity();
  const int first_bottom = bottom.index.front().front();
  for (int k = first_bottom; k < static_cast<int>(disk.size()); ++k) {
    const double h = condyleHeight(disk[k].x(), disk[k].y());
    if (std::isfinite(h)) g.min_vertical_gap_condyle_mm = std::min(g.min_vertical_gap_condyle_mm, disk[k].z() - h);
  }
  for (Vector3d& p : disk) p += top_G;
  g.disk_G_mm = toMesh(disk, triangles);
  g.profile = profile;

  // --- fossa: the swept profile on a structured grid ------------------------------------------
  {
    const double half = A + kFossaMarginMl_mm;
    const double v_min = profile.getCrestV() - kFossaBeyondCrest_mm, v_max = roof + kFossaBehindRoof_mm;
    const int nu = static_cast<int>(std::ceil(2 * half / o.surface_spacing_mm));
    const int nv = static_cast<int>(std::ceil((v_max - v_min) / o.surface_spacing_mm));
    std::vector<Vector3d> vertices;
    std::vector<Vector2d> uv;
    for (int j = 0; j <= nv; ++j) {
      const double v = v_min + (v_max - v_min) * j / nv;
      for (int i = 0; i <= nu; ++i) {
        const double u = -half + 2 * half * i / nu;
        vertices.push_back(top_G + Vector3d(u, v, profile.height(u, v)));
        uv.push_back(Vector2d(u, v));
      }
    }
    std::vector<Eigen::Vector3i> fossa_triangles;
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const int a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
        // alternate the diagonal for a symmetric mesh
        if ((i + j) % 2 == 0) {
          fossa_triangles.emplace_back(a, b, d);
          fossa_triangles.emplace_back(a, d, c);
        } else {
          fossa_triangles.emplace_back(a, b, c);
          fossa_triangles.emplace_back(b, d, c);
        }
      }
    }
    orient(uv, -1, &fossa_triangles);  // normals down, into the joint
    g.fossa_G_mm = toMesh(vertices, fossa_triangles);
  }
  return g;
}

}  // namespace jawsim::plugin::make_model
