// Reading the FE problem XML: every feature parses into the model, and every bad input is an
// InputError naming the file, the line and the fix.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/fem_problem/problem_xml_reader.h"

namespace fp = jawsim::plugin::fem_problem;
using jawsim::fem::InputError;

namespace {

const char* kDisplayName = "problem_under_test.xml";

fp::FemProblem parse(const std::string& text) {
  return fp::parseFemProblemXml(text, kDisplayName, std::filesystem::temp_directory_path());
}

// A complete static problem on a generated box; {MATERIAL}, {EXTRA} and {ANALYSIS} are
// replaced by the tests. Line numbers matter: the material is on line 5.
std::string makeProblem(const std::string& material =
                            R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000"/>)",
                        const std::string& extra = "",
                        const std::string& analysis = R"(<static steps="4"/>)") {
  return std::string(R"(<?xml version="1.0"?>
<fem_problem name="unit">
  <mesh length_unit="m">
    <box lower="0 0 0" upper="1 1 1" divisions="2 2 2"/></mesh>
  )") + material + R"(
  <node_sets>
    <node_set name="bottom"><plane normal="0 0 1" offset="0"/></node_set>
    <node_set name="top"><plane normal="0 0 1" offset="1"/></node_set>
  </node_sets>
  <boundary>
    <fixed node_set="bottom" dofs="z"/>
    <prescribed node_set="top" dof="z" displacement="0.5"/>
  </boundary>
  )" + extra + "\n  " + analysis + R"(
</fem_problem>
)";
}

/// Expects an InputError whose message names the file with `line` and has a fix.
void expectInputError(const std::string& text, int line, const std::string& needle) {
  try {
    parse(text);
    FAIL() << "no InputError for input expected to contain '" << needle << "'";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(std::string(kDisplayName) + ":" + std::to_string(line)),
              std::string::npos)
        << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_FALSE(error.fix().empty()) << message;
  }
}

}  // namespace

TEST(ProblemXmlReader, ReadsEveryFeature) {
  const std::string text = R"(<fem_problem name="all_features">
  <mesh length_unit="mm">
    <box lower="0 0 0" upper="10 20 2" divisions="5 10 1"/>
  </mesh>
  <material type="mooney-rivlin" c1="9e5" c2="9e2" kappa="9e7" volumetric_law="quadratic"
            density="1100" formulation="nodal" rayleigh_mass="0.5" rayleigh_stiffness="1e-4"/>
  <node_sets>
    <node_set name="listed"><nodes>0 1, 2
      7</nodes></node_set>
    <node_set name="boxed"><box lower="0 0 0" upper="10 20 0.1"/></node_set>
    <node_set name="planar"><plane normal="0 0 2" offset="2" tolerance="0.01"/></node_set>
    <node_set name="skin"><surface/></node_set>
    <node_set name="union"><nodes>3</nodes><plane normal="1 0 0" offset="0"/></node_set>
  </node_sets>
  <load_curves>
    <load_curve name="hold" interpolation="step">
      <point time="0" value="0"/><point time="0.5" value="1"/><point time="1" value="2"/>
    </load_curve>
    <load_curve name="ramp"><point time="0" value="0"/><point time="1" value="1"/></load_curve>
  </load_curves>
  <boundary>
    <fixed node_set="boxed" dofs="xyz"/>
    <fixed node_set="union" dofs="x"/>
    <prescribed node_set="planar" dof="z" displacement="-0.4" curve="ramp"/>
  </boundary>
  <loads>
    <nodal_force node_set="listed" force="1 2 3" distribution="per_node" curve="hold"/>
    <nodal_force node_set="skin" force="0 0 -1"/>
  </loads>
  <static steps="8" end_time="2" max_step_cuts="2">
    <newton max_iterations="12" force_tolerance="1e-9" displacement_tolerance="1e-11" line_search="false"/>
  </static>
  <output every="2" vtu="false"/>
</fem_problem>)";
  const fp::FemProblem problem = parse(text);
  EXPECT_EQ(problem.name, "all_features");

  // Lengths in mm are converted to m once.
  EXPECT_DOUBLE_EQ(problem.mesh.file_length_unit_m, 1e-3);
  const auto& box = std::get<fp::BoxMeshSource>(problem.mesh.source);
  EXPECT_DOUBLE_EQ(box.upper_m.y(), 0.02);
  EXPECT_EQ(box.divisions, Eigen::Vector3i(5, 10, 1));

  const fp::MaterialSpec& material = problem.material;
  EXPECT_EQ(material.type, fp::MaterialType::kMooneyRivlin);
  EXPECT_DOUBLE_EQ(material.c1_pa, 9e5);
  EXPECT_DOUBLE_EQ(material.c2_pa, 9e2);
  EXPECT_DOUBLE_EQ(material.bulk_modulus_pa, 9e7);
  EXPECT_EQ(material.volumetric_law, jawsim::fem::VolumetricLaw::kQuadratic);
  EXPECT_DOUBLE_EQ(material.density_kg_per_m3, 1100);
  EXPECT_EQ(material.formulation, jawsim::fem::VolumetricFormulation::kNodal);
  EXPECT_DOUBLE_EQ(material.rayleigh_mass_per_s, 0.5);
  EXPECT_DOUBLE_EQ(material.rayleigh_stiffness_s, 1e-4);
  EXPECT_NE(material.where.find(std::string(kDisplayName) + ":5"), std::string::npos);

  ASSERT_EQ(problem.node_sets.size(), 5u);
  EXPECT_EQ(std::get<fp::IndexSelector>(problem.node_sets[0].selectors[0]).node_indices,
            (std::vector<int>{0, 1, 2, 7}));
  EXPECT_DOUBLE_EQ(std::get<fp::BoxSelector>(problem.node_sets[1].selectors[0]).upper_m.z(), 1e-4);
  const auto& plane = std::get<fp::PlaneSelector>(problem.node_sets[2].selectors[0]);
  EXPECT_TRUE(plane.unit_normal.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(plane.offset_m, 2e-3);
  EXPECT_DOUBLE_EQ(plane.tolerance_m, 1e-5);
  EXPECT_TRUE(std::holds_alternative<fp::SurfaceSelector>(problem.node_sets[3].selectors[0]));
  EXPECT_EQ(problem.node_sets[4].selectors.size(), 2u);

  ASSERT_EQ(problem.load_curves.size(), 2u);
  const fp::LoadCurve& hold = problem.load_curves[0];
  EXPECT_EQ(hold.interpolation, fp::CurveInterpolation::kStep);
  EXPECT_DOUBLE_EQ(hold.evaluate(0.75), 1.0);
  EXPECT_DOUBLE_EQ(hold.evaluate(5.0), 2.0);
  EXPECT_DOUBLE_EQ(problem.load_curves[1].evaluate(0.25), 0.25);

  ASSERT_EQ(problem.fixed.size(), 2u);
  EXPECT_EQ(problem.fixed[0].components, (std::array<bool, 3>{{true, true, true}}));
  EXPECT_EQ(problem.fixed[1].components, (std::array<bool, 3>{{true, false, false}}));
  ASSERT_EQ(problem.prescribed.size(), 1u);
  EXPECT_EQ(problem.prescribed[0].component, 2);
  EXPECT_DOUBLE_EQ(problem.prescribed[0].displacement_m, -4e-4);
  EXPECT_EQ(problem.prescribed[0].curve, "ramp");

  ASSERT_EQ(problem.forces.size(), 2u);
  EXPECT_EQ(problem.forces[0].distribution, fp::ForceDistribution::kPerNode);
  EXPECT_EQ(problem.forces[0].force_n, Eigen::Vector3d(1, 2, 3));  // forces stay in N
  EXPECT_EQ(problem.forces[1].distribution, fp::ForceDistribution::kTotal);
  EXPECT_TRUE(problem.forces[1].curve.empty());

  const auto& statics = std::get<fp::StaticAnalysis>(problem.analysis);
  EXPECT_EQ(statics.num_steps, 8);
  EXPECT_DOUBLE_EQ(statics.end_time_s, 2);
  EXPECT_DOUBLE_EQ(problem.endTime(), 2);
  EXPECT_EQ(statics.max_step_cuts, 2);
  EXPECT_EQ(statics.newton.max_iterations, 12);
  EXPECT_DOUBLE_EQ(statics.newton.force_tolerance, 1e-9);
  EXPECT_DOUBLE_EQ(statics.newton.displacement_tolerance, 1e-11);
  EXPECT_FALSE(statics.newton.line_search);
  EXPECT_EQ(problem.output.every_n_steps, 2);
  EXPECT_FALSE(problem.output.write_vtu);
}

TEST(ProblemXmlReader, ReadsLinearNeoHookeanAndDynamic) {
  const fp::FemProblem linear = parse(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)"));
  EXPECT_EQ(linear.material.type, fp::MaterialType::kLinearElastic);
  EXPECT_DOUBLE_EQ(linear.material.youngs_modulus_pa, 1e6);
  EXPECT_DOUBLE_EQ(linear.material.poissons_ratio, 0.3);
  EXPECT_EQ(linear.material.formulation, jawsim::fem::VolumetricFormulation::kElement);

  const fp::FemProblem neo = parse(makeProblem(
      R"(<material type="neo-hookean" E="2e6" nu="0.45" density="1200"/>)", "",
      R"(<dynamic time_step="1e-3" duration="0.05" mode="full" mass="consistent" max_iterations="7" velocity_tolerance="1e-9" max_step_cuts="3"/>)"));
  EXPECT_EQ(neo.material.type, fp::MaterialType::kNeoHookean);
  const auto& dynamics = std::get<fp::DynamicAnalysis>(neo.analysis);
  EXPECT_DOUBLE_EQ(dynamics.time_step_s, 1e-3);
  EXPECT_DOUBLE_EQ(dynamics.duration_s, 0.05);
  EXPECT_DOUBLE_EQ(neo.endTime(), 0.05);
  EXPECT_EQ(dynamics.integrator.mode, jawsim::fem::BackwardEulerMode::kFullNewton);
  EXPECT_EQ(dynamics.integrator.mass, jawsim::fem::MassMatrixType::kConsistent);
  EXPECT_EQ(dynamics.integrator.max_newton_iterations, 7);
  EXPECT_DOUBLE_EQ(dynamics.integrator.velocity_tolerance, 1e-9);
  EXPECT_EQ(dynamics.max_step_cuts, 3);
  // Defaults: a linearized, lumped step.
  const fp::FemProblem plain = parse(makeProblem(
      R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
      R"(<dynamic time_step="1e-3" duration="0.01"/>)"));
  EXPECT_EQ(std::get<fp::DynamicAnalysis>(plain.analysis).integrator.mode,
            jawsim::fem::BackwardEulerMode::kLinearized);
  EXPECT_EQ(std::get<fp::DynamicAnalysis>(plain.analysis).integrator.mass,
            jawsim::fem::MassMatrixType::kLumped);
}

TEST(ProblemXmlReader, ReadsMeshFilesRelativeToTheProblem) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("jawsim_reader_mesh_paths_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "block.vtu") << "placeholder";
  std::ofstream(folder / "block.obj") << "placeholder";
  std::string text = makeProblem();
  const std::string box = R"(<box lower="0 0 0" upper="1 1 1" divisions="2 2 2"/>)";
  std::string with_file = text;
  with_file.replace(with_file.find(box), box.size(), R"(<file path="block.vtu"/>)");
  {
    std::ofstream(folder / "p.xml") << with_file;
    const fp::FemProblem problem = fp::readFemProblemXml(folder / "p.xml");
    EXPECT_EQ(std::get<fp::TetMeshFileSource>(problem.mesh.source).path, folder / "block.vtu");
  }
  std::string with_surface = text;
  with_surface.replace(with_surface.find(box), box.size(),
                       R"(<surface path="block.obj" max_volume="0.002" min_ratio="1.4" preserve_surface="false"/>)");
  with_surface.replace(with_surface.find("length_unit=\"m\""), 15, "length_unit=\"mm\"");
  {
    std::ofstream(folder / "p.xml") << with_surface;
    const fp::FemProblem problem = fp::readFemProblemXml(folder / "p.xml");
    const auto& surface = std::get<fp::SurfaceMeshSource>(problem.mesh.source);
    EXPECT_EQ(surface.path, folder / "block.obj");
    EXPECT_NEAR(surface.max_volume_m3, 0.002e-9, 1e-24);  // mm³ → m³
    EXPECT_DOUBLE_EQ(surface.min_radius_edge_ratio, 1.4);
    EXPECT_FALSE(surface.preserve_surface);
  }
  std::filesystem::remove_all(folder);
}

TEST(ProblemXmlReader, RejectsUnknownElementsAndAttributes) {
  // Unknown element at the root (line 14: after the boundary block).
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000"/>)",
                               "<gravity g=\"9.81\"/>"),
                   14, "unknown element <gravity>");
  try {
    parse(makeProblem(R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000"/>)",
                      "<gravity/>"));
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("mesh, material, node_sets"), std::string::npos)
        << error.what();
  }
  // Unknown attribute, with the allowed list.
  expectInputError(
      makeProblem(R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000" mu="3"/>)"), 5,
      "unknown attribute 'mu'");
  try {
    parse(makeProblem(R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1000" mu="3"/>)"));
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("c1, c2, kappa"), std::string::npos) << error.what();
  }
  // An attribute of another material type is unknown too.
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3" c1="1"/>)"), 5,
                   "unknown attribute 'c1'");
  // Nested unknown element and stray text.
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"><E>5</E></material>)"), 5,
                   "unknown element <E>");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3">soft</material>)"), 5,
                   "unexpected text");
  expectInputError(makeProblem(R"(<material type="rubber" E="1e6" nu="0.3"/>)"), 5,
                   "linear, neo-hookean, mooney-rivlin");
}

TEST(ProblemXmlReader, RejectsBadNumbers) {
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="1,0" c2="0.5" kappa="1000"/>)"),
                   5, "'1,0', which is not a finite number");
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="1e3x"/>)"),
                   5, "kappa");
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="nan" c2="0.5" kappa="1000"/>)"),
                   5, "not a finite number");
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="inf" c2="0.5" kappa="1000"/>)"),
                   5, "not a finite number");
  expectInputError(makeProblem(R"(<material type="mooney-rivlin" c1="" c2="0.5" kappa="1000"/>)"),
                   5, "c1");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<static steps="2.5"/>)"),
                   15, "not an integer");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<static steps="4"><newton line_search="maybe"/></static>)"),
                   15, "not a boolean");
  std::string bad_vector = makeProblem();
  bad_vector.replace(bad_vector.find("normal=\"0 0 1\""), 14, "normal=\"0 1\"");
  expectInputError(bad_vector, 7, "not three finite numbers");
  std::string zero_normal = makeProblem();
  zero_normal.replace(zero_normal.find("normal=\"0 0 1\""), 14, "normal=\"0 0 0\"");
  expectInputError(zero_normal, 7, "zero vector");
  std::string bad_index = makeProblem();
  bad_index.replace(bad_index.find("<plane normal=\"0 0 1\" offset=\"0\"/>"), 34, "<nodes>1 two</nodes>");
  expectInputError(bad_index, 7, "'two' is not a node index");
}

TEST(ProblemXmlReader, RejectsBadParameters) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"(<material type="mooney-rivlin" c1="-1" c2="0.5" kappa="1000"/>)", "C1 is -1"},
      {R"(<material type="mooney-rivlin" c1="1" c2="-0.5" kappa="1000"/>)", "C2 is -0.5"},
      {R"(<material type="mooney-rivlin" c1="0" c2="0" kappa="1000"/>)", "no shear stiffness"},
      {R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="0"/>)", "kappa is 0"},
      {R"(<material type="mooney-rivlin" c1="1" c2="0.5" kappa="-5"/>)", "kappa is -5"},
      {R"(<material type="mooney-rivlin" c1="1" kappa="10" density="-1"/>)", "density is -1"},
      {R"(<material type="linear" E="-1e6" nu="0.3"/>)", "Young's modulus E is -1000000"},
      {R"(<material type="linear" E="1e6" nu="0.5"/>)", "Poisson's ratio is 0.5"},
      {R"(<material type="neo-hookean" E="1e6" nu="-1.2"/>)", "Poisson's ratio is -1.2"},
      {R"(<material type="linear" E="1e6" nu="0.3" rayleigh_mass="-1"/>)", "rayleigh_mass"},
      {R"(<material type="linear" E="1e6" nu="0.3" formulation="nodal"/>)", "uncoupled"},
  };
  for (const auto& [material, needle] : cases) {
    SCOPED_TRACE(material);
    expectInputError(makeProblem(material), 5, needle);
  }
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<static steps="0"/>)"),
                   15, "steps is 0");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<dynamic time_step="-1e-3" duration="1"/>)"),
                   15, "time_step");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<dynamic time_step="1e-3" duration="0"/>)"),
                   15, "duration");
  std::string bad_box = makeProblem();
  bad_box.replace(bad_box.find("upper=\"1 1 1\""), 13, "upper=\"1 -1 1\"");
  expectInputError(bad_box, 3, "upper corner is not above");
  std::string bad_divisions = makeProblem();
  bad_divisions.replace(bad_divisions.find("divisions=\"2 2 2\""), 17, "divisions=\"2 0 2\"");
  expectInputError(bad_divisions, 4, "divisions");
}

TEST(ProblemXmlReader, RejectsBoxesWithTooManyTets) {
  // 6·1000³ = 6e9 tets would overflow int in makeBoxTetMesh; refused on the <box> line.
  std::string huge = makeProblem();
  huge.replace(huge.find("divisions=\"2 2 2\""), 17, "divisions=\"1000 1000 1000\"");
  expectInputError(huge, 4, "6000000000 tets, more than the 20000000");
  std::string large = makeProblem();
  large.replace(large.find("divisions=\"2 2 2\""), 17, "divisions=\"1000 1000 4\"");
  expectInputError(large, 4, "24000000 tets");
}

TEST(ProblemXmlReader, RejectsTooManyDynamicSteps) {
  const std::string material = R"(<material type="linear" E="1e6" nu="0.3"/>)";
  expectInputError(makeProblem(material, "", R"(<dynamic time_step="1e-12" duration="1"/>)"), 15,
                   "1e+12 steps, more than the 10000000 supported");
  expectInputError(makeProblem(material, "", R"(<dynamic time_step="1e-300" duration="1e10"/>)"),
                   15, "steps");
  // 1e7 steps exactly is allowed.
  const fp::FemProblem ok =
      parse(makeProblem(material, "", R"(<dynamic time_step="1e-7" duration="1"/>)"));
  EXPECT_DOUBLE_EQ(std::get<fp::DynamicAnalysis>(ok.analysis).time_step_s, 1e-7);
}

TEST(ProblemXmlReader, ValidationRejectsLogFilesOutsideTheOutputFolder) {
  const fp::FemProblem base = parse(makeProblem());
  for (const std::string bad : {"../x.txt", "../../x.txt", "logs/../../x.txt", "a/b/../../../x",
                                "..", "a/../disp.txt", "/tmp/x.txt"}) {
    SCOPED_TRACE(bad);
    fp::FemProblem problem = base;
    fp::DataLogRequest log;
    log.file = bad;
    log.data_label = "ux";
    log.quantities = {fp::LogQuantity::kUx};
    log.where = "log.feb:9";
    problem.data_logs.push_back(log);
    try {
      fp::validateFemProblem(problem);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("log.feb:9"), std::string::npos) << error.what();
      EXPECT_FALSE(error.fix().empty());
    }
  }
  for (const std::string good : {"disp.txt", "logs/disp.txt", "..disp.txt", "a..b/c.txt"}) {
    SCOPED_TRACE(good);
    fp::FemProblem problem = base;
    fp::DataLogRequest log;
    log.file = good;
    log.data_label = "ux";
    log.quantities = {fp::LogQuantity::kUx};
    log.where = "log.feb:9";
    problem.data_logs.push_back(log);
    EXPECT_NO_THROW(fp::validateFemProblem(problem));
  }
}

TEST(ProblemXmlReader, RejectsMissingReferences) {
  std::string missing_set = makeProblem();
  missing_set.replace(missing_set.find("node_set=\"top\""), 14, "node_set=\"lid\"");
  expectInputError(missing_set, 12, "node set 'lid' is not defined");
  try {
    parse(missing_set);
  } catch (const InputError& error) {
    EXPECT_NE(error.fix().find("bottom, top"), std::string::npos) << error.what();
  }
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)",
                               R"(<loads><nodal_force node_set="nowhere" force="0 0 1"/></loads>)"),
                   14, "node set 'nowhere'");
  std::string missing_curve = makeProblem();
  missing_curve.replace(missing_curve.find("displacement=\"0.5\""), 18,
                        "displacement=\"0.5\" curve=\"slow\"");
  expectInputError(missing_curve, 12, "load curve 'slow' is not defined");
  std::string duplicate = makeProblem();
  duplicate.replace(duplicate.find("name=\"top\""), 10, "name=\"bottom\"");
  expectInputError(duplicate, 8, "defined twice");
}

TEST(ProblemXmlReader, RejectsStructuralMistakes) {
  std::string no_analysis = makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "", "");
  expectInputError(no_analysis, 2, "no analysis");
  expectInputError(makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)", "",
                               R"(<static steps="1"/><dynamic time_step="1" duration="1"/>)"),
                   2, "both <static> and <dynamic>");
  std::string two_materials = makeProblem(
      R"(<material type="linear" E="1e6" nu="0.3"/><material type="linear" E="1e6" nu="0.3"/>)");
  expectInputError(two_materials, 5, "more than once");
  std::string no_mesh = makeProblem();
  no_mesh.replace(no_mesh.find("<box"), no_mesh.find("</mesh>") - no_mesh.find("<box"), "");
  expectInputError(no_mesh, 3, "0 mesh sources");
  std::string missing_file = makeProblem();
  const std::string box = R"(<box lower="0 0 0" upper="1 1 1" divisions="2 2 2"/>)";
  missing_file.replace(missing_file.find(box), box.size(), R"(<file path="no_such_mesh.vtu"/>)");
  expectInputError(missing_file, 4, "no_such_mesh.vtu");
  std::string bad_unit = makeProblem();
  bad_unit.replace(bad_unit.find("length_unit=\"m\""), 15, "length_unit=\"cm\"");
  expectInputError(bad_unit, 3, "one of: m, mm");
  std::string bad_dofs = makeProblem();
  bad_dofs.replace(bad_dofs.find("dofs=\"z\""), 8, "dofs=\"zw\"");
  expectInputError(bad_dofs, 11, "dofs");
  std::string bad_dof = makeProblem();
  bad_dof.replace(bad_dof.find("dof=\"z\""), 7, "dof=\"r\"");
  expectInputError(bad_dof, 12, "one of: x, y, z");
  expectInputError("<fem_problem name=\"x\"><mesh></fem_problem>", 1, "XML syntax error");
  expectInputError("<problem name=\"x\"/>", 1, "expected <fem_problem>");
  std::string bad_name = makeProblem();
  bad_name.replace(bad_name.find("name=\"unit\""), 11, "name=\"../escape\"");
  expectInputError(bad_name, 2, "output folder");
  std::string curve_order = makeProblem(R"(<material type="linear" E="1e6" nu="0.3"/>)",
      "<load_curves><load_curve name=\"c\">\n<point time=\"1\" value=\"0\"/>\n<point time=\"0.5\" value=\"1\"/></load_curve></load_curves>");
  expectInputError(curve_order, 16, "not after the previous point");
}

TEST(ProblemXmlReader, MissingProblemFileNamesIt) {
  try {
    fp::readFemProblemXml("/nonexistent/folder/problem.xml");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/folder/problem.xml"), std::string::npos);
    EXPECT_FALSE(error.fix().empty());
  }
}
