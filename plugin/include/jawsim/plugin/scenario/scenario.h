#pragma once
/// @file
/// Scenario: one simulated experiment after parsing (the OpenSim setup file's role): which
/// model, what to change in it, how long and with which step, how the muscles are excited,
/// where the jaw starts and what to write. Immutable, SI units (s, m, rad, Hz) whatever the file
/// used. Names of muscles and groups are kept as text here; they are resolved against the model
/// when the ExcitationSchedule is built (excitation_schedule.h). The XML format is documented in
/// docs/scenario-format.md and read by scenario_reader.h.

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace jawsim::plugin::scenario {

/// A change to one attribute of the model file before it is loaded. The model loader's
/// `ModelOverride` (plugin/model/model_loader.h) has the same three fields.
struct ScenarioOverride {
  std::string path;       ///< XPath-like location of the element, e.g. robot/jawsim/muscle[@name='rat']
  std::string attribute;  ///< the attribute to replace, e.g. max_force_N
  std::string value;      ///< its new text, in the unit the model file uses for it
};

/// The time integrator that advances the system.
enum class IntegratorType {
  kRungeKuttaMerson,  ///< Simbody RungeKuttaMersonIntegrator (explicit, error controlled)
  kCPodes,            ///< Simbody CPodesIntegrator (implicit BDF, for stiff rigid models)
  kBackwardEuler,     ///< jawsim's coupled backward Euler (the default; the only one for FEM disks)
};

/// Backward Euler's iterations: "auto" (linearised for models with FEM disks, as the paper;
/// full Newton for rigid models), or either one.
enum class NewtonChoice { kAuto, kFull, kLinearized };

struct IntegratorSettings {
  IntegratorType type = IntegratorType::kBackwardEuler;  ///< the default for every model (issue 4)
  NewtonChoice newton = NewtonChoice::kAuto;             ///< backward Euler only
  /// Backward Euler with FEM disks: the lagged elastic tangent (BackwardEulerSettings::
  /// lag_disk_tangent; `disk_tangent="lagged"`, the default) or one assembled for every matrix
  /// (`"exact"`).
  bool lag_disk_tangent = true;
  double accuracy = 1e-4;  ///< relative accuracy of the error-controlled integrators, in (0, 1)
};

/// How an excitation is interpolated between two knots (t0, u0) and (t1, u1), with
/// s = (t − t0)/(t1 − t0).
enum class Interpolation {
  kLinear,      ///< u = u0 + (u1 − u0) s
  kSmoothStep,  ///< u = u0 + (u1 − u0)(3s² − 2s³): ArtiSynth's "CubicStep", zero slope at knots
};

/// One knot of an excitation curve.
struct Knot {
  double time_s = 0;
  double value = 0;  ///< excitation, dimensionless, in [0, 1]
};

/// The excitation of one muscle or muscle group over time. Before the first knot the value is
/// the first knot's, after the last knot (and from `hold_from_s` on) it stays constant.
struct ExcitationSpec {
  std::string target;  ///< a muscle or muscle-group name of the model
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<Knot> knots;  ///< at least one; times strictly increasing; values in [0, 1]
  /// From this time on the value is frozen at its value at this time (an ArtiSynth probe's stop
  /// time, after which the probe no longer drives the exciter); +infinity when unused.
  double hold_from_s = std::numeric_limits<double>::infinity();
  /// Where the curve came from, for messages: "file:line <excitation>" or "file column 'x'".
  std::string source;
};

/// A rigid change of the mandible's initial pose, applied to the model's initial pose before
/// settling. In the world (skull) frame G, every point p of the mandible moves to
///   p' = c + R(axis, angle)·(p − c) + translation,
/// where c is `rotation_center_G_m`, or the mandible frame's initial origin when absent.
struct MandibleOffset {
  Eigen::Vector3d translation_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_axis_G = Eigen::Vector3d::UnitX();  ///< unit vector
  double rotation_angle_rad = 0;                                 ///< right-hand rule about the axis
  std::optional<Eigen::Vector3d> rotation_center_G_m;
};

/// Where the simulation starts.
struct InitialPose {
  /// Settle: before t = 0, run with zero excitation for `settle_time_s` so the jaw comes to rest
  /// under gravity, passive muscle and ligament forces and contact; the recorded run starts from
  /// the settled state.
  bool settle = false;
  double settle_time_s = 0;  ///< > 0 when settle is on, 0 otherwise
  /// With FEM disks: before everything else, the disks relax for this long [s] between bones
  /// held still (activations held too), so that a disk that starts overlapping its cartilage
  /// (the lineage's right disk, 0.17 mm at 73 nodes) is pushed out quasi-statically instead of
  /// kicking the jaw. 0 switches it off. Ignored without disks.
  double disk_settle_time_s = 0.05;
  std::optional<MandibleOffset> mandible_offset;
};

/// Which result tables to write, and how often.
struct OutputSettings {
  double sampling_hz = 100;  ///< rows per simulated second; 1/sampling_hz ≥ step_s
  bool states = true;        ///< states.sto
  bool muscles = true;       ///< muscles.sto
  bool ligaments = true;     ///< ligaments.sto
  bool contact = true;       ///< contact.sto
};

/// A translation of a welded body's joint origin relative to its parent (for example the
/// lineage's hyoid, shifted by (0, 7, −7) mm from its mesh position).
struct BodyOffset {
  std::string body;  ///< a body (URDF link) name of the model with a fixed joint
  Eigen::Vector3d translation_P_m = Eigen::Vector3d::Zero();  ///< in the parent's frame P
  std::string source;  ///< "file:line <body_offset>", for messages
};

/// A parsed scenario file.
struct Scenario {
  int version = 1;
  std::string name;
  std::string description;                 ///< free text, may be empty
  std::filesystem::path source_file;       ///< the scenario file as given
  std::filesystem::path model_file;        ///< absolute, resolved relative to the scenario file
  std::vector<ScenarioOverride> overrides; ///< applied in order
  std::vector<BodyOffset> body_offsets;    ///< at most one per body
  double duration_s = 0;  ///< simulated time after settling, > 0
  double step_s = 0;      ///< output/control step and the largest integrator step, 0 < step ≤ duration
  IntegratorSettings integrator;
  bool gravity_enabled = true;
  /// Excitation curves from <excitation> elements, probe files and controls tables, in file order.
  /// Several curves may drive the same muscle: their values add (see ExcitationSchedule).
  std::vector<ExcitationSpec> excitations;
  InitialPose initial_pose;
  OutputSettings outputs;
};

}  // namespace jawsim::plugin::scenario
