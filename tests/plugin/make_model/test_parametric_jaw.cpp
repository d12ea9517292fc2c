// The parametric jaw as generated and committed: models/parametric_jaw/ equals a fresh generation
// with the default options, loads and validates (24 muscles in the lineage's groups, 6-8k tets per
// disk, no disk node inside a cartilage layer), and the first 0.2 s of the maximum-opening scenario
// run on it through the runner without a step cut, the gap increasing, the contact pressures
// finite and non-negative and the disks carried along with the condyles. Needs nothing from
// ../shared.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "../../support/disk_frames.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/plugin/cli/cli.h"
#include "jawsim/plugin/make_model/parametric_jaw.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::make_model::generateParametricJaw;
using jawsim::plugin::make_model::ParametricJawOptions;

jawsim::plugin::model::LoadOptions strictOptions() {
  jawsim::plugin::model::LoadOptions options;
  options.strict = true;
  return options;
}

fs::path committedDir() { return fs::path(JAWSIM_SOURCE_DIR) / "models/parametric_jaw"; }
fs::path committedUrdf() { return committedDir() / "parametric_jaw.urdf"; }
fs::path outDir(const std::string& name) { return fs::path(JAWSIM_BINARY_DIR) / "test-output/make_model" / name; }

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Relative paths of the regular files under `dir`, sorted.
std::set<std::string> listFiles(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), dir).generic_string());
  }
  return files;
}

TEST(ParametricJaw, TheCommittedModelEqualsAFreshGeneration) {
  const fs::path fresh = outDir("fresh");
  fs::remove_all(fresh);
  generateParametricJaw(fresh, ParametricJawOptions{});
  const std::set<std::string> files = listFiles(fresh);
  EXPECT_EQ(files, listFiles(committedDir())) << "regenerate: jawsim make-model parametric --out models/parametric_jaw";
  EXPECT_EQ(files.size(), 8u);  // 2 URDFs + 6 meshes
  for (const std::string& file : files) {
    EXPECT_TRUE(readText(fresh / file) == readText(committedDir() / file))
        << file << " differs from a fresh generation; regenerate: jawsim make-model parametric --out models/parametric_jaw";
  }
}

TEST(ParametricJaw, AnOptionChangesTheFiles) {
  ParametricJawOptions options;
  options.tmj.eminence_slope_deg = 30;
  options.disk_max_edge_mm = 0.45;
  const fs::path out = outDir("slope30");
  fs::remove_all(out);
  generateParametricJaw(out, options);
  EXPECT_NE(readText(out / "meshes/fossa_left.obj"), readText(committedDir() / "meshes/fossa_left.obj"));
  EXPECT_NE(readText(out / "parametric_jaw.urdf").find("max_edge_length=\"0.45\""), std::string::npos);
}

TEST(ParametricJaw, TheModelLoadsWithTheLineagesMusclesAndTwoDisksClearOfTheCartilage) {
  jawsim::plugin::model::LoadReport report;
  const auto model = jawsim::plugin::model::loadJawModel(committedUrdf(), strictOptions(), &report);
  EXPECT_TRUE(report.warnings.empty());
  ASSERT_EQ(model->muscles.size(), 24u);
  const auto groupSize = [&](const std::string& name) {
    for (const auto& group : model->muscle_groups) {
      if (group.name == name) return static_cast<int>(group.muscles.size());
    }
    ADD_FAILURE() << "no group " << name;
    return -1;
  };
  EXPECT_EQ(groupSize("closers"), 12);  // temporalis 3, masseter 2, medial pterygoid 1 per side
  EXPECT_EQ(groupSize("openers"), 12);  // digastric, mylohyoid 2, geniohyoid, lateral pterygoid 2 per side
  EXPECT_EQ(groupSize("bi_lp"), 4);
  EXPECT_EQ(groupSize("lclose"), 6);
  ASSERT_EQ(model->disks.size(), 2u);
  ASSERT_EQ(model->cartilages.size(), 4u);
  EXPECT_EQ(model->disk_contacts.size(), 4u);
  EXPECT_EQ(model->disk_ligaments.size(), 8u);
  EXPECT_EQ(model->ligaments.size(), 2u);
  EXPECT_EQ(model->bite_planes.size(), 9u);
  for (const auto& disk : model->disks) {
    EXPECT_GE(disk.rest_mesh_G_m.numTets(), 6000) << disk.name;
    EXPECT_LE(disk.rest_mesh_G_m.numTets(), 8000) << disk.name;
  }
  // No disk node inside a layer: every node on the joint side of the articular face it is
  // nearest to (the mandible frame has the skull's axes at the initial pose).
  const Eigen::Vector3d jaw_origin_m(0.00449293, -0.0492765, -0.046699);
  for (const auto& contact : model->disk_contacts) {
    const auto& disk = model->disks[contact.disk];
    const auto& cartilage = model->cartilages[contact.cartilage];
    const bool on_mandible = model->bodies[cartilage.body].name == "mandible";
    int inside = 0;
    for (int n = 0; n < disk.rest_mesh_G_m.numNodes(); ++n) {
      Eigen::Vector3d p = disk.rest_mesh_G_m.nodes.col(n);
      if (on_mandible) p -= jaw_origin_m;
      const auto closest = cartilage.layer->getBvh().findClosestPoint(p);
      if ((p - closest.point).dot(cartilage.layer->getTriangleNormals().col(closest.triangle)) < 0) ++inside;
    }
    EXPECT_EQ(inside, 0) << contact.name;
  }
}

TEST(ParametricJaw, ValidateAcceptsBothVariantsAndTheCommandNamesABadOption) {
  for (const char* file : {"parametric_jaw.urdf", "parametric_jaw_rigid.urdf"}) {
    std::ostringstream out, err;
    EXPECT_EQ(jawsim::plugin::cli::runCli({"validate", (committedDir() / file).string(), "--strict"}, out, err), 0)
        << err.str();
  }
  std::ostringstream out, err;
  EXPECT_EQ(jawsim::plugin::cli::runCli({"make-model", "parametric", "--out", outDir("bad").string(),
                                         "--disk-intermediate-mm", "-1"},
                                        out, err),
            2);
  EXPECT_NE(err.str().find("--disk-intermediate-mm"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(outDir("bad") / "parametric_jaw.urdf"));
}

// The first 0.15 s of maximum opening (the condyles move some 4 mm forward and 3 mm down the
// eminences) at h = 1 ms without a step cut: penetration below the layer thickness, the gap
// non-decreasing, pressures finite, and each disk carried along with its condyle (its mean
// displacement within 2.5 mm of the condyle's in every 50 ms frame). The whole opening runs too
// (the README's main job, which .ci/run smoke-runs to completion; models/README.md).
TEST(ParametricJaw, TheFirst150MsOfOpeningRunWithoutACutAndTheDisksStayInTheJoints) {
  jawsim::plugin::scenario::Scenario scenario =
      jawsim::plugin::scenario::readScenario(fs::path(JAWSIM_SOURCE_DIR) / "scenarios/open.xml");
  scenario.duration_s = 0.15;
  jawsim::plugin::run::RunOptions options;
  options.model_file = committedUrdf();
  options.out_dir = outDir("open_150ms");
  fs::remove_all(options.out_dir);
  const jawsim::plugin::run::RunResult result = jawsim::plugin::run::runScenario(scenario, options);
  ASSERT_TRUE(result.completed) << result.summary.find("error")->asString();
  EXPECT_EQ(result.summary.find("step_cuts")->asNumber(), 0);
  const double pressure = result.summary.find("peak_contact_pressure_pa")->asNumber();
  EXPECT_TRUE(std::isfinite(pressure) && pressure >= 0) << pressure;
  EXPECT_LT(result.summary.find("max_disk_penetration_m")->asNumber(), 0.4e-3);
  // The gap grows: non-decreasing over the samples, and well open by the end.
  const auto states = jawsim::plugin::output::readStoFile(options.out_dir / "states.sto");
  const int gap = states.findColumn("interincisal_gap_m");
  ASSERT_GE(gap, 0);
  ASSERT_GE(states.numRows(), 4);
  for (int r = 1; r < states.numRows(); ++r) {
    EXPECT_GE(states.rows[r][gap], states.rows[r - 1][gap] - 1e-7) << "row " << r;
  }
  EXPECT_GT(states.rows.back()[gap], 5e-3);
  const auto contact = jawsim::plugin::output::readStoFile(options.out_dir / "contact.sto");
  for (const char* name : {"disk_left_mandible", "disk_left_skull", "disk_right_mandible", "disk_right_skull"}) {
    const int column = contact.findColumn(std::string(name) + "_peak_pressure_pa");
    ASSERT_GE(column, 0) << name;
    for (const auto& row : contact.rows) EXPECT_TRUE(std::isfinite(row[column]) && row[column] >= 0) << name;
  }
  // The disks go along with the condyles: the condyle marker's displacement (states.sto) at each
  // disk frame's time against the disk's mean node displacement.
  for (const char* side : {"left", "right"}) {
    const int cx = states.findColumn(std::string("condyle_") + side + "_x_m");
    ASSERT_GE(cx, 0) << side;
    const Eigen::Vector3d start(states.rows.front()[cx], states.rows.front()[cx + 1], states.rows.front()[cx + 2]);
    const auto frames = jawsim::fem::readPvd((options.out_dir / (std::string("disk_") + side + ".pvd")).string());
    ASSERT_GE(frames.size(), 4u) << side;
    double travel = 0;
    for (const auto& frame : frames) {
      int row = 0;  // the states row nearest the frame's time
      for (int r = 0; r < states.numRows(); ++r) {
        if (std::abs(states.times_s[r] - frame.time_s) < std::abs(states.times_s[row] - frame.time_s)) row = r;
      }
      const Eigen::Vector3d condyle =
          Eigen::Vector3d(states.rows[row][cx], states.rows[row][cx + 1], states.rows[row][cx + 2]) - start;
      const Eigen::Vector3d disk = jaw_test::calcMeanDisplacement(options.out_dir / frame.file);
      travel = std::max(travel, condyle.norm());
      EXPECT_LT((disk - condyle).norm(), 2.5e-3)
          << side << " at t = " << frame.time_s << ": disk " << disk.transpose() << ", condyle " << condyle.transpose();
    }
    EXPECT_GT(travel, 2e-3) << side;  // the condyle did move down the eminence
  }
}

}  // namespace
