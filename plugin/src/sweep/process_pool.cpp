#include "jawsim/plugin/sweep/process_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "jawsim/fem_disk/core/error.h"

extern char** environ;  // the parent's environment (POSIX)

namespace jawsim::plugin::sweep {

namespace {

using Clock = std::chrono::steady_clock;

/// The parent's environment plus the job's defaults that it lacks, as "NAME=value" strings.
std::vector<std::string> makeEnvironment(const ProcessJob& job) {
  std::vector<std::string> environment;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) environment.emplace_back(*entry);
  for (const auto& [name, value] : job.environment_defaults) {
    if (std::getenv(name.c_str()) == nullptr) environment.push_back(name + "=" + value);
  }
  return environment;
}

std::vector<char*> makePointers(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

/// Starts `job`: stdin from /dev/null, stdout and stderr to its log. Returns the pid, or −1 with
/// the reason in `error`.
pid_t startJob(const ProcessJob& job, std::string* error) {
  JAWSIM_ASSERT(!job.argv.empty());
  std::vector<std::string> argv = job.argv;
  std::vector<std::string> environment = makeEnvironment(job);
  std::vector<char*> argv_pointers = makePointers(argv);
  std::vector<char*> environment_pointers = makePointers(environment);
  const std::string log = job.log_file.string();

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int status = posix_spawn(&pid, argv.front().c_str(), &actions, nullptr, argv_pointers.data(),
                                 environment_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) {
    *error = "cannot start " + argv.front() + " (log " + log + "): " + std::strerror(status);
    return -1;
  }
  return pid;
}

struct Running {
  int job;
  pid_t pid;
  Clock::time_point start;
};

}  // namespace

std::string signalName(int signal) {
  switch (signal) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGQUIT: return "SIGQUIT";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    case SIGFPE: return "SIGFPE";
    case SIGKILL: return "SIGKILL";
    case SIGSEGV: return "SIGSEGV";
    case SIGPIPE: return "SIGPIPE";
    case SIGTERM: return "SIGTERM";
    case SIGBUS: return "SIGBUS";
    default: return "signal " + std::to_string(signal);
  }
}

void runProcessPool(const std::vector<ProcessJob>& jobs, int max_parallel,
                    const std::function<void(const ProcessOutcome&, const PoolState&)>& on_end) {
  JAWSIM_ASSERT(max_parallel >= 1);
  std::vector<Running> running;
  std::size_t next = 0;
  const auto state = [&]() {
    return PoolState{static_cast<int>(running.size()), static_cast<int>(jobs.size() - next)};
  };
  // An exception from on_end (or from the pool itself) must not leave children running: they
  // are stopped with SIGTERM and reaped before it propagates.
  try {
    while (next < jobs.size() || !running.empty()) {
      while (next < jobs.size() && static_cast<int>(running.size()) < max_parallel) {
        const int job = static_cast<int>(next++);
        std::string error;
        const pid_t pid = startJob(jobs[job], &error);
        if (pid < 0) {
          ProcessOutcome outcome;
          outcome.job = job;
          outcome.start_error = error;
          on_end(outcome, state());
          continue;
        }
        running.push_back(Running{job, pid, Clock::now()});
      }
      // Poll our own children (waitpid(-1) would reap the caller's other children too).
      bool any_ended = false;
      for (std::size_t i = 0; i < running.size();) {
        int status = 0;
        const pid_t result = ::waitpid(running[i].pid, &status, WNOHANG);
        if (result == 0 || (result < 0 && errno == EINTR)) {
          ++i;
          continue;
        }
        ProcessOutcome outcome;
        outcome.job = running[i].job;
        outcome.started = true;
        outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - running[i].start).count();
        if (result < 0) {
          outcome.start_error = std::string("waitpid failed: ") + std::strerror(errno);
        } else if (WIFEXITED(status)) {
          outcome.exited = true;
          outcome.exit_code = WEXITSTATUS(status);
        } else if (WIFSIGNALED(status)) {
          outcome.signal = WTERMSIG(status);
        } else {
          ++i;  // stopped or continued: still running
          continue;
        }
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        any_ended = true;
        on_end(outcome, state());
      }
      if (!any_ended && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (...) {
    for (const Running& job : running) ::kill(job.pid, SIGTERM);
    for (const Running& job : running) {
      int status = 0;
      while (::waitpid(job.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    throw;
  }
}

}  // namespace jawsim::plugin::sweep
