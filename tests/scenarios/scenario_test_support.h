#pragma once
// End-to-end runs of the starter scenarios on the anatomical model that the build converts
// from ../shared/anatomy (the fem_jaw_model target), in its rigid-TMJ variant fem_jaw_rigid.urdf
// (fem_jaw.urdf has the FEM disks). Without that data they skip.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"

namespace scenario_test {

namespace fs = std::filesystem;

inline fs::path convertedModel() {
  return fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw_rigid.urdf";
}

inline fs::path scenarioFile(const std::string& name) {
  return fs::path(JAWSIM_SOURCE_DIR) / "scenarios" / (name + ".xml");
}

#define SKIP_WITHOUT_CONVERTED_MODEL()                                                     \
  if (!std::filesystem::exists(scenario_test::convertedModel()))                           \
  GTEST_SKIP() << "no converted anatomical model at " << scenario_test::convertedModel()   \
               << " (it is built from ../shared/anatomy, which is absent)"

/// A number from a summary, failing the test when the key is missing.
inline double number(const jawsim::plugin::output::JsonValue& summary, const std::string& key) {
  const jawsim::plugin::output::JsonValue* value = summary.find(key);
  EXPECT_NE(value, nullptr) << "summary has no " << key;
  return value != nullptr ? value->asNumber() : NAN;
}

/// Runs a starter scenario on the converted model into a fresh folder under the build tree.
inline jawsim::plugin::run::RunResult runStarter(const jawsim::plugin::scenario::Scenario& scenario,
                                                 const std::string& out_name) {
  jawsim::plugin::run::RunOptions options;
  options.model_file = convertedModel();
  options.out_dir = fs::path(JAWSIM_BINARY_DIR) / "test-output/scenarios" / out_name;
  fs::remove_all(options.out_dir);
  return jawsim::plugin::run::runScenario(scenario, options);
}

}  // namespace scenario_test
