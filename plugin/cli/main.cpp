// The `jawsim` executable: everything lives in jawsim::plugin::cli so it can be tested.
#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "jawsim/plugin/cli/cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // Debian's Simbody 3.7 is a debug build whose cable paths print their internals to
  // std::cout at every update. jawsim writes its own output through a stream of its own on the
  // same stdout buffer and mutes std::cout, so that results and progress stay readable.
  std::ostream out(std::cout.rdbuf());
  std::cout.rdbuf(nullptr);
  const jawsim::plugin::cli::Terminal terminal{::isatty(STDOUT_FILENO) == 1};
  return jawsim::plugin::cli::runCli(args, out, std::cerr, terminal);
}
