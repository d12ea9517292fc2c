// Reading scenario files: every element parses into the Scenario (SI), the documented example
// parses, controls tables round-trip through the .sto writer, and every bad input is an
// InputError naming the file, the line and the fix.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/scenario/excitation_schedule.h"
#include "jawsim/plugin/scenario/knot_curve.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace sc = jawsim::plugin::scenario;
namespace fs = std::filesystem;
using jawsim::fem::InputError;
using jawsim::plugin::output::StoTable;

namespace {

const char* kDisplayName = "scenario_under_test.xml";
constexpr double kPi = 3.14159265358979323846;

/// A fresh folder per test, removed at the end.
class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("jawsim_scenario_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  sc::Scenario parse(const std::string& text) const {
    return sc::parseScenario(text, kDisplayName, dir_);
  }
  /// Expects an InputError naming `where` (e.g. "file:4") containing `needle`, with a fix.
  void expectError(const std::string& text, const std::string& where,
                   const std::string& needle) const {
    try {
      parse(text);
      ADD_FAILURE() << "no InputError; expected one containing '" << needle << "'";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(where), std::string::npos) << message;
      EXPECT_NE(message.find(needle), std::string::npos) << message;
      EXPECT_FALSE(error.fix().empty()) << message;
    }
  }
  /// The minimal scenario with `extra` on line 4.
  static std::string minimal(const std::string& extra,
                             const std::string& time = R"(<time duration_s="1" step_s="0.01"/>)") {
    return "<scenario version=\"1\" name=\"unit\">\n"
           "  <model file=\"model.urdf\"/>\n"
           "  " + time + "\n"
           "  " + extra + "\n"
           "</scenario>\n";
  }
  /// An error in `extra` on line 4 of the minimal scenario.
  void expectLine4Error(const std::string& extra, const std::string& needle) const {
    expectError(minimal(extra), std::string(kDisplayName) + ":4", needle);
  }

  fs::path dir_;
};

StoTable makeControls() {
  StoTable table;
  table.name = "controls";
  table.column_labels = {"openers", "/forceset/rat", "rad.excitation"};
  table.appendRow(0.0, {0.0, 0.1, 1.0});
  table.appendRow(0.1, {0.3, 0.2, 0.5});
  table.appendRow(0.25, {0.9, 0.0, 0.1});
  return table;
}

}  // namespace

TEST_F(ScenarioFiles, MinimalScenarioHasTheDocumentedDefaults) {
  const sc::Scenario scenario = parse(minimal(""));
  EXPECT_EQ(scenario.version, 1);
  EXPECT_EQ(scenario.name, "unit");
  EXPECT_EQ(scenario.source_file, fs::path(kDisplayName));
  EXPECT_EQ(scenario.model_file, fs::absolute(dir_ / "model.urdf").lexically_normal());
  EXPECT_TRUE(scenario.model_file.is_absolute());
  EXPECT_EQ(scenario.duration_s, 1.0);
  EXPECT_EQ(scenario.step_s, 0.01);
  EXPECT_EQ(scenario.integrator.type, sc::IntegratorType::kBackwardEuler);
  EXPECT_EQ(scenario.integrator.accuracy, 1e-4);
  EXPECT_TRUE(scenario.integrator.lag_disk_tangent);
  EXPECT_TRUE(scenario.gravity_enabled);
  EXPECT_FALSE(scenario.initial_pose.settle);
  EXPECT_EQ(scenario.initial_pose.settle_time_s, 0.0);
  EXPECT_FALSE(scenario.initial_pose.mandible_offset.has_value());
  EXPECT_TRUE(scenario.excitations.empty());
  EXPECT_TRUE(scenario.overrides.empty());
  EXPECT_TRUE(scenario.body_offsets.empty());
  EXPECT_EQ(scenario.outputs.sampling_hz, 100.0);
  EXPECT_TRUE(scenario.outputs.states && scenario.outputs.muscles &&
              scenario.outputs.ligaments && scenario.outputs.contact);
  EXPECT_TRUE(scenario.description.empty());
}

TEST_F(ScenarioFiles, ReadsEveryElement) {
  write("activation.txt", "0.0 1.0 1.0\nCubicStep 7 explicit\n0.0 0\n0.5 1\n");
  fs::create_directories(dir_ / "inputs");
  jawsim::plugin::output::writeStoFile(dir_ / "inputs" / "controls.sto", makeControls());
  const fs::path path = write("full.xml", R"(<?xml version="1.0"?>
<scenario version="1" name="full">
  <description>
    Every element.
  </description>
  <model file="../models/jaw.urdf"/>
  <override path="robot/jawsim/muscle[@name='rat']" attribute="max_force_N" value="100"/>
  <override path="robot/jawsim" attribute="length_unit" value=""/>
  <body_offset body="hyoid" translation="0 7 -7" length_unit="mm"/>
  <body_offset body="tongue" translation="0.001 0 0"/>
  <time duration_s="0.5" step_s="0.002"/>
  <integrator type="cpodes" accuracy="1e-3" disk_tangent="exact"/>
  <gravity enabled="false"/>
  <initial_pose settle="true" settle_time_s="0.25">
    <mandible_offset translation="1 -2 3" length_unit="mm" axis="0 0 2" angle_deg="90"
                     center="10 0 0"/>
  </initial_pose>
  <excitations>
    <excitation target="openers" interpolation="smooth-step">0 0; 0.5 1</excitation>
    <excitation target="closers">
      0.1 0.2
      0.3 0.4;
    </excitation>
    <controls file="inputs/controls.sto"/>
    <excitation target="lad" probe_file="activation.txt"/>
  </excitations>
  <outputs sampling_hz="250" states="true" muscles="false" ligaments="0" contact="1"/>
</scenario>
)");
  const sc::Scenario scenario = sc::readScenario(path);
  EXPECT_EQ(scenario.name, "full");
  EXPECT_EQ(scenario.description, "Every element.");
  EXPECT_EQ(scenario.source_file, path);
  EXPECT_EQ(scenario.model_file,
            fs::absolute(dir_.parent_path() / "models" / "jaw.urdf").lexically_normal());

  ASSERT_EQ(scenario.overrides.size(), 2u);
  EXPECT_EQ(scenario.overrides[0].path, "robot/jawsim/muscle[@name='rat']");
  EXPECT_EQ(scenario.overrides[0].attribute, "max_force_N");
  EXPECT_EQ(scenario.overrides[0].value, "100");
  EXPECT_EQ(scenario.overrides[1].value, "");

  ASSERT_EQ(scenario.body_offsets.size(), 2u);
  EXPECT_EQ(scenario.body_offsets[0].body, "hyoid");
  EXPECT_TRUE(scenario.body_offsets[0].translation_P_m.isApprox(Eigen::Vector3d(0, 7e-3, -7e-3)));
  EXPECT_EQ(scenario.body_offsets[1].translation_P_m, Eigen::Vector3d(0.001, 0, 0));
  EXPECT_NE(scenario.body_offsets[0].source.find("full.xml:9 <body_offset>"), std::string::npos);

  EXPECT_EQ(scenario.duration_s, 0.5);
  EXPECT_EQ(scenario.step_s, 0.002);
  EXPECT_EQ(scenario.integrator.type, sc::IntegratorType::kCPodes);
  EXPECT_EQ(scenario.integrator.accuracy, 1e-3);
  EXPECT_FALSE(scenario.integrator.lag_disk_tangent);
  EXPECT_FALSE(scenario.gravity_enabled);

  EXPECT_TRUE(scenario.initial_pose.settle);
  EXPECT_EQ(scenario.initial_pose.settle_time_s, 0.25);
  ASSERT_TRUE(scenario.initial_pose.mandible_offset.has_value());
  const sc::MandibleOffset& offset = *scenario.initial_pose.mandible_offset;
  EXPECT_TRUE(offset.translation_G_m.isApprox(Eigen::Vector3d(1e-3, -2e-3, 3e-3)));
  EXPECT_EQ(offset.rotation_axis_G, Eigen::Vector3d(0, 0, 1));  // normalised
  EXPECT_DOUBLE_EQ(offset.rotation_angle_rad, kPi / 2);
  ASSERT_TRUE(offset.rotation_center_G_m.has_value());
  EXPECT_TRUE(offset.rotation_center_G_m->isApprox(Eigen::Vector3d(0.01, 0, 0)));

  // File order: openers, closers, the three controls columns, the probe.
  ASSERT_EQ(scenario.excitations.size(), 6u);
  const sc::ExcitationSpec& openers = scenario.excitations[0];
  EXPECT_EQ(openers.target, "openers");
  EXPECT_EQ(openers.interpolation, sc::Interpolation::kSmoothStep);
  ASSERT_EQ(openers.knots.size(), 2u);
  EXPECT_EQ(openers.knots[1].time_s, 0.5);
  EXPECT_EQ(openers.knots[1].value, 1.0);
  EXPECT_NE(openers.source.find("full.xml:19 <excitation>"), std::string::npos) << openers.source;
  const sc::ExcitationSpec& closers = scenario.excitations[1];
  EXPECT_EQ(closers.interpolation, sc::Interpolation::kLinear);
  ASSERT_EQ(closers.knots.size(), 2u);
  EXPECT_EQ(closers.knots[0].time_s, 0.1);
  EXPECT_EQ(closers.knots[1].value, 0.4);
  EXPECT_EQ(scenario.excitations[2].target, "openers");
  EXPECT_EQ(scenario.excitations[3].target, "rat");
  EXPECT_EQ(scenario.excitations[4].target, "rad");
  const sc::ExcitationSpec& probe = scenario.excitations[5];
  EXPECT_EQ(probe.target, "lad");
  EXPECT_EQ(probe.interpolation, sc::Interpolation::kSmoothStep);
  EXPECT_EQ(probe.hold_from_s, 1.0);
  ASSERT_EQ(probe.knots.size(), 2u);

  EXPECT_EQ(scenario.outputs.sampling_hz, 250.0);
  EXPECT_TRUE(scenario.outputs.states);
  EXPECT_FALSE(scenario.outputs.muscles);
  EXPECT_FALSE(scenario.outputs.ligaments);
  EXPECT_TRUE(scenario.outputs.contact);
}

TEST_F(ScenarioFiles, ControlsTableRoundTripsThroughTheStoWriter) {
  const StoTable table = makeControls();
  jawsim::plugin::output::writeStoFile(dir_ / "controls.sto", table);
  const sc::Scenario scenario =
      parse(minimal(R"(<excitations><controls file="controls.sto"/></excitations>)"));
  ASSERT_EQ(scenario.excitations.size(), 3u);
  const char* targets[] = {"openers", "rat", "rad"};
  for (std::size_t column = 0; column < 3; ++column) {
    const sc::ExcitationSpec& spec = scenario.excitations[column];
    EXPECT_EQ(spec.target, targets[column]);
    EXPECT_EQ(spec.interpolation, sc::Interpolation::kLinear);
    EXPECT_NE(spec.source.find("column '" + table.column_labels[column] + "'"), std::string::npos);
    ASSERT_EQ(spec.knots.size(), 3u);
    for (std::size_t row = 0; row < 3; ++row) {
      EXPECT_EQ(spec.knots[row].time_s, table.times_s[row]);  // bit-exact round trip
      EXPECT_EQ(spec.knots[row].value, table.rows[row][column]);
    }
  }
  // Driven through a schedule: rat and rad are muscles 0 and 1, openers = {1, 2}.
  const sc::TargetResolver resolve = [](const std::string& name) -> std::vector<int> {
    const std::map<std::string, std::vector<int>> names = {
        {"rat", {0}}, {"rad", {1}}, {"openers", {1, 2}}};
    return names.at(name);
  };
  const sc::ExcitationSchedule schedule(scenario.excitations, 3, resolve);
  std::vector<double> u;
  schedule.calcExcitations(0.05, &u);  // halfway through the first interval
  EXPECT_NEAR(u[0], 0.15, 1e-15);
  EXPECT_NEAR(u[1], 0.15 + 0.75, 1e-15);  // openers + rad
  EXPECT_NEAR(u[2], 0.15, 1e-15);
  schedule.calcExcitations(0.175, &u);  // halfway through the second
  EXPECT_NEAR(u[0], 0.1, 1e-15);
  EXPECT_NEAR(u[1], 0.9, 1e-15);  // 0.6 + 0.3
  EXPECT_NEAR(u[2], 0.6, 1e-15);
  schedule.calcExcitations(9.0, &u);  // after the last row: held
  EXPECT_DOUBLE_EQ(u[1], 1.0);
  EXPECT_EQ(schedule.getBreakTimes(), std::vector<double>({0.0, 0.1, 0.25}));
}

TEST_F(ScenarioFiles, TheDocumentedExampleParses) {
  const fs::path doc = fs::path(JAWSIM_SOURCE_DIR) / "docs" / "scenario-format.md";
  const std::string text = jawsim::plugin::xml::readTextFile(doc);
  const std::string fence = "```xml scenario-example\n";
  const std::size_t begin = text.find(fence);
  ASSERT_NE(begin, std::string::npos) << "no ```xml scenario-example block in " << doc;
  const std::size_t end = text.find("\n```", begin + fence.size());
  ASSERT_NE(end, std::string::npos);
  const std::string example = text.substr(begin + fence.size(), end - begin - fence.size());
  const sc::Scenario scenario = sc::parseScenario(example, doc.string(), doc.parent_path());
  EXPECT_EQ(scenario.name, "open_close");
  EXPECT_EQ(scenario.model_file,
            fs::absolute(fs::path(JAWSIM_SOURCE_DIR) / "models/fem_jaw/fem_jaw.urdf")
                .lexically_normal());
  EXPECT_EQ(scenario.integrator.type, sc::IntegratorType::kBackwardEuler);
  EXPECT_EQ(scenario.excitations.size(), 3u);
  EXPECT_EQ(scenario.outputs.sampling_hz, 200.0);
  EXPECT_FALSE(scenario.outputs.contact);
  ASSERT_EQ(scenario.body_offsets.size(), 1u);
  // The smooth-step opening reaches half at t = 0.25 s.
  EXPECT_DOUBLE_EQ(sc::KnotCurve(scenario.excitations[0]).calcValue(0.25), 0.5);
}

TEST_F(ScenarioFiles, UnreadableFileAndSyntaxErrors) {
  try {
    sc::readScenario(dir_ / "absent.xml");
    ADD_FAILURE() << "no InputError for a missing file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("absent.xml"), std::string::npos) << error.what();
  }
  expectError("<scenario version=\"1\" name=\"x\">\n  <time duration_s=\"1\" step_s=\"0.1\">\n"
              "</scenario>\n",
              std::string(kDisplayName) + ":", "XML syntax error");
  expectError("<experiment/>", std::string(kDisplayName) + ":1", "expected <scenario>");
}

TEST_F(ScenarioFiles, StructureErrors) {
  expectLine4Error("<plot/>", "unknown element <plot>");
  expectLine4Error(R"(<gravity enabled="true" g="9.81"/>)", "unknown attribute 'g'");
  expectLine4Error(R"(<gravity/>)", "'enabled' is missing");
  expectLine4Error(R"(<gravity enabled="yes"/>)", "not a boolean");
  expectLine4Error(R"(<integrator type="euler"/>)", "use one of: rk-merson, cpodes, backward-euler");
  expectLine4Error(R"(<integrator accuracy="0"/>)", "(0, 1)");
  expectLine4Error(R"(<integrator disk_tangent="stale"/>)", "use one of: lagged, exact");
  expectLine4Error(R"(<outputs sampling_hz="-1"/>)", "must be positive");
  expectLine4Error(R"(<outputs sampling_hz="200"/>)", "finer than step_s");
  expectLine4Error(R"(<initial_pose settle_time_s="1"/>)", "settle is false");
  expectLine4Error(R"(<initial_pose settle="true" settle_time_s="0"/>)", "must be positive");
  expectLine4Error(R"(<initial_pose><mandible_offset angle_deg="5"/></initial_pose>)",
                   "'axis' is missing");
  expectLine4Error(R"(<initial_pose><mandible_offset axis="0 0 0" angle_deg="5"/></initial_pose>)",
                   "zero vector");
  expectLine4Error(R"(<initial_pose><mandible_offset center="0 0 0"/></initial_pose>)",
                   "without a rotation");
  expectLine4Error(R"(<body_offset body="hyoid" translation="0 7"/>)", "three finite numbers");
  expectLine4Error(R"(<body_offset body="hyoid" translation="0 7 7" length_unit="cm"/>)",
                   "use one of: m, mm");
  expectError(minimal("<body_offset body=\"hyoid\" translation=\"0 0 0\"/>\n"
                      "  <body_offset body=\"hyoid\" translation=\"0 0 1\"/>"),
              std::string(kDisplayName) + ":5", "already");
  expectLine4Error(R"(<override path="robot" value="1"/>)", "'attribute' is missing");
  expectLine4Error(R"(<time duration_s="1" step_s="0.01"/>)", "more than once");
  expectError("<scenario version=\"2\" name=\"x\"/>", std::string(kDisplayName) + ":1",
              "version 1");
  expectError("<scenario version=\"1\" name=\"x\"><time duration_s=\"1\" step_s=\"0.1\"/>"
              "</scenario>",
              std::string(kDisplayName) + ":1", "<model> is missing");
  expectError("<scenario version=\"1\" name=\"x\"><model file=\"m.urdf\"/></scenario>",
              std::string(kDisplayName) + ":1", "<time> is missing");
  expectError("<scenario version=\"1\" name=\"\"><model file=\"m.urdf\"/></scenario>",
              std::string(kDisplayName) + ":1", "'name' is empty");
}

TEST_F(ScenarioFiles, TimeErrors) {
  const std::string where = std::string(kDisplayName) + ":3 <time>";
  expectError(minimal("", R"(<time duration_s="-1" step_s="0.01"/>)"), where,
              "'duration_s' is -1 s; it must be positive");
  expectError(minimal("", R"(<time duration_s="0" step_s="0.01"/>)"), where, "must be positive");
  expectError(minimal("", R"(<time duration_s="1" step_s="-0.001"/>)"), where,
              "'step_s' is -0.001 s; it must be positive");
  expectError(minimal("", R"(<time duration_s="0.1" step_s="0.2"/>)"), where,
              "longer than duration_s");
  expectError(minimal("", R"(<time duration_s="1" step_s="nan"/>)"), where, "not a finite number");
  expectError(minimal("", R"(<time duration_s="1" step_s="0.02"/>)"), where,
              "(0.02 s) is longer than the default output period 0.01 s");
}

TEST_F(ScenarioFiles, ExcitationErrors) {
  auto excitation = [](const std::string& element) {
    return "<excitations>" + element + "</excitations>";
  };
  expectLine4Error(excitation(R"(<excitation target="o">0 0; 0.5 1; 0.5 0</excitation>)"),
                   "knot 3 '0.5 0': time 0.5 s does not follow the previous knot's 0.5 s");
  expectLine4Error(excitation(R"(<excitation target="o">0 0; 0.5 1; 0.4 0</excitation>)"),
                   "does not follow");
  expectLine4Error(excitation(R"(<excitation target="o">0 0; 0.5 1.2</excitation>)"),
                   "excitation 1.2 is outside [0, 1]");
  expectLine4Error(excitation(R"(<excitation target="o">0 -0.1</excitation>)"),
                   "outside [0, 1]");
  expectLine4Error(excitation(R"(<excitation target="o">0 0 1</excitation>)"),
                   "not a pair of finite numbers");
  expectLine4Error(excitation(R"(<excitation target="o">0 x</excitation>)"),
                   "not a pair of finite numbers");
  expectLine4Error(excitation(R"(<excitation target="o"> ; </excitation>)"), "no knots");
  expectLine4Error(excitation(R"(<excitation target="o" interpolation="cubic">0 0</excitation>)"),
                   "use one of: linear, smooth-step");
  expectLine4Error(excitation(R"(<excitation target="">0 0</excitation>)"), "'target' is empty");
  expectLine4Error(excitation(R"(<excitation target="o"><knot/></excitation>)"),
                   "unknown element <knot>");
  expectLine4Error(excitation(R"(<ramp/>)"), "unknown element <ramp>");
  expectLine4Error(excitation(R"(<excitation target="o" probe_file="missing.txt"/>)"),
                   "no file");

  write("probe.txt", "0 1 1\nLinear 1 explicit\n0 0\n");
  expectLine4Error(
      excitation(R"(<excitation target="o" probe_file="probe.txt" interpolation="linear"/>)"),
      "together with probe_file");
  expectLine4Error(excitation(R"(<excitation target="o" probe_file="probe.txt">0 0</excitation>)"),
                   "both knot text and probe_file");
  write("bad_probe.txt", "0 1 1\nLinear 1 explicit\n0 0\n0.5 2\n");
  expectError(minimal(excitation(R"(<excitation target="o" probe_file="bad_probe.txt"/>)")),
              "bad_probe.txt:4", "outside [0, 1]");
}

TEST_F(ScenarioFiles, ControlsErrors) {
  auto controls = [](const std::string& file) {
    return R"(<excitations><controls file=")" + file + R"("/></excitations>)";
  };
  expectLine4Error(controls("missing.sto"), "no file");
  expectLine4Error(R"(<excitations><controls/></excitations>)", "'file' is missing");

  write("no_time.sto", "controls\nversion=1\nendheader\nopeners\trat\n0\t0\n");
  expectError(minimal(controls("no_time.sto")), "no_time.sto:4", "the first column is not 'time'");
  try {
    parse(minimal(controls("no_time.sto")));
  } catch (const InputError& error) {
    // The message also names the scenario element that pulled the table in.
    EXPECT_NE(std::string(error.what()).find(std::string(kDisplayName) + ":4 <controls>"),
              std::string::npos)
        << error.what();
  }

  write("only_time.sto", "controls\nendheader\ntime\n0\n");
  expectError(minimal(controls("only_time.sto")), "only_time.sto", "only a time column");
  write("no_rows.sto", "controls\nendheader\ntime\topeners\n");
  expectError(minimal(controls("no_rows.sto")), "no_rows.sto", "no rows");
  write("backwards.sto", "controls\nendheader\ntime\topeners\n0\t0\n0.2\t0.1\n0.1\t0.2\n");
  expectError(minimal(controls("backwards.sto")), "backwards.sto (data row 3, time 0.1)",
              "does not follow");
  write("too_big.sto", "controls\nendheader\ntime\topeners\n0\t0\n0.2\t1.5\n");
  expectError(minimal(controls("too_big.sto")), "too_big.sto (data row 2, time 0.2)",
              "column 'openers' has excitation 1.5, outside [0, 1]");
  write("nan.sto", "controls\nendheader\ntime\topeners\n0\tnan\n");
  expectError(minimal(controls("nan.sto")), "nan.sto (data row 1", "outside [0, 1]");
  write("twice.sto", "controls\nendheader\ntime\trat\t/forceset/rat\n0\t0\t0\n");
  expectError(minimal(controls("twice.sto")), "twice.sto", "two columns drive 'rat'");
  write("ragged.sto", "controls\nendheader\ntime\trat\n0\t0\t0\n");
  expectError(minimal(controls("ragged.sto")), "ragged.sto:4", "3 values for 2 columns");
}
