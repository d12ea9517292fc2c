#include "jawsim/plugin/run/scenario_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Simbody.h>
#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/integrate/simbody_integrator.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/output/disk_field_recorder.h"
#include "jawsim/plugin/output/progress_reporter.h"
#include "jawsim/plugin/output/run_recorder.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/scenario/excitation_schedule.h"
#include "jawsim/plugin/simbody_conversions.h"
#include "jawsim/plugin/system/jaw_system.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::run {
namespace {

using fem::InputError;

/// Simulated time between the disks' field frames (.vtu) [s]: 20 frames per second, a picture
/// every 50 ms, against a table row every sample.
constexpr double kDiskFrameInterval_s = 0.05;

/// The scenario's excitations as the muscles see them; zero before t = 0 (while settling).
class ScheduledExcitation : public muscle::ExcitationSource {
 public:
  explicit ScheduledExcitation(scenario::ExcitationSchedule schedule)
      : schedule_(std::move(schedule)) {}
  void calcExcitations(double time_s, std::vector<double>* excitations) const override {
    if (time_s < 0) {
      excitations->assign(schedule_.getNumMuscles(), 0.0);
      return;
    }
    schedule_.calcExcitations(time_s, excitations);
  }

 private:
  scenario::ExcitationSchedule schedule_;
};

std::string formatXyz(const Eigen::Vector3d& v) {
  return output::formatDouble(v.x()) + " " + output::formatDouble(v.y()) + " " +
         output::formatDouble(v.z());
}

/// A body offset becomes an override of its URDF joint's origin (so that lengths resolved at
/// the initial pose, such as lopt = initial length, see the moved body as the lineage does).
model::ModelOverride makeBodyOffsetOverride(const std::filesystem::path& urdf,
                                            const scenario::BodyOffset& offset) {
  tinyxml2::XMLDocument document;
  JAWSIM_THROW_UNLESS(document.LoadFile(urdf.string().c_str()) == tinyxml2::XML_SUCCESS,
                      urdf.string(), "the model file cannot be read as XML",
                      "check the <model file> path of the scenario");
  const tinyxml2::XMLElement* robot = document.FirstChildElement("robot");
  for (const tinyxml2::XMLElement* joint = robot ? robot->FirstChildElement("joint") : nullptr;
       joint != nullptr; joint = joint->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* child = joint->FirstChildElement("child");
    if (child == nullptr || child->Attribute("link") == nullptr ||
        offset.body != child->Attribute("link")) {
      continue;
    }
    const char* type = joint->Attribute("type");
    const char* name = joint->Attribute("name");
    JAWSIM_THROW_UNLESS(type != nullptr && std::string(type) == "fixed" && name != nullptr,
                        offset.source, "body '" + offset.body + "' is not on a fixed joint",
                        "offset only welded bodies (for the mandible use <initial_pose>)");
    // URDF's default origin is 0; a malformed one must not silently become 0.
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    const tinyxml2::XMLElement* origin = joint->FirstChildElement("origin");
    if (origin != nullptr && origin->Attribute("xyz") != nullptr) {
      const std::vector<std::string> parts = xml::splitList(origin->Attribute("xyz"));
      for (int i = 0; i < 3; ++i) {
        const std::optional<double> value =
            parts.size() == 3 ? xml::parseFiniteDouble(parts[static_cast<size_t>(i)]) : std::nullopt;
        JAWSIM_THROW_UNLESS(value.has_value(), urdf.string() + " <joint name='" + name + "'>",
                            "its <origin xyz> is not three finite numbers",
                            "write the origin as xyz=\"x y z\" in metres");
        xyz[i] = *value;
      }
    }
    xyz += offset.translation_P_m;
    return {"robot/joint[@name='" + std::string(name) + "']/origin", "xyz", formatXyz(xyz)};
  }
  throw InputError(offset.source, "the model has no joint whose child link is '" + offset.body + "'",
                   "name a link of the model that has a fixed joint with an <origin>");
}

/// Moves the mandible by the scenario's rigid offset: p' = c + R(p − c) + t in G.
void applyMandibleOffset(const system::JawSystem& jaw, const scenario::MandibleOffset& offset,
                         SimTK::State* state) {
  const model::JawModel& model = jaw.getModel();
  const SimTK::MobilizedBody& mandible = jaw.getMobilizedBody(model.mandible);
  jaw.getSystem().realize(*state, SimTK::Stage::Position);
  const SimTK::Transform X_GB0 = mandible.getBodyTransform(*state);
  const Eigen::Vector3d p0 = toEigen(X_GB0.p());
  const Eigen::Vector3d c = offset.rotation_center_G_m.value_or(p0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(offset.rotation_angle_rad, offset.rotation_axis_G).toRotationMatrix();
  const Eigen::Vector3d p1 = c + R * (p0 - c) + offset.translation_G_m;
  const SimTK::Transform X_GB1(SimTK::Rotation(toMat33(R), true) * X_GB0.R(), toVec3(p1));
  // The Free mobilizer's q = 0 is the initial pose, so q must fit X_GB0⁻¹·X_GB1.
  mandible.setQToFitTransform(*state, ~X_GB0 * X_GB1);
  jaw.getSystem().realize(*state, SimTK::Stage::Position);
}

std::string integratorName(scenario::IntegratorType type) {
  switch (type) {
    case scenario::IntegratorType::kRungeKuttaMerson: return "rk-merson";
    case scenario::IntegratorType::kCPodes: return "cpodes";
    case scenario::IntegratorType::kBackwardEuler: return "backward-euler";
  }
  return "?";
}

/// The two kinds of time stepping behind one face: Simbody's error-controlled integrators and
/// jawsim's fixed-step backward Euler.
class Advancer {
 public:
  virtual ~Advancer() = default;
  virtual void initialize(const SimTK::State& state) = 0;
  /// Advances to `time_s`; throws std::runtime_error when the integration fails.
  virtual void stepTo(double time_s) = 0;
  virtual const SimTK::State& getState() const = 0;
  virtual long long getNumSteps() const = 0;
  virtual void addStatistics(output::JsonValue* summary) const = 0;
  /// Appends the steps taken since the last call to `table` (steps.sto); nothing for Simbody's.
  virtual void appendStepRecords(output::StoTable*) {}
};

class SimbodyAdvancer final : public Advancer {
 public:
  SimbodyAdvancer(const SimTK::System& system, const std::string& name, double accuracy,
                  double max_step_s)
      : integrator_(integrate::makeSimbodyIntegrator(system, name, accuracy, max_step_s)) {}
  void initialize(const SimTK::State& state) override { integrator_->initialize(state); }
  void stepTo(double time_s) override {
    // stepTo also returns at the start of a continuous interval and at events, before the
    // requested time.
    while (integrator_->getTime() < time_s && !integrator_->isSimulationOver()) {
      integrator_->stepTo(time_s);
    }
    if (integrator_->isSimulationOver() &&
        integrator_->getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
      throw std::runtime_error("the integrator stopped at t = " +
                               output::formatDouble(integrator_->getTime()) + " s: " +
                               SimTK::Integrator::getTerminationReasonString(
                                   integrator_->getTerminationReason()));
    }
  }
  const SimTK::State& getState() const override { return integrator_->getState(); }
  long long getNumSteps() const override { return integrator_->getNumStepsTaken(); }
  void addStatistics(output::JsonValue* summary) const override {
    summary->set("realizations", static_cast<long long>(integrator_->getNumRealizations()))
        .set("step_attempts", static_cast<long long>(integrator_->getNumStepsAttempted()));
  }

 private:
  std::unique_ptr<SimTK::Integrator> integrator_;
};

class BackwardEulerAdvancer final : public Advancer {
 public:
  BackwardEulerAdvancer(const SimTK::MultibodySystem& system, double step_s,
                        const scenario::IntegratorSettings& integrator, const disk::DiskForces* disks)
      : stepper_(system, makeSettings(step_s, integrator, disks != nullptr), disks) {}
  void initialize(const SimTK::State& state) override { stepper_.initialize(state); }
  void stepTo(double time_s) override { stepper_.stepTo(time_s); }
  const SimTK::State& getState() const override { return stepper_.getState(); }
  long long getNumSteps() const override { return stepper_.getStats().steps; }
  void setRigidFrozen(bool frozen) { stepper_.setRigidFrozen(frozen); }
  void appendStepRecords(output::StoTable* table) override {
    for (const integrate::BackwardEulerStepRecord& r : stepper_.takeStepRecords()) {
      table->appendRow(r.time_s, {r.step_s, static_cast<double>(r.newton_iterations),
                                  static_cast<double>(r.contact_nodes)});
    }
  }
  void addStatistics(output::JsonValue* summary) const override {
    const integrate::BackwardEulerStats& stats = stepper_.getStats();
    summary->set("newton", stepper_.getSettings().newton == integrate::NewtonMode::kLinearized ? "linearized" : "full")
        .set("realizations", stats.realizations)
        .set("newton_iterations_total", stats.newton_iterations)
        .set("jacobian_updates", stats.jacobian_updates)
        .set("step_cuts", stats.step_cuts);
    if (stats.factorizations > 0) {
      output::JsonValue times = output::JsonValue::object();
      times.set("assembly_s", stats.assembly_s)
          .set("contact_s", stats.contact_s)
          .set("factorization_s", stats.factorization_s)
          .set("solve_s", stats.solve_s)
          .set("rigid_s", stats.rigid_s);
      summary->set("factorizations", stats.factorizations)
          .set("gmres_solves", stats.gmres_solves)
          .set("gmres_iterations", stats.gmres_iterations)
          .set("lagged_tangents", stats.lagged_tangents)
          .set("contact_nodes_max", static_cast<long long>(stats.max_contact_nodes))
          .set("contact_nodes_mean",
               stats.steps > 0 ? static_cast<double>(stats.contact_nodes) / static_cast<double>(stats.steps) : 0.0)
          .set("contact_pairs_computed", stats.contact_pairs_computed)
          .set("contact_pairs_kept", stats.contact_pairs_kept)
          .set("contact_pairs_linearized", stats.contact_pairs_linearized)
          .set("solver_time_breakdown_s", std::move(times));
    }
  }

 private:
  static integrate::BackwardEulerSettings makeSettings(double step_s, const scenario::IntegratorSettings& integrator,
                                                      bool disks) {
    integrate::BackwardEulerSettings settings;
    settings.step_s = step_s;
    const bool linearized = integrator.newton == scenario::NewtonChoice::kLinearized ||
                            (integrator.newton == scenario::NewtonChoice::kAuto && disks);
    settings.newton = linearized ? integrate::NewtonMode::kLinearized : integrate::NewtonMode::kFull;
    settings.lag_disk_tangent = integrator.lag_disk_tangent;
    return settings;
  }
  integrate::BackwardEulerStepper stepper_;
};

std::unique_ptr<Advancer> makeAdvancer(const system::JawSystem& jaw, const scenario::Scenario& scenario) {
  if (scenario.integrator.type == scenario::IntegratorType::kBackwardEuler) {
    return std::make_unique<BackwardEulerAdvancer>(jaw.getSystem(), scenario.step_s, scenario.integrator,
                                                   jaw.getDiskForces());
  }
  return std::make_unique<SimbodyAdvancer>(jaw.getSystem(), integratorName(scenario.integrator.type),
                                           scenario.integrator.accuracy, scenario.step_s);
}

}  // namespace

RunResult runScenario(const scenario::Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::filesystem::path model_file = options.model_file.value_or(scenario.model_file);

  model::LoadOptions load;
  load.strict = options.strict_model;
  for (const scenario::ScenarioOverride& o : scenario.overrides) {
    load.overrides.push_back({o.path, o.attribute, o.value});
  }
  for (const scenario::BodyOffset& offset : scenario.body_offsets) {
    load.overrides.push_back(makeBodyOffsetOverride(model_file, offset));
  }
  model::LoadReport report;
  const std::shared_ptr<const model::JawModel> model = model::loadJawModel(model_file, load, &report);
  if (options.progress != nullptr) {
    for (const std::string& warning : report.warnings) *options.progress << "warning: " << warning << "\n";
  }

  const std::string integrator_name = integratorName(scenario.integrator.type);

  const scenario::TargetResolver resolve = [&model](const std::string& target) {
    if (const int m = model->findMuscle(target); m >= 0) return std::vector<int>{m};
    if (const int g = model->findMuscleGroup(target); g >= 0) return model->muscle_groups[g].muscles;
    throw std::invalid_argument("'" + target + "' is neither a muscle nor a muscle group of " +
                                model->source_file.string());
  };
  auto excitation = std::make_shared<ScheduledExcitation>(scenario::ExcitationSchedule(
      scenario.excitations, static_cast<int>(model->muscles.size()), resolve));

  system::SystemOptions system_options;
  system_options.gravity = scenario.gravity_enabled;
  system::JawSystem jaw(model, excitation, system_options);
  JAWSIM_THROW_UNLESS(!(jaw.usesCablePaths() && scenario.integrator.type == scenario::IntegratorType::kBackwardEuler),
                      scenario.source_file.string() + " <integrator>",
                      "the model has ligaments over wrap cylinders (Simbody cable paths), which only Simbody's "
                      "integrators keep current",
                      "use type=\"rk-merson\" or type=\"cpodes\" with this model");
  JAWSIM_THROW_UNLESS(jaw.getDiskForces() == nullptr || scenario.integrator.type == scenario::IntegratorType::kBackwardEuler,
                      scenario.source_file.string() + " <integrator>",
                      "the model has FEM disks, which only jawsim's coupled backward Euler integrates (Simbody's "
                      "integrators would leave them frozen, and are hopeless at their stiffness)",
                      "use type=\"backward-euler\" (the default) with this model");
  SimTK::State state = jaw.makeInitialState();
  if (scenario.initial_pose.mandible_offset) {
    applyMandibleOffset(jaw, *scenario.initial_pose.mandible_offset, &state);
  }

  output::JsonValue summary = output::JsonValue::object();
  summary.set("status", "running")
      .set("scenario", scenario.name)
      .set("scenario_file", scenario.source_file.string())
      .set("model", model->name)
      .set("model_file", model_file.string())
      .set("integrator", integrator_name)
      .set("accuracy", scenario.integrator.accuracy)
      .set("gravity", scenario.gravity_enabled);

  output::RecordedTables tables;
  tables.states = scenario.outputs.states;
  tables.muscles = scenario.outputs.muscles;
  tables.ligaments = scenario.outputs.ligaments;
  tables.contact = scenario.outputs.contact;
  output::RunRecorder recorder(jaw, tables);
  output::DiskFieldRecorder disk_fields(jaw, options.out_dir, options.write_files, kDiskFrameInterval_s);
  if (options.write_files && jaw.getDiskForces() != nullptr) std::filesystem::create_directories(options.out_dir);

  output::StoTable step_table;  // steps.sto: one row per accepted backward-Euler step
  step_table.name = "steps";
  step_table.column_labels = {"step_s", "newton_iterations", "contact_nodes"};
  long long steps = 0;
  double integration_wall_s = 0;
  std::string failure;
  const auto integration_start = std::chrono::steady_clock::now();
  try {
    // A settle phase runs over [−T, 0] from `state` and leaves the state at t = 0.
    const auto settle = [&](Advancer* settler, double duration_s) {
      state.setTime(-duration_s);
      settler->initialize(state);
      settler->stepTo(0.0);
      steps += settler->getNumSteps();
      state = settler->getState();
      state.setTime(0.0);
    };
    if (jaw.getDiskForces() != nullptr && scenario.initial_pose.disk_settle_time_s > 0) {
      // The disks relax between bones held still, before anything else (see InitialPose).
      BackwardEulerAdvancer disk_settler(jaw.getSystem(), scenario.step_s, scenario.integrator,
                                         jaw.getDiskForces());
      disk_settler.setRigidFrozen(true);
      const auto settle_start = std::chrono::steady_clock::now();
      settle(&disk_settler, scenario.initial_pose.disk_settle_time_s);
      output::JsonValue settle_summary = output::JsonValue::object();
      settle_summary.set("steps", disk_settler.getNumSteps())
          .set("wall_time_s",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - settle_start).count());
      disk_settler.addStatistics(&settle_summary);
      summary.set("disk_settle_time_s", scenario.initial_pose.disk_settle_time_s)
          .set("disk_settle", std::move(settle_summary));
    }
    if (scenario.initial_pose.settle) {
      // Settle with zero excitation, so the recorded run starts at t = 0.
      settle(makeAdvancer(jaw, scenario).get(), scenario.initial_pose.settle_time_s);
      summary.set("settle_time_s", scenario.initial_pose.settle_time_s);
    }
    std::unique_ptr<Advancer> advancer = makeAdvancer(jaw, scenario);
    advancer->initialize(state);
    output::ProgressReporter progress(options.progress, scenario.duration_s,
                                      options.interactive_progress);
    const double sample_dt = 1.0 / scenario.outputs.sampling_hz;
    const long long samples = static_cast<long long>(std::llround(scenario.duration_s / sample_dt));
    auto record = [&](const SimTK::State& s, double time_s, bool last) {
      jaw.getSystem().realize(s, SimTK::Stage::Acceleration);
      recorder.record(s, time_s);
      disk_fields.record(s, time_s, last);
    };
    record(advancer->getState(), 0.0, samples == 0);
    try {
      for (long long k = 1; k <= samples; ++k) {
        // k / f rather than k·(1/f): 0.235, not 0.23500000000000001, in the tables (the
        // state's own time carries the round-off of the steps that summed to it).
        const double t_sample =
            std::min(scenario.duration_s, static_cast<double>(k) / scenario.outputs.sampling_hz);
        advancer->stepTo(t_sample);
        advancer->appendStepRecords(&step_table);
        const SimTK::State& s = advancer->getState();
        for (int i = 0; i < s.getNQ(); ++i) {
          if (!std::isfinite(s.getQ()[i])) {
            throw std::runtime_error("the state became non-finite at t = " +
                                     output::formatDouble(s.getTime()) +
                                     " s (try a smaller step or a tighter accuracy)");
          }
        }
        record(s, t_sample, k == samples);
        progress.update(t_sample);
      }
    } catch (const std::exception& e) {
      failure = e.what();
      // The last good state's disk fields, for diagnosis.
      disk_fields.record(advancer->getState(), advancer->getState().getTime(), true);
    }
    progress.finish();
    integration_wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - integration_start).count();
    steps += advancer->getNumSteps();
    advancer->addStatistics(&summary);
  } catch (const std::exception& e) {
    failure = e.what();
  }

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double simulated_s = recorder.getLastTime();
  summary.set("status", failure.empty() ? "completed" : "failed");
  if (!failure.empty()) summary.set("error", failure);
  summary.set("simulated_time_s", simulated_s)
      .set("wall_time_s", wall_s)
      .set("steps", steps)
      .set("integration_wall_time_s", integration_wall_s)
      .set("real_time_factor", integration_wall_s > 0 ? simulated_s / integration_wall_s : 0.0)
      .set("samples", recorder.getNumSamples());
  recorder.addSummaryKeys(&summary);
  disk_fields.addSummaryKeys(&summary);

  if (options.write_files) {
    std::filesystem::create_directories(options.out_dir);
    recorder.writeTables(options.out_dir);
    if (step_table.numRows() > 0) output::writeStoFile(options.out_dir / "steps.sto", step_table);
    output::writeJsonFile(options.out_dir / "summary.json", summary);
  }
  RunResult result;
  result.completed = failure.empty();
  result.summary = std::move(summary);
  return result;
}

}  // namespace jawsim::plugin::run
