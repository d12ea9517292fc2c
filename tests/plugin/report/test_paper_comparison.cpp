// The paper table's rows from hand-made run figures: one row per run of a task, "not run" for
// a task without one, a rigid TMJ named as such, ratios in display units, mesh quality once per
// model; the paper's value of a sweep figure; the display units by name.
#include "jawsim/plugin/report/paper_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "jawsim/plugin/report/display_units.h"

namespace jawsim::plugin::report {
namespace {

const PaperRow* findRow(const std::vector<PaperRow>& rows, const std::string& figure, const std::string& task,
                        const std::string& run) {
  for (const PaperRow& row : rows) {
    if (row.figure == figure && row.task == task && row.run == run) return &row;
  }
  return nullptr;
}

RunMetrics makeDiskRun(const std::string& task, double peak_vm_pa) {
  RunMetrics m;
  m.task = task;
  m.model = "jaw";
  m.status = "completed";
  m.max_gap_m = 0.036;
  m.final_gap_m = 0.004;
  m.wall_time_s = 90;
  m.simulated_time_s = 0.75;
  m.wall_per_simulated_s = 120;
  m.peak_contact_pressure_pa = 2e6;
  for (const char* side : {"left", "right"}) {
    DiskMetrics d;
    d.side = side;
    d.peak_von_mises_pa = side[0] == 'l' ? peak_vm_pa : 0.5 * peak_vm_pa;
    d.peak_max_principal_pa = 4e5;
    d.peak_nodal_von_mises_pa = 0.8 * d.peak_von_mises_pa;
    d.peak_nodal_max_principal_pa = 1e5;
    d.peak_max_abs_principal_pa = side[0] == 'l' ? 9e5 : 6e5;
    d.peak_nodal_max_abs_principal_pa = 3e5;
    d.p90_von_mises_pa = 1e5;
    d.p90_max_principal_pa = 5e4;
    d.p90_contact_pressure_pa = 6e5;
    d.has_frames = true;
    d.rest_quality.radius_edge_ratio = {0.7, 4.0, 1.5};
    d.rest_quality.max_dihedral_deg = {80, 170, 110};
    m.disks.push_back(d);
  }
  return m;
}

TEST(PaperComparison, RowsPerRunOfEachTask) {
  RunMetrics rigid;
  rigid.task = "open";
  rigid.max_gap_m = 0.0366;
  rigid.final_gap_m = 0.0366;
  rigid.wall_per_simulated_s = 0.9;
  rigid.peak_contact_pressure_pa = NAN;
  RunMetrics rigid_clench = rigid;
  rigid_clench.task = "clench";
  const std::vector<LabelledMetrics> runs = {{"rigid", rigid}, {"disks", makeDiskRun("open", 3e5)},
                                             {"disks_again", makeDiskRun("protrude", 6e5)},
                                             {"rigid_clench", rigid_clench}};
  const std::vector<PaperRow> rows = comparePaperFigures(runs);

  const PaperRow* gap = findRow(rows, "max opening gap [mm]", "open", "rigid");
  ASSERT_NE(gap, nullptr);
  EXPECT_DOUBLE_EQ(gap->jawsim, 36.6);
  EXPECT_DOUBLE_EQ(gap->paper, 30);
  EXPECT_DOUBLE_EQ(gap->getRatio(), 36.6 / 30);
  const PaperRow* rest = findRow(rows, "rest gap [mm]", "rest", "");
  ASSERT_NE(rest, nullptr);
  EXPECT_EQ(rest->jawsim_text, "not run");
  EXPECT_TRUE(std::isnan(rest->getRatio()));

  // The opening has a disk run: its rigid run is left out of the disk figures; the clenching
  // has only a rigid run, named as such.
  EXPECT_EQ(findRow(rows, "peak disk von Mises [kPa]", "open", "rigid"), nullptr);
  const PaperRow* rigid_vm = findRow(rows, "peak disk von Mises [kPa]", "clench", "rigid_clench");
  ASSERT_NE(rigid_vm, nullptr);
  EXPECT_EQ(rigid_vm->jawsim_text, "rigid TMJ (no disks)");
  EXPECT_EQ(findRow(rows, "peak disk von Mises [kPa]", "clench", ""), nullptr);
  const PaperRow* vm = findRow(rows, "peak disk von Mises [kPa]", "open", "disks");
  ASSERT_NE(vm, nullptr);
  EXPECT_DOUBLE_EQ(vm->jawsim, 300);  // the larger disk's, in kPa
  EXPECT_DOUBLE_EQ(vm->getRatio(), 300.0 / 250);
  const PaperRow* protrusion = findRow(rows, "peak disk von Mises [kPa]", "protrude", "disks_again");
  ASSERT_NE(protrusion, nullptr);
  EXPECT_DOUBLE_EQ(protrusion->getRatio(), 600.0 / 150);
  EXPECT_EQ(findRow(rows, "peak disk max principal [kPa]", "rest", ""), nullptr);  // no such figure
  const PaperRow* nodal = findRow(rows, "peak nodal von Mises [kPa]", "open", "disks");
  ASSERT_NE(nodal, nullptr);
  EXPECT_DOUBLE_EQ(nodal->jawsim, 240);
  EXPECT_DOUBLE_EQ(nodal->paper, 250);
  EXPECT_DOUBLE_EQ(findRow(rows, "peak nodal max principal [kPa]", "protrude", "disks_again")->getRatio(), 100.0 / 100);
  // ArtiSynth's MAP stress, element and nodal peaks (the larger disk's) against the paper's principal.
  EXPECT_DOUBLE_EQ(findRow(rows, "peak |max abs principal| (ArtiSynth MAP) [kPa]", "open", "disks")->jawsim, 900);
  EXPECT_DOUBLE_EQ(
      findRow(rows, "peak nodal |max abs principal| (ArtiSynth MAP) [kPa]", "protrude", "disks_again")->getRatio(),
      300.0 / 100);
  const PaperRow* ratio = findRow(rows, "peak contact pressure / peak max principal", "open", "disks");
  ASSERT_NE(ratio, nullptr);
  EXPECT_DOUBLE_EQ(ratio->jawsim, 2e6 / 4e5);
  EXPECT_DOUBLE_EQ(findRow(rows, "P90 contact pressure / P90 max principal, last frame", "open", "disks")->jawsim, 12);

  // Mesh quality: once for the model "jaw" (the first run with disks), the paper's disks in order.
  int quality_rows = 0;
  for (const PaperRow& row : rows) quality_rows += row.figure.find("radius-edge") != std::string::npos;
  EXPECT_EQ(quality_rows, 2);
  EXPECT_DOUBLE_EQ(findRow(rows, "mean radius-edge ratio, left disk", "open", "disks")->paper, 2.25);
  EXPECT_DOUBLE_EQ(findRow(rows, "mean radius-edge ratio, right disk", "open", "disks")->paper, 1.85);
  EXPECT_DOUBLE_EQ(findRow(rows, "mean max dihedral angle, right disk [deg]", "open", "disks")->getRatio(), 110 / 110.9);
  EXPECT_DOUBLE_EQ(findRow(rows, "wall time per simulated second [s]", "open", "disks")->getRatio(), 120.0 / 441);
  EXPECT_NE(findRow(rows, "wall time per simulated second [s] (rigid TMJ)", "open", "rigid"), nullptr);
}

TEST(PaperComparison, SweepFiguresWithAPaperValue) {
  EXPECT_DOUBLE_EQ(getPaperValueForFigure("max_interincisal_gap_m", "open"), 30);
  EXPECT_TRUE(std::isnan(getPaperValueForFigure("max_interincisal_gap_m", "clench")));
  EXPECT_DOUBLE_EQ(getPaperValueForFigure("final_interincisal_gap_m", "rest"), 5);
  EXPECT_DOUBLE_EQ(getPaperValueForFigure("disks.left.peak_von_mises_pa", "clench"), 500);
  EXPECT_DOUBLE_EQ(getPaperValueForFigure("disks.right.peak_max_principal_pa", "protrude"), 100);
  EXPECT_TRUE(std::isnan(getPaperValueForFigure("steps", "open")));
}

TEST(DisplayUnits, ByTheNamesSuffix) {
  EXPECT_DOUBLE_EQ(getDisplayUnit("max_interincisal_gap_m").per_si, 1e3);
  EXPECT_EQ(getDisplayUnit("max_interincisal_gap_m").unit, "mm");
  EXPECT_EQ(getDisplayUnit("disks.left.peak_von_mises_pa").unit, "kPa");
  EXPECT_DOUBLE_EQ(getDisplayUnit("disks.left.peak_von_mises_pa").per_si, 1e-3);
  EXPECT_EQ(getDisplayUnit("max_tmj_reaction_n.left").unit, "N");  // the parent names the unit
  EXPECT_EQ(getDisplayUnit("final_condyle_displacement_m.left").unit, "mm");
  EXPECT_EQ(getDisplayUnit("disks.left.tets").unit, "");
  EXPECT_EQ(getDisplayUnit("max_bite_force_n").unit, "N");
  EXPECT_EQ(getDisplayUnit("wall_time_s").unit, "s");
  EXPECT_EQ(getDisplayUnit("area_m2").unit, "mm^2");
  EXPECT_EQ(getDisplayUnit("steps").unit, "");
  EXPECT_EQ(formatValue(36.66886), "36.67");
  EXPECT_EQ(formatValue(NAN), "n/a");
}

}  // namespace
}  // namespace jawsim::plugin::report
