// Reading FEBio .feb files: id mapping, the Control/solver mapping onto jawsim's Newton and
// step cuts, materials, notes for mapped settings, and one error per unsupported feature, each
// naming the feature and its file line.

#include <gtest/gtest.h>

#include <functional>

#include "feb_test_support.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/fem_problem/feb_reader.h"

namespace fp = jawsim::plugin::fem_problem;
using feb_test::FebSections;
using jawsim::fem::InputError;

namespace {

FebSections baseProblem() {
  FebSections s;
  s.mesh = std::string(feb_test::kSingleTetMesh) +
      "    <NodeSet name=\"base\"><n id=\"7\"/><n id=\"3\"/><n id=\"12\"/></NodeSet>\n"
      "    <NodeSet name=\"top\">5</NodeSet>\n";
  s.boundary =
      "    <bc name=\"fix\" type=\"zero displacement\" node_set=\"base\">\n"
      "      <x_dof>1</x_dof>\n      <y_dof>1</y_dof>\n      <z_dof>1</z_dof>\n    </bc>\n"
      "    <bc name=\"pull\" type=\"prescribed displacement\" node_set=\"top\">\n"
      "      <dof>z</dof>\n      <value lc=\"1\">0.1</value>\n    </bc>\n";
  return s;
}

fp::FemProblem parse(const std::string& text) { return fp::parseFebProblem(text, "case.feb", "case"); }

/// Parsing `text` fails with an InputError naming `case.feb:LINE` (the line of `at`) and
/// every string of `mentions`.
void expectError(const std::string& text, const std::string& at, const std::vector<std::string>& mentions) {
  const std::string where = "case.feb:" + std::to_string(feb_test::lineOf(text, at));
  try {
    parse(text);
    ADD_FAILURE() << "no error for the file containing '" << at << "'";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(where), std::string::npos) << "expected " << where << " in: " << message;
    for (const std::string& mention : mentions) {
      EXPECT_NE(message.find(mention), std::string::npos) << "expected '" << mention << "' in: " << message;
    }
  }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not found");
  return text.replace(at, from.size(), to);
}

std::string base() { return feb_test::febText(baseProblem()); }

}  // namespace

TEST(FebReader, MapsFebioIdsToIndicesInFileOrder) {
  const fp::FemProblem problem = parse(base());
  const auto& source = std::get<fp::InlineMeshSource>(problem.mesh.source);
  EXPECT_EQ(source.node_ids, std::vector<int>({7, 3, 12, 5}));
  EXPECT_EQ(source.element_ids, std::vector<int>({42}));
  ASSERT_EQ(source.mesh.numTets(), 1);
  EXPECT_EQ(source.mesh.tets.col(0), Eigen::Vector4i(0, 1, 2, 3));
  EXPECT_EQ(source.mesh.nodes.col(1), Eigen::Vector3d(1, 0, 0));
  const fp::NodeSetSpec* set = problem.findNodeSet("base");
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(std::get<fp::IndexSelector>(set->selectors.at(0)).node_indices, std::vector<int>({0, 1, 2}));
  EXPECT_EQ(std::get<fp::IndexSelector>(problem.findNodeSet("top")->selectors.at(0)).node_indices,
            std::vector<int>({3}));
  ASSERT_EQ(problem.fixed.size(), 1u);
  EXPECT_EQ(problem.fixed[0].components, (std::array<bool, 3>{{true, true, true}}));
  ASSERT_EQ(problem.prescribed.size(), 1u);
  EXPECT_EQ(problem.prescribed[0].component, 2);
  EXPECT_DOUBLE_EQ(problem.prescribed[0].displacement_m, 0.1);
  EXPECT_EQ(problem.prescribed[0].curve, "lc1");
  EXPECT_EQ(problem.name, "case");
}

TEST(FebReader, MapsControlOntoNewtonAndStepCuts) {
  FebSections s = baseProblem();
  s.control =
      "    <analysis>static</analysis>\n    <time_steps>8</time_steps>\n    <step_size>0.25</step_size>\n"
      "    <solver type=\"solid\">\n      <dtol>0.002</dtol>\n      <etol>0.02</etol>\n      <rtol>1e-6</rtol>\n"
      "      <max_refs>12</max_refs>\n      <min_residual>1e-18</min_residual>\n"
      "      <qn_method type=\"BFGS\"><max_ups>10</max_ups></qn_method>\n    </solver>\n"
      "    <time_stepper type=\"default\">\n      <max_retries>6</max_retries>\n      <dtmin>0.03</dtmin>\n"
      "      <dtmax>0.25</dtmax>\n      <opt_iter>11</opt_iter>\n    </time_stepper>\n";
  const fp::FemProblem problem = parse(feb_test::febText(s));
  const auto& statics = std::get<fp::StaticAnalysis>(problem.analysis);
  EXPECT_EQ(statics.num_steps, 8);
  EXPECT_DOUBLE_EQ(statics.end_time_s, 2.0);
  EXPECT_EQ(statics.newton.test, jawsim::fem::ConvergenceTest::kFebio);
  EXPECT_DOUBLE_EQ(statics.newton.febio.dtol, 0.002);
  EXPECT_DOUBLE_EQ(statics.newton.febio.etol, 0.02);
  EXPECT_DOUBLE_EQ(statics.newton.febio.rtol, 1e-6);
  EXPECT_DOUBLE_EQ(statics.newton.febio.min_residual, 1e-18);
  EXPECT_EQ(statics.newton.max_iterations, 12);
  // 0.25 / 2^3 = 0.03125 ≥ dtmin, 0.25 / 2^4 < dtmin: 3 cuts although max_retries is 6.
  EXPECT_EQ(statics.max_step_cuts, 3);
  // BFGS and the stepper's step growth are mapped, and the notes say so with their lines.
  bool bfgs = false, growth = false;
  for (const std::string& note : problem.notes) {
    bfgs = bfgs || (note.find("BFGS") != std::string::npos && note.find("full Newton") != std::string::npos);
    growth = growth || note.find("opt_iter") != std::string::npos;
  }
  EXPECT_TRUE(bfgs);
  EXPECT_TRUE(growth);

  // Without <solver> and <time_stepper>: FEBio's defaults and no retries.
  FebSections plain = baseProblem();
  plain.control = "    <analysis>STATIC</analysis>\n    <time_steps>2</time_steps>\n    <step_size>0.5</step_size>\n";
  const fp::FemProblem plain_problem = parse(feb_test::febText(plain));
  const auto& defaults = std::get<fp::StaticAnalysis>(plain_problem.analysis);
  EXPECT_DOUBLE_EQ(defaults.newton.febio.dtol, 0.001);
  EXPECT_DOUBLE_EQ(defaults.newton.febio.etol, 0.01);
  EXPECT_DOUBLE_EQ(defaults.newton.febio.rtol, 0.0);
  EXPECT_EQ(defaults.newton.max_iterations, 15);
  EXPECT_EQ(defaults.max_step_cuts, 0);
}

TEST(FebReader, ReadsMaterialsAndDynamics) {
  FebSections s = baseProblem();
  s.material = "    <material id=\"1\" name=\"rubber\" type=\"Mooney-Rivlin\"><c1>9e5</c1><c2>9e2</c2><k>9e7</k>"
               "<density>1100</density><pressure_model>Abaqus</pressure_model></material>\n";
  s.control = "    <analysis>DYNAMIC</analysis>\n    <time_steps>10</time_steps>\n    <step_size>0.001</step_size>\n";
  const fp::FemProblem problem = parse(feb_test::febText(s));
  EXPECT_EQ(problem.material.type, fp::MaterialType::kMooneyRivlin);
  EXPECT_DOUBLE_EQ(problem.material.c1_pa, 9e5);
  EXPECT_DOUBLE_EQ(problem.material.c2_pa, 9e2);
  EXPECT_DOUBLE_EQ(problem.material.bulk_modulus_pa, 9e7);
  EXPECT_DOUBLE_EQ(problem.material.density_kg_per_m3, 1100);
  EXPECT_EQ(problem.material.volumetric_law, jawsim::fem::VolumetricLaw::kQuadratic);
  const auto& dynamics = std::get<fp::DynamicAnalysis>(problem.analysis);
  EXPECT_DOUBLE_EQ(dynamics.time_step_s, 0.001);
  EXPECT_DOUBLE_EQ(dynamics.duration_s, 0.01);
  bool newmark = false;
  for (const std::string& note : problem.notes) newmark = newmark || note.find("Newmark") != std::string::npos;
  EXPECT_TRUE(newmark);

  s.material = "    <material id=\"2\" name=\"rubber\" type=\"isotropic elastic\"><E>1e6</E><v>0.3</v></material>\n";
  const fp::FemProblem linear = parse(feb_test::febText(s));
  EXPECT_EQ(linear.material.type, fp::MaterialType::kLinearElastic);
  EXPECT_DOUBLE_EQ(linear.material.youngs_modulus_pa, 1e6);
  EXPECT_DOUBLE_EQ(linear.material.poissons_ratio, 0.3);
  EXPECT_DOUBLE_EQ(linear.material.density_kg_per_m3, 1.0);  // FEBio's default density
}

TEST(FebReader, ValueWithoutLoadCurveIsConstant) {
  const fp::FemProblem problem = parse(replaced(base(), "<value lc=\"1\">0.1</value>", "<value>0.1</value>"));
  const fp::LoadCurve* curve = problem.findLoadCurve(problem.prescribed.at(0).curve);
  ASSERT_NE(curve, nullptr);
  EXPECT_DOUBLE_EQ(curve->evaluate(0.01), 1.0);
  EXPECT_DOUBLE_EQ(curve->evaluate(1.0), 1.0);
}

TEST(FebReader, StepCurveHasFebioSemantics) {
  FebSections s = baseProblem();
  s.load_data = "    <load_controller id=\"1\" type=\"loadcurve\"><interpolate>step</interpolate>"
                "<points><pt>0,0</pt><pt>1,10</pt><pt>2,20</pt></points></load_controller>\n";
  const fp::FemProblem problem = parse(feb_test::febText(s));
  const fp::LoadCurve* curve = problem.findLoadCurve("lc1");
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(curve->interpolation, fp::CurveInterpolation::kStepNext);
  EXPECT_DOUBLE_EQ(curve->evaluate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(curve->evaluate(0.5), 10.0);
  EXPECT_DOUBLE_EQ(curve->evaluate(1.0), 20.0);  // FEPointFunction: first knot with t_n > t
  EXPECT_DOUBLE_EQ(curve->evaluate(1.5), 20.0);
  EXPECT_DOUBLE_EQ(curve->evaluate(2.0), 20.0);
  EXPECT_DOUBLE_EQ(curve->evaluate(3.0), 20.0);
}

// --- One error per unsupported feature -------------------------------------------------------
TEST(FebReaderErrors, OtherElementTypes) {
  for (const char* type : {"hex8", "tet10", "penta6"}) {
    expectError(replaced(base(), "type=\"tet4\"", std::string("type=\"") + type + "\""), type, {type, "tet4"});
  }
}

TEST(FebReaderErrors, UnknownMaterial) {
  expectError(replaced(base(), "type=\"Mooney-Rivlin\"", "type=\"Holzapfel-Gasser-Ogden\""),
              "Holzapfel-Gasser-Ogden", {"Holzapfel-Gasser-Ogden", "Mooney-Rivlin"});
  expectError(replaced(base(), "<k>1000</k>", "<k>1000</k><k2>3</k2>"), "<k2>", {"k2"});
}

TEST(FebReaderErrors, UnknownBoundaryConditionType) {
  expectError(replaced(base(), "type=\"zero displacement\"", "type=\"zero rotation\""), "zero rotation",
              {"zero rotation", "prescribed displacement"});
  expectError(replaced(base(), "<z_dof>1</z_dof>", "<z_dof>1</z_dof><u_dof>1</u_dof>"), "<u_dof>", {"u_dof"});
}

TEST(FebReaderErrors, UnknownAttribute) {
  expectError(replaced(base(), "<value lc=\"1\">", "<value lc=\"1\" type=\"map\">"), "type=\"map\"",
              {"unknown attribute 'type'"});
  expectError(replaced(base(), "<node id=\"3\">", "<node id=\"3\" weight=\"2\">"), "weight", {"weight"});
}

TEST(FebReaderErrors, MissingLoadCurveId) {
  expectError(replaced(base(), "lc=\"1\"", "lc=\"9\""), "lc=\"9\"", {"load curve 9", "LoadData"});
}

TEST(FebReaderErrors, BadNodeIdInASet) {
  expectError(replaced(base(), "<n id=\"12\"/>", "<n id=\"99\"/>"), "<n id=\"99\"/>", {"node id 99"});
  expectError(replaced(base(), "<NodeSet name=\"top\">5</NodeSet>", "<NodeSet name=\"top\">5,0</NodeSet>"),
              "5,0", {"'0'"});
  expectError(replaced(base(), "<elem id=\"42\">7,3,12,5</elem>", "<elem id=\"42\">7,3,12,6</elem>"), "7,3,12,6",
              {"node id 6"});
}

TEST(FebReaderErrors, OtherAnalysisTypesAndModules) {
  expectError(replaced(base(), "<analysis>STATIC</analysis>", "<analysis>STEADY-STATE</analysis>"), "STEADY-STATE",
              {"STEADY-STATE", "STATIC or DYNAMIC"});
  expectError(replaced(base(), "<Module type=\"solid\"/>", "<Module type=\"biphasic\"/>"), "biphasic",
              {"biphasic"});
  expectError(replaced(base(), "version=\"4.0\"", "version=\"3.0\""), "version=\"3.0\"", {"3.0", "4.0"});
}

TEST(FebReaderErrors, CompressedOrBinaryFileIsNotXml) {
  const std::string gzip_header("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10);
  try {
    parse(gzip_header + "binary payload");
    ADD_FAILURE() << "a gzip file parsed";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("case.feb"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("XML"), std::string::npos) << error.what();
  }
}

TEST(FebReaderErrors, UnsupportedSectionsAndSettings) {
  expectError(replaced(base(), "  <LoadData>", "  <Contact>\n  </Contact>\n  <LoadData>"), "<Contact>", {"<Contact>"});
  expectError(replaced(base(), "  <LoadData>", "  <Step>\n  </Step>\n  <LoadData>"), "<Step>", {"<Step>"});
  expectError(replaced(base(), "<interpolate>LINEAR</interpolate>", "<interpolate>SMOOTH</interpolate>"), "SMOOTH",
              {"SMOOTH", "LINEAR or STEP"});
  expectError(replaced(base(), "<max_refs>25</max_refs>", "<max_refs>25</max_refs><qn_method type=\"JFNK\"/>"),
              "JFNK", {"JFNK"});
  expectError(replaced(base(), "<max_refs>25</max_refs>", "<max_refs>25</max_refs><beta>0.3</beta>"), "<beta>",
              {"<beta>"});
  expectError(replaced(base(), "mat=\"rubber\"", "mat=\"1\""), "mat=\"1\"", {"'1'", "name"});
  expectError(replaced(base(), "type=\"tet4\" name=\"part\"", "type=\"tet4\" name=\"part\" mat=\"1\""), "mat=\"1\"",
              {"mat", "SolidDomain"});
  expectError(replaced(base(), "<node id=\"12\">", "<node id=\"3\">"), "<node id=\"3\">0,1,0", {"used twice"});
  FebSections logs = baseProblem();
  logs.output = "    <logfile>\n      <element_data data=\"sx;sed\" file=\"e.txt\"/>\n    </logfile>\n";
  expectError(feb_test::febText(logs), "sx;sed", {"'sed'", "effective stress"});
  logs.output = "    <logfile>\n      <node_data data=\"ux\"/>\n    </logfile>\n";
  expectError(feb_test::febText(logs), "data=\"ux\"", {"file="});
  logs.output = "    <logfile>\n      <node_data data=\"ux\" file=\"../escape.txt\"/>\n    </logfile>\n";
  expectError(feb_test::febText(logs), "escape", {"output folder"});
  FebSections loads = baseProblem();
  loads.loads = "    <surface_load type=\"pressure\" surface=\"top\"/>\n";
  expectError(feb_test::febText(loads), "surface_load", {"surface_load"});
  loads.loads = "    <nodal_load type=\"nodal_load\" node_set=\"top\"><dof>p</dof><scale lc=\"1\">1</scale></nodal_load>\n";
  expectError(feb_test::febText(loads), "<dof>p", {"'p'"});
  FebSections two = baseProblem();
  two.material += "    <material id=\"2\" name=\"other\" type=\"neo-Hookean\"><E>1</E><v>0.3</v></material>\n";
  expectError(feb_test::febText(two), "<Material>", {"2 materials"});
}

TEST(FebReaderErrors, InvertedElementNamesItsLine) {
  expectError(replaced(base(), "<elem id=\"42\">7,3,12,5</elem>", "<elem id=\"42\">7,12,3,5</elem>"), "7,12,3,5",
              {"element 42", "inverted"});
}

TEST(FebReader, RecognisesTheRootElement) {
  const std::filesystem::path folder = feb_test::freshFolder("root");
  feb_test::writeText(folder / "a.feb", base());
  feb_test::writeText(folder / "b.feb", "<fem_problem name=\"x\"/>");
  EXPECT_TRUE(fp::isFebFile(folder / "a.feb"));
  EXPECT_FALSE(fp::isFebFile(folder / "b.feb"));
  EXPECT_THROW(fp::isFebFile(folder / "missing.feb"), InputError);
  EXPECT_EQ(fp::readFebProblem(folder / "a.feb").name, "a");
}
