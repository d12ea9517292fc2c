// .sto tables and summary.json: the layout OpenSim expects, exact round trips, atomic files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/output/sto_writer.h"

using jawsim::plugin::output::JsonValue;
using jawsim::plugin::output::StoTable;
namespace out = jawsim::plugin::output;

namespace {

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("jawsim_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::vector<std::string> listFolder(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

StoTable makeTable() {
  StoTable table;
  table.name = "reactions";
  table.column_labels = {"bottom_Fz_N", "top_Fz_N"};
  table.appendRow(0.0, {0.0, -0.0});
  table.appendRow(0.1, {1.0 / 3.0, -1e-300});
  table.appendRow(0.2, {std::numeric_limits<double>::max(), 4.21034e7});
  return table;
}

}  // namespace

TEST(StoWriter, WritesTheOpenSimHeader) {
  std::ostringstream os;
  out::writeSto(os, makeTable());
  const std::string text = os.str();
  EXPECT_EQ(text.rfind("reactions\nversion=1\nnRows=3\nnColumns=3\ninDegrees=no\nendheader\n"
                       "time\tbottom_Fz_N\ttop_Fz_N\n0\t0\t-0\n",
                       0),
            0u)
      << text;
}

TEST(StoWriter, RoundTripsEveryBit) {
  const std::filesystem::path folder = freshFolder("sto_round_trip");
  const StoTable table = makeTable();
  out::writeStoFile(folder / "r.sto", table);
  const StoTable back = out::readStoFile(folder / "r.sto");
  EXPECT_EQ(back.name, "reactions");
  EXPECT_EQ(back.column_labels, table.column_labels);
  EXPECT_FALSE(back.in_degrees);
  ASSERT_EQ(back.numRows(), 3);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(back.times_s[r], table.times_s[r]);
    for (std::size_t c = 0; c < 2; ++c) EXPECT_EQ(back.rows[r][c], table.rows[r][c]);  // bitwise
  }
  EXPECT_EQ(back.findColumn("top_Fz_N"), 1);
  EXPECT_EQ(back.findColumn("time"), -1);
  EXPECT_EQ(listFolder(folder), std::vector<std::string>{"r.sto"});  // no temporary left
  std::filesystem::remove_all(folder);
}

TEST(StoWriter, RejectsBadTables) {
  StoTable table = makeTable();
  EXPECT_THROW(table.appendRow(0.3, {1.0}), std::invalid_argument);
  table.column_labels[0] = "with space";
  std::ostringstream os;
  EXPECT_THROW(out::writeSto(os, table), std::invalid_argument);
}

TEST(StoReader, ReportsMalformedFilesWithTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"t\nversion=1\nnRows=1\nnColumns=2\nendheader\ntime\ta\n0\tx\n", "t.sto:7"},
      {"t\nversion=1\nnRows=2\nnColumns=2\nendheader\ntime\ta\n0\t1\n", "nRows=2"},
      {"t\nversion=1\nnRows=1\nnColumns=2\nendheader\ntime\ta\n0\t1\t2\n", "t.sto:7"},
      {"t\nversion=1\nnRows=1\nnColumns=2\n", "endheader"},
      {"t\nendheader\nangle\ta\n", "'time'"},
  };
  for (const auto& [text, needle] : cases) {
    std::istringstream in(text);
    try {
      out::readSto(in, "t.sto");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const jawsim::fem::InputError& error) {
      EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    }
  }
}

TEST(JsonWriter, WritesOrderedEscapedJson) {
  JsonValue summary = JsonValue::object();
  summary.set("problem", "a \"quoted\"\\name\n")
      .set("tets", 48)
      .set("wall_time_s", 0.25)
      .set("converged", true)
      .set("missing", JsonValue())
      .set("nan_is_null", std::nan(""))
      .set("reaction", JsonValue::array({1.0, -2.5, 1e-300}))
      .set("empty", JsonValue::object());
  summary.set("tets", 49);  // replaces in place, keeps the position
  EXPECT_EQ(summary.dump(0),
            R"({"problem":"a \"quoted\"\\name\n","tets":49,"wall_time_s":0.25,"converged":true,)"
            R"("missing":null,"nan_is_null":null,"reaction":[1,-2.5,1e-300],"empty":{}})");
  EXPECT_EQ(JsonValue::object().set("a", JsonValue::array({1})).dump(2), "{\n  \"a\": [\n    1\n  ]\n}");
  EXPECT_EQ(out::escapeJsonString(std::string("\x01", 1)), "\\u0001");
  EXPECT_THROW(JsonValue(1.0).set("x", 1), std::logic_error);
  ASSERT_NE(summary.find("tets"), nullptr);
  EXPECT_EQ(summary.find("tets")->asNumber(), 49);
}

TEST(JsonWriter, WritesFilesAtomically) {
  const std::filesystem::path folder = freshFolder("json_file");
  out::writeJsonFile(folder / "summary.json", JsonValue::object().set("steps", 3));
  std::ifstream in(folder / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\n  \"steps\": 3\n}\n");
  EXPECT_EQ(listFolder(folder), std::vector<std::string>{"summary.json"});
  std::filesystem::remove_all(folder);
}
