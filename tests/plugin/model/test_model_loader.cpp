// loadJawModel on well-formed files: unit conversion (the same model in mm and in m gives the
// same SI values), initial-pose lengths against hand-computed distances, the body tree,
// muscle-group expansion, overrides, and the example model of docs/model-format.md.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/model/model_summary.h"
#include "model_test_support.h"

namespace jawsim::plugin::model {
namespace {

using test::writeHandcraftedModel;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// URDF's rpy convention, written independently of urdfdom: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The handcrafted model's joints (model_test_support.h).
const Eigen::Matrix3d kR_GM = rpyToRotation(0.1, 0, 0.2);
const Eigen::Vector3d kP_GM(0.001, -0.002, -0.01);
const Eigen::Matrix3d kR_GH = rpyToRotation(0, 0, 0.3);
const Eigen::Vector3d kP_GH(0, -0.02, -0.08);

Eigen::Vector3d mandibleToWorld(const Eigen::Vector3d& p) { return kR_GM * p + kP_GM; }
Eigen::Vector3d hyoidToWorld(const Eigen::Vector3d& p) { return kR_GH * p + kP_GH; }

std::shared_ptr<const JawModel> loadClean(const std::filesystem::path& path, LoadOptions options = {}) {
  LoadReport report;
  auto model = loadJawModel(path, options, &report);
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  return model;
}

TEST(ModelLoader, BodiesFollowTheUrdfTreeWithTheirPosesAndInertia) {
  const auto model = loadClean(writeHandcraftedModel("bodies", "m"));
  EXPECT_EQ(model->name, "handcrafted");
  ASSERT_EQ(model->bodies.size(), 3u);
  EXPECT_EQ(model->bodies[0].name, "skull");
  EXPECT_EQ(model->bodies[0].joint, JointType::kRoot);
  EXPECT_EQ(model->bodies[0].parent, -1);
  EXPECT_EQ(model->bodies[1].name, "mandible");
  EXPECT_EQ(model->bodies[1].joint, JointType::kFloating);
  EXPECT_EQ(model->bodies[2].name, "hyoid");
  EXPECT_EQ(model->bodies[2].joint, JointType::kFixed);
  EXPECT_EQ(model->bodies[2].parent, 0);
  EXPECT_EQ(model->mandible, 1);

  const Body& mandible = model->bodies[1];
  EXPECT_LT((mandible.R_PB - kR_GM).norm(), 1e-14);
  EXPECT_LT((mandible.p_PB_m - kP_GM).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(mandible.mass_kg, 0.2);
  EXPECT_LT((mandible.p_B_com_m - Eigen::Vector3d(0.001, -0.05, -0.03)).norm(), 1e-15);
  Eigen::Matrix3d inertia;
  inertia << 2e-4, 1e-6, 0, 1e-6, 1.5e-4, 2e-6, 0, 2e-6, 1.2e-4;
  EXPECT_LT((mandible.inertia_com_B_kgm2 - inertia).norm(), 1e-18);
  EXPECT_DOUBLE_EQ(mandible.linear_damping_Ns_per_m, 50);
  EXPECT_DOUBLE_EQ(mandible.angular_damping_Nms_per_rad, 1e-4);
  EXPECT_LT((model->bodies[2].R_PB - kR_GH).norm(), 1e-14);
  EXPECT_LT((model->gravity_G_m_per_s2 - Eigen::Vector3d(0, -1, -9.8)).norm(), 1e-15);
  EXPECT_EQ(model->source_file, std::filesystem::absolute(test::scratchFolder() / "bodies.urdf"));
}

TEST(ModelLoader, InitialLengthsMatchHandComputedDistances) {
  const auto model = loadClean(writeHandcraftedModel("lengths", "m"));
  ASSERT_EQ(model->muscles.size(), 3u);

  const Muscle& m1 = model->muscles[0];
  const double m1_length = (mandibleToWorld({0.045, -0.035, -0.04}) - Eigen::Vector3d(0.05, -0.04, 0.02)).norm();
  EXPECT_NEAR(m1.optimal_length_m, m1_length, 1e-15);
  EXPECT_NEAR(m1.peck.max_length_m, 1.5 * m1_length, 1e-15);
  EXPECT_DOUBLE_EQ(m1.peck.passive_fraction, 0.02);
  EXPECT_EQ(m1.law, MuscleLaw::kPeck);
  EXPECT_DOUBLE_EQ(m1.max_force_N, 190.4);
  EXPECT_DOUBLE_EQ(m1.tendon_ratio, 0.5);
  // Defaults of the format.
  EXPECT_DOUBLE_EQ(m1.activation_time_s, 0.015);
  EXPECT_DOUBLE_EQ(m1.deactivation_time_s, 0.050);
  EXPECT_DOUBLE_EQ(m1.damping_Ns_per_m, 0);

  const Muscle& m2 = model->muscles[1];
  EXPECT_EQ(m2.law, MuscleLaw::kThelen);
  EXPECT_DOUBLE_EQ(m2.optimal_length_m, 0.06);  // given, not the initial length
  EXPECT_DOUBLE_EQ(m2.thelen.fl_shape, 0.5);
  EXPECT_DOUBLE_EQ(m2.thelen.passive_shape, 5.0);
  EXPECT_EQ(m2.origin.body, 2);
  EXPECT_NEAR(calcInitialPointInWorld(*model, m2.origin).x(), hyoidToWorld({0.01, 0, 0}).x(), 1e-16);
  EXPECT_DOUBLE_EQ(model->muscles[2].peck.max_length_m, 0.08);

  ASSERT_EQ(model->ligaments.size(), 2u);
  const Ligament& lig = model->ligaments[0];
  ASSERT_EQ(lig.points.size(), 3u);
  const double segment1 = (mandibleToWorld({0.042, -0.012, -0.01}) - Eigen::Vector3d(0.04, -0.01, 0)).norm();
  const double segment2 = std::sqrt(0.002 * 0.002 + 0.002 * 0.002 + 0.01 * 0.01);  // both on the mandible
  EXPECT_NEAR(lig.rest_length_m, segment1 + segment2 + 0.001, 1e-15);
  EXPECT_DOUBLE_EQ(lig.toe_strain, 0.03);
  EXPECT_DOUBLE_EQ(lig.stiffness_N_per_m, 1000);
  ASSERT_TRUE(lig.has_wrap_cylinder);
  EXPECT_LT((lig.wrap_cylinder.axis_B - Eigen::Vector3d::UnitZ()).norm(), 1e-15);  // normalised
  EXPECT_DOUBLE_EQ(lig.wrap_cylinder.radius_m, 0.003);
  EXPECT_DOUBLE_EQ(model->ligaments[1].rest_length_m, 0.02);
  EXPECT_FALSE(model->ligaments[1].has_wrap_cylinder);

  ASSERT_EQ(model->tmj_contacts.size(), 1u);
  const TmjContact& tmj = model->tmj_contacts[0];
  EXPECT_EQ(tmj.side, "left");
  EXPECT_EQ(tmj.surface_body, 0);
  EXPECT_DOUBLE_EQ(tmj.condyle_radius_m, 0.005);
  EXPECT_DOUBLE_EQ(tmj.law.exponent, 1.5);
  EXPECT_DOUBLE_EQ(tmj.law.dissipation_s_per_m, 0.2);
  ASSERT_EQ(tmj.surface_B_m.numTriangles(), 2);
  EXPECT_NEAR(tmj.surface_B_m.vertices(0, 1), 0.055, 1e-16);
  EXPECT_TRUE(tmj.surface_mesh_file.is_absolute());

  ASSERT_EQ(model->bite_planes.size(), 1u);
  EXPECT_LT((model->bite_planes[0].normal_B - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(model->bite_planes[0].law.exponent, 1.0);  // default
  EXPECT_EQ(model->bite_planes[0].plane_body, 0);
  ASSERT_EQ(model->markers.size(), 2u);
  EXPECT_EQ(model->upper_incisor_marker, 0);
  EXPECT_EQ(model->lower_incisor_marker, 1);
  EXPECT_EQ(model->condyle_marker_left, -1);
}

TEST(ModelLoader, MillimetresAndMetresGiveIdenticalSiValues) {
  const auto m = loadClean(writeHandcraftedModel("in_m", "m"));
  const auto mm = loadClean(writeHandcraftedModel("in_mm", "mm"));
  constexpr double kTol = 1e-15;  // m: only the decimal round trip differs
  auto expectPoint = [&](const BodyPoint& a, const BodyPoint& b) {
    EXPECT_EQ(a.body, b.body);
    EXPECT_LT((a.p_B_m - b.p_B_m).norm(), kTol);
    EXPECT_GT(a.p_B_m.norm(), 1e-3);  // would catch a unit lost in both
  };
  ASSERT_EQ(m->muscles.size(), mm->muscles.size());
  for (std::size_t i = 0; i < m->muscles.size(); ++i) {
    expectPoint(m->muscles[i].origin, mm->muscles[i].origin);
    expectPoint(m->muscles[i].insertion, mm->muscles[i].insertion);
    EXPECT_NEAR(m->muscles[i].optimal_length_m, mm->muscles[i].optimal_length_m, kTol);
    EXPECT_NEAR(m->muscles[i].peck.max_length_m, mm->muscles[i].peck.max_length_m, kTol);
  }
  ASSERT_EQ(m->ligaments.size(), mm->ligaments.size());
  for (std::size_t i = 0; i < m->ligaments.size(); ++i) {
    EXPECT_NEAR(m->ligaments[i].rest_length_m, mm->ligaments[i].rest_length_m, kTol);
    for (std::size_t k = 0; k < m->ligaments[i].points.size(); ++k) {
      expectPoint(m->ligaments[i].points[k], mm->ligaments[i].points[k]);
    }
  }
  EXPECT_NEAR(m->ligaments[0].wrap_cylinder.radius_m, mm->ligaments[0].wrap_cylinder.radius_m, kTol);
  EXPECT_LT((m->ligaments[0].wrap_cylinder.p_B_center_m - mm->ligaments[0].wrap_cylinder.p_B_center_m).norm(), kTol);
  const TmjContact& a = m->tmj_contacts[0];
  const TmjContact& b = mm->tmj_contacts[0];
  expectPoint(a.condyle_center, b.condyle_center);
  EXPECT_NEAR(a.condyle_radius_m, b.condyle_radius_m, kTol);
  EXPECT_LT((a.surface_B_m.vertices - b.surface_B_m.vertices).cwiseAbs().maxCoeff(), kTol);
  EXPECT_EQ(a.surface_B_m.triangles, b.surface_B_m.triangles);
  EXPECT_DOUBLE_EQ(a.law.stiffness, b.law.stiffness);  // SI in both: not scaled
  expectPoint(m->bite_planes[0].point, mm->bite_planes[0].point);
  EXPECT_LT((m->bite_planes[0].p_B_plane_m - mm->bite_planes[0].p_B_plane_m).norm(), kTol);
  for (std::size_t i = 0; i < m->markers.size(); ++i) expectPoint(m->markers[i].point, mm->markers[i].point);
  // URDF values are SI in both files.
  EXPECT_EQ(m->bodies[1].p_PB_m, mm->bodies[1].p_PB_m);
  EXPECT_DOUBLE_EQ(m->muscles[1].max_force_N, mm->muscles[1].max_force_N);
}

TEST(ModelLoader, NestedGroupsExpandToSortedUniqueMuscles) {
  const auto model = loadClean(writeHandcraftedModel("groups", "m"));
  ASSERT_EQ(model->muscle_groups.size(), 2u);
  // g1 = "m3 m1" → {m1, m3}; g2 = "g1 m2 m1" → {m1, m2, m3} (m1 twice, once via g1).
  EXPECT_EQ(model->muscle_groups[0].muscles, (std::vector<int>{0, 2}));
  EXPECT_EQ(model->muscle_groups[1].muscles, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(model->findMuscleGroup("g2"), 1);
}

TEST(ModelLoader, GroupsRefuseLaterGroupsUnknownNamesAndMuscleNames) {
  const std::string text = test::handcraftedModel("m", "groups_bad_fossa.obj");
  test::writeText("groups_bad_fossa.obj", test::fossaObj(1.0));
  struct Case {
    std::string from, to, expected;
  };
  for (const Case& c : {Case{"members=\"m3 m1\"", "members=\"g2\"", "no muscle and no earlier group"},
                        Case{"members=\"m3 m1\"", "members=\"m3 nope\"", "'nope'"},
                        Case{"name=\"g1\"", "name=\"m2\"", "the name of a muscle"},
                        Case{"members=\"m3 m1\"", "members=\" \"", "lists no muscle"}}) {
    const auto path = test::writeText("groups_bad.urdf", test::replaced(text, c.from, c.to));
    try {
      loadJawModel(path, {});
      ADD_FAILURE() << "accepted " << c.to;
    } catch (const fem::InputError& error) {
      EXPECT_NE(std::string(error.what()).find(c.expected), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("<muscle_group name="), std::string::npos) << error.what();
    }
  }
}

TEST(ModelLoader, OverridesChangeAMuscleAndAJointOrigin) {
  const auto path = writeHandcraftedModel("overrides", "mm");
  LoadOptions options;
  options.overrides = {{"robot/jawsim/muscle[@name='m1']", "max_force_N", "250"},
                       {"robot/joint[@name='mandible_joint']/origin", "xyz", "0 0 -0.02"},
                       {"robot/joint[@name='mandible_joint']/origin", "rpy", "0 0 0"},
                       // Every muscle: a predicate-free step selects all elements of that name.
                       {"robot/jawsim/muscle", "damping_Ns_per_m", "3"}};
  const auto model = loadClean(path, options);
  EXPECT_DOUBLE_EQ(model->muscles[0].max_force_N, 250);
  EXPECT_DOUBLE_EQ(model->muscles[1].max_force_N, 40);  // untouched
  for (const Muscle& m : model->muscles) EXPECT_DOUBLE_EQ(m.damping_Ns_per_m, 3);
  EXPECT_LT((model->bodies[1].p_PB_m - Eigen::Vector3d(0, 0, -0.02)).norm(), 1e-16);
  // The initial length follows the overridden pose: insertion (45, −35, −40) mm + (0, 0, −20) mm.
  const double expected = (Eigen::Vector3d(0.045, -0.035, -0.06) - Eigen::Vector3d(0.05, -0.04, 0.02)).norm();
  EXPECT_NEAR(model->muscles[0].optimal_length_m, expected, 1e-15);
  // The file itself is unchanged.
  EXPECT_DOUBLE_EQ(loadClean(path)->muscles[0].max_force_N, 190.4);
}

TEST(ModelLoader, OverrideThatMatchesNothingIsAnErrorNamingThePath) {
  const auto path = writeHandcraftedModel("override_miss", "m");
  for (const ModelOverride& bad : {ModelOverride{"robot/jawsim/muscle[@name='nope']", "max_force_N", "1"},
                                   ModelOverride{"robot/joint[@name='hyoid_joint']/axis", "xyz", "1 0 0"},
                                   ModelOverride{"model/jawsim", "length_unit", "m"}}) {
    LoadOptions options;
    options.overrides = {bad};
    try {
      loadJawModel(path, options);
      ADD_FAILURE() << "accepted " << bad.path;
    } catch (const fem::InputError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find("override '" + bad.path + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("selects no element"), std::string::npos) << what;
      EXPECT_NE(what.find("Fix:"), std::string::npos) << what;
    }
  }
  LoadOptions malformed;
  malformed.overrides = {{"robot/jawsim/muscle[name='m1']", "max_force_N", "1"}};
  EXPECT_THROW(loadJawModel(path, malformed), fem::InputError);
  malformed.overrides = {{"robot//jawsim", "x", "1"}};
  EXPECT_THROW(loadJawModel(path, malformed), fem::InputError);
  malformed.overrides = {{"robot/jawsim", "", "1"}};
  EXPECT_THROW(loadJawModel(path, malformed), fem::InputError);
}

TEST(ModelLoader, OverriddenValuesAreCheckedLikeTheFile) {
  LoadOptions options;
  options.overrides = {{"robot/jawsim/muscle[@name='m2']", "max_force_N", "-1"}};
  try {
    loadJawModel(writeHandcraftedModel("override_bad", "m"), options);
    FAIL() << "accepted a negative override";
  } catch (const fem::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("<muscle name='m2'>"), std::string::npos) << error.what();
  }
}

TEST(ModelLoader, DocumentationExampleLoadsWithItsStatedSiValues) {
  const std::string doc = test::readText(std::filesystem::path(JAWSIM_SOURCE_DIR) / "docs" / "model-format.md");
  const std::string urdf = test::extractFencedBlock(doc, "xml model-example");
  const std::string obj = test::extractFencedBlock(doc, "obj model-example-mesh");
  ASSERT_FALSE(urdf.empty()) << "docs/model-format.md has no ```xml model-example block";
  ASSERT_FALSE(obj.empty()) << "docs/model-format.md has no ```obj model-example-mesh block";
  test::writeText("doc_example/fossa_left.obj", obj);
  const auto model = loadClean(test::writeText("doc_example/model.urdf", urdf), LoadOptions{true, {}});

  ASSERT_EQ(model->bodies.size(), 3u);
  EXPECT_EQ(model->bodies[model->mandible].name, "mandible");
  EXPECT_EQ(model->bodies[2].name, "hyoid");
  EXPECT_EQ(model->bodies[2].joint, JointType::kFixed);
  EXPECT_DOUBLE_EQ(model->bodies[1].mass_kg, 0.2);
  EXPECT_LT((model->bodies[1].p_PB_m - Eigen::Vector3d(0, 0, -0.01)).norm(), 1e-16);
  ASSERT_EQ(model->muscles.size(), 2u);
  EXPECT_NEAR(model->muscles[0].optimal_length_m, std::sqrt(0.005 * 0.005 * 2 + 0.07 * 0.07), 1e-15);
  EXPECT_NEAR(model->muscles[0].optimal_length_m, 0.070356, 5e-7);  // as the doc states
  EXPECT_NEAR(model->muscles[0].peck.max_length_m, 1.5 * model->muscles[0].optimal_length_m, 1e-15);
  EXPECT_DOUBLE_EQ(model->muscles[1].optimal_length_m, 0.06);
  EXPECT_DOUBLE_EQ(model->muscles[1].activation_time_s, 0.02);
  ASSERT_EQ(model->muscle_groups.size(), 2u);
  EXPECT_EQ(model->muscle_groups[1].muscles, (std::vector<int>{0, 1}));
  ASSERT_EQ(model->ligaments.size(), 1u);
  EXPECT_NEAR(model->ligaments[0].rest_length_m, 0.031, 1e-15);
  ASSERT_EQ(model->tmj_contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(model->tmj_contacts[0].condyle_radius_m, 0.005);
  EXPECT_EQ(model->tmj_contacts[0].surface_B_m.numVertices(), 4);
  EXPECT_NEAR(model->tmj_contacts[0].surface_B_m.vertices(2, 0), -0.003, 1e-18);
  ASSERT_EQ(model->bite_planes.size(), 1u);
  EXPECT_DOUBLE_EQ(model->bite_planes[0].law.exponent, 1.5);
  ASSERT_EQ(model->markers.size(), 4u);
  // "the lower incisor starts 1 mm below the bite plane"
  const Eigen::Vector3d lower = calcInitialPointInWorld(*model, model->markers[model->lower_incisor_marker].point);
  const Eigen::Vector3d upper = calcInitialPointInWorld(*model, model->markers[model->upper_incisor_marker].point);
  EXPECT_NEAR(upper.z() - lower.z(), 0.001, 1e-15);
  EXPECT_EQ(model->condyle_marker_right, 3);
  EXPECT_DOUBLE_EQ(model->bodies[1].linear_damping_Ns_per_m, 50);
}

TEST(ModelSummary, ListsEveryPartWithSiValues) {
  const auto model = loadClean(writeHandcraftedModel("summary", "mm"));
  const std::string summary = formatModelSummary(*model);
  for (const char* expected : {"bodies: 3", "muscles: 3", "ligaments: 2", "TMJ contacts: 1", "bite planes: 1",
                               "markers: 2", "muscle groups: 2", "Fmax [N]", "mass [kg]", "rest length [m]",
                               "initial slack [m]", "g2: m1 m2 m3", "190.4", "floating", "fixed"}) {
    EXPECT_NE(summary.find(expected), std::string::npos) << expected << " missing in\n" << summary;
  }
  // The ligament's initial slack is its given slack, 1 mm.
  EXPECT_NE(summary.find(" 0.001 "), std::string::npos) << summary;
  // Principal moments of the mandible's diagonal-dominant inertia, smallest first: about 1.2e-4.
  EXPECT_NE(summary.find("0.00011"), std::string::npos) << summary;
}

}  // namespace
}  // namespace jawsim::plugin::model
