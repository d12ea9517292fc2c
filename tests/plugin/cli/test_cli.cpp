// The jawsim executable end to end: help, version, exit codes and error messages of
// `jawsim mesh` and `jawsim fem`.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Per process, so that concurrent test runs (other builds, ctest -j) never share files.
const std::filesystem::path kFolder =
    std::filesystem::temp_directory_path() / ("jawsim_cli_test_" + std::to_string(::getpid()));

/// Removes this process's scratch folder after the last test.
class RemoveScratchFolder : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(kFolder); }
};
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchFolder);

/// Runs the built `jawsim` with `arguments` (a shell fragment), capturing stdout and stderr.
CommandResult runJawsim(const std::string& arguments) {
  std::filesystem::create_directories(kFolder);
  // ctest runs the tests of this file in parallel processes: one capture file pair per test.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path out_file = kFolder / (test + ".out.txt");
  const std::filesystem::path err_file = kFolder / (test + ".err.txt");
  const std::string command = std::string("\"") + JAWSIM_EXECUTABLE + "\" " + arguments + " >\"" +
                              out_file.string() + "\" 2>\"" + err_file.string() + "\"";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(out_file);
  result.err = readText(err_file);
  return result;
}

/// A closed unit cube surface (12 triangles, outward normals) or, with `open`, without its top.
void writeCubeObj(const std::filesystem::path& path, bool open) {
  std::ofstream obj(path);
  for (int i = 0; i < 8; ++i) obj << "v " << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
  const int faces[12][3] = {{1, 3, 2}, {2, 3, 4},   // z = 0 (outward −z)
                            {5, 6, 8}, {5, 8, 7},   // z = 1 (top)
                            {1, 2, 6}, {1, 6, 5},   // y = 0
                            {3, 7, 8}, {3, 8, 4},   // y = 1
                            {1, 5, 7}, {1, 7, 3},   // x = 0
                            {2, 4, 8}, {2, 8, 6}};  // x = 1
  for (int f = 0; f < 12; ++f) {
    if (open && (f == 2 || f == 3)) continue;
    obj << "f " << faces[f][0] << " " << faces[f][1] << " " << faces[f][2] << "\n";
  }
}

}  // namespace

TEST(Cli, HelpListsTheSubcommands) {
  const CommandResult result = runJawsim("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* command : {"fem", "mesh", "version", "help"}) {
    EXPECT_NE(result.out.find(std::string("  ") + command), std::string::npos) << result.out;
  }
  EXPECT_EQ(runJawsim("fem --help").exit_code, 0);
  EXPECT_EQ(runJawsim("mesh --help").exit_code, 0);
}

TEST(Cli, Version) {
  const CommandResult result = runJawsim("version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out.rfind("jawsim ", 0), 0u) << result.out;
  EXPECT_NE(result.out.find('.'), std::string::npos);
}

TEST(Cli, UsageErrorsExitWithTwo) {
  for (const char* arguments : {"", "frobnicate", "fem", "fem a.xml b.xml", "fem x.xml --speed 3",
                                "mesh cube.obj", "mesh cube.obj -o out.vtu --min-ratio abc"}) {
    SCOPED_TRACE(arguments);
    const CommandResult result = runJawsim(arguments);
    EXPECT_EQ(result.exit_code, 2);
    if (std::string(arguments).empty()) continue;  // prints the usage
    EXPECT_EQ(result.err.rfind("jawsim: error: ", 0), 0u) << result.err;
  }
}

TEST(Cli, MeshRefusesAnOpenSurface) {
  const std::filesystem::path surface = kFolder / "open_cube.obj";
  std::filesystem::create_directories(kFolder);
  writeCubeObj(surface, /*open=*/true);
  const CommandResult result = runJawsim("mesh \"" + surface.string() + "\" --max-volume 0.01 --min-ratio 1.5 -o \"" +
                                         (kFolder / "open.vtu").string() + "\"");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err.rfind("jawsim: error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("open_cube.obj"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(kFolder / "open.vtu"));
}

TEST(Cli, MeshesAClosedSurface) {
  if (std::string(JAWSIM_TETGEN_EXECUTABLE).empty()) GTEST_SKIP() << "tetgen not installed";
  const std::filesystem::path surface = kFolder / "cube.obj";
  std::filesystem::create_directories(kFolder);
  writeCubeObj(surface, /*open=*/false);
  const std::filesystem::path mesh = kFolder / "cube.vtu";
  std::filesystem::remove(mesh);
  const CommandResult result = runJawsim("mesh \"" + surface.string() + "\" --max-volume 0.01 --min-ratio 1.5 --scale 0.001 -o \"" +
                                         mesh.string() + "\"");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(mesh));
  EXPECT_NE(result.out.find("tets: "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("radius-edge ratio"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("volume: 1e-09"), std::string::npos) << result.out;  // 1 mm³ in m³
  // The 12-triangle cube can only be refined when tetgen may add surface nodes.
  const CommandResult refined = runJawsim("mesh \"" + surface.string() + "\" --max-volume 0.01 --refine-surface -o \"" +
                                          mesh.string() + "\"");
  EXPECT_EQ(refined.exit_code, 0) << refined.err;
  const std::size_t at = refined.out.find("tets: ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stoi(refined.out.substr(at + 6)), 100) << refined.out;
}

TEST(Cli, FemRunsAProblem) {
  const std::filesystem::path out = kFolder / "uniaxial";
  std::filesystem::remove_all(out);
  const CommandResult result = runJawsim("fem \"" + std::string(JAWSIM_SOURCE_DIR) +
                                         "/scenarios/fem/uniaxial_mooney_rivlin.xml\" --out \"" + out.string() + "\"");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("step 5/5"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("status: completed"), std::string::npos) << result.out;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  const CommandResult quiet = runJawsim("fem \"" + std::string(JAWSIM_SOURCE_DIR) +
                                        "/scenarios/fem/uniaxial_mooney_rivlin.xml\" --quiet --out \"" + out.string() + "\"");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out.find("step 1/5"), std::string::npos) << quiet.out;
  EXPECT_NE(quiet.out.find("reaction top"), std::string::npos) << quiet.out;
}

TEST(Cli, FemInputErrorsExitWithTwoAndNameTheLine) {
  std::filesystem::create_directories(kFolder);
  const std::filesystem::path problem = kFolder / "bad.xml";
  std::ofstream(problem) << "<fem_problem name=\"bad\">\n<mesh><box lower=\"0 0 0\" upper=\"1 1 1\" divisions=\"1 1 1\"/></mesh>\n"
                            "<material type=\"mooney-rivlin\" c1=\"-1\" kappa=\"10\"/>\n<static steps=\"1\"/>\n</fem_problem>\n";
  const CommandResult result = runJawsim("fem \"" + problem.string() + "\" --out \"" + (kFolder / "bad").string() + "\"");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err.rfind("jawsim: error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("bad.xml:3"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("Fix:"), std::string::npos) << result.err;
  const CommandResult missing = runJawsim("fem \"" + (kFolder / "nope.xml").string() + "\"");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.xml"), std::string::npos);
}

TEST(Cli, FemRuntimeFailureExitsWithOne) {
  std::string xml = readText(std::string(JAWSIM_SOURCE_DIR) + "/scenarios/fem/uniaxial_mooney_rivlin.xml");
  xml.replace(xml.find("displacement=\"0.5\""), 18, "displacement=\"-1.5\"");
  xml.replace(xml.find("<static steps=\"5\">"), 18, "<static steps=\"2\" max_step_cuts=\"0\">");
  std::filesystem::create_directories(kFolder);
  std::ofstream(kFolder / "crush.xml") << xml;
  const std::filesystem::path out = kFolder / "crush";
  std::filesystem::remove_all(out);
  const CommandResult result = runJawsim("fem \"" + (kFolder / "crush.xml").string() + "\" --quiet --out \"" + out.string() + "\"");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err.rfind("jawsim: error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("step"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("status: failed"), std::string::npos) << result.out;
  EXPECT_NE(readText(out / "summary.json").find("\"failed\""), std::string::npos);
}
