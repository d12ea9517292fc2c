#pragma once
/// @file
/// The `jawsim` command line (docs/cli.md): subcommands `run`, `sweep`, `report`, `validate`,
/// `convert`, `make-model`, `mesh`, `fem`, `version`, `help`.
/// Lives in the library so that tests can run it in-process; plugin/cli/main.cpp only calls
/// runCli. Exit codes: 0 success, 1 runtime failure (a run that did not converge, an I/O
/// failure; for `validate`, an invalid model), 2 input or usage error. Errors go to `err` as
/// one line starting "jawsim: error: ".

#include <ostream>
#include <string>
#include <vector>

namespace jawsim::plugin::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitInputError = 2;

/// What the caller knows of the console that `out` writes to.
struct Terminal {
  bool out_is_terminal = false;   ///< draw progress bars in place instead of printing lines
};

/// Runs the command line `args` (without the program name), printing to `out` and `err`.
/// Returns the exit code; never throws.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
           Terminal terminal = {});

/// The top-level help text (lists every subcommand).
std::string usageText();

}  // namespace jawsim::plugin::cli
