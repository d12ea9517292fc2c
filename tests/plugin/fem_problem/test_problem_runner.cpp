// End-to-end runs of FE problems: closed forms (uniaxial Mooney-Rivlin, simple shear patch),
// equilibrium of reactions and loads, dynamics, outputs that parse back, failures with
// labelled partial results, and atomic files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/plugin/fem_problem/problem_runner.h"
#include "jawsim/plugin/fem_problem/problem_setup.h"
#include "jawsim/plugin/fem_problem/problem_xml_reader.h"
#include "jawsim/plugin/output/sto_reader.h"

namespace fp = jawsim::plugin::fem_problem;
namespace output = jawsim::plugin::output;
using jawsim::fem::InputError;

namespace {

const std::filesystem::path kScenarios = std::filesystem::path(JAWSIM_SOURCE_DIR) / "scenarios" / "fem";

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("jawsim_run_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fp::FemRunSummary runQuietly(const fp::FemProblem& problem, const std::filesystem::path& folder) {
  fp::FemRunOptions options;
  options.output_dir = folder;
  options.num_threads = 1;  // robust timing on a shared machine; results do not depend on it
  return fp::runFemProblem(problem, options);
}

const jawsim::fem::FieldData& findField(const std::vector<jawsim::fem::FieldData>& fields, const std::string& name) {
  for (const auto& field : fields) {
    if (field.name == name) return field;
  }
  throw std::runtime_error("no field " + name);
}

double lastValue(const output::StoTable& table, const std::string& column) {
  const int c = table.findColumn(column);
  if (c < 0) throw std::runtime_error("no column " + column);
  return table.rows.back()[static_cast<std::size_t>(c)];
}

struct VtuFrame {
  jawsim::fem::TetMesh mesh;
  jawsim::fem::VtuFields fields;
};

VtuFrame readFrame(const std::filesystem::path& path) {
  VtuFrame frame;
  frame.mesh = jawsim::fem::readVtu(path.string(), &frame.fields);
  return frame;
}

/// Files in `folder` that are not among the results a run writes (temporaries, half files).
std::vector<std::string> strayFiles(const std::filesystem::path& folder, const std::string& name) {
  std::vector<std::string> stray;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string file = entry.path().filename().string();
    const bool frame = file.rfind(name + "_", 0) == 0 && entry.path().extension() == ".vtu";
    if (!frame && file != name + ".pvd" && file != "reactions.sto" && file != "summary.json") stray.push_back(file);
  }
  return stray;
}

}  // namespace

TEST(ProblemRunner, UniaxialMooneyRivlinMatchesTheClosedForm) {
  const fp::FemProblem problem = fp::readFemProblemXml(kScenarios / "uniaxial_mooney_rivlin.xml");
  const std::filesystem::path folder = freshFolder("uniaxial");
  const fp::FemRunSummary summary = runQuietly(problem, folder);
  EXPECT_EQ(summary.status, "completed");
  EXPECT_EQ(summary.completed_steps, 5);

  // Every element carries σzz = 4.21034 Pa (the reference of the issue, 6 digits) and no
  // lateral stress: the deformation is homogeneous.
  const VtuFrame frame = readFrame(folder / "uniaxial_mooney_rivlin_0005.vtu");
  const auto& cauchy = findField(frame.fields.cell_data, "cauchy_stress");
  ASSERT_EQ(cauchy.num_components, 9);
  const std::size_t tets = cauchy.values.size() / 9;
  ASSERT_GT(tets, 0u);
  for (std::size_t e = 0; e < tets; ++e) {
    EXPECT_NEAR(cauchy.values[9 * e + 8], 4.21034, 5e-6) << "element " << e;
    EXPECT_NEAR(cauchy.values[9 * e + 0], 0.0, 1e-8) << "element " << e;
    EXPECT_NEAR(cauchy.values[9 * e + 4], 0.0, 1e-8) << "element " << e;
  }

  // The reaction on the pulled face is σzz times the deformed cross-section.
  const auto& displacement = findField(frame.fields.point_data, "displacement");
  const Eigen::Matrix3Xd& rest = frame.mesh.nodes;
  double lateral_stretch = 0;
  for (int n = 0; n < rest.cols(); ++n) {
    if (std::abs(rest(0, n) - 1.0) < 1e-12) lateral_stretch = 1.0 + displacement.values[3 * static_cast<std::size_t>(n)];
  }
  ASSERT_LT(lateral_stretch, 1.0);
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");
  ASSERT_EQ(reactions.numRows(), 6);  // t = 0 and five steps
  const double area = lateral_stretch * lateral_stretch;
  EXPECT_NEAR(lastValue(reactions, "top_Fz_N"), 4.21034 * area, 5e-6 * area);
  // Newton's third law: the bottom carries the opposite force; the symmetry planes carry none.
  EXPECT_NEAR(lastValue(reactions, "bottom_Fz_N"), -lastValue(reactions, "top_Fz_N"), 1e-8);
  EXPECT_NEAR(lastValue(reactions, "symmetry_x_Fx_N"), 0.0, 1e-8);
  EXPECT_NEAR(lastValue(reactions, "symmetry_y_Fy_N"), 0.0, 1e-8);
  EXPECT_TRUE(strayFiles(folder, problem.name).empty());
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, SimpleShearPatchReproducesTheLinearFieldAndStress) {
  // u_x = γ z prescribed on the boundary only (ring node sets per layer); the interior nodes
  // are free and must follow the linear field, and σxz = 2γ(C1 + C2) exactly (J = 1).
  const double gamma = 0.3, c1 = 1e3, c2 = 2e2;
  const int layers = 4;
  std::ostringstream xml;
  xml << "<fem_problem name=\"shear_patch\">\n"
      << "<mesh><box lower=\"0 0 0\" upper=\"1 1 1\" divisions=\"4 4 4\"/></mesh>\n"
      << "<material type=\"mooney-rivlin\" c1=\"" << c1 << "\" c2=\"" << c2 << "\" kappa=\"1e5\"/>\n<node_sets>\n";
  for (int k = 0; k <= layers; ++k) {
    const double z = static_cast<double>(k) / layers;
    xml << "<node_set name=\"layer" << k << "\">";
    if (k == 0 || k == layers) {
      xml << "<plane normal=\"0 0 1\" offset=\"" << z << "\"/>";
    } else {
      for (const char* face : {"0 0 Z\" upper=\"0 1 Z", "1 0 Z\" upper=\"1 1 Z", "0 0 Z\" upper=\"1 0 Z",
                               "0 1 Z\" upper=\"1 1 Z"}) {
        std::string corners = face;
        for (std::size_t p; (p = corners.find('Z')) != std::string::npos;) corners.replace(p, 1, std::to_string(z));
        xml << "<box lower=\"" << corners << "\"/>";
      }
    }
    xml << "</node_set>\n";
  }
  xml << "</node_sets>\n<boundary>\n";
  for (int k = 0; k <= layers; ++k) {
    const double z = static_cast<double>(k) / layers;
    xml << "<fixed node_set=\"layer" << k << "\" dofs=\"yz\"/>"
        << "<prescribed node_set=\"layer" << k << "\" dof=\"x\" displacement=\"" << gamma * z << "\"/>\n";
  }
  xml << "</boundary>\n<static steps=\"3\"><newton force_tolerance=\"1e-12\"/></static>\n</fem_problem>\n";
  const fp::FemProblem problem = fp::parseFemProblemXml(xml.str(), "shear_patch.xml", ".");
  const std::filesystem::path folder = freshFolder("shear");
  runQuietly(problem, folder);

  const VtuFrame frame = readFrame(folder / "shear_patch_0003.vtu");
  const auto& displacement = findField(frame.fields.point_data, "displacement");
  int interior = 0;
  for (int n = 0; n < frame.mesh.nodes.cols(); ++n) {
    const Eigen::Vector3d X = frame.mesh.nodes.col(n);
    const bool inside = (X.array() > 1e-9).all() && (X.array() < 1 - 1e-9).all();
    interior += inside;
    const std::size_t i = 3 * static_cast<std::size_t>(n);
    EXPECT_NEAR(displacement.values[i], gamma * X.z(), 1e-9) << "node " << n;
    EXPECT_NEAR(displacement.values[i + 1], 0.0, 1e-9) << "node " << n;
    EXPECT_NEAR(displacement.values[i + 2], 0.0, 1e-9) << "node " << n;
  }
  EXPECT_EQ(interior, 27);  // the patch really has free nodes
  const auto& cauchy = findField(frame.fields.cell_data, "cauchy_stress");
  for (std::size_t e = 0; e < cauchy.values.size() / 9; ++e) {
    EXPECT_NEAR(cauchy.values[9 * e + 2], 2 * gamma * (c1 + c2), 1e-6) << "element " << e;  // σxz
    EXPECT_NEAR(cauchy.values[9 * e + 6], 2 * gamma * (c1 + c2), 1e-6) << "element " << e;  // σzx
  }
  // No external load: the reactions of all constrained sets sum to zero.
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");
  for (const char* axis : {"x", "y", "z"}) {
    double total = 0;
    for (int k = 0; k <= layers; ++k) total += lastValue(reactions, "layer" + std::to_string(k) + "_F" + axis + "_N");
    EXPECT_NEAR(total, 0.0, 1e-8) << axis;
  }
  EXPECT_GT(lastValue(reactions, "layer4_Fx_N"), 0.0);  // the top is pushed along +x
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, ReactionsBalanceAppliedForces) {
  const fp::FemProblem problem = fp::readFemProblemXml(kScenarios / "cantilever.xml");
  const std::filesystem::path folder = freshFolder("cantilever");
  const fp::FemRunSummary summary = runQuietly(problem, folder);
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");
  ASSERT_EQ(reactions.numRows(), 5);
  for (int r = 0; r < reactions.numRows(); ++r) {
    for (const char* axis : {"x", "y", "z"}) {
      const std::size_t clamp = static_cast<std::size_t>(reactions.findColumn(std::string("clamp_F") + axis + "_N"));
      const std::size_t applied = static_cast<std::size_t>(reactions.findColumn(std::string("applied_F") + axis + "_N"));
      EXPECT_NEAR(reactions.rows[static_cast<std::size_t>(r)][clamp] + reactions.rows[static_cast<std::size_t>(r)][applied],
                  0.0, 1e-9);
    }
  }
  EXPECT_NEAR(lastValue(reactions, "applied_Fz_N"), -0.01, 1e-15);
  EXPECT_NEAR(lastValue(reactions, "clamp_Fz_N"), 0.01, 1e-9);
  EXPECT_NEAR(reactions.rows[2][static_cast<std::size_t>(reactions.findColumn("applied_Fz_N"))], -0.005, 1e-15);  // ramp
  ASSERT_EQ(summary.reaction_sets, std::vector<std::string>{"clamp"});
  EXPECT_NEAR(summary.final_reactions_n[0].z(), 0.01, 1e-9);
  // The tip goes down, by less than the Euler-Bernoulli 4 mm (linear tets are stiff).
  const VtuFrame frame = readFrame(folder / "cantilever_0004.vtu");
  const auto& u = findField(frame.fields.point_data, "displacement");
  double tip = 0;
  for (int n = 0; n < frame.mesh.nodes.cols(); ++n) {
    if (frame.mesh.nodes(0, n) > 0.1 - 1e-9) tip = std::min(tip, u.values[3 * static_cast<std::size_t>(n) + 2]);
  }
  EXPECT_LT(tip, -0.3e-3);
  EXPECT_GT(tip, -4.5e-3);
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, DiskCompressionDemoRunsAndBalances) {
  const fp::FemProblem problem = fp::readFemProblemXml(kScenarios / "disk_compression.xml");
  const std::filesystem::path folder = freshFolder("disk");
  std::vector<std::string> progress;
  fp::FemRunOptions options;
  options.output_dir = folder;
  options.num_threads = 1;
  options.progress = [&](const std::string& line) { progress.push_back(line); };
  const fp::FemRunSummary summary = fp::runFemProblem(problem, options);
  EXPECT_EQ(summary.status, "completed");
  EXPECT_EQ(summary.completed_steps, 10);
  EXPECT_GE(progress.size(), 11u);
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");
  const double upper = lastValue(reactions, "upper_plate_Fz_N");
  EXPECT_LT(upper, 0.0);  // the plate pushes down on the specimen
  EXPECT_NEAR(lastValue(reactions, "lower_plate_Fz_N"), -upper, 1e-6 * std::abs(upper));
  // Compression of 15 % of a 1e-4 m² block with E ≈ 6(C1 + C2) ≈ 5.4 MPa, stiffened by the
  // bonded, nearly incompressible layer: at least the uniaxial estimate.
  EXPECT_GT(-upper, 0.15 * 5.4e6 * 1e-4);
  const std::string json = readText(folder / "summary.json");
  EXPECT_NE(json.find("\"status\": \"completed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mesh_quality\""), std::string::npos);
  EXPECT_NE(json.find("\"lower_plate\""), std::string::npos);
  const std::string pvd = readText(folder / "disk_compression.pvd");
  EXPECT_NE(pvd.find("disk_compression_0010.vtu"), std::string::npos) << pvd;
  EXPECT_TRUE(strayFiles(folder, problem.name).empty());
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, DynamicStepsWriteFramesAndTables) {
  const std::string xml = R"(<fem_problem name="dyn">
  <mesh length_unit="mm"><box lower="0 0 0" upper="10 10 10" divisions="2 2 2"/></mesh>
  <material type="neo-hookean" E="1e5" nu="0.3" density="1000" rayleigh_mass="50"/>
  <node_sets>
    <node_set name="base"><plane normal="0 0 1" offset="0"/></node_set>
    <node_set name="lid"><plane normal="0 0 1" offset="10"/></node_set>
  </node_sets>
  <load_curves><load_curve name="ramp_hold"><point time="0" value="0"/><point time="0.05" value="1"/></load_curve></load_curves>
  <boundary>
    <fixed node_set="base" dofs="xyz"/>
    <prescribed node_set="lid" dof="z" displacement="-1" curve="ramp_hold"/>
  </boundary>
  <dynamic time_step="0.005" duration="0.2" mode="full" mass="consistent"/>
  <output every="10"/>
</fem_problem>)";
  const fp::FemProblem problem = fp::parseFemProblemXml(xml, "dyn.xml", ".");
  const std::filesystem::path folder = freshFolder("dynamic");
  const fp::FemRunSummary summary = runQuietly(problem, folder);
  EXPECT_EQ(summary.completed_steps, 40);
  EXPECT_NEAR(summary.end_time_s, 0.2, 1e-12);
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");
  EXPECT_EQ(reactions.numRows(), 41);
  EXPECT_NEAR(reactions.times_s.back(), 0.2, 1e-12);
  // Frames at rest and every 10 steps.
  for (const char* frame : {"dyn_0000.vtu", "dyn_0010.vtu", "dyn_0020.vtu", "dyn_0030.vtu", "dyn_0040.vtu"}) {
    EXPECT_TRUE(std::filesystem::exists(folder / frame)) << frame;
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "dyn_0005.vtu"));
  // Long after the ramp the damped block is at rest: the lid and base reactions balance.
  const double lid = lastValue(reactions, "lid_Fz_N");
  EXPECT_LT(lid, 0.0);
  EXPECT_NEAR(lastValue(reactions, "base_Fz_N"), -lid, 0.02 * std::abs(lid));
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, FailureNamesTheStepAndKeepsCompleteLabelledResults) {
  // Compressing a block beyond its own height must invert elements.
  std::string xml = readText(kScenarios / "uniaxial_mooney_rivlin.xml");
  xml.replace(xml.find("displacement=\"0.5\""), 18, "displacement=\"-1.5\"");
  xml.replace(xml.find("<static steps=\"5\">"), 18, "<static steps=\"3\" max_step_cuts=\"1\">");
  const fp::FemProblem problem = fp::parseFemProblemXml(xml, "crush.xml", ".");
  const std::filesystem::path folder = freshFolder("failure");
  try {
    runQuietly(problem, folder);
    FAIL() << "the run did not fail";
  } catch (const fp::FemRunError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("static step"), std::string::npos) << message;
    EXPECT_NE(message.find("element"), std::string::npos) << message;
    EXPECT_EQ(error.summary().status, "failed");
    EXPECT_LT(error.summary().completed_steps, 3);
  }
  const std::string json = readText(folder / "summary.json");
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"failure\""), std::string::npos) << json;
  const output::StoTable reactions = output::readStoFile(folder / "reactions.sto");  // complete
  EXPECT_GE(reactions.numRows(), 1);
  EXPECT_TRUE(strayFiles(folder, problem.name).empty());
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, NonConvergenceIsAFailure) {
  std::string xml = readText(kScenarios / "uniaxial_mooney_rivlin.xml");
  xml.replace(xml.find("max_iterations=\"30\""), 19, "max_iterations=\"1\"");
  xml.replace(xml.find("<static steps=\"5\">"), 18, "<static steps=\"1\" max_step_cuts=\"0\">");
  const fp::FemProblem problem = fp::parseFemProblemXml(xml, "stiff.xml", ".");
  const std::filesystem::path folder = freshFolder("nonconvergence");
  EXPECT_THROW(runQuietly(problem, folder), fp::FemRunError);
  EXPECT_NE(readText(folder / "summary.json").find("\"failed\""), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(ProblemRunner, EmptyNodeSetNamesTheSetAndLine) {
  std::string xml = readText(kScenarios / "uniaxial_mooney_rivlin.xml");
  xml.replace(xml.find("offset=\"1\""), 10, "offset=\"7\"");  // "top" now misses the mesh
  const fp::FemProblem problem = fp::parseFemProblemXml(xml, "miss.xml", ".");
  const std::filesystem::path folder = freshFolder("empty_set");
  try {
    runQuietly(problem, folder);
    std::filesystem::remove_all(folder);
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("miss.xml:"), std::string::npos) << message;
    EXPECT_NE(message.find("node set 'top' selects no node"), std::string::npos) << message;
    EXPECT_FALSE(error.fix().empty());
  }
  std::filesystem::remove_all(folder);
  std::string index_xml = readText(kScenarios / "uniaxial_mooney_rivlin.xml");
  index_xml.replace(index_xml.find("<plane normal=\"0 0 1\" offset=\"1\"/>"), 34, "<nodes>0 1 9999</nodes>");
  try {
    fp::prepareFemProblem(fp::parseFemProblemXml(index_xml, "index.xml", "."));
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("node 9999"), std::string::npos) << error.what();
  }
}

TEST(ProblemSetup, ConflictingConstraintsNameBothLines) {
  std::string xml = readText(kScenarios / "uniaxial_mooney_rivlin.xml");
  xml.replace(xml.find("<fixed node_set=\"bottom\" dofs=\"z\"/>"), 35, "<fixed node_set=\"top\" dofs=\"z\"/>");
  try {
    fp::prepareFemProblem(fp::parseFemProblemXml(xml, "conflict.xml", "."));
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("also constrained at conflict.xml:"), std::string::npos) << message;
  }
}

TEST(ProblemSetup, LoadsFollowCurvesAndRamps) {
  const std::string xml = R"(<fem_problem name="loads">
  <mesh><box lower="0 0 0" upper="1 1 1" divisions="1 1 1"/></mesh>
  <material type="linear" E="1e6" nu="0.3"/>
  <node_sets>
    <node_set name="top"><plane normal="0 0 1" offset="1"/></node_set>
    <node_set name="bottom"><plane normal="0 0 1" offset="0"/></node_set>
  </node_sets>
  <load_curves><load_curve name="step" interpolation="step"><point time="0" value="0"/><point time="0.5" value="2"/></load_curve></load_curves>
  <boundary><fixed node_set="bottom"/><prescribed node_set="top" dof="y" displacement="0.1" curve="step"/></boundary>
  <loads><nodal_force node_set="top" force="0 0 8"/><nodal_force node_set="top" force="1 0 0" distribution="per_node"/></loads>
  <static steps="4" end_time="2"/>
</fem_problem>)";
  const fp::FemProblem problem = fp::parseFemProblemXml(xml, "loads.xml", ".");
  const fp::PreparedFemProblem prepared = fp::prepareFemProblem(problem);
  const std::vector<int>& top = prepared.node_set_nodes[0];
  ASSERT_EQ(top.size(), 4u);
  const jawsim::fem::StaticLoad load = fp::evaluateLoad(problem, prepared, 1.0);  // ramp 1/2, step 2
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int node : top) total += load.external_force_n.segment<3>(3 * node);
  EXPECT_TRUE(total.isApprox(Eigen::Vector3d(4 * 0.5, 0, 8 * 0.5))) << total.transpose();
  const Eigen::VectorXd rest = prepared.model->getRestPositions();
  int prescribed = 0;
  for (std::size_t k = 0; k < load.fixed_dofs.size(); ++k) {
    const int dof = load.fixed_dofs[k];
    const bool on_top = std::count(top.begin(), top.end(), dof / 3) > 0;
    const double expected = on_top && dof % 3 == 1 ? 0.2 : 0.0;
    EXPECT_NEAR(load.fixed_positions_m[k] - rest[dof], expected, 1e-15) << dof;
    prescribed += on_top;
  }
  EXPECT_EQ(prescribed, 4);
  EXPECT_EQ(load.fixed_dofs.size(), 12u + 4u);  // bottom xyz, top y
  ASSERT_EQ(prepared.reaction_groups.size(), 2u);
  EXPECT_EQ(prepared.reaction_groups[0].node_set, "bottom");
  EXPECT_EQ(prepared.reaction_groups[1].dofs[1].size(), 4u);
  EXPECT_TRUE(prepared.reaction_groups[1].dofs[0].empty());
}
