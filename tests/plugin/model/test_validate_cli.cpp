// `jawsim validate` through the built executable: exit codes (0 valid, 1 invalid, 2 usage),
// the summary on stdout, warnings and the error message on stderr, and --strict.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "model_test_support.h"

namespace jawsim::plugin::model {
namespace {

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

CommandResult runJawsim(const std::string& arguments) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto out_file = test::scratchFolder() / (test + ".out.txt");
  const auto err_file = test::scratchFolder() / (test + ".err.txt");
  const std::string command = std::string("\"") + JAWSIM_EXECUTABLE + "\" " + arguments + " >\"" +
                              out_file.string() + "\" 2>\"" + err_file.string() + "\"";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = test::readText(out_file);
  result.err = test::readText(err_file);
  return result;
}

std::string quoted(const std::filesystem::path& path) { return "\"" + path.string() + "\""; }

TEST(ValidateCli, AGoodModelIsValidAndSummarised) {
  const auto path = test::writeHandcraftedModel("cli_good", "mm");
  const CommandResult result = runJawsim("validate " + quoted(path));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  for (const char* expected : {"model 'handcrafted'", "bodies: 3", "muscles: 3", "Fmax [N]", "m1", "lig",
                               "tmj_left", "valid: ", "(0 warnings)"}) {
    EXPECT_NE(result.out.find(expected), std::string::npos) << expected << " missing in\n" << result.out;
  }
}

TEST(ValidateCli, AnInvalidModelExitsWithOneAndNamesTheElement) {
  test::writeText("cli_bad_fossa.obj", test::fossaObj(1000.0));
  const std::string text = test::replaced(test::handcraftedModel("mm", "cli_bad_fossa.obj"), "max_force_N=\"40\"",
                                          "max_force_N=\"-40\"");
  const auto path = test::writeText("cli_bad.urdf", text);
  const CommandResult result = runJawsim("validate " + quoted(path));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.out, "");
  const std::string expected = "jawsim: error: " + path.string() + ":" +
                               std::to_string(test::lineOf(text, "<muscle name=\"m2\"")) +
                               " <muscle name='m2'>: attribute 'max_force_N' is -40";
  EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("Fix: "), std::string::npos) << result.err;
}

TEST(ValidateCli, WarningsGoToStderrAndStrictMakesThemErrors) {
  test::writeText("cli_warn_fossa.obj", test::fossaObj(1000.0));
  const std::string text = test::replaced(test::handcraftedModel("mm", "cli_warn_fossa.obj"), "<muscle name=\"m3\"",
                                          "<muscle colour=\"red\" name=\"m3\"");
  const auto path = test::writeText("cli_warn.urdf", text);
  const CommandResult lenient = runJawsim("validate " + quoted(path));
  EXPECT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_NE(lenient.err.find("jawsim: warning: "), std::string::npos) << lenient.err;
  EXPECT_NE(lenient.err.find("<muscle name='m3'>: unknown attribute 'colour'"), std::string::npos) << lenient.err;
  EXPECT_NE(lenient.out.find("(1 warning)"), std::string::npos) << lenient.out;

  const CommandResult strict = runJawsim("validate --strict " + quoted(path));
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_NE(strict.err.find("jawsim: error: "), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("unknown attribute 'colour'"), std::string::npos) << strict.err;
}

TEST(ValidateCli, MissingFileIsInvalidAndUsageErrorsExitWithTwo) {
  const CommandResult missing = runJawsim("validate " + quoted(test::scratchFolder() / "nope.urdf"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot open the file"), std::string::npos) << missing.err;

  const CommandResult none = runJawsim("validate");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("give exactly one MODEL.urdf"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("jawsim validate --help"), std::string::npos) << none.err;
  const CommandResult option = runJawsim("validate model.urdf --fast");
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.err.find("unknown option '--fast'"), std::string::npos) << option.err;

  const CommandResult help = runJawsim("validate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: jawsim validate MODEL.urdf [--strict]"), std::string::npos) << help.out;
  const CommandResult top = runJawsim("--help");
  EXPECT_NE(top.out.find("  validate MODEL.urdf"), std::string::npos) << top.out;
}

}  // namespace
}  // namespace jawsim::plugin::model
