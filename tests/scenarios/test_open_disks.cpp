// The FEM-disk anatomical model (fem_jaw.urdf) through the scenario runner: the first 20 ms of
// maximum opening, after the disks' settle phase, with the coupled linearised backward Euler.
// Physical and output assertions only (the full-length runs do not yet complete: issue 4).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "scenario_test_support.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::output::JsonValue;

TEST(OpenWithDisks, TheFirstStepsRunWithoutCutsAndWriteTheDiskOutputs) {
  const fs::path model = fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw.urdf";
  if (!fs::exists(model)) GTEST_SKIP() << "no converted anatomical model at " << model;
  jawsim::plugin::scenario::Scenario scenario =
      jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("open"));
  scenario.duration_s = 0.02;
  jawsim::plugin::run::RunOptions options;
  options.model_file = model;
  options.out_dir = fs::path(JAWSIM_BINARY_DIR) / "test-output/scenarios/open_disks";
  fs::remove_all(options.out_dir);
  const jawsim::plugin::run::RunResult result = jawsim::plugin::run::runScenario(scenario, options);
  ASSERT_TRUE(result.completed) << result.summary.find("error")->asString();
  const JsonValue& summary = result.summary;
  EXPECT_EQ(scenario_test::number(summary, "step_cuts"), 0);
  // The disks: both reported, stresses finite and positive; no element inverted (the run would
  // have failed), penetration inside the layer.
  const JsonValue* disks = summary.find("disks");
  ASSERT_NE(disks, nullptr);
  for (const char* side : {"left", "right"}) {
    const JsonValue* disk = disks->find(side);
    ASSERT_NE(disk, nullptr) << side;
    EXPECT_GT(disk->find("tets")->asNumber(), 5000) << side;
    const double von_mises = disk->find("peak_von_mises_pa")->asNumber();
    EXPECT_TRUE(std::isfinite(von_mises) && von_mises > 0) << side;
  }
  const double pressure = scenario_test::number(summary, "peak_contact_pressure_pa");
  EXPECT_TRUE(std::isfinite(pressure) && pressure >= 0);
  EXPECT_LT(scenario_test::number(summary, "max_disk_penetration_m"), 0.4e-3);
  // The files: the frames listed by the .pvd exist; steps.sto has one row per step.
  for (const char* name : {"disk_left", "disk_right", "disk_left_skull", "disk_right_mandible"}) {
    const fs::path pvd = options.out_dir / (std::string(name) + ".pvd");
    ASSERT_TRUE(fs::exists(pvd)) << pvd;
    const auto frames = jawsim::fem::readPvd(pvd.string());
    ASSERT_FALSE(frames.empty()) << pvd;
    for (const auto& frame : frames) EXPECT_TRUE(fs::exists(options.out_dir / frame.file)) << frame.file;
  }
  const auto steps = jawsim::plugin::output::readStoFile(options.out_dir / "steps.sto");
  EXPECT_EQ(steps.numRows(), 20);
  const auto contact = jawsim::plugin::output::readStoFile(options.out_dir / "contact.sto");
  const int column = contact.findColumn("disk_right_mandible_peak_pressure_pa");
  ASSERT_GE(column, 0);
  for (const auto& row : contact.rows) EXPECT_GE(row[column], 0);
}

}  // namespace
