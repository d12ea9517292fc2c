#pragma once
/// @file
/// RunRecorder: samples a running JawSystem into the OpenSim Storage tables of a run
/// (states.sto, muscles.sto, ligaments.sto, contact.sto) and keeps the running extremes that
/// summary.json reports. Column labels carry their SI unit; the layout is documented in
/// docs/scenario-format.md ("Outputs").

#include <filesystem>
#include <string>

#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_writer.h"

namespace SimTK {
class State;
}

namespace jawsim::plugin::system {
class JawSystem;
}

namespace jawsim::plugin::output {

/// Which tables a run writes.
struct RecordedTables {
  bool states = true, muscles = true, ligaments = true, contact = true;
};

class RunRecorder {
 public:
  /// Sets up the column labels of the tables `tables` enables from `system`'s model; `system`
  /// must outlive the recorder.
  RunRecorder(const system::JawSystem& system, RecordedTables tables);

  /// Appends one row to every table from `state`, realized to Acceleration (so that the
  /// excitations and forces are current), labelled `time_s` (the sample's nominal time, which
  /// the state's time matches up to the round-off of summed steps). Updates the extremes.
  void record(const SimTK::State& state, double time_s);

  /// Writes the enabled tables into `dir` atomically (each to a temporary name, renamed when
  /// complete).
  void writeTables(const std::filesystem::path& dir) const;

  /// The recorded extremes as summary keys (SI): max/final inter-incisal gap, max bite force,
  /// max TMJ reaction per side, final condyle displacement per side.
  void addSummaryKeys(JsonValue* summary) const;

  /// The tables recorded so far (states.sto, muscles.sto, ligaments.sto, contact.sto; see
  /// docs/scenario-format.md); a disabled table stays empty.
  const StoTable& getStates() const { return states_; }
  const StoTable& getMuscles() const { return muscles_; }
  const StoTable& getLigaments() const { return ligaments_; }
  const StoTable& getContact() const { return contact_; }
  /// Rows recorded so far and the time of the last one [s] (0 before any).
  long long getNumSamples() const { return num_samples_; }
  double getLastTime() const { return last_time_s_; }
  /// The largest inter-incisal gap recorded [m] (0 before any row).
  double getMaxInterincisalGap() const { return max_gap_m_; }
  /// The largest total bite force recorded, bite planes plus tooth contacts [N].
  double getMaxBiteForce() const { return max_bite_force_N_; }

 private:
  const system::JawSystem& system_;
  RecordedTables tables_;
  StoTable states_, muscles_, ligaments_, contact_;
  double max_gap_m_ = 0, final_gap_m_ = 0, max_bite_force_N_ = 0;
  double max_tmj_left_N_ = 0, max_tmj_right_N_ = 0;
  bool has_condyles_ = false;
  double condyle_start_[2][3] = {};   ///< [left|right][xyz] m, at the first sample
  double condyle_last_[2][3] = {};
  double max_disk_pressure_pa_ = 0;     ///< over every disk contact and sample
  double max_disk_penetration_m_ = 0;
  bool recorded_any_ = false;
  long long num_samples_ = 0;
  double last_time_s_ = 0;
};

}  // namespace jawsim::plugin::output
