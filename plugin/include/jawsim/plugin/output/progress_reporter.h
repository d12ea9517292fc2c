#pragma once
/// @file
/// Progress of a run on the console: on a terminal, one bar redrawn in place with the
/// simulated time, percentage and estimated time left; otherwise (a log file, CI) plain lines
/// at every 10 % so logs stay short.

#include <chrono>
#include <ostream>
#include <string>

namespace jawsim::plugin::output {

class ProgressReporter {
 public:
  /// `total_s` is the simulated duration; `interactive` selects the terminal bar.
  ProgressReporter(std::ostream* out, double total_s, bool interactive);

  /// Reports that the run has reached simulated time `time_s`. Cheap when nothing is drawn.
  void update(double time_s);
  /// Ends the bar (a newline on a terminal).
  void finish();

 private:
  std::ostream* out_;
  double total_s_;
  bool interactive_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int next_decile_ = 1;
  bool drew_ = false;
};

/// "1 m 05 s", "12.3 s", "850 ms".
std::string formatDuration(double seconds);

}  // namespace jawsim::plugin::output
