// FEBio .feb problems run end to end: the closed form of the uncoupled Mooney-Rivlin solid in
// uniaxial stretch (a single tet with scrambled FEBio ids, then a cube of tets), simple shear,
// the same problem as .feb and as jawsim XML giving identical results, FEBio's STEP curves,
// nodal loads, the logfile tables parsed back in FEBio's layout, and the `jawsim fem` command.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "feb_test_support.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/plugin/fem_problem/feb_reader.h"
#include "jawsim/plugin/fem_problem/problem_runner.h"
#include "jawsim/plugin/fem_problem/problem_xml_reader.h"
#include "jawsim/plugin/output/sto_reader.h"

namespace fp = jawsim::plugin::fem_problem;
using feb_test::FebSections;
using feb_test::LogBlock;

namespace {

fp::FemRunSummary run(const fp::FemProblem& problem, const std::filesystem::path& folder) {
  fp::FemRunOptions options;
  options.output_dir = folder;
  options.num_threads = 1;
  return fp::runFemProblem(problem, options);
}

const jawsim::fem::FieldData& field(const std::vector<jawsim::fem::FieldData>& fields, const std::string& name) {
  for (const auto& f : fields) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no field " + name);
}

/// A single tet with FEBio ids 7, 3, 12, 5 (out of order, with gaps) and element id 42,
/// stretched along z to λ = 1.5 with the lateral faces free.
FebSections singleTet() {
  FebSections s;
  s.mesh = std::string(feb_test::kSingleTetMesh) +
      "    <NodeSet name=\"x0\"><n id=\"7\"/><n id=\"12\"/><n id=\"5\"/></NodeSet>\n"
      "    <NodeSet name=\"y0\">7, 3, 5</NodeSet>\n"
      "    <NodeSet name=\"z0\"><n id=\"7\"/><n id=\"3\"/><n id=\"12\"/></NodeSet>\n"
      "    <NodeSet name=\"top\"><n id=\"5\"/></NodeSet>\n";
  s.boundary =
      "    <bc name=\"sx\" type=\"zero displacement\" node_set=\"x0\"><x_dof>1</x_dof></bc>\n"
      "    <bc name=\"sy\" type=\"zero displacement\" node_set=\"y0\"><y_dof>1</y_dof></bc>\n"
      "    <bc name=\"sz\" type=\"zero displacement\" node_set=\"z0\"><z_dof>1</z_dof></bc>\n"
      "    <bc name=\"pull\" type=\"prescribed displacement\" node_set=\"top\">\n"
      "      <dof>z</dof>\n      <value lc=\"1\">0.5</value>\n      <relative>0</relative>\n    </bc>\n";
  s.output =
      "    <logfile>\n"
      "      <node_data data=\"ux;uy;uz\" delim=\",\" file=\"disp.txt\"/>\n"
      "      <node_data data=\"Rx;Ry;Rz\" delim=\",\" file=\"reactions.txt\" node_set=\"top\"/>\n"
      "      <element_data data=\"sx;sy;sz;sxy;syz;sxz;J;effective stress;s1;s3\" file=\"stress.txt\"/>\n"
      "    </logfile>\n";
  return s;
}

fp::FemProblem parse(const std::string& text, const std::string& name) {
  return fp::parseFebProblem(text, name + ".feb", name);
}

/// The last block, by value (binding a reference to it extends the copy's lifetime).
LogBlock lastBlock(const std::vector<LogBlock>& blocks) {
  if (blocks.empty()) throw std::runtime_error("no blocks");
  return blocks.back();
}

/// The cube [0,1]³ of 2×2×2×6 tets, z-stretched to λ = 1.5 on symmetry planes.
FebSections uniaxialCube(const jawsim::fem::TetMesh& mesh) {
  FebSections s;
  s.mesh = feb_test::meshXml(mesh) +
           feb_test::nodeSetXml("x0", mesh, [](const Eigen::Vector3d& X) { return X.x() == 0; }) +
           feb_test::nodeSetXml("y0", mesh, [](const Eigen::Vector3d& X) { return X.y() == 0; }, false) +
           feb_test::nodeSetXml("z0", mesh, [](const Eigen::Vector3d& X) { return X.z() == 0; }) +
           feb_test::nodeSetXml("top", mesh, [](const Eigen::Vector3d& X) { return X.z() == 1; });
  s.boundary =
      "    <bc type=\"zero displacement\" node_set=\"x0\"><x_dof>1</x_dof><y_dof>0</y_dof></bc>\n"
      "    <bc type=\"zero displacement\" node_set=\"y0\"><y_dof>1</y_dof></bc>\n"
      "    <bc type=\"zero displacement\" node_set=\"z0\"><z_dof>1</z_dof></bc>\n"
      "    <bc type=\"prescribed displacement\" node_set=\"top\"><dof>z</dof><value lc=\"1\">0.5</value></bc>\n";
  s.output = "    <logfile>\n      <element_data data=\"sx;sy;sz;sxz;J\" delim=\",\" file=\"stress.csv\"/>\n    </logfile>\n";
  return s;
}

jawsim::fem::TetMesh unitCube(int n) {
  return jawsim::fem::makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), Eigen::Vector3i(n, n, n));
}

}  // namespace

TEST(FebRuns, ClosedFormReferenceIsTheIssueValue) {
  // The test's own closed form (bisection on σ_lateral = 0) reproduces the issue's 4.21034.
  const Eigen::Vector2d reference = feb_test::mooneyRivlinUniaxial(1.0, 0.5, 1000.0, 1.5);
  EXPECT_NEAR(reference[1], 4.21034, 5e-6);
  EXPECT_LT(reference[0], 1.0);
}

TEST(FebRuns, SingleTetUniaxialMooneyRivlinMatchesClosedForm) {
  const std::filesystem::path folder = feb_test::freshFolder("single_tet");
  const fp::FemProblem problem = parse(feb_test::febText(singleTet()), "single_tet");
  const fp::FemRunSummary summary = run(problem, folder);
  ASSERT_EQ(summary.status, "completed");
  const Eigen::Vector2d reference = feb_test::mooneyRivlinUniaxial(1.0, 0.5, 1000.0, 1.5);

  const std::vector<LogBlock> stress = feb_test::parseFebioLog(feb_test::readText(folder / "stress.txt"), ' ');
  ASSERT_EQ(stress.size(), 6u);  // step 0 and the 5 steps
  const LogBlock& last = lastBlock(stress);
  EXPECT_EQ(last.data, "sx;sy;sz;sxy;syz;sxz;J;effective stress;s1;s3");
  ASSERT_EQ(last.ids, std::vector<int>({42}));
  const std::vector<double>& s = last.values[0];
  ASSERT_EQ(s.size(), 10u);
  EXPECT_NEAR(s[2], reference[1], 1e-8);  // σzz
  EXPECT_NEAR(s[2], 4.21034, 5e-6);
  EXPECT_NEAR(s[0], 0.0, 1e-8);
  EXPECT_NEAR(s[1], 0.0, 1e-8);
  for (int k : {3, 4, 5}) EXPECT_NEAR(s[static_cast<std::size_t>(k)], 0.0, 1e-8);
  EXPECT_NEAR(s[6], reference[0] * reference[0] * 1.5, 1e-9);  // J = a² λ
  EXPECT_NEAR(s[7], reference[1], 1e-8);                        // von Mises of uniaxial stress
  EXPECT_NEAR(s[8], reference[1], 1e-8);                        // s1 = σzz
  EXPECT_NEAR(s[9], 0.0, 1e-8);                                 // s3 = lateral

  // Displacements by FEBio id: node 3 = (1,0,0) contracts to x = a; node 5 rises by 0.5.
  const std::vector<LogBlock> disp = feb_test::parseFebioLog(feb_test::readText(folder / "disp.txt"), ',');
  const LogBlock& d = lastBlock(disp);
  ASSERT_EQ(d.ids, std::vector<int>({7, 3, 12, 5}));
  EXPECT_NEAR(1.0 + d.values[1][0], reference[0], 1e-9);
  EXPECT_NEAR(1.0 + d.values[2][1], reference[0], 1e-9);
  EXPECT_DOUBLE_EQ(d.values[3][2], 0.5);
  EXPECT_EQ(d.values[0], std::vector<double>({0, 0, 0}));

  // The reaction on the pulled node is σzz times the deformed face area a²/2.
  const LogBlock& r = lastBlock(feb_test::parseFebioLog(feb_test::readText(folder / "reactions.txt"), ','));
  ASSERT_EQ(r.ids, std::vector<int>({5}));
  // Node 5's force is v σ ∇N₅ with v = a²λ/6 and ∇N₅ = e_z/λ: σzz a²/6.
  EXPECT_NEAR(r.values[0][2], reference[1] * reference[0] * reference[0] / 6, 1e-8);
  EXPECT_NEAR(r.values[0][0], 0.0, 1e-10);  // σxz = 0
}

TEST(FebRuns, UnitCubeUniaxialMooneyRivlinIsHomogeneous) {
  const std::filesystem::path folder = feb_test::freshFolder("unit_cube");
  const jawsim::fem::TetMesh mesh = unitCube(2);
  const fp::FemProblem problem = parse(feb_test::febText(uniaxialCube(mesh)), "unit_cube");
  ASSERT_EQ(run(problem, folder).status, "completed");
  const Eigen::Vector2d reference = feb_test::mooneyRivlinUniaxial(1.0, 0.5, 1000.0, 1.5);
  const LogBlock& last = lastBlock(feb_test::parseFebioLog(feb_test::readText(folder / "stress.csv"), ','));
  ASSERT_EQ(static_cast<int>(last.ids.size()), mesh.numTets());
  for (std::size_t e = 0; e < last.ids.size(); ++e) {
    EXPECT_EQ(last.ids[e], static_cast<int>(e) + 1);
    EXPECT_NEAR(last.values[e][0], 0.0, 1e-8) << "element " << e + 1;
    EXPECT_NEAR(last.values[e][1], 0.0, 1e-8) << "element " << e + 1;
    EXPECT_NEAR(last.values[e][2], reference[1], 1e-8) << "element " << e + 1;
    EXPECT_NEAR(last.values[e][3], 0.0, 1e-8) << "element " << e + 1;
    EXPECT_NEAR(last.values[e][4], reference[0] * reference[0] * 1.5, 1e-9) << "element " << e + 1;
  }
  // The .vtu frames and reactions.sto are written as for jawsim's own problems.
  EXPECT_TRUE(std::filesystem::exists(folder / "unit_cube.pvd"));
  const auto reactions = jawsim::plugin::output::readStoFile(folder / "reactions.sto");
  const int column = reactions.findColumn("top_Fz_N");
  ASSERT_GE(column, 0);
  EXPECT_NEAR(reactions.rows.back()[static_cast<std::size_t>(column)], reference[1] * reference[0] * reference[0], 1e-8);
}

TEST(FebRuns, SimpleShearGivesTwoGammaTimesC1PlusC2) {
  // u = (γ z, 0, 0) on every boundary node of a 4×4×2 block (the bottom through a <Surface>);
  // the 9 interior nodes are free. Simple shear of the uncoupled Mooney-Rivlin solid:
  // σxz = 2γ(C1 + C2) exactly, J = 1, so every element, interior ones included, carries it.
  const double gamma = 0.2;
  const jawsim::fem::TetMesh mesh = jawsim::fem::makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(),
                                                                 Eigen::Vector3i(4, 4, 2));
  auto onSide = [](const Eigen::Vector3d& X) { return X.x() == 0 || X.x() == 1 || X.y() == 0 || X.y() == 1; };
  std::string bottom = "    <Surface name=\"bottom\">\n";
  int face_id = 0;
  static const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (int e = 0; e < mesh.numTets(); ++e) {
    for (const auto& f : kFaces) {
      bool flat = true;
      for (int k : f) flat = flat && mesh.nodes(2, mesh.tets(k, e)) == 0;
      if (!flat) continue;
      bottom += "      <tri3 id=\"" + std::to_string(++face_id) + "\">" + std::to_string(mesh.tets(f[0], e) + 1) + "," +
                std::to_string(mesh.tets(f[1], e) + 1) + "," + std::to_string(mesh.tets(f[2], e) + 1) + "</tri3>\n";
    }
  }
  bottom += "    </Surface>\n";
  ASSERT_EQ(face_id, 32);
  FebSections s;
  s.control = "    <analysis>STATIC</analysis>\n    <time_steps>2</time_steps>\n    <step_size>0.5</step_size>\n";
  s.mesh = feb_test::meshXml(mesh) + bottom +
           feb_test::nodeSetXml("mid", mesh, [&](const Eigen::Vector3d& X) { return X.z() == 0.5 && onSide(X); }) +
           feb_test::nodeSetXml("top", mesh, [](const Eigen::Vector3d& X) { return X.z() == 1; });
  s.boundary =
      "    <bc type=\"zero displacement\" node_set=\"@surface:bottom\"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc>\n"
      "    <bc type=\"zero displacement\" node_set=\"mid\"><y_dof>1</y_dof><z_dof>1</z_dof></bc>\n"
      "    <bc type=\"zero displacement\" node_set=\"top\"><y_dof>1</y_dof><z_dof>1</z_dof></bc>\n"
      "    <bc type=\"prescribed displacement\" node_set=\"mid\"><dof>x</dof><value lc=\"1\">0.1</value></bc>\n"
      "    <bc type=\"prescribed displacement\" node_set=\"top\"><dof>x</dof><value lc=\"1\">0.2</value></bc>\n";
  s.output = "    <logfile>\n      <element_data data=\"sxz;sxy;syz;J\" file=\"shear.txt\"/>\n    </logfile>\n";
  const std::filesystem::path folder = feb_test::freshFolder("shear");
  ASSERT_EQ(run(parse(feb_test::febText(s), "shear"), folder).status, "completed");
  const LogBlock& last = lastBlock(feb_test::parseFebioLog(feb_test::readText(folder / "shear.txt"), ' '));
  ASSERT_EQ(static_cast<int>(last.ids.size()), mesh.numTets());
  for (std::size_t e = 0; e < last.ids.size(); ++e) {
    EXPECT_NEAR(last.values[e][0], 2 * gamma * (1.0 + 0.5), 1e-9) << "element " << e + 1;
    EXPECT_NEAR(last.values[e][1], 0.0, 1e-9);
    EXPECT_NEAR(last.values[e][2], 0.0, 1e-9);
    EXPECT_NEAR(last.values[e][3], 1.0, 1e-10);  // printed with 12 digits
  }
}

TEST(FebRuns, FebAndJawsimXmlGiveIdenticalResults) {
  const jawsim::fem::TetMesh mesh = unitCube(2);
  auto set = [&](const std::string& name, const std::function<bool(const Eigen::Vector3d&)>& select) {
    return "    <node_set name=\"" + name + "\"><nodes>" + feb_test::indexList(mesh, select) + "</nodes></node_set>\n";
  };
  const std::string xml =
      "<fem_problem name=\"cube_xml\">\n"
      "  <mesh length_unit=\"m\"><box lower=\"0 0 0\" upper=\"1 1 1\" divisions=\"2 2 2\"/></mesh>\n"
      "  <material type=\"mooney-rivlin\" c1=\"1\" c2=\"0.5\" kappa=\"1000\" volumetric_law=\"logarithmic\" density=\"1\"/>\n"
      "  <node_sets>\n" +
      set("x0", [](const Eigen::Vector3d& X) { return X.x() == 0; }) +
      set("y0", [](const Eigen::Vector3d& X) { return X.y() == 0; }) +
      set("z0", [](const Eigen::Vector3d& X) { return X.z() == 0; }) +
      set("top", [](const Eigen::Vector3d& X) { return X.z() == 1; }) +
      "  </node_sets>\n"
      "  <load_curves><load_curve name=\"lc1\"><point time=\"0\" value=\"0\"/><point time=\"1\" value=\"1\"/></load_curve></load_curves>\n"
      "  <boundary>\n"
      "    <fixed node_set=\"x0\" dofs=\"x\"/>\n    <fixed node_set=\"y0\" dofs=\"y\"/>\n    <fixed node_set=\"z0\" dofs=\"z\"/>\n"
      "    <prescribed node_set=\"top\" dof=\"z\" displacement=\"0.5\" curve=\"lc1\"/>\n"
      "  </boundary>\n"
      "  <static steps=\"5\" end_time=\"1\" max_step_cuts=\"0\">\n"
      "    <newton max_iterations=\"25\" criterion=\"febio\" dtol=\"1e-9\" etol=\"1e-12\" rtol=\"0\"/>\n"
      "  </static>\n"
      "</fem_problem>\n";
  const fp::FemProblem from_xml = fp::parseFemProblemXml(xml, "cube.xml", ".");
  FebSections s = uniaxialCube(mesh);
  s.output.clear();
  const fp::FemProblem from_feb = parse(feb_test::febText(s), "cube_feb");
  const std::filesystem::path folder_xml = feb_test::freshFolder("same_xml");
  const std::filesystem::path folder_feb = feb_test::freshFolder("same_feb");
  const fp::FemRunSummary a = run(from_xml, folder_xml);
  const fp::FemRunSummary b = run(from_feb, folder_feb);
  EXPECT_EQ(a.newton_iterations, b.newton_iterations);
  EXPECT_GT(a.newton_iterations, 5);
  ASSERT_EQ(a.final_reactions_n.size(), b.final_reactions_n.size());
  for (std::size_t i = 0; i < a.final_reactions_n.size(); ++i) {
    EXPECT_EQ(a.final_reactions_n[i], b.final_reactions_n[i]) << a.reaction_sets[i];  // bitwise
  }
  jawsim::fem::VtuFields fields_xml, fields_feb;
  jawsim::fem::readVtu((folder_xml / "cube_xml_0005.vtu").string(), &fields_xml);
  jawsim::fem::readVtu((folder_feb / "cube_feb_0005.vtu").string(), &fields_feb);
  EXPECT_EQ(field(fields_xml.point_data, "displacement").values, field(fields_feb.point_data, "displacement").values);
  EXPECT_EQ(field(fields_xml.cell_data, "cauchy_stress").values, field(fields_feb.cell_data, "cauchy_stress").values);
  EXPECT_EQ(feb_test::readText(folder_xml / "reactions.sto").substr(feb_test::readText(folder_xml / "reactions.sto").find("endheader")),
            feb_test::readText(folder_feb / "reactions.sto").substr(feb_test::readText(folder_feb / "reactions.sto").find("endheader")));
}

TEST(FebRuns, StepCurveFollowsFebioStepInterpolation) {
  // FEBio's STEP (FEPointFunction): between knots the value of the NEXT knot. Knots
  // (0,0) (0.4,0.5) (0.8,1); steps at t = 0.2 .. 1: 0.5, 1 (t = 0.4 is inside [0.4, 0.8)), 1, 1, 1.
  FebSections s = singleTet();
  s.load_data =
      "    <load_controller id=\"1\" type=\"loadcurve\">\n      <interpolate>STEP</interpolate>\n"
      "      <extend>CONSTANT</extend>\n      <points><pt>0,0</pt><pt>0.4,0.5</pt><pt>0.8,1</pt></points>\n"
      "    </load_controller>\n";
  s.boundary.replace(s.boundary.find("0.5</value>"), 3, "0.2");
  const std::filesystem::path folder = feb_test::freshFolder("step_curve");
  ASSERT_EQ(run(parse(feb_test::febText(s), "step_curve"), folder).status, "completed");
  const std::vector<LogBlock> disp = feb_test::parseFebioLog(feb_test::readText(folder / "disp.txt"), ',');
  ASSERT_EQ(disp.size(), 6u);
  const std::vector<double> expected = {0, 0.1, 0.2, 0.2, 0.2, 0.2};
  for (std::size_t k = 0; k < disp.size(); ++k) {
    EXPECT_EQ(disp[k].step, static_cast<int>(k));
    EXPECT_NEAR(disp[k].time, 0.2 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(disp[k].values[3][2], expected[k], 1e-15) << "step " << k;
  }
}

TEST(FebRuns, NodalLoadIsBalancedByTheReactions) {
  const jawsim::fem::TetMesh mesh = unitCube(2);
  FebSections s;
  s.material = "    <material id=\"1\" name=\"rubber\" type=\"neo-Hookean\"><E>100</E><v>0.3</v></material>\n";
  s.mesh = feb_test::meshXml(mesh) +
           feb_test::nodeSetXml("bottom", mesh, [](const Eigen::Vector3d& X) { return X.z() == 0; }) +
           feb_test::nodeSetXml("top", mesh, [](const Eigen::Vector3d& X) { return X.z() == 1; });
  s.boundary = "    <bc type=\"zero displacement\" node_set=\"bottom\"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc>\n";
  s.loads = "    <nodal_load name=\"push\" type=\"nodal_load\" node_set=\"top\">\n      <dof>y</dof>\n"
            "      <scale lc=\"1\">0.25</scale>\n    </nodal_load>\n";
  const std::filesystem::path folder = feb_test::freshFolder("nodal_load");
  const fp::FemRunSummary summary = run(parse(feb_test::febText(s), "nodal_load"), folder);
  ASSERT_EQ(summary.status, "completed");
  ASSERT_EQ(summary.reaction_sets, std::vector<std::string>({"bottom"}));
  // 9 top nodes, 0.25 each (FEBio adds the value to every node of the set).
  EXPECT_NEAR(summary.final_reactions_n[0].y(), -9 * 0.25, 1e-9);
  EXPECT_NEAR(summary.final_reactions_n[0].x(), 0.0, 1e-9);
}

TEST(FebRuns, FebioTolerancesAreHonoured) {
  // FEBio's defaults (dtol 1e-3, etol 1e-2) stop Newton earlier than tight ones; both meet
  // the closed form to what the tolerance promises.
  const Eigen::Vector2d reference = feb_test::mooneyRivlinUniaxial(1.0, 0.5, 1000.0, 1.5);
  int iterations[2] = {0, 0};
  for (int loose = 0; loose < 2; ++loose) {
    FebSections s = singleTet();
    if (loose) {
      s.control.replace(s.control.find("<dtol>1e-9</dtol>"), 17, "<dtol>0.001</dtol>");
      s.control.replace(s.control.find("<etol>1e-12</etol>"), 18, "<etol>0.01</etol>");
    }
    const std::filesystem::path folder = feb_test::freshFolder("tolerance" + std::to_string(loose));
    const fp::FemRunSummary summary = run(parse(feb_test::febText(s), "tolerance"), folder);
    ASSERT_EQ(summary.status, "completed");
    iterations[loose] = summary.newton_iterations;
    const LogBlock& last = lastBlock(feb_test::parseFebioLog(feb_test::readText(folder / "stress.txt"), ' '));
    EXPECT_NEAR(last.values[0][2], reference[1], loose ? 1e-2 : 1e-8);
  }
  EXPECT_LT(iterations[1], iterations[0]);
}

TEST(FebRuns, CommandLineRunsTheShippedExampleAndDispatchesOnTheRoot) {
  const std::filesystem::path folder = feb_test::freshFolder("cli");
  const std::filesystem::path example =
      std::filesystem::path(JAWSIM_SOURCE_DIR) / "scenarios" / "fem" / "feb" / "uniaxial_mooney_rivlin.feb";
  const std::string command = std::string(JAWSIM_EXECUTABLE) + " fem " + example.string() + " --out " +
                              (folder / "out").string() + " --threads 1 > " + (folder / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << feb_test::readText(folder / "log.txt");
  EXPECT_NE(feb_test::readText(folder / "out" / "summary.json").find("\"completed\""), std::string::npos);
  const std::vector<LogBlock> stress =
      feb_test::parseFebioLog(feb_test::readText(folder / "out" / "stress.csv"), ',');
  ASSERT_FALSE(stress.empty());
  EXPECT_NEAR(stress.back().values[0][2], 4.21034, 5e-6);

  // The root element decides: FEBio text under a .xml name is still read as FEBio.
  feb_test::writeText(folder / "renamed.xml", feb_test::febText(singleTet()));
  const std::string renamed = std::string(JAWSIM_EXECUTABLE) + " fem " + (folder / "renamed.xml").string() +
                              " --quiet --threads 1 --out " + (folder / "out2").string() + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(renamed.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(folder / "out2" / "disp.txt"));

  // An unsupported feature is an input error: exit code 2, the message names it and its line.
  std::string text = feb_test::febText(singleTet());
  text.replace(text.find("type=\"tet4\""), 11, "type=\"hex8\"");
  feb_test::writeText(folder / "hex.feb", text);
  const std::string bad = std::string(JAWSIM_EXECUTABLE) + " fem " + (folder / "hex.feb").string() + " > " +
                          (folder / "bad.txt").string() + " 2>&1";
  const int status = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string message = feb_test::readText(folder / "bad.txt");
  EXPECT_NE(message.find("hex8"), std::string::npos) << message;
  EXPECT_NE(message.find("hex.feb:" + std::to_string(feb_test::lineOf(text, "hex8"))), std::string::npos) << message;
}
