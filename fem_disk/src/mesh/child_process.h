#pragma once
// Private: runs a program as a child process (no shell), its output captured in a file.

#include <string>
#include <vector>

namespace jawsim::fem::mesh_detail {

struct ChildProcessResult {
  int spawn_errno = 0;  ///< non-zero when the program could not be started (e.g. ENOENT)
  bool exited = false;  ///< true when it exited normally; then exit_code is valid
  int exit_code = 0;
  int signal = 0;       ///< the signal that ended it, when !exited
  std::string output;   ///< its stdout and stderr, interleaved
};

/// Runs `arguments[0]` (searched on PATH when it has no '/') with `arguments`, stdin from
/// /dev/null, stdout and stderr to `log_path`, and waits for it.
ChildProcessResult runChildProcess(const std::vector<std::string>& arguments,
                                   const std::string& log_path);

}  // namespace jawsim::fem::mesh_detail
