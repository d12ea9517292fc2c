// Sensitivity of the results to the estimated mandible inertia (issue 3: the data set has no
// full mandible mesh, so its inertia is an estimate; docs/fem-jaw-conversion.md). The jaw's
// motions are muscle-driven and slow, so halving or doubling the rotational inertia, or moving
// the centre of mass by 5 mm, must change the maximum opening by only a few per cent.

#include <tinyxml2.h>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/sto_writer.h"
#include "scenario_test_support.h"

namespace {

using jawsim::plugin::scenario::ScenarioOverride;

/// Overrides that scale the mandible's URDF inertia tensor by `factor` and shift its centre
/// of mass by `dz_m` along z.
std::vector<ScenarioOverride> scaledInertia(double factor, double dz_m) {
  tinyxml2::XMLDocument urdf;
  EXPECT_EQ(urdf.LoadFile(scenario_test::convertedModel().c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* link = urdf.FirstChildElement("robot")->FirstChildElement("link");
  while (link != nullptr && std::string(link->Attribute("name")) != "mandible") {
    link = link->NextSiblingElement("link");
  }
  EXPECT_NE(link, nullptr);
  const tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial");
  const tinyxml2::XMLElement* inertia = inertial->FirstChildElement("inertia");
  const std::string path = "robot/link[@name='mandible']/inertial";
  std::vector<ScenarioOverride> overrides;
  for (const char* component : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    overrides.push_back({path + "/inertia", component,
                         jawsim::plugin::output::formatDouble(factor * inertia->DoubleAttribute(component))});
  }
  double x = 0, y = 0, z = 0;
  std::sscanf(inertial->FirstChildElement("origin")->Attribute("xyz"), "%lf %lf %lf", &x, &y, &z);
  overrides.push_back({path + "/origin", "xyz",
                       jawsim::plugin::output::formatDouble(x) + " " + jawsim::plugin::output::formatDouble(y) +
                           " " + jawsim::plugin::output::formatDouble(z + dz_m)});
  return overrides;
}

double maxOpening(double factor, double dz_m, const std::string& name) {
  auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("open"));
  scenario.overrides = scaledInertia(factor, dz_m);
  const auto result = scenario_test::runStarter(scenario, name);
  EXPECT_TRUE(result.completed) << result.summary.dump();
  return scenario_test::number(result.summary, "max_interincisal_gap_m");
}

TEST(InertiaSensitivityRigid, OpeningBarelyDependsOnTheEstimatedInertia) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  const double nominal = maxOpening(1.0, 0.0, "inertia-nominal");
  const double half = maxOpening(0.5, 0.0, "inertia-half");
  const double twice = maxOpening(2.0, 0.0, "inertia-twice");
  const double lower_com = maxOpening(1.0, -0.005, "inertia-com-down");
  ASSERT_GT(nominal, 0.01);
  EXPECT_NEAR(half / nominal, 1.0, 0.05);
  EXPECT_NEAR(twice / nominal, 1.0, 0.05);
  EXPECT_NEAR(lower_com / nominal, 1.0, 0.05);
}

}  // namespace
