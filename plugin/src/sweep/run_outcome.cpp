#include "jawsim/plugin/sweep/run_outcome.h"

#include <fstream>

#include "jawsim/plugin/output/json_reader.h"

namespace jawsim::plugin::sweep {

namespace fs = std::filesystem;
using output::JsonValue;

namespace {

/// The last non-empty line of a log file ("" when none).
std::string readLastLine(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

std::optional<RunRecord> readFinishedRun(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_regular_file(dir / "summary.json", error)) return std::nullopt;
  JsonValue summary;
  try {
    summary = output::readJsonFile(dir / "summary.json");
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const JsonValue* status = summary.find("status");
  if (status == nullptr || status->kind() != JsonValue::Kind::kString ||
      (status->asString() != "completed" && status->asString() != "failed")) {
    return std::nullopt;
  }
  RunRecord run;
  run.completed = status->asString() == "completed";
  if (!run.completed) {
    const JsonValue* message = summary.find("error");
    run.reason = message && message->kind() == JsonValue::Kind::kString && !message->asString().empty()
                     ? message->asString()
                     : "the run failed (summary.json gives no reason)";
  }
  if (const JsonValue* wall = summary.find("wall_time_s"); wall && wall->kind() == JsonValue::Kind::kNumber) {
    run.wall_time_s = wall->asNumber();
  }
  return run;
}

RunRecord describeEndedRun(const ProcessOutcome& outcome, const fs::path& dir) {
  RunRecord run;
  run.wall_time_s = outcome.wall_time_s;
  if (!outcome.started || !outcome.start_error.empty()) {
    run.reason = outcome.start_error;
    return run;
  }
  const std::optional<RunRecord> summary = readFinishedRun(dir);
  if (summary && summary->wall_time_s) run.wall_time_s = summary->wall_time_s;
  if (outcome.exited && outcome.exit_code == 0) {
    run.completed = summary && summary->completed;
    if (!run.completed) run.reason = "jawsim run exited with 0 but left no completed summary.json";
    return run;
  }
  if (summary && !summary->completed) {
    run.reason = summary->reason;
    return run;
  }
  run.reason = outcome.exited ? "jawsim run exited with " + std::to_string(outcome.exit_code)
                              : "jawsim run was killed by " + signalName(outcome.signal);
  // The child's own error line, without the "jawsim: error: " that every error line starts with.
  const std::string last_line = readLastLine(dir / "run.log");
  const std::string prefix = "jawsim: error: ";
  if (!last_line.empty()) {
    run.reason += ": " + (last_line.rfind(prefix, 0) == 0 ? last_line.substr(prefix.size()) : last_line);
  }
  return run;
}

}  // namespace jawsim::plugin::sweep
