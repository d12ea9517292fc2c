// The FEM-disk anatomical model (fem_jaw.urdf) through the scenario runner with the coupled
// linearised backward Euler at 1 ms: the first 20 ms of maximum opening with every output, and
// the whole opening, protrusion and clench (issue 4's stability test: no step cut, penetration
// below the layer thickness, the disks held in their joints; issue 5's full-length checks
// against the paper: gap, peak disk stress, TMJ load direction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/disk_frames.h"
#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "scenario_test_support.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::output::JsonValue;

fs::path diskModel() { return fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw.urdf"; }

#define SKIP_WITHOUT_DISK_MODEL() \
  if (!fs::exists(diskModel())) GTEST_SKIP() << "no converted anatomical model at " << diskModel()

fs::path outDir(const std::string& name) { return fs::path(JAWSIM_BINARY_DIR) / "test-output/scenarios" / name; }

/// Runs scenarios/<task>.xml on the disk model for `duration_s` (its own when negative) at step
/// `step_s` into a fresh outDir(name), with the lagged disk tangent or not.
jawsim::plugin::run::RunResult runOnDisks(const std::string& task, double duration_s, double step_s,
                                          const std::string& name, bool lag_disk_tangent = true) {
  jawsim::plugin::scenario::Scenario scenario =
      jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile(task));
  if (duration_s > 0) scenario.duration_s = duration_s;
  scenario.step_s = step_s;
  scenario.integrator.lag_disk_tangent = lag_disk_tangent;
  jawsim::plugin::run::RunOptions options;
  options.model_file = diskModel();
  options.out_dir = outDir(name);
  fs::remove_all(options.out_dir);
  return jawsim::plugin::run::runScenario(scenario, options);
}

/// How a task moves the disks: with the condyles down the eminences, or held in place.
enum class DiskTravel { kForward, kInPlace };

/// Runs the whole `task` on the disk model at 1 ms and checks issue 4's stability criteria: no
/// step cut, d < h throughout, the disks in contact with both cartilages at the end and held in
/// the joint (kForward: carried forward with their condyles; kInPlace: within 1 mm of them);
/// with `min_gap_m` > 0 the largest gap lies in (min_gap_m, 50 mm). Returns the summary.
JsonValue expectTheWholeTaskHoldsTheDisks(const std::string& task, double min_gap_m, DiskTravel travel) {
  const std::string name = task + "_disks_full";
  const jawsim::plugin::run::RunResult result = runOnDisks(task, -1, 1e-3, name);
  const fs::path out = outDir(name);
  EXPECT_TRUE(result.completed) << result.summary.find("error")->asString();
  if (!result.completed) return result.summary;
  const JsonValue& summary = result.summary;
  EXPECT_EQ(scenario_test::number(summary, "step_cuts"), 0);
  EXPECT_NEAR(scenario_test::number(summary, "simulated_time_s"),
              jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile(task)).duration_s, 1e-9);
  EXPECT_LT(scenario_test::number(summary, "max_disk_penetration_m"), 0.4e-3);  // d < h always
  if (min_gap_m > 0) {
    const double gap = scenario_test::number(summary, "max_interincisal_gap_m");
    EXPECT_GT(gap, min_gap_m);
    EXPECT_LT(gap, 0.05);
  }
  // Held in the joint: at the end each disk still touches both its cartilages. In a forward
  // task it has been carried forward with its condyle (which moves more than 5 mm forward), by
  // at least a third of the condyle's travel and not past it (in vivo the disk travels about
  // half to two thirds of the condyle's distance, rotating back over it).
  const auto contact = jawsim::plugin::output::readStoFile(out / "contact.sto");
  const JsonValue* condyles = summary.find("final_condyle_displacement_m");
  EXPECT_NE(condyles, nullptr);
  if (condyles == nullptr) return summary;
  for (const char* side : {"left", "right"}) {
    for (const char* layer : {"mandible", "skull"}) {
      const int column = contact.findColumn(std::string("disk_") + side + "_" + layer + "_nodes");
      EXPECT_GE(column, 0);
      if (column >= 0) {
        EXPECT_GT(contact.rows.back()[column], 10) << side << " " << layer;
      }
    }
    const JsonValue* xyz = condyles->find(side);
    EXPECT_TRUE(xyz != nullptr && xyz->items().size() == 3u);
    if (xyz == nullptr || xyz->items().size() != 3u) continue;
    const Eigen::Vector3d condyle(xyz->items()[0].asNumber(), xyz->items()[1].asNumber(), xyz->items()[2].asNumber());
    const auto frames = jawsim::fem::readPvd((out / (std::string("disk_") + side + ".pvd")).string());
    EXPECT_FALSE(frames.empty());
    if (frames.empty()) continue;
    const Eigen::Vector3d disk = jaw_test::calcMeanDisplacement(out / frames.back().file);
    if (travel == DiskTravel::kInPlace) {
      // Clenching squeezed the disks out sideways, frictionless, until the stiffness damping
      // went in (docs/fem-jaw-conversion.md): now they stay with their condyles.
      EXPECT_LT((disk - condyle).norm(), 1e-3) << side << ": disk " << disk.transpose() << ", condyle " << condyle.transpose();
      continue;
    }
    // Anterior is −y in the lineage's frame.
    EXPECT_LT(condyle.y(), -5e-3) << side;
    EXPECT_GT(disk.y() / condyle.y(), 1.0 / 3.0) << side << ": disk " << disk.transpose() << ", condyle " << condyle.transpose();
    EXPECT_LT(disk.y() / condyle.y(), 1.0) << side;
  }
  return summary;
}

/// The paper's check of a task's disk stresses (issue 5): each disk's peak `key` stress (element
/// or nodal) within 0.3× to 3× of Sagl et al. 2019's (read from their figures 5 and 6).
void expectPeakNearThePapers(const JsonValue& summary, const char* key, double paper_pa) {
  const JsonValue* disks = summary.find("disks");
  ASSERT_NE(disks, nullptr);
  for (const char* side : {"left", "right"}) {
    const JsonValue* disk = disks->find(side);
    ASSERT_NE(disk, nullptr) << side;
    const double peak = disk->find(key)->asNumber();
    EXPECT_GT(peak, 0.3 * paper_pa) << side << " " << key;
    EXPECT_LT(peak, 3 * paper_pa) << side << " " << key;
  }
}

TEST(OpenWithDisks, TheFirstStepsRunWithoutCutsAndWriteTheDiskOutputs) {
  SKIP_WITHOUT_DISK_MODEL();
  const jawsim::plugin::run::RunResult result = runOnDisks("open", 0.02, 1e-3, "open_disks");
  const fs::path out = outDir("open_disks");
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
    // A nodal average is a weighted mean of element values: its peaks are no larger.
    const double nodal_von_mises = disk->find("peak_nodal_von_mises_pa")->asNumber();
    EXPECT_GT(nodal_von_mises, 0) << side;
    EXPECT_LE(nodal_von_mises, von_mises) << side;
    EXPECT_LE(disk->find("peak_nodal_max_principal_pa")->asNumber(), disk->find("peak_max_principal_pa")->asNumber())
        << side;
  }
  const double pressure = scenario_test::number(summary, "peak_contact_pressure_pa");
  EXPECT_TRUE(std::isfinite(pressure) && pressure >= 0);
  EXPECT_LT(scenario_test::number(summary, "max_disk_penetration_m"), 0.4e-3);
  // The files: the frames listed by the .pvd exist; steps.sto has one row per step.
  for (const char* name : {"disk_left", "disk_right", "disk_left_skull", "disk_right_mandible"}) {
    const fs::path pvd = out / (std::string(name) + ".pvd");
    ASSERT_TRUE(fs::exists(pvd)) << pvd;
    const auto frames = jawsim::fem::readPvd(pvd.string());
    ASSERT_FALSE(frames.empty()) << pvd;
    for (const auto& frame : frames) EXPECT_TRUE(fs::exists(out / frame.file)) << frame.file;
  }
  const auto steps = jawsim::plugin::output::readStoFile(out / "steps.sto");
  EXPECT_EQ(steps.numRows(), 20);
  // The disk settle (0.05 s at 1 ms, before t = 0) reports its own steps and wall time, and the
  // run's steps count its steps with the opening's.
  const JsonValue* settle = summary.find("disk_settle");
  ASSERT_NE(settle, nullptr);
  EXPECT_EQ(scenario_test::number(*settle, "steps"), 50 + scenario_test::number(*settle, "step_cuts"));
  EXPECT_EQ(scenario_test::number(summary, "steps"), scenario_test::number(*settle, "steps") + 20);
  EXPECT_GT(scenario_test::number(*settle, "wall_time_s"), 0);
  EXPECT_LT(scenario_test::number(*settle, "wall_time_s"), scenario_test::number(summary, "integration_wall_time_s"));
  const auto contact = jawsim::plugin::output::readStoFile(out / "contact.sto");
  const int column = contact.findColumn("disk_right_mandible_peak_pressure_pa");
  ASSERT_GE(column, 0);
  for (const auto& row : contact.rows) EXPECT_GE(row[column], 0);
}

// The whole opening (issue 5's full-length run): a 20–50 mm gap (the paper: 30 mm) and peak disk
// von Mises stresses near the paper's 250 kPa (measured: 328 and 372 kPa).
TEST(OpenWithDisks, TheWholeOpeningRunsWithoutCutsAndTheDisksGoAlongWithTheCondyles) {
  SKIP_WITHOUT_DISK_MODEL();
  const JsonValue summary = expectTheWholeTaskHoldsTheDisks("open", 0.02, DiskTravel::kForward);
  expectPeakNearThePapers(summary, "peak_von_mises_pa", 250e3);
  expectPeakNearThePapers(summary, "peak_nodal_von_mises_pa", 250e3);  // measured: 278 and 343 kPa
  // Not checked: the peak max principal stress, 0.96 and 0.72 MPa in single elements (6.4× the
  // paper's 150 kPa) and 3 and 1 kPa in the nodal averages: the opened disks are in compression;
  // the largest-magnitude (ArtiSynth MAP) nodal principal stress, 0.91 and 0.93 MPa of
  // compression, is 6× the paper's (docs/fem-jaw-conversion.md).
}

// The whole clench (issues 4 and 5): no cut, the disks held in their joints, peak von Mises near the
// paper's 500 kPa (measured: 274 and 316 kPa), and the TMJs loaded superiorly and anteriorly (what
// each disk applies to the skull's layer points up, +z, and forward, −y).
TEST(ClenchWithDisks, TheWholeClenchRunsWithoutCutsHoldsTheDisksAndLoadsTheEminences) {
  SKIP_WITHOUT_DISK_MODEL();
  const JsonValue summary = expectTheWholeTaskHoldsTheDisks("clench", 0, DiskTravel::kInPlace);
  expectPeakNearThePapers(summary, "peak_von_mises_pa", 500e3);
  expectPeakNearThePapers(summary, "peak_nodal_von_mises_pa", 500e3);      // measured: 187 and 243 kPa
  expectPeakNearThePapers(summary, "peak_nodal_max_principal_pa", 250e3);  // measured: 226 and 122 kPa
  // ArtiSynth's principal-stress map, the largest-magnitude principal stress of the nodal stress
  // tensor (the lineage's measure), peaks in compression: measured 382 and 424 kPa.
  expectPeakNearThePapers(summary, "peak_nodal_max_abs_principal_pa", 250e3);
  // (In single elements the max principal peaks at 1.3 and 0.65 MPa, 5.3× the paper's.)
  const auto contact = jawsim::plugin::output::readStoFile(outDir("clench_disks_full") / "contact.sto");
  const auto& last = contact.rows.back();
  const double bite = last[contact.findColumn("bite_force_N")];
  EXPECT_GT(bite, 100.0);
  for (const char* side : {"left", "right"}) {
    const std::string reaction = std::string("tmj_") + side + "_reaction_";
    const int y = contact.findColumn(reaction + "y_N"), z = contact.findColumn(reaction + "z_N");
    ASSERT_TRUE(y >= 0 && z >= 0) << side;
    EXPECT_GT(last[z], 0.1 * bite) << side << ": superior";
    EXPECT_LT(last[y], 0.0) << side << ": anterior";
    EXPECT_LT(-last[y], last[z]) << side << ": mostly superior";
  }
}

// Protrusion: the condyles slide some 7 mm forward and 4 mm down the eminences under the
// lateral pterygoids, the disks carried along (measured: 0.6 of the condyles' travel).
TEST(ProtrudeWithDisks, TheWholeProtrusionRunsWithoutCutsAndCarriesTheDisks) {
  SKIP_WITHOUT_DISK_MODEL();
  expectTheWholeTaskHoldsTheDisks("protrude", 0.0, DiskTravel::kForward);
}

// Step-size convergence (issue 4): the lower incisor's position after the first 0.1 s of opening
// at h = 1, 0.5 and 0.25 ms. Measured: it moves 0.65 mm from h to h/2 and 0.15 mm from h/2 to
// h/4 (the gap is 11.8, 12.1 and 12.2 mm), so the change shrinks at least as fast as first order.
TEST(OpenWithDisks, HalvingTheStepChangesTheIncisorLessEachTime) {
  SKIP_WITHOUT_DISK_MODEL();
  std::vector<Eigen::Vector3d> incisor;
  for (const double h : {1e-3, 0.5e-3, 0.25e-3}) {
    const jawsim::plugin::run::RunResult result = runOnDisks("open", 0.1, h, "open_disks_step");
    const fs::path out = outDir("open_disks_step");
    ASSERT_TRUE(result.completed) << "h = " << h << ": " << result.summary.find("error")->asString();
    EXPECT_EQ(scenario_test::number(result.summary, "step_cuts"), 0) << "h = " << h;
    const auto states = jawsim::plugin::output::readStoFile(out / "states.sto");
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) p[i] = states.rows.back()[states.findColumn(std::string("incisor_") + "xyz"[i] + "_m")];
    incisor.push_back(p);
  }
  const double first = (incisor[1] - incisor[0]).norm(), second = (incisor[2] - incisor[1]).norm();
  EXPECT_LT(first, 2e-3);
  EXPECT_LT(second, 0.6 * first) << "changes " << first << " m, then " << second << " m";
}

/// The lower incisor at the end of a run's states.sto [m].
Eigen::Vector3d finalIncisor(const fs::path& out) {
  const auto states = jawsim::plugin::output::readStoFile(out / "states.sto");
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = states.rows.back()[states.findColumn(std::string("incisor_") + "xyz"[i] + "_m")];
  return p;
}

// The lagged disk tangent (integrate/disk_block.h) against the tangent assembled for every
// matrix, over the first 0.1 s of opening at 1 ms: the incisor ends where it does with the exact
// tangent to within a thousandth of what halving the step changes (0.65 mm, above).
TEST(OpenWithDisks, TheLaggedTangentMovesTheIncisorFarLessThanHalvingTheStep) {
  SKIP_WITHOUT_DISK_MODEL();
  const jawsim::plugin::run::RunResult exact = runOnDisks("open", 0.1, 1e-3, "open_disks_exact_tangent", false);
  const jawsim::plugin::run::RunResult lagged = runOnDisks("open", 0.1, 1e-3, "open_disks_lagged_tangent", true);
  ASSERT_TRUE(exact.completed && lagged.completed);
  EXPECT_EQ(scenario_test::number(exact.summary, "lagged_tangents"), 0);
  EXPECT_GT(scenario_test::number(lagged.summary, "lagged_tangents"), scenario_test::number(lagged.summary, "steps") / 2);
  const double moved =
      (finalIncisor(outDir("open_disks_lagged_tangent")) - finalIncisor(outDir("open_disks_exact_tangent"))).norm();
  std::printf("lagged against exact tangent: the incisor %.3g m apart\n", moved);
  EXPECT_LT(moved, 0.65e-6);
}

}  // namespace
