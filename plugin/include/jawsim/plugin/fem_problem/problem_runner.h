#pragma once
/// @file
/// Runs a standalone FE problem and writes its results (`jawsim fem`):
///  - static: load steps with Newton (failed steps are retried as half steps), or
///  - dynamic: backward-Euler steps (an inverted element halves the step);
/// writing to the output folder, every file atomically:
///  - `<name>_NNNN.vtu` per output step (point data: displacement [m], von_mises_nodal [Pa];
///    cell data: von_mises [Pa], max_principal [Pa], cauchy_stress [Pa, 9 components row-major],
///    J) and `<name>.pvd` listing them with their times;
///  - `reactions.sto`: per constrained node set the reaction force [N] Σ −(f_int + f_ext) over
///    its constrained DOFs (dynamics: also minus inertia and damping), and the total applied
///    force, one row per step (time 0 included);
///  - `summary.json`: mesh, steps, Newton iterations, wall time, peak stresses, final
///    reactions, mesh quality, and "status" ("completed" or "failed").
/// After a failure every file written is complete and consistent with the steps that
/// converged; summary.json says "failed" and why, and FemRunError is thrown.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/plugin/fem_problem/fem_problem.h"

namespace jawsim::plugin::fem_problem {

struct FemRunOptions {
  std::filesystem::path output_dir;  ///< created if absent
  /// Receives one human-readable line per step and per phase; may be empty.
  std::function<void(const std::string&)> progress;
  /// Assembly threads (0: the OpenMP default). Results do not depend on it; on a loaded
  /// machine 1 can be much faster than spinning OpenMP threads.
  int num_threads = 0;
};

/// The key results of a run (also written to summary.json).
struct FemRunSummary {
  std::string status;             ///< "completed" or "failed"
  int num_nodes = 0;
  int num_tets = 0;
  int completed_steps = 0;        ///< solved increments (cut steps count each part)
  int step_cuts = 0;
  int newton_iterations = 0;      ///< total over all steps
  int indefinite_solves = 0;      ///< Newton solves that used LU: the tangent was not positive definite
  double end_time_s = 0;          ///< the last time reached
  double wall_time_s = 0;
  double peak_von_mises_pa = 0;   ///< over all elements and steps
  double peak_max_principal_pa = 0;
  std::vector<std::string> reaction_sets;
  std::vector<Eigen::Vector3d> final_reactions_n;  ///< parallel to reaction_sets
  std::vector<std::filesystem::path> files;        ///< every file written
};

/// A run that stopped before its end (non-convergence, an inverted element). The partial
/// results are already written and labelled; `summary()` describes them.
class FemRunError : public std::runtime_error {
 public:
  FemRunError(const std::string& message, FemRunSummary summary)
      : std::runtime_error(message), summary_(std::move(summary)) {}
  const FemRunSummary& summary() const { return summary_; }

 private:
  FemRunSummary summary_;
};

/// Runs `problem` and writes its results to `options.output_dir`. Throws InputError for input
/// found wrong while setting up (empty node sets, bad mesh), FemRunError when the solution
/// fails, with the partial results written.
FemRunSummary runFemProblem(const FemProblem& problem, const FemRunOptions& options);

/// The default output folder of a problem: results/<problem name>.
std::filesystem::path defaultOutputDir(const FemProblem& problem);

}  // namespace jawsim::plugin::fem_problem
