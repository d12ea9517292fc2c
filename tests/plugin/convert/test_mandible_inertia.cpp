// The mandible COM/inertia estimate: its construction on a synthetic body (hand-computed
// expectations), and on the fem_jaw data its sensitivity to each assumption (±25 %) and its
// order of magnitude against the lineage's superseded explicit inertia.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/mass_properties.h"
#include "jawsim/plugin/convert/fem_jaw_converter.h"
#include "jawsim/plugin/convert/mandible_inertia.h"
#include "jawsim/plugin/convert/yaml_subset.h"

namespace jawsim::plugin::convert {
namespace {

const std::filesystem::path kData = std::filesystem::path(JAWSIM_SHARED_DIR) / "anatomy/fem_jaw";

/// A box-shaped "anterior body" across the midline x = 0 and two condyle points behind and
/// above it: every quantity of the estimate can be computed by hand.
MandibleGeometry syntheticGeometry() {
  MandibleGeometry g;
  g.anterior_body_mm = fem::makeBoxSurface(Eigen::Vector3d(0, -70, -60), Eigen::Matrix3d::Identity(),
                                           Eigen::Vector3d(30, 20, 10));  // x ∈ ±30, y ∈ [−90, −50], z ∈ [−70, −50]
  g.condyle_left_mm = Eigen::Vector3d(30, -10, -10);
  g.condyle_right_mm = Eigen::Vector3d(-30, -10, -10);
  return g;
}

MandibleInertiaAssumptions syntheticAssumptions() {
  MandibleInertiaAssumptions a;
  a.midsagittal_x_mm = 0;
  a.cut_face_depth_mm = 1;  // only the box's posterior face (y = −50)
  return a;
}

TEST(MandibleInertia, SyntheticBodyMatchesAHandComputation) {
  MandibleInertiaAssumptions a = syntheticAssumptions();
  a.ramus_density_ratio = 2.0;
  const MandibleInertiaEstimate e = estimateMandibleInertia(syntheticGeometry(), a);
  // The posterior face's vertices on the left: (30, −50, −70) and (30, −50, −50).
  EXPECT_LT((e.ramus_left.lower_end_mm - Eigen::Vector3d(30, -50, -60)).norm(), 1e-12);
  EXPECT_LT((e.ramus_right.lower_end_mm - Eigen::Vector3d(-30, -50, -60)).norm(), 1e-12);
  // Long axis from (30, −50, −60) to (30, −10, −10): length √(40² + 50²), in the sagittal plane,
  // so the thickness axis is exactly x.
  const double length = std::sqrt(40.0 * 40 + 50 * 50);
  EXPECT_NEAR(e.ramus_left.half_extents_mm.x(), length / 2, 1e-12);
  EXPECT_NEAR(e.ramus_left.half_extents_mm.y(), 15.0, 1e-12);
  EXPECT_NEAR(e.ramus_left.half_extents_mm.z(), 4.5, 1e-12);
  EXPECT_LT((e.ramus_left.axes.col(0) - Eigen::Vector3d(0, 40, 50) / length).norm(), 1e-12);
  EXPECT_LT((e.ramus_left.axes.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(e.ramus_left.axes.determinant(), 1.0, 1e-12);

  // Masses: body V_b = 60·40·20, each ramus V_r = length·30·9, density ρ for the body, 2ρ for the rami.
  const double V_b = 60.0 * 40 * 20, V_r = length * 30 * 9;
  const double rho = 0.2 / (V_b + 2 * 2 * V_r);
  EXPECT_NEAR(e.total.mass, 0.2, 1e-15);
  EXPECT_NEAR(e.anterior_body.mass, rho * V_b, 1e-15);
  EXPECT_NEAR(e.ramus_left.mass.mass, 2 * rho * V_r, 1e-15);
  EXPECT_NEAR(e.ramus_mass_share, 4 * V_r / (V_b + 4 * V_r), 1e-14);
  // COM: the mass-weighted mean of the box centre and the two plate centres (symmetric in x).
  const Eigen::Vector3d plate_center_y_z(0, -30, -35);
  const Eigen::Vector3d expected_com =
      (rho * V_b * Eigen::Vector3d(0, -70, -60) + 4 * rho * V_r * plate_center_y_z) / 0.2;
  EXPECT_LT((e.total.com - expected_com).norm(), 1e-10);
  // Inertia about x: box m(b² + c²)/12 + plates (m(L² + W²)/12 about their own x = thickness
  // axis) + the parallel-axis terms of all three parts.
  const double m_b = rho * V_b, m_r = 2 * rho * V_r;
  const auto yz2 = [&](const Eigen::Vector3d& p) {
    return std::pow(p.y() - expected_com.y(), 2) + std::pow(p.z() - expected_com.z(), 2);
  };
  const double expected_Ixx = m_b * (40.0 * 40 + 20 * 20) / 12 + m_b * yz2(Eigen::Vector3d(0, -70, -60)) +
                              2 * (m_r * (length * length + 30.0 * 30) / 12 + m_r * yz2(plate_center_y_z));
  EXPECT_NEAR(e.total.inertia_about_com(0, 0), expected_Ixx, 1e-10 * expected_Ixx);
}

TEST(MandibleInertia, RefusesBadAssumptions) {
  for (const std::function<void(MandibleInertiaAssumptions&)>& spoil :
       std::vector<std::function<void(MandibleInertiaAssumptions&)>>{
           [](MandibleInertiaAssumptions& a) { a.total_mass_kg = 0; },
           [](MandibleInertiaAssumptions& a) { a.ramus_width_mm = -1; },
           [](MandibleInertiaAssumptions& a) { a.ramus_thickness_mm = NAN; },
           [](MandibleInertiaAssumptions& a) { a.ramus_density_ratio = 0; },
           [](MandibleInertiaAssumptions& a) { a.midsagittal_x_mm = 100; },  // no vertex on the left
           [](MandibleInertiaAssumptions& a) { a.ramus_width_mm = 80; },     // wider than long
       }) {
    MandibleInertiaAssumptions a = syntheticAssumptions();
    spoil(a);
    EXPECT_THROW(estimateMandibleInertia(syntheticGeometry(), a), fem::InputError);
  }
}

/// How far the estimate moves between two assumption sets: COM shift [mm] and the largest
/// relative change of a principal moment.
struct Change {
  double com_mm = 0;
  double moment_relative = 0;
};

Change compare(const MandibleInertiaEstimate& base, const MandibleInertiaEstimate& varied) {
  const Eigen::Vector3d m0 = fem::calcPrincipalMoments(base.total.inertia_about_com);
  const Eigen::Vector3d m1 = fem::calcPrincipalMoments(varied.total.inertia_about_com);
  return {(varied.total.com - base.total.com).norm(), ((m1 - m0).array() / m0.array()).abs().maxCoeff()};
}

TEST(MandibleInertia, FemJawSensitivityToEachAssumptionIsBounded) {
  if (!std::filesystem::exists(kData / "model.yaml")) GTEST_SKIP() << "shared data absent: " << kData;
  const MandibleGeometry geometry = readFemJawMandibleGeometry(kData);
  const MandibleInertiaAssumptions base_assumptions;
  const MandibleInertiaEstimate base = estimateMandibleInertia(geometry, base_assumptions);
  const Eigen::Vector3d moments = fem::calcPrincipalMoments(base.total.inertia_about_com);
  std::printf("baseline: COM (%.3f, %.3f, %.3f) mm world, ramus mass share %.3f, principal moments %.1f %.1f %.1f kg mm^2\n",
              base.total.com.x(), base.total.com.y(), base.total.com.z(), base.ramus_mass_share, moments(0),
              moments(1), moments(2));

  // ±25 % in each assumption, one at a time. The bounds are the measured maxima (printed
  // below: 3.8 mm and 8.6 % over all eight variations) rounded up by about a third, so that a
  // change of the model's construction that makes it markedly more sensitive fails here. 3.8 mm
  // is 4 % of the mandible's 90 mm depth, and 9 % is well inside the factor ~2 by which the
  // estimate and the lineage's superseded inertia differ.
  constexpr double kMaxComShiftMm = 5.0;
  constexpr double kMaxMomentChange = 0.12;
  struct Parameter {
    const char* name;
    double MandibleInertiaAssumptions::*field;
  };
  const Parameter parameters[] = {{"ramus_width_mm", &MandibleInertiaAssumptions::ramus_width_mm},
                                  {"ramus_thickness_mm", &MandibleInertiaAssumptions::ramus_thickness_mm},
                                  {"ramus_density_ratio", &MandibleInertiaAssumptions::ramus_density_ratio},
                                  {"cut_face_depth_mm", &MandibleInertiaAssumptions::cut_face_depth_mm}};
  Change worst;
  for (const Parameter& parameter : parameters) {
    for (const double factor : {0.75, 1.25}) {
      MandibleInertiaAssumptions varied = base_assumptions;
      varied.*parameter.field *= factor;
      const Change change = compare(base, estimateMandibleInertia(geometry, varied));
      std::printf("%-20s x%.2f: COM shift %.3f mm, largest principal moment change %.2f %%\n", parameter.name, factor,
                  change.com_mm, 100 * change.moment_relative);
      EXPECT_LT(change.com_mm, kMaxComShiftMm) << parameter.name << " x" << factor;
      EXPECT_LT(change.moment_relative, kMaxMomentChange) << parameter.name << " x" << factor;
      worst.com_mm = std::max(worst.com_mm, change.com_mm);
      worst.moment_relative = std::max(worst.moment_relative, change.moment_relative);
    }
  }
  // Width, thickness and density ratio all scale the rami's mass, so together they compound:
  // all three at ×1.25 (ramus mass ×1.95) or ×0.75 (×0.42). Measured: 8.9 / 10.7 mm and
  // 14 / 22 %; bounded with the same margin, as the worst case of the documented assumptions.
  for (const double factor : {0.75, 1.25}) {
    MandibleInertiaAssumptions varied = base_assumptions;
    varied.ramus_width_mm *= factor;
    varied.ramus_thickness_mm *= factor;
    varied.ramus_density_ratio *= factor;
    const Change change = compare(base, estimateMandibleInertia(geometry, varied));
    std::printf("width, thickness and density ratio together x%.2f: COM shift %.3f mm, principal moments %.2f %%\n",
                factor, change.com_mm, 100 * change.moment_relative);
    EXPECT_LT(change.com_mm, 14.0);
    EXPECT_LT(change.moment_relative, 0.30);
  }
  // The variations do move the estimate (a bound that nothing approaches would test nothing).
  EXPECT_GT(worst.com_mm, 0.3 * kMaxComShiftMm);
  EXPECT_GT(worst.moment_relative, 0.3 * kMaxMomentChange);
}

TEST(MandibleInertia, FemJawEstimateIsPlausible) {
  if (!std::filesystem::exists(kData / "model.yaml")) GTEST_SKIP() << "shared data absent: " << kData;
  const YamlNode yaml = readYamlFile(kData / "model.yaml");
  const MandibleInertiaEstimate e = estimateMandibleInertia(readFemJawMandibleGeometry(kData), {});
  EXPECT_NEAR(e.total.mass, 0.2, 1e-15);
  // The jaw frame origin is the vertex centroid of the full (missing) mandible mesh. A vertex
  // centroid is not the volume centroid, but for a bone surface meshed about uniformly it lies
  // within a few mm of it: the estimated COM should be near it.
  const Eigen::Vector3d jaw_origin =
      yaml.at("load_transforms").at("translate_frame").at("frame_origins_world").at("jaw").at("origin").asVector3();
  std::printf("COM - jaw frame origin: %.3f mm\n", (e.total.com - jaw_origin).norm());
  EXPECT_LT((e.total.com - jaw_origin).norm(), 8.0);
  EXPECT_NEAR(e.total.com.x(), jaw_origin.x(), 1.0);  // about symmetric
  // Order of magnitude against the lineage's superseded explicit inertia (legacy frame, so only
  // the principal moments compare): within a factor 3 each.
  const YamlNode& J = yaml.at("bodies").findItemWith("name", "jaw").at("superseded_explicit_inertia")
                          .at("inertia_kg_mm2_after_Rz(-90)");
  Eigen::Matrix3d legacy;
  legacy << J.at("Jxx").asDouble(), J.at("Jxy").asDouble(), J.at("Jxz").asDouble(),  //
      J.at("Jxy").asDouble(), J.at("Jyy").asDouble(), J.at("Jyz").asDouble(),         //
      J.at("Jxz").asDouble(), J.at("Jyz").asDouble(), J.at("Jzz").asDouble();
  const Eigen::Vector3d ours = fem::calcPrincipalMoments(e.total.inertia_about_com);
  const Eigen::Vector3d theirs = fem::calcPrincipalMoments(legacy);
  std::printf("principal moments: estimate %.1f %.1f %.1f, superseded %.1f %.1f %.1f kg mm^2\n", ours(0), ours(1),
              ours(2), theirs(0), theirs(1), theirs(2));
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(ours(k) / theirs(k), 3.0) << k;
    EXPECT_GT(ours(k) / theirs(k), 1.0 / 3.0) << k;
  }
  // Triangle inequalities of a physical inertia.
  EXPECT_LT(ours(2), ours(0) + ours(1));
}

}  // namespace
}  // namespace jawsim::plugin::convert
