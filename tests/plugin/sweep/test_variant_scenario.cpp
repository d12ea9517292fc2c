// The variant's scenario file: read back with the scenario reader from another folder, it has
// the model and every file path absolute, the sweep's duration, the base's overrides and then
// the variant's, and the base's excitations; the text is the same every time.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/plugin/scenario/scenario_reader.h"
#include "jawsim/plugin/sweep/variant_scenario.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

TEST(VariantScenario, ReadsBackFromTheVariantFolderWithTheOverridesAfterTheBasesOwn) {
  test::writeText("base/model/jaw.urdf", "<robot name=\"unused\"/>\n");
  test::writeText("base/controls.sto", "controls\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\n"
                                       "time\trat\n0\t0\n0.1\t0.5\n");
  test::writeText("base/probe.txt", "0.0 1.0 1.0\nLinear 1 explicit\n0.0 0\n0.2 1\n");
  const fs::path base = test::writeText("base/open.xml", R"(<?xml version="1.0"?>
<!-- the base scenario -->
<scenario version="1" name="open">
  <model file="model/jaw.urdf"/>
  <override path="robot/jawsim/muscle[@name='rat']" attribute="max_force_N" value="100"/>
  <time duration_s="0.75" step_s="0.001"/>
  <excitations>
    <excitation target="openers" interpolation="smooth-step">
      0 0
      0.5 1
    </excitation>
    <excitation target="lat" probe_file="probe.txt"/>
    <controls file="controls.sto"/>
  </excitations>
</scenario>
)");
  Variant variant;
  variant.name = "c1_9e4";
  variant.overrides = {{"robot/jawsim/disk[@name='disk_left']/mooney_rivlin", "c1_pa", "9e4"},
                       {"robot/jawsim/disk[@name='disk_right']/mooney_rivlin", "c1_pa", "9e4"}};
  const fs::path model = fs::absolute(test::scratchFolder() / "other/model.urdf");
  const std::string text = makeVariantScenarioXml(fs::absolute(base), model, 0.05, variant, "note with -- dashes");
  EXPECT_EQ(makeVariantScenarioXml(fs::absolute(base), model, 0.05, variant, "note with -- dashes"), text);
  EXPECT_EQ(text.find("-- dashes"), std::string::npos) << "no -- inside a comment";

  const fs::path written = test::writeText("elsewhere/deeper/scenario.xml", text);
  const auto scenario = jawsim::plugin::scenario::readScenario(written);
  EXPECT_EQ(scenario.name, "open");
  EXPECT_EQ(scenario.model_file, model);
  EXPECT_EQ(scenario.duration_s, 0.05);
  EXPECT_EQ(scenario.step_s, 0.001);
  ASSERT_EQ(scenario.overrides.size(), 3u);
  EXPECT_EQ(scenario.overrides[0].value, "100") << "the base's own first";
  EXPECT_EQ(scenario.overrides[1].path, "robot/jawsim/disk[@name='disk_left']/mooney_rivlin");
  EXPECT_EQ(scenario.overrides[2].value, "9e4");
  ASSERT_EQ(scenario.excitations.size(), 3u) << "the knots, the probe file and the controls table";
  EXPECT_EQ(scenario.excitations[0].knots.size(), 2u);
  EXPECT_EQ(scenario.excitations[1].target, "lat");
  EXPECT_EQ(scenario.excitations[2].target, "rat");

  // Without a duration the base's stays.
  const std::string full = makeVariantScenarioXml(fs::absolute(base), model, std::nullopt, variant, "n");
  EXPECT_EQ(jawsim::plugin::scenario::parseScenario(full, "full.xml", "/").duration_s, 0.75);
}

}  // namespace
