// Every shipped scenario (scenarios/*.xml) runs on the project's own default jaw with its FEM
// disks, as a fresh clone has it (no ../shared needed), shortened to 0.1 s where the full task
// would cost CI too much, with a physical check of what the task does: chewing and rest run
// whole. The rigid-TMJ variant of the default jaw runs the opening.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "jawsim/plugin/output/sto_reader.h"
#include "scenario_test_support.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::output::StoTable;
using scenario_test::number;

struct SmokeRun {
  jawsim::plugin::run::RunResult result;
  StoTable states, contact;
};

/// Runs scenarios/<name>.xml for `duration_s` (0: its full length) on its own model or on
/// `model` and reads the tables back.
SmokeRun runShipped(const std::string& name, double duration_s, const fs::path& model = {}) {
  auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile(name));
  if (duration_s > 0) scenario.duration_s = duration_s;
  jawsim::plugin::run::RunOptions options;
  if (!model.empty()) options.model_file = model;
  options.out_dir = fs::path(JAWSIM_BINARY_DIR) / "test-output/shipped" /
                    (name + (model.empty() ? "" : "_" + model.stem().string()));
  fs::remove_all(options.out_dir);
  SmokeRun run;
  run.result = jawsim::plugin::run::runScenario(scenario, options);
  if (run.result.completed) {
    run.states = jawsim::plugin::output::readStoFile(options.out_dir / "states.sto");
    run.contact = jawsim::plugin::output::readStoFile(options.out_dir / "contact.sto");
  }
  return run;
}

std::vector<double> column(const StoTable& table, const std::string& label) {
  const int c = table.findColumn(label);
  EXPECT_GE(c, 0) << table.name << " has no column " << label;
  std::vector<double> values;
  if (c >= 0) {
    for (const auto& row : table.rows) values.push_back(row[c]);
  }
  return values;
}

/// What every run must satisfy: no cut step, finite states, contact forces, pressures and areas
/// finite and non-negative (the EF law and the bite planes only push), penetrations within the
/// default jaw's cartilage thickness h = 0.4 mm.
void expectSoundRun(const SmokeRun& run) {
  constexpr double cartilage_thickness_m = 0.4e-3;
  ASSERT_TRUE(run.result.completed) << run.result.summary.dump();
  EXPECT_EQ(number(run.result.summary, "step_cuts"), 0);
  for (const auto& row : run.states.rows) {
    for (double value : row) ASSERT_TRUE(std::isfinite(value));
  }
  int checked = 0;
  for (size_t c = 0; c < run.contact.column_labels.size(); ++c) {
    const std::string& label = run.contact.column_labels[c];
    const auto endsWith = [&](const std::string& suffix) {
      return label.size() >= suffix.size() && label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    const bool non_negative = endsWith("_pressure_pa") || endsWith("_area_m2") || endsWith("_penetration_m") ||
                              (endsWith("_force_N") && label.find("_F_") == std::string::npos);
    for (const auto& row : run.contact.rows) {
      ASSERT_TRUE(std::isfinite(row[c])) << label;
      if (non_negative) {
        EXPECT_GE(row[c], 0.0) << label;
      }
      if (endsWith("_penetration_m")) {
        EXPECT_LT(row[c], cartilage_thickness_m) << label;
      }
    }
    if (non_negative) ++checked;
  }
  EXPECT_GT(checked, 0) << "no contact column was checked";
}

fs::path defaultRigidJaw() {
  return fs::path(JAWSIM_SOURCE_DIR) / "models/parametric_jaw/parametric_jaw_rigid.urdf";
}

/// With disks: every disk's element quality held (no tet inverted: the run would have stopped),
/// its peak stresses finite and positive, the disks touching their cartilage.
void expectSoundDisks(const SmokeRun& run) {
  const auto* disks = run.result.summary.find("disks");
  ASSERT_NE(disks, nullptr);
  for (const char* side : {"left", "right"}) {
    const auto* disk = disks->find(side);
    ASSERT_NE(disk, nullptr) << side;
    for (const char* key : {"peak_von_mises_pa", "peak_max_principal_pa"}) {
      const double value = disk->find(key)->asNumber();
      EXPECT_TRUE(std::isfinite(value)) << side << " " << key;
    }
    EXPECT_GT(disk->find("peak_von_mises_pa")->asNumber(), 0) << side;
  }
  EXPECT_GT(number(run.result.summary, "peak_contact_pressure_pa"), 0.0) << "the disks touch the cartilage";
}

TEST(ShippedScenarios, AllRunOnTheDefaultJawByDefault) {
  std::set<std::string> shipped;
  for (const auto& entry : fs::directory_iterator(fs::path(JAWSIM_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".xml") continue;
    shipped.insert(entry.path().stem().string());
    const auto scenario = jawsim::plugin::scenario::readScenario(entry.path());
    EXPECT_EQ(fs::weakly_canonical(scenario.model_file),
              fs::weakly_canonical(fs::path(JAWSIM_SOURCE_DIR) / "models/parametric_jaw/parametric_jaw.urdf"))
        << entry.path();
  }
  // Each has its smoke test below; a new scenario must get one.
  EXPECT_EQ(shipped, (std::set<std::string>{"chew", "clench", "open", "protrude", "rest"}));
}

void expectTheGapWidensMonotonically(const SmokeRun& run) {
  const auto gap = column(run.states, "interincisal_gap_m");
  ASSERT_GE(gap.size(), 20u);
  for (size_t k = 1; k < gap.size(); ++k) EXPECT_GE(gap[k], gap[k - 1] - 1e-7) << "row " << k;
  EXPECT_GT(gap.back(), gap.front() + 5e-3);
}

TEST(ShippedScenarios, OpenWidensTheGapMonotonicallyInItsFirst100Ms) {
  const SmokeRun run = runShipped("open", 0.1);
  expectSoundRun(run);
  expectSoundDisks(run);
  expectTheGapWidensMonotonically(run);
}

TEST(ShippedScenarios, OpenRunsOnTheRigidVariantToo) {
  const SmokeRun run = runShipped("open", 0.1, defaultRigidJaw());
  expectSoundRun(run);
  EXPECT_EQ(run.result.summary.find("disks"), nullptr);
  expectTheGapWidensMonotonically(run);
}

TEST(ShippedScenarios, ClenchHoldsTheJawInOcclusionWithAPositiveBiteForce) {
  const SmokeRun run = runShipped("clench", 0.1);
  expectSoundRun(run);
  expectSoundDisks(run);
  const auto gap = column(run.states, "interincisal_gap_m");
  const auto bite = column(run.contact, "bite_force_N");
  ASSERT_FALSE(gap.empty());
  ASSERT_FALSE(bite.empty());
  for (double g : gap) EXPECT_LT(g, 4e-3) << "clenching must not open the jaw";
  EXPECT_GT(bite.back(), 50.0) << "at half excitation the closers press the teeth together";
  for (size_t k = 1; k < bite.size(); ++k) EXPECT_GE(bite[k], 0.0);
  // No bouncing on the teeth: once they bear load the bite force does not halve between samples
  // (without the stepper's rigid corrections it swung between 15 and 1100 N, then to 13 kN).
  for (size_t k = 1; k < bite.size(); ++k) {
    if (bite[k - 1] > 50.0) {
      EXPECT_GT(bite[k], 0.5 * bite[k - 1]) << "row " << k;
    }
  }
  // The condyles load the eminences superiorly and anteriorly through the disks (what each disk
  // applies to the skull's layer, tmj_*_reaction, points up and forward: +z, −y), and carry a good
  // part of what the closers pull.
  for (const char* side : {"left", "right"}) {
    const std::string tmj = std::string("tmj_") + side + "_reaction_";
    const auto y = column(run.contact, tmj + "y_N"), z = column(run.contact, tmj + "z_N");
    ASSERT_FALSE(y.empty() || z.empty()) << side;
    const double fy = y.back(), fz = z.back();
    EXPECT_GT(fz, 0.1 * bite.back()) << side;
    EXPECT_LT(fy, 0.0) << side;
    EXPECT_LT(-fy, fz) << side << ": mostly superior";
  }
}

TEST(ShippedScenarios, RestLetsTheJawDropUnderGravity) {
  const SmokeRun run = runShipped("rest", 0.1);
  expectSoundRun(run);
  expectSoundDisks(run);
  const auto z = column(run.states, "incisor_z_m");
  ASSERT_FALSE(z.empty());
  EXPECT_LT(z.back(), z.front() - 0.2e-3) << "with 0.08 % closer activity the jaw falls open";
  EXPECT_LT(number(run.result.summary, "max_interincisal_gap_m"), 15e-3);
}

TEST(ShippedScenarios, ProtrudeBringsTheIncisorForwardInItsFirst100Ms) {
  const SmokeRun run = runShipped("protrude", 0.1);
  expectSoundRun(run);
  expectSoundDisks(run);
  const auto y = column(run.states, "incisor_y_m");  // anterior is −y
  ASSERT_FALSE(y.empty());
  EXPECT_LT(y.back(), y.front() - 0.2e-3);
}

TEST(ShippedScenarios, ChewOpensSwingsToTheWorkingSideAndClosesOntoTheTeeth) {
  const SmokeRun run = runShipped("chew", 0);  // the whole 0.8 s cycle: about 2 minutes
  expectSoundRun(run);
  expectSoundDisks(run);
  const auto gap = column(run.states, "interincisal_gap_m");
  const auto x = column(run.states, "incisor_x_m");  // the right (working) side is −x
  const auto bite = column(run.contact, "bite_force_N");
  ASSERT_FALSE(gap.empty());
  ASSERT_EQ(x.size(), gap.size());
  ASSERT_EQ(bite.size(), gap.size());
  double max_gap = 0, min_dx = 0;
  size_t open_row = 0;
  for (size_t k = 0; k < gap.size(); ++k) {
    if (gap[k] > max_gap) { max_gap = gap[k]; open_row = k; }
    min_dx = std::min(min_dx, x[k] - x.front());
  }
  EXPECT_GT(max_gap, 10e-3);
  EXPECT_LT(max_gap, 30e-3) << "a chewing stroke opens less than maximal opening";
  EXPECT_LT(min_dx, -1.5e-3) << "the closing stroke swings to the working side";
  double max_bite_after_opening = 0;
  for (size_t k = open_row; k < bite.size(); ++k) max_bite_after_opening = std::max(max_bite_after_opening, bite[k]);
  EXPECT_GT(max_bite_after_opening, 50.0) << "the power stroke closes onto the teeth";
  EXPECT_LT(gap.back(), 4e-3);
}

TEST(ShippedScenarios, RestRunsItsWhole2sAndSettles) {
  const SmokeRun run = runShipped("rest", 0);  // 2 s: about 4 minutes
  expectSoundRun(run);
  expectSoundDisks(run);
  EXPECT_LT(number(run.result.summary, "max_disk_penetration_m"), 0.4e-3);
  const double gap = number(run.result.summary, "final_interincisal_gap_m");
  EXPECT_GT(gap, 0.5e-3) << "the teeth part at rest";
  EXPECT_LT(gap, 15e-3);
  // Steady: over the last 0.2 s the gap changes by less than 2 % of itself.
  const auto gaps = column(run.states, "interincisal_gap_m");
  ASSERT_GT(gaps.size(), 21u);
  EXPECT_NEAR(gaps.back(), gaps[gaps.size() - 21], 0.02 * gap);
}

}  // namespace
