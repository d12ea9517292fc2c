#include "jawsim/plugin/output/progress_reporter.h"

#include <cmath>
#include <cstdio>

namespace jawsim::plugin::output {

ProgressReporter::ProgressReporter(std::ostream* out, double total_s, bool interactive)
    : out_(out), total_s_(total_s), interactive_(interactive),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

std::string formatDuration(double seconds) {
  char text[64];
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 1) {
    std::snprintf(text, sizeof(text), "%.0f ms", seconds * 1e3);
  } else if (seconds < 60) {
    std::snprintf(text, sizeof(text), "%.1f s", seconds);
  } else {
    const int minutes = static_cast<int>(seconds / 60);
    std::snprintf(text, sizeof(text), "%d min %02d s", minutes,
                  static_cast<int>(seconds - 60.0 * minutes));
  }
  return text;
}

void ProgressReporter::update(double time_s) {
  if (out_ == nullptr || total_s_ <= 0) return;
  const double fraction = std::min(1.0, std::max(0.0, time_s / total_s_));
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double remaining_s = fraction > 0 ? elapsed_s * (1 - fraction) / fraction : NAN;
  char line[160];
  if (interactive_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    std::snprintf(line, sizeof(line), "\r[%s] %5.1f%%  t = %.3f / %.3f s  ETA %s   ",
                  bar.c_str(), 100 * fraction, time_s, total_s_, formatDuration(remaining_s).c_str());
    *out_ << line << std::flush;
    drew_ = true;
    return;
  }
  while (next_decile_ <= 10 && fraction >= next_decile_ / 10.0 - 1e-12) {
    std::snprintf(line, sizeof(line), "progress %3d%%  t = %.3f s  elapsed %s  ETA %s\n",
                  10 * next_decile_, time_s, formatDuration(elapsed_s).c_str(),
                  formatDuration(remaining_s).c_str());
    *out_ << line;
    ++next_decile_;
  }
}

void ProgressReporter::finish() {
  if (out_ != nullptr && interactive_ && drew_) *out_ << "\n" << std::flush;
}

}  // namespace jawsim::plugin::output
