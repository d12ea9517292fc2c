// `jawsim sweep` end to end through the executable, on the rigid variant of the default jaw
// (models/parametric_jaw/parametric_jaw_rigid.urdf, named by each sweep's <model>) with the
// first 0.1 s of scenarios/open.xml: the collected table against the variants' own results, a
// stronger opener opening wider, resuming, --jobs 2 against --jobs 1, a failing variant, and
// bad sweep files and options that write nothing.


#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/json_reader.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using jawsim::plugin::output::JsonValue;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

const fs::path kSource = JAWSIM_SOURCE_DIR;
const fs::path kRigidModel = kSource / "models/parametric_jaw/parametric_jaw_rigid.urdf";


/// The three-variant sweep: the anterior digastrics' maximal force at 10, 40 (the model's own)
/// and 160 N, over the first 0.1 s of the opening.
const std::string kDigastricSweep = R"(<?xml version="1.0"?>
<sweep version="1" name="digastric">
  <scenario file=")" + (kSource / "scenarios/open.xml").string() + R"("/>
  <model file=")" + kRigidModel.string() + R"("/>
  <time duration_s="0.1"/>
  <parameter name="digastric_N" values="10 40 160">
    <set path="robot/jawsim/muscle[@name='lad']" attribute="max_force_N"/>
    <set path="robot/jawsim/muscle[@name='rad']" attribute="max_force_N"/>
  </parameter>
  <reference variant="digastric_N_40"/>
  <figure name="max_gap_m" summary="max_interincisal_gap_m"/>
  <figure name="tmj_left_n" summary="max_tmj_reaction_n.left"/>
  <figure name="incisor_z_max_abs_diff_m" table="states.sto" column="incisor_z_m" statistic="max_abs_diff_to_reference"/>
  <figure name="incisor_y_final_diff_m" table="states.sto" column="incisor_y_m" statistic="final_diff_to_reference"/>
  <figure name="incisor_z_min_m" table="states.sto" column="incisor_z_m" statistic="min"/>
</sweep>
)";

const std::vector<std::string> kVariants = {"digastric_N_10", "digastric_N_40", "digastric_N_160"};

/// A column of a variant's states.sto.
std::vector<double> readStates(const fs::path& dir, const std::string& column) {
  const auto table = jawsim::plugin::output::readStoFile(dir / "states.sto");
  const int c = table.findColumn(column);
  EXPECT_GE(c, 0) << column;
  std::vector<double> values;
  for (const auto& row : table.rows) values.push_back(row[c]);
  return values;
}

double summaryNumber(const fs::path& dir, const std::string& path) {
  const JsonValue summary = jawsim::plugin::output::readJsonFile(dir / "summary.json");
  const JsonValue* value = jawsim::plugin::output::findJsonPath(summary, path);
  EXPECT_TRUE(value != nullptr && value->kind() == JsonValue::Kind::kNumber) << path;
  return value ? value->asNumber() : 0;
}

const JsonValue& member(const JsonValue& object, const std::string& key) {
  const JsonValue* value = object.find(key);
  if (value == nullptr) throw std::runtime_error("no key " + key);
  return *value;
}

TEST(SweepCli, RunsThreeVariantsAndCollectsTheFiguresOfTheirOwnResults) {
  const fs::path sweep = test::writeText("digastric.xml", kDigastricSweep);
  const fs::path out = test::scratchFolder() / "digastric";
  const test::JawsimCommand result = test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  for (const std::string& name : kVariants) {
    EXPECT_NE(result.out.find("] " + name + " completed in "), std::string::npos) << result.out;
  }
  EXPECT_NE(result.out.find("[3/3] "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("(0 running, 0 left)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("3 of 3 variants completed"), std::string::npos) << result.out;

  // sweep.csv: the header and one row per variant in variant order.
  const std::string csv = test::readText(out / "sweep.csv");
  const std::string header =
      "variant,status,digastric_N,max_gap_m,tmj_left_n,incisor_z_max_abs_diff_m,incisor_y_final_diff_m,incisor_z_min_m\n";
  ASSERT_EQ(csv.substr(0, header.size()), header) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_NE(csv.find("\ndigastric_N_10,completed,10,"), std::string::npos) << csv;
  EXPECT_LT(csv.find("\ndigastric_N_10,"), csv.find("\ndigastric_N_40,"));
  EXPECT_LT(csv.find("\ndigastric_N_40,"), csv.find("\ndigastric_N_160,"));

  // sweep.json: each figure is what the variant's own files give.
  const JsonValue table = jawsim::plugin::output::readJsonFile(out / "sweep.json");
  EXPECT_EQ(member(table, "name").asString(), "digastric");
  EXPECT_EQ(member(table, "reference").asString(), "digastric_N_40");
  EXPECT_EQ(member(table, "model_file").asString(), kRigidModel.lexically_normal().string());
  EXPECT_EQ(member(table, "scenario_file").asString(), (kSource / "scenarios/open.xml").lexically_normal().string());
  ASSERT_EQ(member(table, "parameters").items().size(), 1u);
  ASSERT_EQ(member(table, "figures").items().size(), 5u);
  const std::vector<JsonValue>& variants = member(table, "variants").items();
  ASSERT_EQ(variants.size(), 3u);
  const fs::path reference_dir = out / "variants/digastric_N_40";
  const std::vector<double> z_ref = readStates(reference_dir, "incisor_z_m");
  const std::vector<double> y_ref = readStates(reference_dir, "incisor_y_m");
  std::vector<double> gaps;
  for (std::size_t v = 0; v < 3; ++v) {
    const JsonValue& row = variants[v];
    const fs::path dir = out / ("variants/" + kVariants[v]);
    EXPECT_EQ(member(row, "name").asString(), kVariants[v]);
    EXPECT_EQ(member(row, "dir").asString(), "variants/" + kVariants[v]);
    EXPECT_EQ(member(row, "status").asString(), "completed");
    EXPECT_TRUE(member(row, "reason").isNull());
    EXPECT_EQ(member(row, "wall_time_s").asNumber(), summaryNumber(dir, "wall_time_s"));
    EXPECT_EQ(member(member(row, "parameters"), "digastric_N").asNumber(), std::vector<double>({10, 40, 160})[v]);
    const JsonValue& figures = member(row, "figures");
    EXPECT_EQ(member(figures, "max_gap_m").asNumber(), summaryNumber(dir, "max_interincisal_gap_m"));
    EXPECT_EQ(member(figures, "tmj_left_n").asNumber(), summaryNumber(dir, "max_tmj_reaction_n.left"));
    const std::vector<double> z = readStates(dir, "incisor_z_m");
    const std::vector<double> y = readStates(dir, "incisor_y_m");
    ASSERT_EQ(z.size(), z_ref.size());
    ASSERT_EQ(z.size(), 21u) << "0.1 s at 200 Hz";
    double max_abs_dz = 0;
    for (std::size_t k = 0; k < z.size(); ++k) max_abs_dz = std::max(max_abs_dz, std::abs(z[k] - z_ref[k]));
    EXPECT_EQ(member(figures, "incisor_z_max_abs_diff_m").asNumber(), max_abs_dz);
    EXPECT_EQ(member(figures, "incisor_y_final_diff_m").asNumber(), y.back() - y_ref.back());
    EXPECT_EQ(member(figures, "incisor_z_min_m").asNumber(), *std::min_element(z.begin(), z.end()));
    gaps.push_back(member(figures, "max_gap_m").asNumber());

    // The variant ran its own scenario: the base with the sweep's duration and the overrides last.
    const auto scenario = jawsim::plugin::scenario::readScenario(dir / "scenario.xml");
    EXPECT_EQ(scenario.duration_s, 0.1);
    EXPECT_EQ(scenario.model_file, kRigidModel.lexically_normal());
    ASSERT_GE(scenario.overrides.size(), 2u);
    EXPECT_EQ(scenario.overrides.back().value, std::to_string(std::vector<int>({10, 40, 160})[v]));
    EXPECT_EQ(summaryNumber(dir, "simulated_time_s"), 0.1);
    EXPECT_TRUE(fs::is_regular_file(dir / "run.log"));
  }
  EXPECT_EQ(member(member(variants[1], "figures"), "incisor_z_max_abs_diff_m").asNumber(), 0.0)
      << "the reference against itself";
  EXPECT_GT(member(member(variants[0], "figures"), "incisor_z_max_abs_diff_m").asNumber(), 1e-5);
  // Physics: a stronger opener opens wider (measured 10.9, 12.5 and 16.6 mm at 0.1 s).
  EXPECT_GT(gaps[1], gaps[0] + 5e-4);
  EXPECT_GT(gaps[2], gaps[1] + 5e-4);

  // sweep.sto: the variant index as time, then the parameter and the figures.
  const auto sto = jawsim::plugin::output::readStoFile(out / "sweep.sto");
  ASSERT_EQ(sto.numRows(), 3);
  EXPECT_EQ(sto.times_s, (std::vector<double>{0, 1, 2}));
  ASSERT_EQ(sto.column_labels.size(), 6u);
  EXPECT_EQ(sto.column_labels[0], "digastric_N");
  EXPECT_EQ(sto.rows[2][0], 160);
  EXPECT_EQ(sto.rows[2][sto.findColumn("max_gap_m")], gaps[2]);
}

/// Sets a file's modification time an hour back, so that a rewrite shows whatever the clock's grain.
fs::file_time_type ageFile(const fs::path& path) {
  const fs::file_time_type old = fs::last_write_time(path) - std::chrono::hours(1);
  fs::last_write_time(path, old);
  return old;
}

TEST(SweepCli, ResumingSkipsCompletedVariantsAndRerunsAVariantWhoseScenarioChanged) {
  const fs::path sweep = test::writeText("resume.xml", kDigastricSweep);
  const fs::path out = test::scratchFolder() / "resume";
  ASSERT_EQ(test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string() + " --jobs 1").exit_code, 0);
  const std::string csv = test::readText(out / "sweep.csv");
  std::vector<fs::file_time_type> times;
  for (const std::string& name : kVariants) times.push_back(ageFile(out / "variants" / name / "summary.json"));

  const test::JawsimCommand again = test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  for (std::size_t v = 0; v < kVariants.size(); ++v) {
    EXPECT_NE(again.out.find(kVariants[v] + " completed earlier, not rerun"), std::string::npos) << again.out;
    EXPECT_EQ(fs::last_write_time(out / "variants" / kVariants[v] / "summary.json"), times[v]) << kVariants[v];
  }
  EXPECT_NE(again.out.find("(3 from earlier runs)"), std::string::npos) << again.out;
  EXPECT_EQ(test::readText(out / "sweep.csv"), csv);

  // A variant whose scenario.xml differs from the one the sweep writes runs again; the others do not.
  const fs::path changed = out / "variants/digastric_N_160/scenario.xml";
  const std::string written = test::readText(changed);
  test::writeText(fs::relative(changed, test::scratchFolder()).string(), written + "<!-- edited -->\n");
  const test::JawsimCommand rerun = test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.out << rerun.err;
  EXPECT_NE(rerun.out.find("] digastric_N_160 completed in "), std::string::npos) << rerun.out;
  EXPECT_NE(fs::last_write_time(out / "variants/digastric_N_160/summary.json"), times[2]);
  EXPECT_EQ(test::readText(changed), written) << "the sweep's own scenario.xml again";
  for (std::size_t v = 0; v < 2; ++v) {
    EXPECT_NE(rerun.out.find(kVariants[v] + " completed earlier, not rerun"), std::string::npos) << rerun.out;
    EXPECT_EQ(fs::last_write_time(out / "variants" / kVariants[v] / "summary.json"), times[v]) << kVariants[v];
  }
  EXPECT_EQ(test::readText(out / "sweep.csv"), csv) << "a deterministic rerun gives the same figures";
}

TEST(SweepCli, TwoJobsGiveTheSameTableAsOne) {
  const fs::path sweep = test::writeText("jobs.xml", kDigastricSweep);
  const fs::path one = test::scratchFolder() / "jobs1";
  const fs::path two = test::scratchFolder() / "jobs2";
  ASSERT_EQ(test::runJawsimCommand("sweep " + sweep.string() + " --out " + one.string() + " --jobs 1 --quiet").exit_code, 0);
  const test::JawsimCommand parallel = test::runJawsimCommand("sweep " + sweep.string() + " --out " + two.string() + " --jobs 2");
  ASSERT_EQ(parallel.exit_code, 0) << parallel.out << parallel.err;
  EXPECT_NE(parallel.out.find("up to 2 at a time"), std::string::npos) << parallel.out;
  EXPECT_EQ(test::readText(two / "sweep.csv"), test::readText(one / "sweep.csv"));
  const auto sto_one = jawsim::plugin::output::readStoFile(one / "sweep.sto");
  const auto sto_two = jawsim::plugin::output::readStoFile(two / "sweep.sto");
  EXPECT_EQ(sto_two.rows, sto_one.rows);
}

TEST(SweepCli, AFailingVariantIsAFailedRowWithItsReasonAndTheOthersComplete) {
  const fs::path sweep = test::writeText("failing.xml", R"(<?xml version="1.0"?>
<sweep version="1" name="failing">
  <scenario file=")" + (kSource / "scenarios/open.xml").string() + R"("/>
  <model file=")" + kRigidModel.string() + R"("/>
  <time duration_s="0.05"/>
  <variant name="bad">
    <override path="robot/jawsim/muscle[@name='lad']" attribute="max_force_N" value="abc"/>
  </variant>
  <variant name="good"/>
  <figure name="max_gap_m" summary="max_interincisal_gap_m"/>
  <figure name="disk_tets" summary="disks.left.tets"/>
</sweep>
)");
  const fs::path out = test::scratchFolder() / "failing";
  const test::JawsimCommand result = test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string() + " --jobs 2");
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_NE(result.out.find("] bad failed after "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("] good completed in "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("1 of 2 variants completed, 1 failed"), std::string::npos) << result.out;
  // The rigid model's summary has no disks: a warning naming the figure's line, an empty value.
  EXPECT_NE(result.err.find("jawsim: warning: figure disk_tets (" + sweep.string() +
                            ":11 <figure>): summary.json has no 'disks.left.tets' (1 variant)"),
            std::string::npos)
      << result.err;

  const JsonValue table = jawsim::plugin::output::readJsonFile(out / "sweep.json");
  const std::vector<JsonValue>& variants = member(table, "variants").items();
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(member(variants[0], "status").asString(), "failed");
  const std::string reason = member(variants[0], "reason").asString();
  test::expectContains(reason, {"exited with 2", "max_force_N", "'abc'", "Fix: "});
  EXPECT_TRUE(member(member(variants[0], "figures"), "max_gap_m").isNull());
  EXPECT_TRUE(member(variants[0], "parameters").members().empty()) << "the sweep has no parameters";
  EXPECT_EQ(member(variants[1], "status").asString(), "completed");
  EXPECT_EQ(member(member(variants[1], "figures"), "max_gap_m").asNumber(),
            summaryNumber(out / "variants/good", "max_interincisal_gap_m"));
  EXPECT_FALSE(fs::exists(out / "variants/bad/summary.json"));
  const std::string csv = test::readText(out / "sweep.csv");
  EXPECT_NE(csv.find("\nbad,failed,,\n"), std::string::npos) << csv;
  EXPECT_TRUE(member(member(variants[1], "figures"), "disk_tets").isNull());
  EXPECT_NE(csv.find("\ngood,completed,0."), std::string::npos) << csv;
}

TEST(SweepCli, BadSweepFilesAndOptionsAreInputErrorsThatWriteNothing) {
  const std::string head = "<?xml version=\"1.0\"?>\n<sweep version=\"1\" name=\"bad\">\n";
  const std::string scenario = "  <scenario file=\"" + (kSource / "scenarios/open.xml").string() + "\"/>\n  <model file=\"" +
                               kRigidModel.string() + "\"/>\n";
  const std::string set = "<set path=\"robot/jawsim/muscle[@name='lad']\" attribute=\"max_force_N\"/>";
  struct Case {
    const char* what;
    std::string text;
    std::string needle;  ///< the text on the line the error names
  };
  const std::vector<Case> cases = {
      {"unknown element", head + scenario + "  <variant name=\"a\"/>\n  <variants/>\n</sweep>\n", "<variants/>"},
      {"missing scenario", head + "  <scenario file=\"no_such_scenario.xml\"/>\n  <variant name=\"a\"/>\n</sweep>\n",
       "<scenario"},
      {"a parameter with no values", head + scenario + "  <parameter name=\"f\" values=\"\">" + set + "</parameter>\n</sweep>\n",
       "<parameter"},
      {"duplicate variant names", head + scenario + "  <variant name=\"a\"/>\n  <variant name=\"a\" />\n</sweep>\n",
       "<variant name=\"a\" />"},
      {"two references",
       head + scenario + "  <variant name=\"a\"/>\n  <reference variant=\"a\"/>\n  <reference variant=\"a\" />\n</sweep>\n",
       "<reference variant=\"a\" />"},
  };
  const fs::path out = test::scratchFolder() / "never_written";
  for (const Case& c : cases) {
    const fs::path sweep = test::writeText("bad_sweep.xml", c.text);
    const test::JawsimCommand result = test::runJawsimCommand("sweep " + sweep.string() + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 2) << c.what << "\n" << result.out << result.err;
    test::expectContains(result.err, {"jawsim: error: " + test::at(sweep.string(), c.text, c.needle), "Fix: "});
    EXPECT_FALSE(fs::exists(out)) << c.what;
  }

  const fs::path good = test::writeText("good_sweep.xml", head + scenario + "  <variant name=\"a\"/>\n</sweep>\n");
  for (const std::string& options : {std::string("--jobs 0"), std::string("--jobs two"), std::string("--model nowhere.urdf"),
                                     std::string("--frobnicate")}) {
    const test::JawsimCommand result = test::runJawsimCommand("sweep " + good.string() + " --out " + out.string() + " " + options);
    EXPECT_EQ(result.exit_code, 2) << options << "\n" << result.out << result.err;
    EXPECT_NE(result.err.find("jawsim: error: "), std::string::npos) << options << result.err;
    EXPECT_FALSE(fs::exists(out)) << options;
  }
}

TEST(SweepCli, HelpDescribesTheCommand) {
  const test::JawsimCommand help = test::runJawsimCommand("sweep --help");
  EXPECT_EQ(help.exit_code, 0);
  test::expectContains(help.out, {"usage: jawsim sweep SWEEP.xml", "--jobs N", "--model", "docs/sweep-format.md", "Exit codes"});
  const test::JawsimCommand top = test::runJawsimCommand("--help");
  EXPECT_NE(top.out.find("  sweep SWEEP.xml"), std::string::npos) << top.out;
}

}  // namespace
