#include "jawsim/plugin/fem_problem/problem_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/dynamics/backward_euler.h"
#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/fem_disk/post/mesh_quality.h"
#include "jawsim/fem_disk/post/nodal_average.h"
#include "jawsim/fem_disk/post/stress_measures.h"
#include "jawsim/fem_disk/solver/static_solver.h"
#include "jawsim/plugin/fem_problem/data_log_writer.h"
#include "jawsim/plugin/fem_problem/problem_setup.h"
#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_writer.h"

namespace jawsim::plugin::fem_problem {

namespace {

using Clock = std::chrono::steady_clock;
using output::JsonValue;

std::string formatNumber(double value, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << value;
  return os.str();
}

JsonValue vectorJson(const Eigen::Vector3d& v) { return JsonValue::array({v.x(), v.y(), v.z()}); }

JsonValue statsJson(const fem::QualityStats& stats) {
  return JsonValue::object().set("min", stats.min).set("mean", stats.mean).set("max", stats.max);
}

/// One run: the solution state, the result tables and the files written so far.
class ProblemRun {
 public:
  ProblemRun(const FemProblem& problem, PreparedFemProblem prepared, const FemRunOptions& options)
      : problem_(problem),
        prepared_(std::move(prepared)),
        model_(*prepared_.model),
        options_(options),
        data_(model_),
        start_(Clock::now()) {
    std::filesystem::create_directories(options_.output_dir);
    // summary.json is written last: a stale one must not vouch for this run while it goes on.
    std::filesystem::remove(options_.output_dir / "summary.json");
    summary_.status = "running";
    summary_.num_nodes = model_.numNodes();
    summary_.num_tets = model_.numElements();
    for (const ReactionGroup& group : prepared_.reaction_groups) summary_.reaction_sets.push_back(group.node_set);
    summary_.final_reactions_n.assign(summary_.reaction_sets.size(), Eigen::Vector3d::Zero());

    reactions_.name = problem_.name + "_reactions";
    for (const std::string& set : summary_.reaction_sets) {
      for (const char* axis : {"x", "y", "z"}) reactions_.column_labels.push_back(set + "_F" + axis + "_N");
    }
    for (const char* axis : {"x", "y", "z"}) reactions_.column_labels.push_back(std::string("applied_F") + axis + "_N");

    if (!problem_.data_logs.empty()) {
      data_logs_.emplace(problem_, prepared_, options_.output_dir);
      for (const DataLogRequest& log : problem_.data_logs) {
        // A stale log from an earlier run must not pass for this one's.
        std::filesystem::remove(options_.output_dir / log.file);
      }
    }
    quality_ = fem::calcMeshQuality(model_.getRestMesh());
    x_ = model_.getRestPositions();
    v_ = Eigen::VectorXd::Zero(model_.numDofs());
  }

  FemRunSummary run() {
    for (const std::string& note : problem_.notes) say("note: " + note);
    say("mesh: " + std::to_string(summary_.num_nodes) + " nodes, " + std::to_string(summary_.num_tets) +
        " tets, volume " + formatNumber(quality_.volume) + " m^3; material " + model_.getMaterial().getName());
    recordStep(0, 0.0, Eigen::VectorXd::Zero(model_.numDofs()), /*force_output=*/true);
    try {
      if (const auto* statics = std::get_if<StaticAnalysis>(&problem_.analysis)) {
        runStatic(*statics);
      } else {
        runDynamic(std::get<DynamicAnalysis>(problem_.analysis));
      }
    } catch (const StepFailure& failure) {
      summary_.status = "failed";
      failure_ = failure.what();
      finish();
      throw FemRunError(failure_, summary_);
    }
    summary_.status = "completed";
    finish();
    return summary_;
  }

 private:
  struct StepFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

  void say(const std::string& line) const {
    if (options_.progress) options_.progress(line);
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // --- static --------------------------------------------------------------------------
  void runStatic(const StaticAnalysis& analysis) {
    const int steps = analysis.num_steps;
    for (int step = 1; step <= steps; ++step) {
      const double t_from = analysis.end_time_s * (step - 1) / steps;
      const double t_to = analysis.end_time_s * step / steps;
      int iterations = 0;
      const bool ok = solveStaticIncrement(analysis, t_from, t_to, 0, &iterations);
      if (!ok) {
        throw StepFailure("static step " + std::to_string(step) + " of " + std::to_string(steps) +
                          " (t = " + formatNumber(t_to) + " s) failed after " +
                          std::to_string(analysis.max_step_cuts) + " step cuts: " + last_failure_ +
                          ". Fix: use more <static steps>, a larger max_iterations, or check the loads");
      }
      summary_.completed_steps = step;
      summary_.end_time_s = t_to;
      calcFemState(model_, x_, fem::AssemblyOutput::kForce, &data_);
      const fem::StaticLoad load = evaluateLoad(problem_, prepared_, t_to);
      const Eigen::VectorXd residual = data_.internal_force + load.external_force_n;
      recordStep(step, t_to, load.external_force_n, step == steps, &residual);
      say("step " + std::to_string(step) + "/" + std::to_string(steps) + "  t = " + formatNumber(t_to) +
          " s  Newton iterations " + std::to_string(iterations) + "  max von Mises " +
          formatNumber(last_peak_von_mises_) + " Pa");
    }
  }

  bool solveStaticIncrement(const StaticAnalysis& analysis, double t_from, double t_to, int depth,
                            int* iterations) {
    const Eigen::VectorXd x_start = x_;
    const fem::StaticLoad load = evaluateLoad(problem_, prepared_, t_to);
    const fem::NewtonReport report = fem::solveStaticEquilibrium(model_, load, analysis.newton, &x_);
    summary_.newton_iterations += report.iterations;
    summary_.indefinite_solves += report.indefinite_fallbacks;
    *iterations += report.iterations;
    if (report.converged) return true;
    x_ = x_start;
    last_failure_ = report.failure;
    if (depth >= analysis.max_step_cuts) return false;
    ++summary_.step_cuts;
    say("  t = " + formatNumber(t_to) + " s: " + report.failure + "; retrying as two half steps");
    const double t_mid = 0.5 * (t_from + t_to);
    return solveStaticIncrement(analysis, t_from, t_mid, depth + 1, iterations) &&
           solveStaticIncrement(analysis, t_mid, t_to, depth + 1, iterations);
  }

  // --- dynamic -------------------------------------------------------------------------
  void runDynamic(const DynamicAnalysis& analysis) {
    fem::BackwardEulerIntegrator integrator(model_, analysis.integrator);
    fem::FemBodyState state{x_, v_};
    const int steps = std::max(1, static_cast<int>(std::ceil(analysis.duration_s / analysis.time_step_s - 1e-9)));
    for (int step = 1; step <= steps; ++step) {
      const double t_from = std::min(analysis.duration_s, analysis.time_step_s * (step - 1));
      const double t_to = step == steps ? analysis.duration_s : analysis.time_step_s * step;
      int iterations = 0;
      double last_h = t_to - t_from;
      if (!stepDynamic(analysis, &integrator, t_from, t_to, 0, &state, &iterations, &last_h)) {
        throw StepFailure("dynamic step " + std::to_string(step) + " of " + std::to_string(steps) +
                          " (t = " + formatNumber(t_to) + " s) failed after " +
                          std::to_string(analysis.max_step_cuts) + " step cuts: " + last_failure_ +
                          (analysis.integrator.mode == fem::BackwardEulerMode::kFullNewton
                               ? ". Fix: use a smaller time_step or a larger velocity_tolerance"
                               : ". Fix: use a smaller time_step, or mode=\"full\""));
      }
      x_ = state.x;
      summary_.completed_steps = step;
      summary_.end_time_s = t_to;
      // The reaction includes inertia and damping: R = M a + D v − f_int − f_ext, where a is
      // the acceleration of the last (sub)step and D the damping that step used.
      calcFemState(model_, state.x, fem::AssemblyOutput::kForce, &data_);
      const fem::StaticLoad load = evaluateLoad(problem_, prepared_, t_to);
      const Eigen::VectorXd acceleration = (state.v - last_v_before_substep_) / last_h;
      Eigen::VectorXd residual = data_.internal_force + load.external_force_n -
                                 integrator.calcInertiaForce(acceleration) - integrator.calcDampingForce(state.v);
      const bool output_now = step % problem_.output.every_n_steps == 0 || step == steps;
      recordStep(step, t_to, load.external_force_n, step == steps, &residual, output_now);
      if (output_now) {
        say("step " + std::to_string(step) + "/" + std::to_string(steps) + "  t = " + formatNumber(t_to) +
            " s  Newton iterations " + std::to_string(iterations) + "  max von Mises " +
            formatNumber(last_peak_von_mises_) + " Pa");
      }
    }
  }

  bool stepDynamic(const DynamicAnalysis& analysis, fem::BackwardEulerIntegrator* integrator, double t_from,
                   double t_to, int depth, fem::FemBodyState* state, int* iterations, double* last_h) {
    const double h = t_to - t_from;
    const fem::StaticLoad load = evaluateLoad(problem_, prepared_, t_to);
    std::vector<double> velocities(load.fixed_dofs.size());
    for (std::size_t k = 0; k < load.fixed_dofs.size(); ++k) {
      // The velocity that lands each constrained DOF exactly on its target at t_to.
      velocities[k] = (load.fixed_positions_m[k] - state->x[load.fixed_dofs[k]]) / h;
    }
    const fem::FemBodyState saved = *state;
    const fem::StepReport report = integrator->step(h, load.fixed_dofs, velocities, load.external_force_n, state);
    summary_.newton_iterations += report.newton_iterations;
    *iterations += report.newton_iterations;
    if (report.ok) {
      last_v_before_substep_ = saved.v;
      *last_h = h;
      return true;
    }
    *state = saved;
    last_failure_ = report.failure.empty() ? "element " + std::to_string(report.first_invalid_element) + " inverted"
                                           : report.failure;
    if (depth >= analysis.max_step_cuts) return false;
    ++summary_.step_cuts;
    say("  t = " + formatNumber(t_to) + " s: " + last_failure_ + "; retrying as two half steps");
    const double t_mid = 0.5 * (t_from + t_to);
    return stepDynamic(analysis, integrator, t_from, t_mid, depth + 1, state, iterations, last_h) &&
           stepDynamic(analysis, integrator, t_mid, t_to, depth + 1, state, iterations, last_h);
  }

  // --- results -------------------------------------------------------------------------
  /// Records the reactions of a solved step and, when due, writes its .vtu frame; then
  /// rewrites reactions.sto and the .pvd so that they are always complete.
  void recordStep(int step, double t, const Eigen::VectorXd& external_force, bool is_last,
                  const Eigen::VectorXd* residual = nullptr, std::optional<bool> output_now = std::nullopt) {
    std::vector<double> row;
    if (residual != nullptr) {
      const std::vector<Eigen::Vector3d> reactions = calcReactions(prepared_, *residual);
      summary_.final_reactions_n = reactions;
      for (const Eigen::Vector3d& r : reactions) row.insert(row.end(), {r.x(), r.y(), r.z()});
    } else {
      row.assign(3 * prepared_.reaction_groups.size(), 0.0);
    }
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();
    for (int node = 0; node < model_.numNodes(); ++node) applied += external_force.segment<3>(3 * node);
    row.insert(row.end(), {applied.x(), applied.y(), applied.z()});
    reactions_.appendRow(t, row);

    // Stresses every step (for the peaks), the .vtu only on output steps.
    const std::vector<Eigen::Matrix3d> stresses = fem::calcElementCauchyStress(model_, x_);
    Eigen::VectorXd von_mises(model_.numElements());
    Eigen::VectorXd max_principal(model_.numElements());
    for (int e = 0; e < model_.numElements(); ++e) {
      von_mises[e] = fem::calcVonMisesStress(stresses[static_cast<std::size_t>(e)]);
      max_principal[e] = fem::calcMaxPrincipalStress(stresses[static_cast<std::size_t>(e)]);
    }
    last_peak_von_mises_ = von_mises.size() > 0 ? von_mises.maxCoeff() : 0.0;
    summary_.peak_von_mises_pa = std::max(summary_.peak_von_mises_pa, last_peak_von_mises_);
    summary_.peak_max_principal_pa =
        std::max(summary_.peak_max_principal_pa, max_principal.size() > 0 ? max_principal.maxCoeff() : 0.0);

    if (data_logs_) writeDataLogs(step, t, stresses, residual);

    const bool write_frame = problem_.output.write_vtu &&
                             (output_now.value_or(step % problem_.output.every_n_steps == 0) || is_last || step == 0);
    if (write_frame) {
      writeFrame(step, t, stresses, von_mises, max_principal);
    }
    const std::filesystem::path sto = options_.output_dir / "reactions.sto";
    output::writeStoFile(sto, reactions_);
    noteFile(sto);
  }

  /// Appends this step to every FEBio logfile table. Reactions: −residual on constrained DOFs.
  void writeDataLogs(int step, double t, const std::vector<Eigen::Matrix3d>& stresses,
                     const Eigen::VectorXd* residual) {
    Eigen::VectorXd reactions = Eigen::VectorXd::Zero(model_.numDofs());
    if (residual != nullptr) {
      for (const ConstrainedDof& constrained : prepared_.constraints) {
        reactions[constrained.dof] = -(*residual)[constrained.dof];
      }
    }
    Eigen::VectorXd element_J;
    if (data_logs_->needsElementData()) {
      calcFemState(model_, x_, fem::AssemblyOutput::kEnergy, &data_);
      element_J = data_.element_J;
    }
    DataLogSample sample;
    sample.step = step;
    sample.time_s = t;
    sample.positions = &x_;
    sample.reactions = &reactions;
    sample.cauchy_stress = &stresses;
    sample.element_J = &element_J;
    data_logs_->record(sample);
    for (const std::filesystem::path& file : data_logs_->files()) noteFile(file);
  }

  void writeFrame(int step, double t, const std::vector<Eigen::Matrix3d>& stresses,
                  const Eigen::VectorXd& von_mises, const Eigen::VectorXd& max_principal) {
    const int N = model_.numNodes();
    const int E = model_.numElements();
    calcFemState(model_, x_, fem::AssemblyOutput::kEnergy, &data_);  // element J at x
    fem::FieldData displacement{"displacement", 3, {}};
    const Eigen::VectorXd u = x_ - model_.getRestPositions();
    displacement.values.assign(u.data(), u.data() + u.size());
    const Eigen::VectorXd nodal_von_mises =
        fem::averageElementsToNodes(model_.getRestMesh(), von_mises, model_.getRestVolumes());
    fem::FieldData nodal_vm{"von_mises_nodal", 1, {}};
    nodal_vm.values.assign(nodal_von_mises.data(), nodal_von_mises.data() + N);
    fem::FieldData vm{"von_mises", 1, {}};
    vm.values.assign(von_mises.data(), von_mises.data() + E);
    fem::FieldData principal{"max_principal", 1, {}};
    principal.values.assign(max_principal.data(), max_principal.data() + E);
    fem::FieldData cauchy{"cauchy_stress", 9, {}};
    cauchy.values.reserve(static_cast<std::size_t>(9 * E));
    for (const Eigen::Matrix3d& sigma : stresses) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) cauchy.values.push_back(sigma(i, j));
      }
    }
    fem::FieldData volume_ratio{"J", 1, {}};
    volume_ratio.values.assign(data_.element_J.data(), data_.element_J.data() + E);

    // The frame holds the rest mesh with the displacement field (ParaView: "Warp By Vector").
    fem::VtuFields fields;
    fields.point_data = {displacement, nodal_vm};
    fields.cell_data = {vm, principal, cauchy, volume_ratio};
    char name[64];
    std::snprintf(name, sizeof(name), "_%04d.vtu", step);
    const std::string file = problem_.name + name;
    fem::writeVtu((options_.output_dir / file).string(), model_.getRestMesh(), fields);
    noteFile(options_.output_dir / file);
    frames_.push_back(fem::PvdFrame{t, file});
    const std::filesystem::path pvd = options_.output_dir / (problem_.name + ".pvd");
    fem::writePvd(pvd.string(), frames_);
    noteFile(pvd);
  }

  void noteFile(const std::filesystem::path& path) {
    if (std::find(summary_.files.begin(), summary_.files.end(), path) == summary_.files.end()) {
      summary_.files.push_back(path);
    }
  }

  void finish() {
    summary_.wall_time_s = elapsed();
    JsonValue json = JsonValue::object();
    json.set("problem", problem_.name)
        .set("source", problem_.source_file.string())
        .set("status", summary_.status);
    if (!failure_.empty()) json.set("failure", failure_);
    json.set("analysis", std::holds_alternative<StaticAnalysis>(problem_.analysis) ? "static" : "dynamic")
        .set("material", model_.getMaterial().getName())
        .set("nodes", summary_.num_nodes)
        .set("tets", summary_.num_tets)
        .set("dofs", model_.numDofs())
        .set("steps", summary_.completed_steps)
        .set("steps_requested", requestedSteps())
        .set("step_cuts", summary_.step_cuts)
        .set("newton_iterations", summary_.newton_iterations)
        .set("indefinite_solves", summary_.indefinite_solves)
        .set("end_time_s", summary_.end_time_s)
        .set("wall_time_s", summary_.wall_time_s)
        .set("peak_von_mises_pa", summary_.peak_von_mises_pa)
        .set("peak_max_principal_pa", summary_.peak_max_principal_pa);
    JsonValue reactions = JsonValue::object();
    for (std::size_t i = 0; i < summary_.reaction_sets.size(); ++i) {
      reactions.set(summary_.reaction_sets[i], vectorJson(summary_.final_reactions_n[i]));
    }
    json.set("final_reactions_n", reactions);
    JsonValue quality = JsonValue::object();
    quality.set("volume_m3", quality_.volume)
        .set("radius_edge_ratio", statsJson(quality_.radius_edge_ratio))
        .set("min_dihedral_deg", statsJson(quality_.min_dihedral_deg))
        .set("max_dihedral_deg", statsJson(quality_.max_dihedral_deg));
    json.set("mesh_quality", quality);
    JsonValue notes = JsonValue::array();
    for (const std::string& note : problem_.notes) notes.push(note);
    json.set("notes", notes);
    JsonValue files = JsonValue::array();
    for (const std::filesystem::path& file : summary_.files) files.push(file.filename().string());
    json.set("files", files);
    const std::filesystem::path path = options_.output_dir / "summary.json";
    noteFile(path);
    output::writeJsonFile(path, json);
  }

  int requestedSteps() const {
    if (const auto* statics = std::get_if<StaticAnalysis>(&problem_.analysis)) return statics->num_steps;
    const auto& dynamics = std::get<DynamicAnalysis>(problem_.analysis);
    return std::max(1, static_cast<int>(std::ceil(dynamics.duration_s / dynamics.time_step_s - 1e-9)));
  }

  const FemProblem& problem_;
  PreparedFemProblem prepared_;
  const fem::FemModel& model_;
  const FemRunOptions& options_;
  fem::FemData data_;
  Clock::time_point start_;
  fem::MeshQualityReport quality_;
  Eigen::VectorXd x_, v_;
  Eigen::VectorXd last_v_before_substep_;
  output::StoTable reactions_;
  std::optional<DataLogWriter> data_logs_;
  std::vector<fem::PvdFrame> frames_;
  FemRunSummary summary_;
  std::string failure_;
  std::string last_failure_;
  double last_peak_von_mises_ = 0;
};

}  // namespace

std::filesystem::path defaultOutputDir(const FemProblem& problem) {
  return std::filesystem::path("results") / problem.name;
}

FemRunSummary runFemProblem(const FemProblem& problem, const FemRunOptions& options) {
  FemRunOptions resolved = options;
  if (resolved.output_dir.empty()) resolved.output_dir = defaultOutputDir(problem);
  if (resolved.progress) resolved.progress("setting up " + problem.name + " from " + problem.source_file.string());
  PreparedFemProblem prepared = prepareFemProblem(problem, resolved.num_threads);
  ProblemRun run(problem, std::move(prepared), resolved);
  return run.run();
}

}  // namespace jawsim::plugin::fem_problem
