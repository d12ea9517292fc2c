// The figures of a run folder: summary.json paths and the statistics of a .sto column, against
// values computed here by hand, and empty values with the reason for what is not there.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/sweep/sweep_figures.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;
using jawsim::plugin::output::JsonValue;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// A run folder with states.sto holding x(t) = a·sin(10 t) + b at t = 0, 0.01, ..., 0.2 and a summary.
fs::path writeRun(const std::string& name, double a, double b, int rows = 21) {
  const fs::path dir = test::scratchFolder() / name;
  fs::create_directories(dir);
  jawsim::plugin::output::StoTable table;
  table.name = "states";
  table.column_labels = {"x_m", "other"};
  for (int k = 0; k < rows; ++k) table.appendRow(0.01 * k, {a * std::sin(0.1 * k) + b, 1.0});
  jawsim::plugin::output::writeStoFile(dir / "states.sto", table);
  JsonValue summary = JsonValue::object();
  summary.set("status", "completed")
      .set("max_interincisal_gap_m", a)
      .set("disks", JsonValue::object().set("left", JsonValue::object().set("tets", 7700)))
      .set("nothing", JsonValue())
      .set("integrator", "backward-euler");
  jawsim::plugin::output::writeJsonFile(dir / "summary.json", summary);
  return dir;
}

FigureSpec tableFigure(TableStatistic statistic) {
  FigureSpec figure;
  figure.name = "f";
  figure.source_kind = FigureSource::kTable;
  figure.table = "states.sto";
  figure.column = "x_m";
  figure.statistic = statistic;
  return figure;
}

FigureSpec summaryFigure(const std::string& path) {
  FigureSpec figure;
  figure.name = "f";
  figure.summary_path = path;
  return figure;
}

TEST(SweepFigures, TableStatisticsAreThoseOfTheColumn) {
  const fs::path run = writeRun("run", 2.0, 0.5);
  const fs::path reference = writeRun("reference", 1.0, 0.25);
  // x − x_ref = sin(0.1 k) + 0.25 for k = 0..20: 0.1·20 = 2 rad passes the maximum at π/2.
  const struct {
    TableStatistic statistic;
    double expected;
  } cases[] = {
      {TableStatistic::kFinal, 2 * std::sin(2.0) + 0.5},
      {TableStatistic::kMax, 2 * std::sin(1.6) + 0.5},  // k = 16, the sample nearest π/2
      {TableStatistic::kMin, 0.5},
      {TableStatistic::kFinalDiffToReference, std::sin(2.0) + 0.25},
      {TableStatistic::kMaxAbsDiffToReference, std::sin(1.6) + 0.25},
  };
  for (const auto& c : cases) {
    const FigureValue value = calcFigure(tableFigure(c.statistic), run, &reference);
    ASSERT_TRUE(value.value.has_value()) << value.problem;
    EXPECT_NEAR(*value.value, c.expected, 1e-15) << static_cast<int>(c.statistic);
  }
  // |x − x_ref| when the difference is negative: the reference against the run.
  const FigureValue reverse = calcFigure(tableFigure(TableStatistic::kMaxAbsDiffToReference), reference, &run);
  ASSERT_TRUE(reverse.value.has_value());
  EXPECT_NEAR(*reverse.value, std::sin(1.6) + 0.25, 1e-15);
  const FigureValue self = calcFigure(tableFigure(TableStatistic::kMaxAbsDiffToReference), run, &run);
  EXPECT_EQ(self.value, 0.0);
}

TEST(SweepFigures, SummaryFiguresFollowDottedPaths) {
  const fs::path run = writeRun("summary_run", 0.03, 0);
  EXPECT_EQ(calcFigure(summaryFigure("max_interincisal_gap_m"), run, nullptr).value, 0.03);
  EXPECT_EQ(calcFigure(summaryFigure("disks.left.tets"), run, nullptr).value, 7700.0);
  const FigureValue null = calcFigure(summaryFigure("nothing"), run, nullptr);
  EXPECT_FALSE(null.value.has_value());
  EXPECT_EQ(null.problem, "") << "null is a non-finite number, not a mistake";
  const FigureValue missing = calcFigure(summaryFigure("disks.right.tets"), run, nullptr);
  EXPECT_FALSE(missing.value.has_value());
  EXPECT_NE(missing.problem.find("has no 'disks.right.tets'"), std::string::npos) << missing.problem;
  const FigureValue text = calcFigure(summaryFigure("integrator"), run, nullptr);
  EXPECT_NE(text.problem.find("is not a number"), std::string::npos) << text.problem;
}

TEST(SweepFigures, WhatIsNotThereIsAnEmptyValueWithItsReason) {
  const fs::path run = writeRun("short_run", 1.0, 0.0, 11);
  const fs::path reference = writeRun("long_reference", 1.0, 0.0);
  const FigureValue other_times = calcFigure(tableFigure(TableStatistic::kMaxAbsDiffToReference), run, &reference);
  EXPECT_FALSE(other_times.value.has_value());
  EXPECT_NE(other_times.problem.find("other times than the reference"), std::string::npos) << other_times.problem;
  EXPECT_NE(calcFigure(tableFigure(TableStatistic::kFinalDiffToReference), run, nullptr).problem.find("reference"),
            std::string::npos);
  FigureSpec wrong_column = tableFigure(TableStatistic::kMax);
  wrong_column.column = "y_m";
  EXPECT_NE(calcFigure(wrong_column, run, nullptr).problem.find("has no column 'y_m'"), std::string::npos);
  FigureSpec wrong_table = tableFigure(TableStatistic::kMax);
  wrong_table.table = "muscles.sto";
  EXPECT_NE(calcFigure(wrong_table, run, nullptr).problem.find("muscles.sto"), std::string::npos);
  EXPECT_NE(calcFigure(summaryFigure("x"), test::scratchFolder() / "nowhere", nullptr).problem.find("summary.json"),
            std::string::npos);
}

}  // namespace

namespace {

/// A run folder whose disk_left.pvd lists two frames; the last has the nodes at rest + u with the
/// point field von_mises_pa. Nodes 0–3 are a tet shared by every such folder; `extra` adds a node
/// (a refined interior) at (0.25, 0.25, 0.25) mm, sharing no rest position.
fs::path writeDiskRun(const std::string& name, const std::vector<double>& von_mises, bool extra) {
  const fs::path dir = test::scratchFolder() / name;
  fs::create_directories(dir / "disk_left_frames");
  jawsim::fem::TetMesh mesh;
  const int n = extra ? 5 : 4;
  mesh.nodes.resize(3, 5);
  mesh.nodes << 0, 1e-3, 0, 0, 2.5e-4,  //
      0, 0, 1e-3, 0, 2.5e-4,            //
      0, 0, 0, 1e-3, 2.5e-4;
  if (!extra) mesh.nodes.conservativeResize(3, 4);
  mesh.tets.resize(4, extra ? 4 : 1);
  if (extra) {
    mesh.tets.col(0) << 0, 1, 2, 4;
    mesh.tets.col(1) << 0, 3, 1, 4;
    mesh.tets.col(2) << 0, 2, 3, 4;
    mesh.tets.col(3) << 1, 3, 2, 4;
  } else {
    mesh.tets.col(0) << 0, 1, 2, 3;
  }
  jawsim::fem::VtuFields fields;
  jawsim::fem::FieldData u{"displacement_m", 3, {}};
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d shift(1e-5 * k, -2e-5, 3e-6 * k);  // deformed: points = rest + u
    mesh.nodes.col(k) += shift;
    for (int i = 0; i < 3; ++i) u.values.push_back(shift[i]);
  }
  fields.point_data = {u, {"von_mises_pa", 1, von_mises}};
  jawsim::fem::writeVtu((dir / "disk_left_frames/disk_left_00001.vtu").string(), mesh, fields);
  jawsim::fem::writePvd((dir / "disk_left.pvd").string(),
                        {{0.0, "disk_left_frames/none.vtu"}, {0.2, "disk_left_frames/disk_left_00001.vtu"}});
  return dir;
}

FigureSpec diskFigure(const std::string& field) {
  FigureSpec figure;
  figure.name = "disk_left_von_mises_map_difference";
  figure.source_kind = FigureSource::kDiskFieldDifference;
  figure.disk = "disk_left";
  figure.field = field;
  return figure;
}

TEST(SweepFigures, ADiskMapDiffersFromTheReferencesOverTheSharedNodes) {
  const fs::path reference = writeDiskRun("disk_reference", {100, 200, 300, 400, 999}, true);
  const fs::path coarse = writeDiskRun("disk_coarse", {110, 180, 300, 440}, false);
  ASSERT_TRUE(needsReference(diskFigure("von_mises_pa")));
  // Over nodes 0–3 (the reference's interior node 4 has no partner): (10 + 20 + 0 + 40) / 1000.
  const FigureValue value = calcFigure(diskFigure("von_mises_pa"), coarse, &reference);
  ASSERT_TRUE(value.value.has_value()) << value.problem;
  EXPECT_NEAR(*value.value, 70.0 / 1000.0, 1e-12);
  const FigureValue same = calcFigure(diskFigure("von_mises_pa"), reference, &reference);
  ASSERT_TRUE(same.value.has_value());
  EXPECT_EQ(*same.value, 0.0);
  EXPECT_FALSE(calcFigure(diskFigure("von_mises_pa"), coarse, nullptr).value.has_value());
  const FigureValue missing = calcFigure(diskFigure("max_principal_pa"), coarse, &reference);
  EXPECT_FALSE(missing.value.has_value());
  EXPECT_NE(missing.problem.find("max_principal_pa"), std::string::npos) << missing.problem;
}

}  // namespace
