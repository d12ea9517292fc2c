// The YAML subset reader: each construct on small strings, the errors (file, line, key), and
// the real fem_jaw model.yaml (skipped without the shared data).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/convert/yaml_subset.h"

namespace jawsim::plugin::convert {
namespace {

using fem::InputError;

/// The message of the InputError that `f` throws (fails the test when it throws none).
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

TEST(YamlSubset, BlockMappingsScalarsAndComments) {
  const YamlNode doc = parseYaml(
      "# a comment\n"
      "name: jaw   # trailing comment\n"
      "mass_kg: 0.2\n"
      "count: -12\n"
      "dynamic: true\n"
      "origin: null\n"
      "empty:\n"
      "note: \"a # inside quotes: kept\"\n"
      "single: 'it''s'\n"
      "plain: Peck (2000), Arch. Oral Biol.\n"
      "nested:\n"
      "  inner:\n"
      "    value: 1.5e-3\n"
      "  other: x\n",
      "test.yaml");
  ASSERT_TRUE(doc.isMapping());
  EXPECT_EQ(doc.size(), 10u);
  EXPECT_EQ(doc.at("name").asString(), "jaw");
  EXPECT_DOUBLE_EQ(doc.at("mass_kg").asDouble(), 0.2);
  EXPECT_EQ(doc.at("count").asInt(), -12);
  EXPECT_TRUE(doc.at("dynamic").asBool());
  EXPECT_TRUE(doc.at("origin").isNull());
  EXPECT_TRUE(doc.at("empty").isNull());
  EXPECT_EQ(doc.at("note").asString(), "a # inside quotes: kept");
  EXPECT_TRUE(doc.at("note").isQuoted());
  EXPECT_EQ(doc.at("single").asString(), "it's");
  EXPECT_EQ(doc.at("plain").asString(), "Peck (2000), Arch. Oral Biol.");
  EXPECT_DOUBLE_EQ(doc.at("nested").at("inner").at("value").asDouble(), 1.5e-3);
  EXPECT_EQ(doc.at("nested").at("other").asString(), "x");
  EXPECT_EQ(doc.at("nested").at("inner").at("value").getLine(), 13);
  EXPECT_EQ(doc.at("nested").at("inner").at("value").getPath(), "nested.inner.value");
  EXPECT_EQ(doc.getEntries()[1].first, "mass_kg");  // file order is kept
}

TEST(YamlSubset, BlockSequencesOfMappingsAndScalars) {
  const YamlNode doc = parseYaml(
      "list:\n"
      "  - name: rat\n"
      "    fmax_N: 158.0\n"
      "    points: [[1, 2, 3], [4, 5, 6]]\n"
      "  # a comment between items\n"
      "  - name: lat\n"
      "    fmax_N: 95.6\n"
      "  - plain item\n"
      "  - \"quoted item\"\n"
      "  -\n"
      "    late: 1\n"
      "same_indent:\n"
      "- a\n"
      "- b\n"
      "rows:\n"
      "  - [0.5, 1]\n"
      "  - - nested\n"
      "    - seq\n",
      "test.yaml");
  const YamlNode& list = doc.at("list");
  ASSERT_EQ(list.size(), 5u);
  EXPECT_EQ(list.item(0).at("name").asString(), "rat");
  EXPECT_DOUBLE_EQ(list.item(1).at("fmax_N").asDouble(), 95.6);
  EXPECT_EQ(list.item(0).at("points").item(1).asVector3(), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(list.item(2).asString(), "plain item");
  EXPECT_EQ(list.item(3).asString(), "quoted item");
  EXPECT_EQ(list.item(4).at("late").asInt(), 1);
  EXPECT_EQ(list.findItemWith("name", "lat").at("fmax_N").getPath(), "list[1].fmax_N");
  EXPECT_EQ(doc.at("same_indent").asStrings(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(doc.at("rows").item(0).asDoubles(), (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(doc.at("rows").item(1).asStrings(), (std::vector<std::string>{"nested", "seq"}));
}

TEST(YamlSubset, FlowCollections) {
  const YamlNode doc = parseYaml(
      "point: {name: BiteICP, pCA: [-2.26103, -44.0217, 6.87158], normal: [0.0, 0.0, -1.0], note: \"a, b}\"}\n"
      "matrix: [[1, 0, 0], [0, 1, 0],\n"
      "         [0, 0, 1]]   # spread over two lines\n"
      "words: [mandible.obj (missing), disc_right surface, 'x, y']\n"
      "empty: []\n"
      "empty_map: {}\n"
      "nulls: {a: , b: null}\n",
      "test.yaml");
  const YamlNode& point = doc.at("point");
  EXPECT_EQ(point.at("name").asString(), "BiteICP");
  EXPECT_EQ(point.at("pCA").asVector3(), Eigen::Vector3d(-2.26103, -44.0217, 6.87158));
  EXPECT_EQ(point.at("note").asString(), "a, b}");
  EXPECT_EQ(doc.at("matrix").asMatrix3(), Eigen::Matrix3d::Identity());
  EXPECT_EQ(doc.at("words").asStrings(),
            (std::vector<std::string>{"mandible.obj (missing)", "disc_right surface", "x, y"}));
  EXPECT_EQ(doc.at("empty").size(), 0u);
  EXPECT_EQ(doc.at("empty_map").size(), 0u);
  EXPECT_TRUE(doc.at("nulls").at("a").isNull());
  EXPECT_TRUE(doc.at("nulls").at("b").isNull());
  EXPECT_EQ(doc.at("matrix").item(2).item(2).getPath(), "matrix[2][2]");
}

TEST(YamlSubset, BlockScalarsAreKeptAsText) {
  const YamlNode doc = parseYaml(
      "formula: |\n"
      "  l = length   # not a comment here\n"
      "\n"
      "    indented: more\n"
      "next: 1\n",
      "test.yaml");
  EXPECT_EQ(doc.at("formula").asString(), "l = length   # not a comment here\n\n  indented: more\n");
  EXPECT_EQ(doc.at("next").asInt(), 1);
}

TEST(YamlSubset, TypeMismatchesNameFileLineAndKey) {
  const YamlNode doc = parseYaml("a:\n  b: text\n  c: \"1.5\"\n  d: [1, x, 3]\n  e: 1.5\n", "dir/model.yaml");
  std::string message = errorOf([&] { doc.at("a").at("b").asDouble(); });
  EXPECT_NE(message.find("dir/model.yaml:2 (a.b)"), std::string::npos) << message;
  EXPECT_NE(message.find("'text'"), std::string::npos) << message;
  message = errorOf([&] { doc.at("a").at("c").asDouble(); });  // quoted: a string, not a number
  EXPECT_NE(message.find("dir/model.yaml:3 (a.c)"), std::string::npos) << message;
  message = errorOf([&] { doc.at("a").at("d").asVector3(); });
  EXPECT_NE(message.find("(a.d[1])"), std::string::npos) << message;
  message = errorOf([&] { doc.at("a").at("missing"); });
  EXPECT_NE(message.find("missing key 'a.missing'"), std::string::npos) << message;
  EXPECT_NE(message.find("dir/model.yaml:2"), std::string::npos) << message;
  EXPECT_NE(errorOf([&] { doc.at("a").at("e").asInt(); }).find("whole number"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.at("a").at("e").asBool(); }).find("true or false"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.at("a").item(0); }).find("a sequence"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.at("a").at("e").asMatrix3(); }).find("3 rows"), std::string::npos);
  // Hex, infinities and NaN are not decimal numbers.
  for (const char* text : {"0x10", "inf", "nan", "1e999", "1.2.3", "-"}) {
    const YamlNode value = parseYaml(std::string("v: ") + text + "\n", "t.yaml");
    EXPECT_THROW(value.at("v").asDouble(), InputError) << text;
  }
}

TEST(YamlSubset, SyntaxErrorsNameTheLine) {
  EXPECT_NE(errorOf([] { parseYaml("a: 1\na: 2\n", "t.yaml"); }).find("t.yaml:2"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: [1, 2\nb: 3\n", "t.yaml"); }).find("t.yaml:1"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: \"open\nb: 3\n", "t.yaml"); }).find("unterminated"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a:\n\tb: 1\n", "t.yaml"); }).find("tab"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: 1\n  b: 2\n", "t.yaml"); }).find("t.yaml:2"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: &anchor 1\n", "t.yaml"); }).find("not supported"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("---\na: 1\n", "t.yaml"); }).find("not supported"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: {b 1}\n", "t.yaml"); }).find("t.yaml:1"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("  a: 1\nb: 2\n", "t.yaml"); }).find("t.yaml:2"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYaml("a: [1] x\n", "t.yaml"); }).find("unexpected text"), std::string::npos);
  EXPECT_TRUE(parseYaml("", "t.yaml").isNull());
  EXPECT_TRUE(parseYaml("# only a comment\n\n", "t.yaml").isNull());
  EXPECT_NE(errorOf([] { readYamlFile("/nonexistent/model.yaml"); }).find("/nonexistent/model.yaml"),
            std::string::npos);
}

TEST(YamlSubset, ReadsTheFemJawModelYaml) {
  const std::filesystem::path path = std::filesystem::path(JAWSIM_SHARED_DIR) / "anatomy/fem_jaw/model.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const YamlNode doc = readYamlFile(path);
  EXPECT_EQ(doc.at("schema").asString(), "fem_jaw_model/1");
  EXPECT_EQ(doc.at("load_transforms").at("amira_rotation").at("matrix_row_major").asMatrix3()(1, 2), 0.161392094);
  const YamlNode& muscles = doc.at("muscles").at("list");
  ASSERT_EQ(muscles.size(), 24u);
  EXPECT_EQ(muscles.item(0).at("name").asString(), "rat");
  EXPECT_DOUBLE_EQ(muscles.item(0).at("lopt").asDouble(), 71.4578);
  EXPECT_EQ(muscles.item(23).at("name").asString(), "lgh");
  EXPECT_EQ(muscles.findItemWith("name", "rsp").at("fmax_N").asDouble(), 28.671429);
  EXPECT_EQ(doc.at("bodies").findItemWith("name", "jaw").at("superseded_explicit_inertia")
                .at("inertia_kg_mm2_after_Rz(-90)").at("Jyy").asDouble(),
            92.19);
  EXPECT_EQ(doc.at("constraints").at("bite_planes").at("planes").size(), 5u);
  EXPECT_EQ(doc.at("exciters").at("groups").at("hopen").asStrings(),
            (std::vector<std::string>{"s+ad", "s+my", "s+gh"}));
  EXPECT_EQ(doc.at("ligaments").at("list").item(0).at("node_indices").size(), 20u);
  EXPECT_TRUE(doc.at("bodies").findItemWith("name", "skull").at("mass_kg").isNull());
  EXPECT_FALSE(doc.at("constraints").at("bite_planes").at("enabled_by_default").asBool());
  EXPECT_NE(doc.at("muscles").at("force_formula").asString().find("fa = 0.5*(1 + cos(2*pi*ln))"), std::string::npos);
  EXPECT_EQ(doc.at("unresolved").size(), 4u);
  EXPECT_EQ(doc.at("constraints").at("condylar_constraints").at("curvilinear_tmj").at("left_path_world").size(), 21u);
}

}  // namespace
}  // namespace jawsim::plugin::convert
