#pragma once
/// @file
/// A pool of child processes: runs a list of commands, at most N at a time, each with its
/// standard output and error in a log file, and reports each as it ends. POSIX (posix_spawn,
/// waitpid); nothing here knows about sweeps.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace jawsim::plugin::sweep {

/// One command to run.
struct ProcessJob {
  std::vector<std::string> argv;       ///< argv[0] is the program's path (not searched in PATH)
  std::filesystem::path log_file;      ///< stdout and stderr go here (created or truncated)
  /// Environment variables given to the child unless the parent's environment has them already
  /// (e.g. OMP_NUM_THREADS=1); the rest of the parent's environment is passed on unchanged.
  std::vector<std::pair<std::string, std::string>> environment_defaults;
};

/// How one job ended.
struct ProcessOutcome {
  int job = -1;              ///< its index in the job list
  bool started = false;      ///< false: posix_spawn failed (start_error says why)
  std::string start_error;
  bool exited = false;       ///< it exited (exit_code holds the status)
  int exit_code = -1;
  int signal = 0;            ///< it was killed by this signal (exited is false)
  double wall_time_s = 0;    ///< from the start to the moment the pool saw it end [s]
};

/// The pool's state when a job ended.
struct PoolState {
  int running = 0;  ///< jobs still running
  int waiting = 0;  ///< jobs not started yet
};

/// Runs `jobs` in list order, at most `max_parallel` (≥ 1) at a time, and calls `on_end` in the
/// calling thread as each job ends (in the order they end). Returns when every job has ended.
/// Children are reaped by their pids only, so other children of the caller are left alone. When
/// `on_end` throws, the jobs still running are stopped (SIGTERM), reaped, and the exception goes on.
void runProcessPool(const std::vector<ProcessJob>& jobs, int max_parallel,
                    const std::function<void(const ProcessOutcome&, const PoolState&)>& on_end);

/// "SIGKILL", "SIGSEGV", ... ("signal N" for others).
std::string signalName(int signal);

}  // namespace jawsim::plugin::sweep
