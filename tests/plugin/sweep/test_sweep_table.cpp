// The collected table's three files from a table built here: the JSON layout that `jawsim
// report` reads, the CSV text, the .sto columns, and the atomic write.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/json_reader.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/sweep/sweep_table.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;
using jawsim::plugin::output::JsonValue;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// Two product variants (a numeric and a text parameter), one failed, and an explicit variant.
SweepTable makeTable() {
  SweepTable table;
  table.name = "study";
  table.sweep_file = "/s/study.xml";
  table.scenario_file = "/s/open.xml";
  table.reference = "c1_9e5__kind_a";
  table.parameter_names = {"c1", "kind"};
  table.figure_names = {"gap_m", "dz_m"};
  table.figure_summary_paths = {"max_interincisal_gap_m", ""};
  auto row = [](std::string name, bool completed, std::string reason, double wall,
                std::vector<std::optional<std::string>> parameters, std::vector<std::optional<double>> figures) {
    SweepRow r;
    r.name = name;
    r.dir = "variants/" + name;
    r.completed = completed;
    r.reason = reason;
    r.wall_time_s = wall;
    r.parameter_values = parameters;
    r.figures = figures;
    return r;
  };
  table.rows = {row("c1_9e5__kind_a", true, "", 1.5, {"9e5", "a"}, {0.1, 0.0}),
                row("c1_9e4__kind_a", false, "inverted, element 7", 0.25, {"9e4", "a"}, {std::nullopt, std::nullopt}),
                row("extra", true, "", 2, {std::nullopt, std::nullopt}, {0.125, std::nullopt})};
  return table;
}

TEST(SweepTable, JsonHoldsEveryVariantWithNumbersTextAndNulls) {
  const JsonValue json = jawsim::plugin::output::parseJson(makeSweepJson(makeTable()).dump(), "sweep.json");
  const std::vector<std::string> keys = {"name", "sweep_file", "scenario_file", "model_file", "reference",
                                         "parameters", "figures", "figure_summary_paths", "variants"};
  ASSERT_EQ(json.members().size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(json.members()[i].first, keys[i]);
  EXPECT_TRUE(json.find("model_file")->isNull());
  // Only the summary figure has a path; the report matches the paper's values by it.
  ASSERT_EQ(json.find("figure_summary_paths")->members().size(), 1u);
  EXPECT_EQ(json.find("figure_summary_paths")->find("gap_m")->asString(), "max_interincisal_gap_m");
  EXPECT_EQ(json.find("reference")->asString(), "c1_9e5__kind_a");
  EXPECT_EQ(json.find("parameters")->items()[1].asString(), "kind");
  const std::vector<JsonValue>& variants = json.find("variants")->items();
  ASSERT_EQ(variants.size(), 3u);
  const JsonValue& failed = variants[1];
  EXPECT_EQ(failed.find("dir")->asString(), "variants/c1_9e4__kind_a");
  EXPECT_EQ(failed.find("status")->asString(), "failed");
  EXPECT_EQ(failed.find("reason")->asString(), "inverted, element 7");
  EXPECT_EQ(failed.find("wall_time_s")->asNumber(), 0.25);
  EXPECT_EQ(failed.find("parameters")->find("c1")->asNumber(), 9e4) << "a number where the text is one";
  EXPECT_EQ(failed.find("parameters")->find("kind")->asString(), "a");
  EXPECT_TRUE(failed.find("figures")->find("gap_m")->isNull());
  EXPECT_TRUE(variants[0].find("reason")->isNull());
  EXPECT_EQ(variants[0].find("figures")->find("gap_m")->asNumber(), 0.1);
  EXPECT_TRUE(variants[2].find("parameters")->find("c1")->isNull());
}

TEST(SweepTable, CsvHasTheHeaderAndOneRowPerVariantWithEmptyCellsForMissingValues) {
  EXPECT_EQ(makeSweepCsv(makeTable()),
            "variant,status,c1,kind,gap_m,dz_m\n"
            "c1_9e5__kind_a,completed,9e5,a,0.1,0\n"
            "c1_9e4__kind_a,failed,9e4,a,,\n"
            "extra,completed,,,0.125,\n");
}

TEST(SweepTable, StoHasTheNumericParametersAndEveryFigureWithNanForMissingValues) {
  const fs::path out = test::scratchFolder() / "table";
  fs::create_directories(out);
  writeSweepTable(makeTable(), out);
  const auto sto = jawsim::plugin::output::readStoFile(out / "sweep.sto");
  EXPECT_EQ(sto.name, "study");
  EXPECT_EQ(sto.column_labels, (std::vector<std::string>{"c1", "gap_m", "dz_m"})) << "kind is text";
  EXPECT_EQ(sto.times_s, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(sto.rows[0], (std::vector<double>{9e5, 0.1, 0.0}));
  EXPECT_EQ(sto.rows[1][0], 9e4);
  EXPECT_TRUE(std::isnan(sto.rows[1][1]));
  EXPECT_TRUE(std::isnan(sto.rows[2][0]));
  EXPECT_EQ(sto.rows[2][1], 0.125);
  EXPECT_EQ(test::readText(out / "sweep.csv"), makeSweepCsv(makeTable()));
  EXPECT_EQ(test::readText(out / "sweep.json"), makeSweepJson(makeTable()).dump() + "\n");
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << "a temporary file left: " << entry.path();
  }
}

}  // namespace
