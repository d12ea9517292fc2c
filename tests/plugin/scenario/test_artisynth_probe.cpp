// ArtiSynth NumericInputProbe activation files: header, knots, time mapping, errors, and the
// lineage's own input_activation.txt.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/scenario/artisynth_probe.h"
#include "jawsim/plugin/scenario/knot_curve.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace sc = jawsim::plugin::scenario;
using jawsim::fem::InputError;

namespace {

void expectProbeError(const std::string& text, int line, const std::string& needle) {
  try {
    sc::parseArtisynthProbe(text, "probe.txt");
    FAIL() << "no InputError; expected one containing '" << needle << "'";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("probe.txt:" + std::to_string(line)), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_FALSE(error.fix().empty()) << message;
  }
}

}  // namespace

TEST(ArtisynthProbe, ParsesTheLineageFormat) {
  const sc::ArtisynthProbe probe =
      sc::parseArtisynthProbe("0.0 1.0 1.0\nCubicStep 7 explicit\n0.0 0\n0.5 1\n", "probe.txt");
  EXPECT_EQ(probe.start_time_s, 0.0);
  EXPECT_EQ(probe.stop_time_s, 1.0);
  EXPECT_EQ(probe.time_scale, 1.0);
  EXPECT_EQ(probe.interpolation, sc::Interpolation::kSmoothStep);
  EXPECT_EQ(probe.declared_vector_size, 7);
  ASSERT_EQ(probe.knots.size(), 2u);
  EXPECT_EQ(probe.knots[1].time_s, 0.5);
  EXPECT_EQ(probe.knots[1].value, 1.0);

  const sc::KnotCurve curve(sc::makeExcitationFromProbe(probe, "openers", "probe.txt"));
  EXPECT_DOUBLE_EQ(curve.calcValue(0.125), 0.15625);  // smooth step at s = 1/4
  EXPECT_DOUBLE_EQ(curve.calcValue(0.25), 0.5);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.9), 1.0);
}

TEST(ArtisynthProbe, MapsProbeTimeAndHoldsFromStopTime) {
  // t = 0.2 + 2τ: knots at t = 0.2 and 1.2; the probe stops at t = 0.7 (τ = 0.25, value 0.5).
  const sc::ArtisynthProbe probe = sc::parseArtisynthProbe(
      "# comment line\n0.2 0.7 2   # start stop scale\nLinear 1 explicit\n0 0  0.5 1\n",
      "probe.txt");
  const sc::ExcitationSpec spec = sc::makeExcitationFromProbe(probe, "rad", "probe.txt");
  EXPECT_EQ(spec.target, "rad");
  EXPECT_EQ(spec.interpolation, sc::Interpolation::kLinear);
  ASSERT_EQ(spec.knots.size(), 2u);
  EXPECT_DOUBLE_EQ(spec.knots[0].time_s, 0.2);
  EXPECT_DOUBLE_EQ(spec.knots[1].time_s, 1.2);
  EXPECT_EQ(spec.hold_from_s, 0.7);
  const sc::KnotCurve curve(spec);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.1), 0.0);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.45), 0.25);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.7), 0.5);
  EXPECT_DOUBLE_EQ(curve.calcValue(1.0), 0.5);  // frozen after stopTime
}

TEST(ArtisynthProbe, TimeStepModeSpacesValuesEvenly) {
  const sc::ArtisynthProbe probe =
      sc::parseArtisynthProbe("0 1 1\nLinear 1 0.25\n0\n0.5\n1\n", "probe.txt");
  ASSERT_EQ(probe.knots.size(), 3u);
  EXPECT_EQ(probe.knots[1].time_s, 0.25);
  EXPECT_EQ(probe.knots[2].time_s, 0.5);
  EXPECT_EQ(probe.knots[2].value, 1.0);
}

TEST(ArtisynthProbe, BadInputsNameTheLineAndFix) {
  expectProbeError("", 1, "startTime");
  expectProbeError("0 1\n", 1, "timeScale");
  expectProbeError("0 one 1\n", 1, "'one'");
  expectProbeError("1 0 1\nLinear 1 explicit\n0 0\n", 1, "before startTime");
  expectProbeError("0 1 0\nLinear 1 explicit\n0 0\n", 1, "timeScale is 0");
  expectProbeError("0 1 1\nCubic 1 explicit\n0 0\n", 2, "'Cubic' is not supported");
  expectProbeError("0 1 1\nLinear x explicit\n0 0\n", 2, "vector size");
  expectProbeError("0 1 1\nLinear 1 implicit\n0 0\n", 2, "'implicit'");
  expectProbeError("0 1 1\nLinear 1 explicit\n", 2, "no knots");
  expectProbeError("0 1 1\nLinear 1 explicit\n0 0\n0.5\n", 4, "no value");
  expectProbeError("0 1 1\nLinear 1 explicit\n0 0\n0.5 1\n0.5 0\n", 5, "strictly increasing");
  expectProbeError("0 1 1\nLinear 1 explicit\n0 0\n0.5 1.5\n", 4, "outside [0, 1]");
}

TEST(ArtisynthProbe, ReadsTheSharedActivationFile) {
  const std::filesystem::path path =
      std::filesystem::path(JAWSIM_SHARED_DIR) / "anatomy/fem_jaw/input_activation.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const sc::ArtisynthProbe probe =
      sc::parseArtisynthProbe(jawsim::plugin::xml::readTextFile(path), path.string());
  // The README documents: 0.0 1.0 1.0 / CubicStep 7 explicit / (0, 0) and (0.5, 1).
  EXPECT_EQ(probe.start_time_s, 0.0);
  EXPECT_EQ(probe.stop_time_s, 1.0);
  EXPECT_EQ(probe.time_scale, 1.0);
  EXPECT_EQ(probe.interpolation, sc::Interpolation::kSmoothStep);
  ASSERT_EQ(probe.knots.size(), 2u);
  EXPECT_EQ(probe.knots[0].time_s, 0.0);
  EXPECT_EQ(probe.knots[0].value, 0.0);
  EXPECT_EQ(probe.knots[1].time_s, 0.5);
  EXPECT_EQ(probe.knots[1].value, 1.0);
}
