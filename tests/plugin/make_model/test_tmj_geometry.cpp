// The parametric TMJ meets its figures, measured on the generated surfaces: the eminence's slope
// and height on the fossa, the disk's band thicknesses by ray casts, the condyle's extents, closed
// disk surfaces, the clearance to both articular faces; options change what is measured; bad
// options are refused naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/plugin/make_model/lineage_jaw_data.h"
#include "jawsim/plugin/make_model/tmj_geometry.h"
#include "make_model_test_support.h"

namespace {

using jawsim::plugin::make_model::buildTmjGeometry;
using jawsim::plugin::make_model::getLineageJawData;
using jawsim::plugin::make_model::TmjGeometry;
using jawsim::plugin::make_model::TmjShapeOptions;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

TmjGeometry buildLeft(const TmjShapeOptions& options = {}) {
  return buildTmjGeometry("left", getLineageJawData().condyle_top_left_mm, options);
}

/// Half width of the midline strip the eminence is measured in [mm] (the fossa's mediolateral
/// dome drops 0.001 mm there).
constexpr double kMidline_mm = 0.25;

/// The eminence measured on the fossa mesh on the midline (|u| ≤ kMidline_mm): the steepest facet
/// angle anterior of the roof [deg], and the roof-to-crest drop [mm] (highest vertex minus the
/// lowest anterior of the roof).
struct Eminence {
  double slope_deg = 0, height_mm = 0;
};
Eminence measureEminence(const TmjGeometry& g) {
  Eminence e;
  double top = -1e9, crest = 1e9;
  const auto& m = g.fossa_G_mm;
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vector3d p = m.vertices.col(v) - g.origin_G_mm;
    if (std::abs(p.x()) > kMidline_mm) continue;
    top = std::max(top, p.z());
  }
  // the roof's v: where the highest midline vertex is
  double roof_v = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vector3d p = m.vertices.col(v) - g.origin_G_mm;
    if (std::abs(p.x()) <= kMidline_mm && p.z() == top) roof_v = p.y();
  }
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vector3d p = m.vertices.col(v) - g.origin_G_mm;
    if (std::abs(p.x()) <= kMidline_mm && p.y() < roof_v) crest = std::min(crest, p.z());
  }
  for (int t = 0; t < m.numTriangles(); ++t) {
    const Vector3d c = (m.vertices.col(m.triangles(0, t)) + m.vertices.col(m.triangles(1, t)) +
                        m.vertices.col(m.triangles(2, t))) / 3 - g.origin_G_mm;
    if (std::abs(c.x()) > kMidline_mm || c.y() > roof_v) continue;
    const Vector3d n = make_model_test::calcTriangleNormal(m, t);
    e.slope_deg = std::max(e.slope_deg, std::acos(std::min(1.0, std::abs(n.z()))) * 180 / kPi);
  }
  e.height_mm = top - crest;
  return e;
}

/// The disk's thickness on the midline at local v: a ray from above the top face, down along
/// the fossa's normal there, through the disk (second hit minus first).
double measureThickness(const TmjGeometry& g, double v) {
  const double slope = g.profile.slope(v);
  const Vector3d normal_down = Vector3d(0, slope, -1).normalized();
  const Vector3d start = g.origin_G_mm + Vector3d(0, v, g.profile.height(v)) - 2.0 * normal_down;
  const std::vector<double> hits = make_model_test::calcRayHits(g.disk_G_mm, start, normal_down);
  if (hits.size() < 2) return -1;
  return hits[1] - hits[0];
}

TEST(TmjGeometry, TheDefaultJointMeetsThePublishedFigures) {
  const TmjShapeOptions options;
  const TmjGeometry g = buildLeft(options);
  const Eminence e = measureEminence(g);
  EXPECT_NEAR(e.slope_deg, 40.0, 1.0);
  EXPECT_NEAR(e.height_mm, 7.0, 0.05);
  const double pb = measureThickness(g, g.posterior_band_v_mm), iz = measureThickness(g, g.intermediate_v_mm),
               ab = measureThickness(g, g.anterior_band_v_mm);
  std::printf("left disk midline thickness: posterior band %.3f, intermediate %.3f, anterior band %.3f mm\n", pb, iz, ab);
  EXPECT_NEAR(pb, 3.0, 0.05);
  EXPECT_NEAR(iz, 1.0, 0.05);
  EXPECT_NEAR(ab, 2.0, 0.05);
  // Biconcave: the intermediate zone is the thinnest along the midline between the bands.
  for (double v = g.anterior_band_v_mm; v <= g.posterior_band_v_mm; v += 0.25) {
    EXPECT_GE(measureThickness(g, v), iz - 0.02) << v;
  }
  // The condyle: about 20 mm mediolateral, 8-10 mm anteroposterior.
  const Vector3d lo = g.condyle_G_mm.vertices.rowwise().minCoeff(), hi = g.condyle_G_mm.vertices.rowwise().maxCoeff();
  EXPECT_GT(hi.x() - lo.x(), 19.0);
  EXPECT_LT(hi.x() - lo.x(), 21.0);
  EXPECT_GT(hi.y() - lo.y(), 8.0);
  EXPECT_LT(hi.y() - lo.y(), 10.0);
  EXPECT_NEAR(hi.z(), getLineageJawData().condyle_top_left_mm.z(), 1e-9);  // the lineage's condyle top
}

TEST(TmjGeometry, TheDiskIsAClosedSurfaceClearOfBothArticularFaces) {
  for (const char* side : {"left", "right"}) {
    const Vector3d top = std::string(side) == "left" ? getLineageJawData().condyle_top_left_mm
                                                     : getLineageJawData().condyle_top_right_mm;
    const TmjGeometry g = buildTmjGeometry(side, top, {});
    EXPECT_NO_THROW(jawsim::fem::requireClosedManifold(g.disk_G_mm, side));
    EXPECT_GT(jawsim::fem::calcSignedVolume(g.disk_G_mm), 250.0) << side;  // mm³, outward oriented
    // Every disk vertex lies on the joint side of both faces (d < 0), and the nearest is within
    // the clearance (0.02-0.05 mm, 0.04 by default).
    for (const jawsim::fem::TriMesh* face : {&g.condyle_G_mm, &g.fossa_G_mm}) {
      const jawsim::fem::TriangleBvh bvh(*face);
      double nearest = 1e9;
      int behind = 0;
      for (int v = 0; v < g.disk_G_mm.numVertices(); ++v) {
        const Vector3d p = g.disk_G_mm.vertices.col(v);
        const auto closest = bvh.findClosestPoint(p);
        if ((p - closest.point).dot(make_model_test::calcTriangleNormal(*face, closest.triangle)) < 0 &&
            closest.distance > 1e-9) {
          ++behind;
        }
        nearest = std::min(nearest, closest.distance);
      }
      std::printf("%s disk: nearest vertex %.4f mm from the %s face\n", side, nearest,
                  face == &g.condyle_G_mm ? "condylar" : "fossa");
      EXPECT_EQ(behind, 0) << side;
      EXPECT_GT(nearest, 0.02) << side;
      EXPECT_LT(nearest, 0.05) << side;
    }
  }
}

TEST(TmjGeometry, TheFossaIsADomeOverTheCondylesPoles) {
  // Over the condyle's medial and lateral poles (|u| = 8.5-10 mm, within 1 mm of the condyle
  // top anteroposteriorly) the fossa's facets face the midline and are inclined at least 20° (23.7° measured)
  // mediolaterally, and the fossa there lies at least 1.5 mm below its midline: a dome that holds
  // the condyle sideways.
  const TmjGeometry g = buildLeft();
  const auto& m = g.fossa_G_mm;
  int facets = 0;
  double least_ml_deg = 90;
  for (int t = 0; t < m.numTriangles(); ++t) {
    const Vector3d c = (m.vertices.col(m.triangles(0, t)) + m.vertices.col(m.triangles(1, t)) +
                        m.vertices.col(m.triangles(2, t))) / 3 - g.origin_G_mm;
    if (std::abs(c.x()) < 8.5 || std::abs(c.x()) > 10 || std::abs(c.y()) > 1) continue;
    const Vector3d n = make_model_test::calcTriangleNormal(m, t);  // into the joint: down
    ++facets;
    EXPECT_LT(n.z(), 0);
    EXPECT_LT(n.x() * c.x(), 0) << "facet at u = " << c.x() << " faces away from the midline";
    least_ml_deg = std::min(least_ml_deg, std::atan2(std::abs(n.x()), std::abs(n.z())) * 180 / kPi);
  }
  std::printf("fossa over the poles: %d facets, mediolateral inclination at least %.1f deg\n", facets, least_ml_deg);
  EXPECT_GT(facets, 20);
  EXPECT_GT(least_ml_deg, 20.0);
  const double midline = make_model_test::calcRayHits(m, g.origin_G_mm + Vector3d(0, 0, 20), Vector3d(0, 0, -1)).at(0);
  for (const double u : {-9.0, 9.0}) {
    const double pole = make_model_test::calcRayHits(m, g.origin_G_mm + Vector3d(u, 0, 20), Vector3d(0, 0, -1)).at(0);
    EXPECT_GT(pole - midline, 1.5) << u;
  }
}

TEST(TmjGeometry, TheDiskFollowsTheFossaAndSitsOnTheCondyle) {
  // Vertical rays over the condyle's articular top (polar angle ≤ 50°): the disk's top lies within
  // 0.15 mm of the fossa everywhere (the clearance 0.04 mm along the normal; more where the rounded
  // rim nose lies over the condyle), and its bottom within 0.1 mm of the condyle on most of them (where the designed thickness reaches the
  // condyle it is clamped to it), nowhere inside it.
  const TmjGeometry g = buildLeft();
  const TmjShapeOptions o;
  const double A = o.condyle_width_mm / 2, B = o.condyle_depth_mm / 2, limit = std::sin(50 * kPi / 180);
  double worst_top = 0;
  int rays = 0, seated = 0;
  for (double u = -A; u <= A; u += 0.37) {
    for (double v = -B; v <= B; v += 0.29) {
      if ((u / A) * (u / A) + (v / B) * (v / B) > limit * limit) continue;
      const Vector3d from = g.origin_G_mm + Vector3d(u, v, 20), down(0, 0, -1);
      const std::vector<double> fossa = make_model_test::calcRayHits(g.fossa_G_mm, from, down);
      const std::vector<double> disk = make_model_test::calcRayHits(g.disk_G_mm, from, down);
      const std::vector<double> condyle = make_model_test::calcRayHits(g.condyle_G_mm, from, down);
      ASSERT_EQ(fossa.size(), 1u) << u << ", " << v;
      ASSERT_EQ(disk.size(), 2u) << u << ", " << v;
      ASSERT_EQ(condyle.size(), 1u) << u << ", " << v;
      ASSERT_LT(fossa[0], disk[0]);
      ASSERT_LT(disk[1], condyle[0]);
      worst_top = std::max(worst_top, disk[0] - fossa[0]);
      if (condyle[0] - disk[1] < 0.1) ++seated;
      ++rays;
    }
  }
  std::printf("disk over the condyle (%d rays): top at most %.4f mm below the fossa, bottom within 0.1 mm of the "
              "condyle on %d rays\n", rays, worst_top, seated);
  EXPECT_GT(rays, 500);
  EXPECT_LT(worst_top, 0.15);
  EXPECT_GT(seated, rays * 7 / 10);  // 627 of 780 measured
}

TEST(TmjGeometry, OptionsChangeTheMeasuredGeometry) {
  for (const double slope : {30.0, 45.0}) {
    TmjShapeOptions options;
    options.eminence_slope_deg = slope;
    EXPECT_NEAR(measureEminence(buildLeft(options)).slope_deg, slope, 1.0) << slope;
  }
  TmjShapeOptions options;
  options.eminence_height_mm = 5.5;
  options.disk_posterior_band_mm = 2.5;
  options.disk_intermediate_mm = 0.8;
  options.disk_anterior_band_mm = 1.6;
  const TmjGeometry g = buildLeft(options);
  EXPECT_NEAR(measureEminence(g).height_mm, 5.5, 0.05);
  EXPECT_NEAR(measureThickness(g, g.posterior_band_v_mm), 2.5, 0.05);
  EXPECT_NEAR(measureThickness(g, g.intermediate_v_mm), 0.8, 0.05);
  EXPECT_NEAR(measureThickness(g, g.anterior_band_v_mm), 1.6, 0.05);
}

/// Expects an InputError whose message contains `needle`.
void expectRefused(const TmjShapeOptions& options, const std::string& needle) {
  try {
    buildLeft(options);
    ADD_FAILURE() << "accepted; expected an error naming " << needle;
  } catch (const jawsim::fem::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Fix"), std::string::npos) << error.what();
  }
}

TEST(TmjGeometry, BadOptionsAreRefusedNamingTheOption) {
  TmjShapeOptions o;
  o.disk_posterior_band_mm = -1;
  expectRefused(o, "--disk-posterior-band-mm");
  o = {};
  o.cartilage_thickness_mm = 0;
  expectRefused(o, "--cartilage-thickness-mm");
  o = {};
  o.eminence_slope_deg = 80;
  expectRefused(o, "--eminence-slope-deg");
  o = {};
  o.disk_intermediate_mm = 2.5;  // thicker than the anterior band
  expectRefused(o, "biconcave");
  o = {};
  o.disk_posterior_band_mm = 7;  // does not fit under the eminence
  expectRefused(o, "--eminence-height-mm");
}

}  // namespace
