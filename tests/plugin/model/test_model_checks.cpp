// loadJawModel refuses bad input with a message that names the file, the line and element,
// and the fix; unknown extension parts are warnings, or errors when strict.

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/model/model_loader.h"
#include "model_test_support.h"

namespace jawsim::plugin::model {
namespace {

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

const char* kMesh = "checks_fossa.obj";

std::string goodText() {
  test::writeText(kMesh, test::fossaObj(1000.0));
  return test::handcraftedModel("mm", kMesh);
}

/// Loads `text` and returns the InputError's message ("" and a failure when it loads).
std::string loadError(const std::string& text, bool strict = false, const std::string& name = "bad.urdf") {
  const auto path = test::writeText(name, text);
  try {
    LoadOptions options;
    options.strict = strict;
    loadJawModel(path, options);
  } catch (const fem::InputError& error) {
    EXPECT_FALSE(error.fix().empty()) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "the model loaded";
  return "";
}


std::string at(const std::string& text, const std::string& needle) { return test::at("bad.urdf", text, needle); }

TEST(ModelChecks, TheGoodModelLoadsWithoutWarnings) {
  LoadReport report;
  const auto model = loadJawModel(test::writeText("good.urdf", goodText()), {}, &report);
  EXPECT_EQ(model->muscles.size(), 3u);
  EXPECT_TRUE(report.warnings.empty());
}

TEST(ModelChecks, UnknownBody) {
  const std::string text = test::replaced(goodText(), "<insertion body=\"mandible\"", "<insertion body=\"jaw\"");
  test::expectContains(loadError(text), {at(text, "<insertion body=\"jaw\"") + "<insertion>", "unknown body 'jaw'",
                                   "Fix: name one of the URDF links: skull, mandible, hyoid"});
}

TEST(ModelChecks, OriginEqualsInsertion) {
  // The mandible joint puts mandible point q at R q + p; an origin on the mandible itself
  // at the insertion's point coincides exactly.
  const std::string text = test::replaced(goodText(), "<origin body=\"skull\" point=\"50 -40 20\"/>",
                                          "<origin body=\"mandible\" point=\"45 -35 -40\"/>");
  const std::string message = loadError(text);
  test::expectContains(message, {at(text, "<muscle name=\"m1\"") + "<muscle name='m1'>", "coincide at the initial pose",
                           "Fix: move the origin or the insertion"});
  // Points on different bodies that meet only through a joint's pose: the hyoid's origin is
  // at (0, −20, −80) mm in the skull.
  const std::string through_joint =
      test::replaced(test::replaced(goodText(), "<origin body=\"hyoid\" point=\"10 0 0\"/>",
                                    "<origin body=\"hyoid\" point=\"0 0 0\"/>"),
                     "<insertion body=\"mandible\" point=\"10 -60 -20\"/>", "<insertion body=\"skull\" point=\"0 -20 -80\"/>");
  test::expectContains(loadError(through_joint), {"<muscle name='m2'>", "coincide at the initial pose"});
}

TEST(ModelChecks, NegativeAndNonFiniteMaxForce) {
  const std::string good = goodText();
  const std::string negative = test::replaced(good, "max_force_N=\"190.4\"", "max_force_N=\"-5\"");
  test::expectContains(loadError(negative), {at(negative, "<muscle name=\"m1\"") + "<muscle name='m1'>",
                                       "'max_force_N' is -5; it must be greater than 0", "Fix: give a positive"});
  for (const char* bad : {"nan", "NaN", "inf", "1e999", "12N", ""}) {
    const std::string text = test::replaced(good, "max_force_N=\"190.4\"", std::string("max_force_N=\"") + bad + "\"");
    const std::string message = loadError(text);
    test::expectContains(message, {"<muscle name='m1'>", "max_force_N"});
  }
}

TEST(ModelChecks, ParametersOutOfRange) {
  struct Case {
    std::string from, to, element, expected;
  };
  const std::vector<Case> cases = {
      {"tendon_ratio=\"0.5\"", "tendon_ratio=\"1\"", "<muscle name='m1'>", "must lie in [0, 1)"},
      {"max_length_ratio=\"1.5\"", "max_length_ratio=\"1\"", "<muscle name='m1'>", "must exceed 1"},
      {"max_length=\"80\"", "max_length=\"40\"", "<muscle name='m3'>", "not greater than the optimal length"},
      {"max_length_ratio=\"1.5\"", "", "<muscle name='m1'>", "neither max_length nor max_length_ratio"},
      {"fl_shape=\"0.5\"", "fl_shape=\"0\"", "<muscle name='m2'>", "'fl_shape' is 0"},
      {"tendon_ratio=\"0.1\"", "tendon_ratio=\"0.1\" activation_time_s=\"0\"", "<muscle name='m2'>",
       "activation_time_s"},
      {"stiffness_N_per_m=\"1000\"", "stiffness_N_per_m=\"-1\"", "<ligament name='lig'>", "must not be negative"},
      {"radius=\"3\"", "radius=\"0\"", "<wrap_cylinder>", "'radius' is 0"},
      {"radius=\"5\"", "radius=\"-5\"", "<condyle>", "'radius' is -5"},
      {"exponent=\"1.5\"", "exponent=\"0.5\"", "<tmj_contact name='tmj_left'>", "at least 1"},
      {"stiffness=\"1e5\"", "stiffness=\"0\"", "<bite_plane name='incisors'>", "greater than 0"},
      {"normal=\"0 0 -3\"", "normal=\"0 0 0\"", "<plane>", "zero vector"},
      {"rest_length=\"20\"", "rest_length=\"20\" slack=\"-20\"", "<ligament name='lig_given'>", "rest length"},
      {"law=\"peck\"", "law=\"hill\"", "<muscle name='m1'>", "use one of: peck, thelen"},
      {"side=\"left\"", "side=\"up\"", "<tmj_contact", "left, right"},
      {"version=\"1\"", "version=\"2\"", "<jawsim>", "reads version 1"},
      {"length_unit=\"mm\"", "length_unit=\"cm\"", "<jawsim>", "use one of: m, mm"},
      {"linear_Ns_per_m=\"50\"", "linear_Ns_per_m=\"-50\"", "<body_damping>", "must not be negative"},
      {"<body_damping body=\"mandible\"", "<body_damping body=\"hyoid\"", "<body_damping>", "not a floating body"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string text = test::replaced(goodText(), c.from, c.to);
    test::expectContains(loadError(text), {c.element, c.expected, "Fix:"});
  }
}

TEST(ModelChecks, MalformedVectors) {
  const std::string good = goodText();
  for (const char* bad : {"1 2", "1 2 3 4", "1 2 x", "1mm 2 3", "1 nan 3"}) {
    SCOPED_TRACE(bad);
    const std::string text = test::replaced(good, "<marker name=\"upper\" body=\"skull\" point=\"0 -90 -4\"",
                                            std::string("<marker name=\"upper\" body=\"skull\" point=\"") + bad + "\"");
    test::expectContains(loadError(text), {at(text, "<marker name=\"upper\"") + "<marker name='upper'>",
                                     "not three finite numbers", "Fix: write three plain numbers"});
  }
  // In the URDF part too, before urdfdom sees it.
  const std::string joint = test::replaced(good, "xyz=\"0.001 -0.002 -0.01\"", "xyz=\"0.001 -0.002\"");
  test::expectContains(loadError(joint), {at(joint, "xyz=\"0.001 -0.002\"") + "<origin>", "not 3 finite numbers"});
  const std::string mass = test::replaced(good, "<mass value=\"0.2\"/>", "<mass value=\"nan\"/>");
  test::expectContains(loadError(mass), {at(mass, "value=\"nan\"") + "<mass>", "not a finite number"});
}

TEST(ModelChecks, MissingMeshFiles) {
  const std::string surface = test::replaced(goodText(), kMesh, "no_such_fossa.obj");
  test::expectContains(loadError(surface), {at(surface, "no_such_fossa.obj") + "<articular_surface>",
                                      "'no_such_fossa.obj', which is not found", "relative to the URDF file"});
  const std::string visual =
      test::replaced(goodText(), "<link name=\"hyoid\">",
                     "<link name=\"hyoid\">\n    <visual><geometry><mesh filename=\"meshes/hyoid.stl\"/></geometry></visual>");
  test::expectContains(loadError(visual), {at(visual, "<link name=\"hyoid\">") + "<link name='hyoid'>",
                                     "mesh file 'meshes/hyoid.stl' not found", "Fix: put the mesh there"});
}

TEST(ModelChecks, InertiaMustBePhysical) {
  const std::string good = goodText();
  const std::string where = at(good, "<link name=\"mandible\">") + "<link name='mandible'>";
  // Not positive definite (a negative moment).
  test::expectContains(loadError(test::replaced(good, "ixx=\"2e-4\"", "ixx=\"-2e-4\"")),
                 {where, "not positive definite", "Fix: give ixx"});
  // Positive definite but no rigid body: 1.2e-4 + 1.5e-4 < 4e-4.
  test::expectContains(loadError(test::replaced(good, "ixx=\"2e-4\"", "ixx=\"4e-4\"")),
                 {where, "triangle inequality"});
  // A floating body needs mass.
  test::expectContains(loadError(test::replaced(good, "<mass value=\"0.2\"/>", "<mass value=\"0\"/>")),
                 {where, "needs a mass > 0"});
  // The fixed hyoid may be a point mass (zero inertia) but not a negative-inertia one.
  EXPECT_NO_THROW(loadJawModel(test::writeText("hyoid_point.urdf",
                                               test::replaced(good, "ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"",
                                                              "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"")),
                               {}));
  test::expectContains(loadError(test::replaced(good, "ixx=\"1e-6\"", "ixx=\"-1e-6\"")),
                 {"<link name='hyoid'>", "not positive semidefinite"});
  test::expectContains(loadError(test::replaced(good, "<origin xyz=\"0.001 -0.05 -0.03\" rpy=\"0 0 0\"/>",
                                          "<origin xyz=\"0.001 -0.05 -0.03\" rpy=\"0 0.1 0\"/>")),
                 {where, "rpy> is not zero"});
}

TEST(ModelChecks, JointTreeProblems) {
  const std::string good = goodText();
  const std::string revolute = test::replaced(good, "type=\"fixed\"", "type=\"revolute\"");
  test::expectContains(loadError(revolute), {at(revolute, "type=\"revolute\"") + "<joint name='hyoid_joint'>",
                                       "joint type 'revolute' is not supported", "type=\"floating\""});
  const std::string self_joint = test::replaced(good, "<parent link=\"skull\"/>\n    <child link=\"hyoid\"/>",
                                               "<parent link=\"mandible\"/>\n    <child link=\"mandible\"/>");
  test::expectContains(loadError(self_joint), {"<joint name='hyoid_joint'>", "connects a link to itself"});
  const std::string orphan = test::replaced(good, "<link name=\"skull\"/>", "<link name=\"skull\"/>\n  <link name=\"loose\"/>");
  test::expectContains(loadError(orphan), {"more than one root link", "skull, loose", "Fix: make the skull the only root"});
  const std::string no_float = test::replaced(good, "type=\"floating\"", "type=\"fixed\"");
  test::expectContains(loadError(no_float), {"<robot name='handcrafted'>", "no link has a floating joint"});
  // A free hyoid: floating on the mandible or on the root (then the mandible is the link named
  // "mandible"); several floating bodies none of which is named so are refused.
  const std::string free_hyoid = test::replaced(
      test::replaced(good, "type=\"fixed\"", "type=\"floating\""),
      "<parent link=\"skull\"/>\n    <child link=\"hyoid\"/>", "<parent link=\"mandible\"/>\n    <child link=\"hyoid\"/>");
  const auto free_model = loadJawModel(test::writeText("free_hyoid.urdf", free_hyoid), {});
  EXPECT_EQ(free_model->mandible, 1);
  EXPECT_EQ(free_model->bodies[2].joint, JointType::kFloating);
  EXPECT_EQ(free_model->bodies[2].parent, 1);
  const std::string two_floating = test::replaced(good, "type=\"fixed\"", "type=\"floating\"");
  EXPECT_EQ(loadJawModel(test::writeText("two_floating.urdf", two_floating), {})->mandible, 1);
  const std::string unnamed = test::replaced(test::replaced(two_floating, "link=\"mandible\"", "link=\"jaw\""),
                                             "<link name=\"mandible\">", "<link name=\"jaw\">");
  test::expectContains(loadError(unnamed), {"several links float on the root (jaw, hyoid)", "name its link 'mandible'"});
  const std::string unknown_link = test::replaced(good, "<child link=\"hyoid\"/>", "<child link=\"tongue\"/>");
  test::expectContains(loadError(unknown_link), {"<joint name='hyoid_joint'>", "unknown link 'tongue'"});
  const std::string duplicate_link = test::replaced(good, "<link name=\"hyoid\">", "<link name=\"mandible\">");
  test::expectContains(loadError(duplicate_link), {"a second link named 'mandible'"});
}

TEST(ModelChecks, DuplicateNamesAndMissingParts) {
  const std::string good = goodText();
  const std::string duplicate = test::replaced(good, "<muscle name=\"m3\"", "<muscle name=\"m1\"");
  test::expectContains(loadError(duplicate), {"a second <muscle> named 'm1'", "unique name"});
  const std::string no_insertion =
      test::replaced(good, "<insertion body=\"mandible\" point=\"10 -60 -20\"/>", "");
  test::expectContains(loadError(no_insertion), {"<muscle name='m2'>", "has no <insertion> child"});
  const std::string one_point =
      test::replaced(good, "<point body=\"mandible\" point=\"-40 -10 -20\"/>", "");
  test::expectContains(loadError(one_point), {"<ligament name='lig_given'>", "a ligament needs at least 2"});
  const std::string marker = test::replaced(good, "<interincisal upper=\"upper\"", "<interincisal upper=\"top\"");
  test::expectContains(loadError(marker), {"<interincisal>", "unknown marker 'top'", "<marker name=\"top\""});
  const std::string second_jawsim = test::replaced(good, "</robot>", "<jawsim version=\"1\"/>\n</robot>");
  test::expectContains(loadError(second_jawsim), {"a second <jawsim> element"});
  test::expectContains(loadError("<robot name=\"x\"><link name=\"a\"/>"), {"bad.urdf:1", "XML syntax error"});
  test::expectContains(loadError("<model/>"), {"expected <robot>"});
}

TEST(ModelChecks, UnknownExtensionPartsWarnOrFailWhenStrict) {
  const std::string text = test::replaced(
      test::replaced(goodText(), "<muscle_group name=\"g1\"", "<meniscus name=\"left\"/>\n    <muscle_group name=\"g1\""),
      "fl_shape=\"0.5\"", "fl_shape=\"0.5\" max_length=\"70\"");
  const auto path = test::writeText("unknown.urdf", text);
  LoadReport report;
  const auto model = loadJawModel(path, {}, &report);
  EXPECT_EQ(model->muscles.size(), 3u);
  ASSERT_EQ(report.warnings.size(), 2u);
  // Document order is not guaranteed across kinds; find each.
  const std::string all = report.warnings[0] + "\n" + report.warnings[1];
  test::expectContains(all, {"unknown.urdf:" + std::to_string(test::lineOf(text, "<meniscus ")) + " <meniscus name='left'>",
                       "unknown element <meniscus> inside <jawsim>",
                       "unknown.urdf:" + std::to_string(test::lineOf(text, "<muscle name=\"m2\"")) +
                           " <muscle name='m2'>: unknown attribute 'max_length'"});

  test::expectContains(loadError(text, true), {"unknown", "Fix: remove it or correct its spelling"});
  // Without the unknown element, strict still refuses the thelen muscle's peck attribute.
  const std::string attribute_only = test::replaced(goodText(), "fl_shape=\"0.5\"", "fl_shape=\"0.5\" max_length=\"70\"");
  test::expectContains(loadError(attribute_only, true),
                 {"<muscle name='m2'>", "unknown attribute 'max_length'", "fl_shape", "passive_shape"});
}

TEST(ModelChecks, FlippedArticularSurfaceWarns) {
  test::writeText("flipped_fossa.obj", "v 35 -10 4\nv 55 -10 4\nv 55 10 4\nv 35 10 4\nf 1 2 3\nf 1 3 4\n");
  const auto path = test::writeText("flipped.urdf", test::handcraftedModel("mm", "flipped_fossa.obj"));
  LoadReport report;
  loadJawModel(path, {}, &report);
  ASSERT_EQ(report.warnings.size(), 1u);
  test::expectContains(report.warnings[0], {"<articular_surface>", "faces away", "reverse"});
}

}  // namespace
}  // namespace jawsim::plugin::model
