#include "jawsim/plugin/output/json_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::output {
namespace {

JsonValue sampleSummary() {
  JsonValue disk = JsonValue::object();
  disk.set("peak_von_mises_pa", 2.5e5).set("tets", 6213).set("name", "disk \"left\"\n\t\\");
  JsonValue disks = JsonValue::object();
  disks.set("left", disk).set("right", JsonValue());
  JsonValue root = JsonValue::object();
  root.set("status", "completed")
      .set("disks", disks)
      .set("flags", JsonValue::array({true, false, JsonValue()}))
      .set("tiny", 1.2345678901234567e-300)
      .set("negative", -0.1)
      .set("nan", std::numeric_limits<double>::quiet_NaN());
  return root;
}

TEST(JsonReader, WhatTheWriterWritesReadsBackIdentically) {
  const JsonValue written = sampleSummary();
  for (int indent : {0, 2}) {
    const JsonValue read = parseJson(written.dump(indent), "summary.json");
    EXPECT_EQ(read.dump(2), written.dump(2)) << "indent " << indent;
  }
  const JsonValue read = parseJson(written.dump(), "summary.json");
  EXPECT_EQ(read.find("disks")->find("left")->find("name")->asString(), "disk \"left\"\n\t\\");
  EXPECT_EQ(read.find("tiny")->asNumber(), 1.2345678901234567e-300);  // shortest round trip
  EXPECT_TRUE(read.find("nan")->isNull());
}

TEST(JsonReader, DottedPathsFollowObjects) {
  const JsonValue root = parseJson(sampleSummary().dump(), "summary.json");
  const JsonValue* peak = findJsonPath(root, "disks.left.peak_von_mises_pa");
  ASSERT_NE(peak, nullptr);
  EXPECT_EQ(peak->asNumber(), 2.5e5);
  EXPECT_EQ(findJsonPath(root, "disks.middle.tets"), nullptr);
  EXPECT_EQ(findJsonPath(root, "status.more"), nullptr);  // a string is not an object
  EXPECT_EQ(findJsonPath(root, "status")->asString(), "completed");
}

TEST(JsonReader, UnicodeEscapesBecomeUtf8) {
  const JsonValue v = parseJson(R"(["\u00e9\u20ac\ud83d\ude00\/"])", "t.json");
  EXPECT_EQ(v.items().at(0).asString(), "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80/");
}

TEST(JsonReader, NumbersFollowTheJsonGrammar) {
  EXPECT_EQ(parseJson("[0, -0.5, 1e3, 2E-2, 12]", "t").items().at(2).asNumber(), 1000.0);
  for (const char* bad : {"01", "1.", ".5", "+1", "1e", "-", "NaN", "Infinity", "1e999"}) {
    EXPECT_THROW(parseJson(bad, "t"), fem::InputError) << bad;
  }
}

TEST(JsonReader, MalformedTextNamesTheFileLineAndColumn) {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": [1, 2,]\n}";
  try {
    parseJson(text, "run/summary.json");
    FAIL() << "no error";
  } catch (const fem::InputError& e) {
    EXPECT_EQ(e.where(), "run/summary.json:3:14");
    EXPECT_NE(std::string(e.what()).find("Fix:"), std::string::npos);
  }
  for (const char* bad : {"", "{", "{\"a\" 1}", "{\"a\":1,}", "[1 2]", "\"open", "{\"a\":1}{}",
                          "{\"a\":1,\"a\":2}", "\"tab\there\"", "\"\\x\"", "\"\\ud800\"", "tru"}) {
    EXPECT_THROW(parseJson(bad, "t"), fem::InputError) << bad;
  }
}

TEST(JsonReader, DeepNestingIsAnErrorNotACrash) {
  EXPECT_THROW(parseJson(std::string(100000, '['), "t"), fem::InputError);
}

TEST(JsonReader, AMissingFileIsAnInputErrorNamingIt) {
  try {
    readJsonFile("/nonexistent/summary.json");
    FAIL() << "no error";
  } catch (const fem::InputError& e) {
    EXPECT_EQ(e.where(), "/nonexistent/summary.json");
  }
}

}  // namespace
}  // namespace jawsim::plugin::output
