// The `jawsim` executable: everything lives in jawsim::plugin::cli so it can be tested.
#include <iostream>
#include <string>
#include <vector>

#include "jawsim/plugin/cli/cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return jawsim::plugin::cli::runCli(args, std::cout, std::cerr);
}
