// The <tooth_contact> element: read in SI from a model in mm, and its input errors.

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/model/model_loader.h"
#include "model_test_support.h"

namespace {

namespace test = jawsim::plugin::model::test;
using jawsim::plugin::model::loadJawModel;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

const char* kToothContact = R"(
    <tooth_contact name="incisor_tip" stiffness="2e10" exponent="1" dissipation_s_per_m="1">
      <tooth body="mandible" point="0 -90 5" radius="0.5"/>
      <surface body="skull" mesh="occlusal.obj"/>
    </tooth_contact>
  </jawsim>)";

std::string exampleWithToothContact() {
  const std::string doc = test::readText(std::filesystem::path(JAWSIM_SOURCE_DIR) / "docs/model-format.md");
  test::writeText("tooth/fossa_left.obj", test::extractFencedBlock(doc, "obj model-example-mesh"));
  test::writeText("tooth/occlusal.obj", "v -5 -95 -4\nv 5 -95 -4\nv 5 -85 -4\nv -5 -85 -4\nf 1 2 3\nf 1 3 4\n");
  return test::replaced(test::extractFencedBlock(doc, "xml model-example"), "\n  </jawsim>", kToothContact);
}

TEST(ToothContactElement, IsReadInSIUnits) {
  const auto model = loadJawModel(test::writeText("tooth/model.urdf", exampleWithToothContact()), {});
  ASSERT_EQ(model->tooth_contacts.size(), 1u);
  const auto& tooth = model->tooth_contacts[0];
  EXPECT_EQ(tooth.name, "incisor_tip");
  EXPECT_EQ(tooth.tooth.body, model->findBody("mandible"));
  EXPECT_NEAR(tooth.tooth.p_B_m.y(), -0.090, 1e-15);
  EXPECT_NEAR(tooth.radius_m, 0.0005, 1e-15);
  EXPECT_EQ(tooth.surface_body, 0);
  EXPECT_EQ(tooth.surface_B_m.numTriangles(), 2);
  EXPECT_NEAR(tooth.surface_B_m.vertices(2, 0), -0.004, 1e-15);
  EXPECT_EQ(tooth.law.stiffness, 2e10);
}

TEST(ToothContactElement, RefusesAMissingMeshAndAToothOnTheSurfacesBody) {
  const std::string good = exampleWithToothContact();
  const std::string missing = test::replaced(good, "mesh=\"occlusal.obj\"", "mesh=\"no_such.obj\"");
  try {
    loadJawModel(test::writeText("tooth/missing.urdf", missing), {});
    FAIL() << "a missing mesh was accepted";
  } catch (const jawsim::fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such.obj"), std::string::npos) << e.what();
  }
  const std::string same_body = test::replaced(good, "<surface body=\"skull\"", "<surface body=\"mandible\"");
  EXPECT_THROW(loadJawModel(test::writeText("tooth/same.urdf", same_body), {}), jawsim::fem::InputError);
}

}  // namespace
