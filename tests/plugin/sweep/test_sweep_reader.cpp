// The sweep file reader and the variant expansion: the documented example, the product's order
// and names, explicit variants, the shipped sweeps (scenarios/sweeps/*.xml) with their override values,
// and errors that name file:line <element> and the fix.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/sweep/sweep_reader.h"
#include "jawsim/plugin/sweep/variant_expansion.h"
#include "jawsim/plugin/xml/strict_xml.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

const fs::path kSource = JAWSIM_SOURCE_DIR;

/// A sweep file in the scratch folder, beside a copy-free reference to scenarios/open.xml.
fs::path writeSweep(const std::string& name, const std::string& body) {
  return test::writeText("sweeps/" + name, "<?xml version=\"1.0\"?>\n<sweep version=\"1\" name=\"" +
                                               name.substr(0, name.find('.')) + "\">\n  <scenario file=\"" +
                                               (kSource / "scenarios/open.xml").string() + "\"/>\n" + body +
                                               "</sweep>\n");
}

/// The InputError message of reading `path` ("" when it reads).
std::string readError(const fs::path& path) {
  try {
    readSweep(path);
  } catch (const jawsim::fem::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SweepReader, TheProductRunsTheLastParameterFastestAndNamesVariantsByTheirValues) {
  const fs::path path = writeSweep("product.xml", R"(
  <time duration_s="0.05"/>
  <parameter name="a" values="1 2">
    <set path="robot/jawsim/muscle[@name='lad']" attribute="max_force_N"/>
    <set path="robot/jawsim/muscle[@name='rad']" attribute="max_force_N"/>
  </parameter>
  <parameter name="b" values="x1, x2 x3">
    <set path="robot/link[@name='mandible']/inertial/mass" attribute="value"/>
  </parameter>
  <variant name="base"/>
  <variant name="heavy">
    <override path="robot/link[@name='mandible']/inertial/mass" attribute="value" value="0.4"/>
  </variant>
  <reference variant="a_2__b_x1"/>
  <figure name="gap_m" summary="max_interincisal_gap_m"/>
)");
  const Sweep sweep = readSweep(path);
  EXPECT_EQ(sweep.name, "product");
  EXPECT_EQ(sweep.source_file, fs::absolute(path).lexically_normal());
  EXPECT_EQ(sweep.scenario_file, (kSource / "scenarios/open.xml").lexically_normal());
  EXPECT_EQ(sweep.base_scenario.name, "open");
  ASSERT_TRUE(sweep.duration_s.has_value());
  EXPECT_EQ(*sweep.duration_s, 0.05);
  EXPECT_FALSE(sweep.model_file.has_value());
  ASSERT_TRUE(sweep.reference.has_value());
  EXPECT_EQ(*sweep.reference, "a_2__b_x1");

  const std::vector<Variant> variants = expandVariants(sweep);
  std::vector<std::string> names;
  for (const Variant& v : variants) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"a_1__b_x1", "a_1__b_x2", "a_1__b_x3", "a_2__b_x1", "a_2__b_x2",
                                             "a_2__b_x3", "base", "heavy"}));
  // a_2__b_x3: both muscles get 2, the mandible mass x3, in parameter and target order.
  const Variant& v = variants[5];
  ASSERT_EQ(v.overrides.size(), 3u);
  EXPECT_EQ(v.overrides[0].path, "robot/jawsim/muscle[@name='lad']");
  EXPECT_EQ(v.overrides[0].attribute, "max_force_N");
  EXPECT_EQ(v.overrides[0].value, "2");
  EXPECT_EQ(v.overrides[1].path, "robot/jawsim/muscle[@name='rad']");
  EXPECT_EQ(v.overrides[1].value, "2");
  EXPECT_EQ(v.overrides[2].attribute, "value");
  EXPECT_EQ(v.overrides[2].value, "x3");
  EXPECT_EQ(v.parameter_values, (std::vector<std::optional<std::string>>{"2", "x3"}));
  // Explicit variants: their own overrides, no parameter values.
  EXPECT_TRUE(variants[6].overrides.empty());
  ASSERT_EQ(variants[7].overrides.size(), 1u);
  EXPECT_EQ(variants[7].overrides[0].value, "0.4");
  EXPECT_EQ(variants[7].parameter_values, (std::vector<std::optional<std::string>>{std::nullopt, std::nullopt}));
  EXPECT_EQ(findVariant(variants, "heavy"), 7);
  EXPECT_EQ(findVariant(variants, "light"), -1);
}

TEST(SweepReader, TheDocumentedExampleReadsAndExpandsAsDocsSay) {
  const std::string doc = test::readText(kSource / "docs/sweep-format.md");
  const std::string example = test::extractFencedBlock(doc, "xml sweep-example");
  ASSERT_FALSE(example.empty()) << "no ```xml sweep-example block in docs/sweep-format.md";
  // Its relative paths are those of a file in scenarios/sweeps/.
  const Sweep sweep = parseSweep(example, "sweep-example.xml", kSource / "scenarios/sweeps");
  const std::vector<Variant> variants = expandVariants(sweep);
  ASSERT_EQ(variants.size(), 16u);
  EXPECT_EQ(variants[0].name, "c1_9e4__c2_9");
  EXPECT_EQ(variants[1].name, "c1_9e4__c2_9e1");
  EXPECT_EQ(variants[14].name, "c1_9e6__c2_9e4");
  EXPECT_EQ(variants[15].name, "heavy_jaw");
  EXPECT_EQ(sweep.duration_s, 0.2);
  EXPECT_EQ(sweep.figures.size(), 3u);
}

TEST(SweepReader, TheMaterialStudyExpandsToFifteenRunsOfThePapersValuesOnBothDisks) {
  const Sweep sweep = readSweep(kSource / "scenarios/sweeps/material_sensitivity.xml");
  EXPECT_EQ(sweep.scenario_file, (kSource / "scenarios/open.xml").lexically_normal());
  ASSERT_TRUE(sweep.model_file.has_value());
  EXPECT_EQ(*sweep.model_file, (kSource / "models/parametric_jaw/parametric_jaw.urdf").lexically_normal());
  EXPECT_FALSE(sweep.duration_s.has_value()) << "the paper's study is the whole opening";
  const std::vector<Variant> variants = expandVariants(sweep);
  ASSERT_EQ(variants.size(), 15u);
  const std::vector<double> c1 = {9e4, 9e5, 9e6};                 // one order down and up
  const std::vector<double> c2 = {9, 90, 900, 9000, 90000};       // two orders down and up
  std::set<std::pair<double, double>> seen;
  for (const Variant& v : variants) {
    ASSERT_EQ(v.overrides.size(), 4u) << v.name;
    std::set<std::string> c1_disks, c2_disks;
    double c1_value = 0, c2_value = 0;
    for (const auto& o : v.overrides) {
      const std::optional<double> value = jawsim::plugin::xml::parseFiniteDouble(o.value);
      ASSERT_TRUE(value.has_value()) << o.value;
      const std::string disk = o.path.substr(0, o.path.find("']") + 2);
      EXPECT_EQ(o.path.substr(o.path.size() - 14), "/mooney_rivlin") << o.path;
      if (o.attribute == "c1_pa") {
        c1_disks.insert(disk);
        c1_value = *value;
      } else {
        ASSERT_EQ(o.attribute, "c2_pa");
        c2_disks.insert(disk);
        c2_value = *value;
      }
    }
    const std::set<std::string> both = {"robot/jawsim/disk[@name='disk_left']", "robot/jawsim/disk[@name='disk_right']"};
    EXPECT_EQ(c1_disks, both) << v.name;
    EXPECT_EQ(c2_disks, both) << v.name;
    EXPECT_NE(std::find(c1.begin(), c1.end(), c1_value), c1.end()) << v.name;
    EXPECT_NE(std::find(c2.begin(), c2.end(), c2_value), c2.end()) << v.name;
    seen.insert({c1_value, c2_value});
  }
  EXPECT_EQ(seen.size(), 15u) << "every (C1, C2) pair once";
  EXPECT_EQ(variants[findVariant(variants, "c1_9e4__c2_9e2")].overrides[2].value, "9e2");

  // The reference is the paper's material, which is the model's own.
  ASSERT_TRUE(sweep.reference.has_value());
  EXPECT_EQ(*sweep.reference, "c1_9e5__c2_9e2");
  const std::string model_text = test::readText(*sweep.model_file);
  EXPECT_NE(model_text.find("<mooney_rivlin c1_pa=\"900000\" c2_pa=\"900\""), std::string::npos);

  // The overrides select the model's elements: one variant loaded, both disks' materials changed.
  jawsim::plugin::model::LoadOptions load;
  for (const auto& o : variants[findVariant(variants, "c1_9e4__c2_9e4")].overrides) {
    load.overrides.push_back({o.path, o.attribute, o.value});
  }
  const auto model = jawsim::plugin::model::loadJawModel(*sweep.model_file, load);
  ASSERT_EQ(model->disks.size(), 2u);
  for (const auto& disk : model->disks) {
    EXPECT_EQ(disk.material.c1_pa, 9e4) << disk.name;
    EXPECT_EQ(disk.material.c2_pa, 9e4) << disk.name;
  }

  // The paper's figures: the incisor's largest distance from the reference run, per axis.
  std::set<std::string> columns;
  for (const FigureSpec& figure : sweep.figures) {
    if (figure.statistic == TableStatistic::kMaxAbsDiffToReference) columns.insert(figure.table + ":" + figure.column);
  }
  EXPECT_EQ(columns, (std::set<std::string>{"states.sto:incisor_x_m", "states.sto:incisor_y_m", "states.sto:incisor_z_m"}));
}

TEST(SweepReader, TheMeshConvergenceStudyExpandsToFiveMeshesOnBothDisks) {
  const Sweep sweep = readSweep(kSource / "scenarios/sweeps/mesh_convergence.xml");
  const std::vector<Variant> variants = expandVariants(sweep);
  ASSERT_EQ(variants.size(), 5u);
  const std::vector<std::string> edges = {"1.0", "0.9", "0.8", "0.7", "0.65"};
  for (std::size_t i = 0; i < variants.size(); ++i) {
    EXPECT_EQ(variants[i].name, "max_edge_mm_" + edges[i]);
    ASSERT_EQ(variants[i].overrides.size(), 2u);
    EXPECT_EQ(variants[i].overrides[0].path, "robot/jawsim/disk[@name='disk_left']");
    EXPECT_EQ(variants[i].overrides[1].path, "robot/jawsim/disk[@name='disk_right']");
    for (const auto& o : variants[i].overrides) {
      EXPECT_EQ(o.attribute, "max_edge_length");
      EXPECT_EQ(o.value, edges[i]);
    }
  }
  // max_edge_length is in the model's length_unit, which is mm.
  EXPECT_NE(test::readText(*sweep.model_file).find("<jawsim version=\"1\" length_unit=\"mm\">"), std::string::npos);
  ASSERT_TRUE(sweep.reference.has_value());
  EXPECT_EQ(*sweep.reference, "max_edge_mm_0.65");
  std::set<std::string> paths;
  for (const FigureSpec& figure : sweep.figures) paths.insert(figure.summary_path);
  for (const char* key : {"disks.left.tets", "disks.right.tets", "disks.left.peak_von_mises_pa",
                          "disks.right.peak_von_mises_pa", "wall_time_s"}) {
    EXPECT_EQ(paths.count(key), 1u) << key;
  }
  int map_differences = 0;
  for (const FigureSpec& figure : sweep.figures) {
    if (figure.source_kind != FigureSource::kDiskFieldDifference) continue;
    ++map_differences;
    EXPECT_TRUE(figure.disk == "disk_left" || figure.disk == "disk_right") << figure.disk;
    EXPECT_TRUE(figure.field == "von_mises_pa" || figure.field == "max_principal_pa") << figure.field;
  }
  EXPECT_EQ(map_differences, 4);
}

TEST(SweepReader, TheAnatomicalMeshStudyRemeshesBothDisksAndKeepsTheConvertedMesh) {
  if (!fs::exists(fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw.urdf")) {
    GTEST_SKIP() << "no converted anatomical model (it is built from ../shared/anatomy, which is absent)";
  }
  const Sweep sweep = readSweep(kSource / "scenarios/sweeps/mesh_convergence_fem_jaw.xml");
  const std::vector<Variant> variants = expandVariants(sweep);
  ASSERT_EQ(variants.size(), 5u);
  EXPECT_EQ(variants.back().name, "surface_only");
  EXPECT_TRUE(variants.back().overrides.empty()) << "the converted disks as they are";
  ASSERT_TRUE(sweep.reference.has_value());
  EXPECT_EQ(*sweep.reference, "max_edge_mm_1.2");
  EXPECT_FALSE(sweep.duration_s.has_value()) << "the whole opening";
}

struct BadSweep {
  const char* what;
  std::string body;
  std::string element;  ///< the line's text the error must point at
  std::string message;  ///< a part of the problem or fix
};

TEST(SweepReader, BadSweepFilesAreErrorsNamingTheLineAndTheFix) {
  const std::string set = "<set path=\"robot/jawsim/muscle\" attribute=\"max_force_N\"/>";
  const std::vector<BadSweep> cases = {
      {"unknown element", "  <variant name=\"a\"/>\n  <varient name=\"b\"/>\n", "<varient", "unknown element <varient>"},
      {"no values", "  <parameter name=\"p\" values=\" \">" + set + "</parameter>\n", "<parameter", "lists no values"},
      {"no set", "  <parameter name=\"p\" values=\"1 2\"/>\n", "<parameter", "sets no model attribute"},
      {"a value twice", "  <parameter name=\"p\" values=\"1 2 1\">" + set + "</parameter>\n", "<parameter",
       "lists '1' twice"},
      {"a value unfit for a name", "  <parameter name=\"p\" values=\"1 a/b\">" + set + "</parameter>\n", "<parameter",
       "'a/b'"},
      {"a bad parameter name", "  <parameter name=\"p q\" values=\"1\">" + set + "</parameter>\n", "<parameter",
       "not a parameter name"},
      {"two parameters alike", "  <parameter name=\"p\" values=\"1\">" + set + "</parameter>\n  <parameter name=\"p\" values=\"2\">" + set + "</parameter>\n",
       "<parameter name=\"p\" values=\"2\"", "names another parameter"},
      {"duplicate variant names", "  <variant name=\"a\"/>\n  <variant name=\"b\"/>\n  <variant name=\"a\">\n  </variant>\n",
       "<variant name=\"a\">", "is taken already"},
      {"a variant named like a product variant", "  <parameter name=\"p\" values=\"1\">" + set + "</parameter>\n  <variant name=\"p_1\"/>\n",
       "<variant name=\"p_1\"", "is taken already"},
      {"two references", "  <variant name=\"a\"/>\n  <variant name=\"b\"/>\n  <reference variant=\"a\"/>\n  <reference variant=\"b\"/>\n",
       "<reference variant=\"b\"", "appears more than once"},
      {"a reference to no variant", "  <variant name=\"a\"/>\n  <reference variant=\"z\"/>\n", "<reference",
       "none of the sweep's variants"},
      {"no variants", "  <figure name=\"g\" summary=\"max_interincisal_gap_m\"/>\n", "<sweep", "has no variants"},
      {"a figure with both sources", "  <variant name=\"a\"/>\n  <figure name=\"g\" summary=\"x\" table=\"states.sto\"/>\n",
       "<figure", "names more than one of summary, table and disk"},
      {"a disk figure with a column", "  <variant name=\"a\"/>\n  <reference variant=\"a\"/>\n  <figure name=\"g\" disk=\"disk_left\" field=\"von_mises_pa\" column=\"c\"/>\n",
       "<figure", "a disk figure takes disk and field"},
      {"a field without a disk", "  <variant name=\"a\"/>\n  <figure name=\"g\" table=\"states.sto\" column=\"c\" statistic=\"max\" field=\"f\"/>\n",
       "<figure", "is given without disk"},
      {"a disk figure without a reference", "  <variant name=\"a\"/>\n  <figure name=\"g\" disk=\"disk_left\" field=\"von_mises_pa\"/>\n",
       "<figure", "a disk figure compares with the reference variant"},
      {"an unknown statistic", "  <variant name=\"a\"/>\n  <figure name=\"g\" table=\"states.sto\" column=\"c\" statistic=\"mean\"/>\n",
       "<figure", "use one of: final, max, min"},
      {"a table that is no run table", "  <variant name=\"a\"/>\n  <figure name=\"g\" table=\"../x.sto\" column=\"c\" statistic=\"max\"/>\n",
       "<figure", "not a .sto table"},
      {"a comparison without a reference",
       "  <variant name=\"a\"/>\n  <figure name=\"g\" table=\"states.sto\" column=\"c\" statistic=\"max_abs_diff_to_reference\"/>\n",
       "<figure", "has no <reference>"},
      {"a figure named like a parameter", "  <parameter name=\"p\" values=\"1\">" + set + "</parameter>\n  <figure name=\"p\" summary=\"x\"/>\n",
       "<figure", "names a parameter or figure already"},
      {"a duration shorter than a step", "  <time duration_s=\"0.0001\"/>\n  <variant name=\"a\"/>\n", "<time",
       "shorter than the base scenario's step_s"},
      {"a missing model", "  <model file=\"no_such_model.urdf\"/>\n  <variant name=\"a\"/>\n", "<model", "there is no file"},
  };
  for (const BadSweep& c : cases) {
    const fs::path path = writeSweep("bad.xml", c.body);
    const std::string text = test::readText(path);
    const std::string message = readError(path);
    ASSERT_FALSE(message.empty()) << c.what << ": no error";
    test::expectContains(message, {test::at(path.string(), text, c.element), c.message, "Fix: "});
  }
}

TEST(SweepReader, AMissingOrBadBaseScenarioIsNamedWithTheSweepsLine) {
  const fs::path missing = test::writeText(
      "sweeps/missing.xml", "<sweep version=\"1\" name=\"m\">\n  <scenario file=\"nowhere/open.xml\"/>\n  <variant name=\"a\"/>\n</sweep>\n");
  test::expectContains(readError(missing), {missing.string() + ":2 <scenario>", "there is no file", "Fix: "});

  const fs::path scenario = test::writeText("sweeps/bad_scenario.xml",
                                            "<scenario version=\"1\" name=\"s\">\n  <model file=\"m.urdf\"/>\n"
                                            "  <time duration_s=\"-1\" step_s=\"0.001\"/>\n</scenario>\n");
  const fs::path sweep = test::writeText(
      "sweeps/uses_bad.xml", "<sweep version=\"1\" name=\"u\">\n  <variant name=\"a\"/>\n  <scenario file=\"bad_scenario.xml\"/>\n</sweep>\n");
  test::expectContains(readError(sweep), {scenario.string() + ":3 <time>", "the base scenario of " + sweep.string() + ":3 <scenario>",
                                          "Fix: "});
}

}  // namespace
