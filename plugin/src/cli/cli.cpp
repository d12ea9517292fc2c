#include "jawsim/plugin/cli/cli.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/mass_properties.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"
#include "jawsim/fem_disk/post/mesh_quality.h"
#include "jawsim/plugin/convert/fem_jaw_converter.h"
#include "jawsim/plugin/make_model/parametric_jaw.h"
#include "jawsim/plugin/fem_problem/feb_reader.h"
#include "jawsim/plugin/fem_problem/problem_runner.h"
#include "jawsim/plugin/fem_problem/problem_xml_reader.h"
#include "jawsim/plugin/output/progress_reporter.h"
#include "jawsim/plugin/report/report_builder.h"
#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "jawsim/plugin/sweep/sweep_reader.h"
#include "jawsim/plugin/sweep/sweep_run.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/model/model_summary.h"
#include "jawsim/plugin/version.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::cli {

namespace {

/// A mistake in the command line itself (exit code 2, with a hint to the command's help).
struct UsageError : std::runtime_error {
  UsageError(const std::string& message, std::string command_name)
      : std::runtime_error(message), command(std::move(command_name)) {}
  std::string command;
};

const char* kMeshUsage =
    "usage: jawsim mesh SURFACE.(obj|stl) -o OUT.(vtu|node|inp) [--max-volume V] [--min-ratio Q]\n"
    "                   [--scale S] [--refine-surface] [--tetgen PROGRAM]\n"
    "\n"
    "Meshes a closed, manifold triangle surface into tetrahedra with the tetgen program,\n"
    "keeping the surface vertices as the first nodes in their input order.\n"
    "\n"
    "  -o, --output OUT   the tet mesh to write (.vtu, .node (+ .ele), .inp)\n"
    "  --max-volume V     largest tet volume, in the output's length unit cubed (default: none)\n"
    "  --min-ratio Q      radius-edge ratio bound, >= 1 (default 1.5; smaller is better-shaped)\n"
    "  --scale S          multiply the surface's coordinates by S first (0.001: mm to m)\n"
    "  --refine-surface   let tetgen add nodes on the surface (needed to refine a coarse surface;\n"
    "                     the input vertices stay the first nodes either way)\n"
    "  --tetgen PROGRAM   the tetgen program to run\n";

const char* kFemUsage =
    "usage: jawsim fem PROBLEM.(xml|feb) [--out DIR] [--quiet] [--threads N]\n"
    "\n"
    "Runs a standalone finite-element problem and writes .vtu frames with a .pvd series,\n"
    "reactions.sto and summary.json. PROBLEM is jawsim's XML (<fem_problem> root,\n"
    "docs/fem-problem-format.md) or an FEBio 4.0 .feb file (<febio_spec> root,\n"
    "docs/febio-format.md), which also writes its <logfile> tables in FEBio's layout.\n"
    "\n"
    "  --out DIR   output folder (default: results/<problem name>)\n"
    "  --quiet     print only the final summary\n"
    "  --threads N assembly threads (default: the OpenMP default; results do not depend on it)\n";

const char* kRunUsage =
    "usage: jawsim run SCENARIO.xml [--out DIR] [--model MODEL.urdf] [--strict] [--quiet]\n"
    "\n"
    "Runs a forward-dynamics experiment (docs/scenario-format.md) on a jaw model\n"
    "(docs/model-format.md) and writes states.sto, muscles.sto, ligaments.sto, contact.sto\n"
    "and summary.json into DIR. Shows a progress bar with ETA on a terminal.\n"
    "\n"
    "  --out DIR           output folder (default: results/<scenario name>)\n"
    "  --model MODEL.urdf  run on this model instead of the scenario's\n"
    "  --strict            unknown model elements or attributes are errors, not warnings\n"
    "  --quiet             print only the final summary\n";
const char* kSweepUsage =
    "usage: jawsim sweep SWEEP.xml [--out DIR] [--jobs N] [--model MODEL.urdf] [--quiet]\n"
    "\n"
    "Runs the variants of one scenario that SWEEP.xml describes (docs/sweep-format.md), each as\n"
    "its own 'jawsim run' in DIR/variants/<variant>/ (scenario.xml, run.log and the results),\n"
    "N at a time, and collects every variant's figures into DIR/sweep.json, sweep.csv and\n"
    "sweep.sto. A variant whose folder holds the same scenario.xml and a summary.json is not\n"
    "run again, so an interrupted sweep resumes where it stopped (a changed model file is not\n"
    "seen: delete DIR/variants to rerun everything).\n"
    "\n"
    "  --out DIR           output folder (default: results/<sweep name>)\n"
    "  --jobs N            variants run at a time (default: the number of cores); with N > 1\n"
    "                      each run gets OMP_NUM_THREADS=1 unless it is set\n"
    "  --model MODEL.urdf  run every variant on this model instead of the sweep's or scenario's\n"
    "  --quiet             no line per finished variant, only the final count\n"
    "\n"
    "Exit codes: 0 every variant completed, 1 some failed (their reasons are in sweep.json),\n"
    "2 a bad sweep file or option (nothing is written).\n";
const char* kValidateUsage =
    "usage: jawsim validate MODEL.urdf [--strict]\n"
    "\n"
    "Loads a jaw model (URDF with the <jawsim> extension, docs/model-format.md), runs every\n"
    "check of the loader and prints a summary of the model in SI units: bodies, muscles with\n"
    "their lengths at the initial pose, ligaments with their initial slack, contacts, markers\n"
    "and groups. Warnings (unknown extension elements or attributes) go to stderr.\n"
    "\n"
    "  --strict   treat unknown extension elements and attributes as errors\n"
    "\n"
    "Exit codes: 0 the model is valid, 1 it is not (the reason on stderr), 2 usage error.\n";
const char* kConvertUsage =
    "usage: jawsim convert fem-jaw [--data DIR] [--out DIR]\n"
    "\n"
    "Converts a data set into a jawsim jaw model (URDF with the <jawsim> extension and its\n"
    "meshes). Data sets:\n"
    "  fem-jaw   the ArtiSynth FEM jaw of Sagl et al. (2019), anatomy/fem_jaw: writes\n"
    "            DIR/fem_jaw.urdf (FEM disks), DIR/fem_jaw_rigid.urdf (rigid TMJ) and\n"
    "            DIR/meshes/*.obj (docs/fem-jaw-conversion.md)\n"
    "\n"
    "  --data DIR  the data set folder, holding model.yaml (default: the build's\n"
    "              JAWSIM_SHARED_DIR/anatomy/fem_jaw, see 'jawsim convert --help')\n"
    "  --out DIR   the output folder, created if absent (default: fem_jaw)\n";

const char* kMakeModelUsage =
    "usage: jawsim make-model parametric [--out DIR] [--eminence-slope-deg 40] [--eminence-height-mm 7]\n"
    "                                    [--disk-posterior-band-mm 3] [--disk-intermediate-mm 1]\n"
    "                                    [--disk-anterior-band-mm 2] [--cartilage-thickness-mm 0.4]\n"
    "                                    [--disk-max-edge-mm L]\n"
    "\n"
    "Generates jawsim's own jaw model from published figures (models/README.md): writes\n"
    "DIR/parametric_jaw.urdf (FEM disks), DIR/parametric_jaw_rigid.urdf (rigid TMJ) and\n"
    "DIR/meshes/*.obj. The defaults give the committed models/parametric_jaw/.\n"
    "\n"
    "  --out DIR                    the output folder, created if absent (default: parametric_jaw)\n"
    "  --eminence-slope-deg A       steepest angle of the eminence's posterior slope (10-70)\n"
    "  --eminence-height-mm H       fossa roof to eminence crest\n"
    "  --disk-posterior-band-mm T   disk thickness at the posterior band\n"
    "  --disk-intermediate-mm T     ... at the intermediate zone (thinner than both bands)\n"
    "  --disk-anterior-band-mm T    ... at the anterior band\n"
    "  --cartilage-thickness-mm H   both elastic-foundation cartilage layers\n"
    "  --disk-max-edge-mm L         TetGen volume bound for the disks (default: none; -q2 -Y)\n";

const char* kReportUsage =
    "usage: jawsim report RUN_OR_SWEEP_DIR... [--out REPORT_DIR]\n"
    "\n"
    "Writes REPORT_DIR/report.md with PNG pictures beside it from run folders ('jawsim run')\n"
    "and sweep folders ('jawsim sweep'): jawsim's figures beside those of Sagl et al. (2019)\n"
    "(gaps, disk stresses, contact pressure, mesh quality, wall time), then per run the key\n"
    "figures, the inter-incisal gap, the incisor and condyle paths, the largest muscle forces,\n"
    "the disks' stress maps and the cartilage pressure maps at the last frame, and per sweep\n"
    "the variants' table and each figure against the variants. No ParaView needed.\n"
    "\n"
    "  --out REPORT_DIR   the report folder, created if absent (default: report)\n"
    "\n"
    "A folder that is neither a run nor a sweep is an input error (exit code 2), and nothing\n"
    "is written.\n";

/// The data set folder compiled in (the build's JAWSIM_SHARED_DIR), empty when none was given.
std::string defaultFemJawDataDir() {
#ifdef JAWSIM_DEFAULT_SHARED_DIR
  return std::string(JAWSIM_DEFAULT_SHARED_DIR) + "/anatomy/fem_jaw";
#else
  return "";
#endif
}

/// Command-line options of one subcommand: positional arguments and --name value pairs.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;
  std::vector<std::string> flags;
  bool help = false;

  std::optional<std::string> option(const std::string& name) const {
    for (const auto& [key, value] : options) {
      if (key == name) return value;
    }
    return std::nullopt;
  }
  bool flag(const std::string& name) const {
    for (const std::string& f : flags) {
      if (f == name) return true;
    }
    return false;
  }
};

ParsedArgs parseArgs(const std::vector<std::string>& args, const std::string& command,
                     const std::vector<std::string>& value_options,
                     const std::vector<std::string>& flag_options) {
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      parsed.help = true;
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-') {
      std::string name = arg;
      std::optional<std::string> inline_value;
      if (const std::size_t equals = arg.find('='); equals != std::string::npos) {
        name = arg.substr(0, equals);
        inline_value = arg.substr(equals + 1);
      }
      if (std::find(value_options.begin(), value_options.end(), name) != value_options.end()) {
        if (!inline_value) {
          if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value", command);
          inline_value = args[++i];
        }
        parsed.options.emplace_back(name, *inline_value);
      } else if (std::find(flag_options.begin(), flag_options.end(), name) != flag_options.end() &&
                 !inline_value) {
        parsed.flags.push_back(name);
      } else {
        throw UsageError("unknown option '" + arg + "'", command);
      }
      continue;
    }
    parsed.positional.push_back(arg);
  }
  return parsed;
}

double parsePositiveOption(const ParsedArgs& parsed, const std::string& name, double default_value,
                           const std::string& command, bool allow_zero = false) {
  const std::optional<std::string> text = parsed.option(name);
  if (!text) return default_value;
  const std::optional<double> value = xml::parseFiniteDouble(*text);
  if (!value || *value < 0 || (*value == 0 && !allow_zero)) {
    throw UsageError(name + " is '" + *text + "'; it needs a positive number", command);
  }
  return *value;
}

std::string fixed(double value, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << value;
  return os.str();
}

void printQuality(std::ostream& out, const fem::TetMesh& mesh) {
  const fem::MeshQualityReport quality = fem::calcMeshQuality(mesh);
  out << "nodes: " << mesh.numNodes() << "\n"
      << "tets: " << mesh.numTets() << "\n"
      << "volume: " << fixed(quality.volume, 8) << "\n"
      << "radius-edge ratio: min " << fixed(quality.radius_edge_ratio.min, 4) << ", mean "
      << fixed(quality.radius_edge_ratio.mean, 4) << ", max " << fixed(quality.radius_edge_ratio.max, 4) << "\n"
      << "dihedral angle: min " << fixed(quality.min_dihedral_deg.min, 4) << " deg, max "
      << fixed(quality.max_dihedral_deg.max, 4) << " deg; mean of the per-tet minimum "
      << fixed(quality.min_dihedral_deg.mean, 4) << " deg, of the maximum " << fixed(quality.max_dihedral_deg.mean, 4)
      << " deg\n";
}

int runMesh(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs parsed =
      parseArgs(args, "mesh", {"-o", "--output", "--max-volume", "--min-ratio", "--scale", "--tetgen"},
                {"--refine-surface"});
  if (parsed.help) {
    out << kMeshUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give exactly one SURFACE file", "mesh");
  std::optional<std::string> output = parsed.option("-o");
  if (!output) output = parsed.option("--output");
  if (!output) throw UsageError("give the output file with -o OUT.vtu", "mesh");
  const double scale = parsePositiveOption(parsed, "--scale", 1.0, "mesh");
  const double max_volume = parsePositiveOption(parsed, "--max-volume", 0.0, "mesh");
  const double min_ratio = parsePositiveOption(parsed, "--min-ratio", 1.5, "mesh");
  if (min_ratio < 1.0) throw UsageError("--min-ratio must be at least 1 (TetGen's bound)", "mesh");

  const std::filesystem::path surface_path = parsed.positional.front();
  const fem::TriMesh surface = fem::readSurfaceMesh(surface_path.string());
  // Refuses open or non-manifold surfaces with the check's own message (exit code 2).
  fem::requireClosedManifold(surface, surface_path.string());

  fem::TetgenOptions options;
  options.max_volume = max_volume / (scale * scale * scale);  // tetgen meshes in the input's unit
  options.min_radius_edge_ratio = min_ratio;
  options.preserve_surface = !parsed.flag("--refine-surface");
  if (const std::optional<std::string> tetgen = parsed.option("--tetgen")) options.executable = *tetgen;
  fem::TetMesh mesh = fem::meshWithTetgen(surface, options, surface_path.string());
  if (scale != 1.0) fem::scaleInPlace(mesh, scale);
  fem::writeTetMesh(mesh, *output);
  out << "wrote " << *output << "\n";
  printQuality(out, mesh);
  return kExitOk;
}

int runFem(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs parsed = parseArgs(args, "fem", {"--out", "--threads"}, {"--quiet"});
  if (parsed.help) {
    out << kFemUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give exactly one PROBLEM.xml or PROBLEM.feb", "fem");
  const bool quiet = parsed.flag("--quiet");
  // The root element decides the format: <febio_spec> is FEBio's, anything else jawsim's
  // (whose reader names the expected <fem_problem> root).
  const std::filesystem::path problem_path = parsed.positional.front();
  const fem_problem::FemProblem problem = fem_problem::isFebFile(problem_path)
                                              ? fem_problem::readFebProblem(problem_path)
                                              : fem_problem::readFemProblemXml(problem_path);
  fem_problem::FemRunOptions options;
  options.output_dir = parsed.option("--out").value_or(fem_problem::defaultOutputDir(problem).string());
  if (const std::optional<std::string> threads = parsed.option("--threads")) {
    const std::optional<int> count = xml::parseInt(*threads);
    if (!count || *count < 1 || *count > 256) throw UsageError("--threads needs a whole number from 1 to 256", "fem");
    options.num_threads = *count;
  }
  if (!quiet) {
    options.progress = [&out](const std::string& line) { out << line << std::endl; };
  }
  auto printSummary = [&](const fem_problem::FemRunSummary& summary) {
    out << "status: " << summary.status << "\n"
        << "nodes: " << summary.num_nodes << ", tets: " << summary.num_tets << "\n"
        << "steps: " << summary.completed_steps << " (" << summary.step_cuts << " cuts), Newton iterations: "
        << summary.newton_iterations << "\n"
        << "peak von Mises: " << fixed(summary.peak_von_mises_pa, 6) << " Pa, peak max principal: "
        << fixed(summary.peak_max_principal_pa, 6) << " Pa\n";
    for (std::size_t i = 0; i < summary.reaction_sets.size(); ++i) {
      const Eigen::Vector3d& r = summary.final_reactions_n[i];
      out << "reaction " << summary.reaction_sets[i] << ": (" << fixed(r.x(), 6) << ", " << fixed(r.y(), 6) << ", "
          << fixed(r.z(), 6) << ") N\n";
    }
    out << "wall time: " << fixed(summary.wall_time_s, 3) << " s\n"
        << "results: " << options.output_dir.string() << "\n";
  };
  try {
    printSummary(fem_problem::runFemProblem(problem, options));
  } catch (const fem_problem::FemRunError& error) {
    printSummary(error.summary());
    throw;
  }
  return kExitOk;
}

int runRun(const std::vector<std::string>& args, std::ostream& out, Terminal terminal) {
  const ParsedArgs parsed = parseArgs(args, "run", {"--out", "--model"}, {"--quiet", "--strict"});
  if (parsed.help) {
    out << kRunUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give exactly one SCENARIO.xml", "run");
  const scenario::Scenario scenario = scenario::readScenario(parsed.positional.front());
  run::RunOptions options;
  options.out_dir = parsed.option("--out").value_or((std::filesystem::path("results") / scenario.name).string());
  if (const std::optional<std::string> model = parsed.option("--model")) options.model_file = *model;
  options.strict_model = parsed.flag("--strict");
  if (!parsed.flag("--quiet")) {
    options.progress = &out;
    options.interactive_progress = terminal.out_is_terminal;
  }
  const run::RunResult result = run::runScenario(scenario, options);
  out << result.summary.dump(2) << "\n" << "results: " << options.out_dir.string() << "\n";
  return result.completed ? kExitOk : kExitRuntimeFailure;
}

int runSweepCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs parsed = parseArgs(args, "sweep", {"--out", "--jobs", "--model"}, {"--quiet"});
  if (parsed.help) {
    out << kSweepUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give exactly one SWEEP.xml", "sweep");
  sweep::SweepOptions options;
  options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const std::optional<std::string> jobs = parsed.option("--jobs")) {
    const std::optional<int> count = xml::parseInt(*jobs);
    if (!count || *count < 1 || *count > 256) throw UsageError("--jobs needs a whole number from 1 to 256", "sweep");
    options.jobs = *count;
  }
  if (const std::optional<std::string> model = parsed.option("--model")) options.model_file = *model;
  const sweep::Sweep spec = sweep::readSweep(parsed.positional.front());
  options.out_dir = parsed.option("--out").value_or((std::filesystem::path("results") / spec.name).string());
  if (!parsed.flag("--quiet")) options.progress = &out;
  options.warnings = &err;
  const sweep::SweepResult result = sweep::runSweep(spec, options);
  const int total = result.num_completed + result.num_failed;
  out << "sweep " << spec.name << ": " << result.num_completed << " of " << total << " variants completed";
  if (result.num_failed > 0) out << ", " << result.num_failed << " failed";
  if (result.num_reused > 0) out << " (" << result.num_reused << " from earlier runs)";
  out << "\nresults: " << (options.out_dir / "sweep.csv").string() << "\n";
  return result.num_failed == 0 ? kExitOk : kExitRuntimeFailure;
}

int runReport(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs parsed = parseArgs(args, "report", {"--out"}, {});
  if (parsed.help) {
    out << kReportUsage;
    return kExitOk;
  }
  if (parsed.positional.empty()) throw UsageError("give at least one run or sweep folder", "report");
  report::ReportOptions options;
  options.inputs.assign(parsed.positional.begin(), parsed.positional.end());
  options.out_dir = parsed.option("--out").value_or("report");
  const report::ReportResult result = report::writeReport(options);
  out << "wrote " << result.report_file.string() << " with " << result.pictures.size() << " picture"
      << (result.pictures.size() == 1 ? "" : "s") << " ("
      << result.num_runs << " run" << (result.num_runs == 1 ? "" : "s") << ", " << result.num_sweeps << " sweep"
      << (result.num_sweeps == 1 ? "" : "s") << ")\n";
  return kExitOk;
}

int runValidate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs parsed = parseArgs(args, "validate", {}, {"--strict"});
  if (parsed.help) {
    out << kValidateUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give exactly one MODEL.urdf", "validate");
  model::LoadOptions options;
  options.strict = parsed.flag("--strict");
  model::LoadReport report;
  const std::filesystem::path model_path = parsed.positional.front();
  std::shared_ptr<const model::JawModel> loaded;
  try {
    loaded = model::loadJawModel(model_path, options, &report);
  } catch (const fem::InputError& error) {
    // The answer to "is this model valid?" is no: exit 1, not the usage/input code 2.
    for (const std::string& warning : report.warnings) err << "jawsim: warning: " << warning << "\n";
    err << "jawsim: error: " << error.what() << "\n";
    return kExitRuntimeFailure;
  }
  for (const std::string& warning : report.warnings) err << "jawsim: warning: " << warning << "\n";
  out << model::formatModelSummary(*loaded);
  out << "\nvalid: " << model_path.string() << " (" << report.warnings.size() << " warning"
      << (report.warnings.size() == 1 ? "" : "s") << ")\n";
  return kExitOk;
}

int runConvert(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs parsed = parseArgs(args, "convert", {"--data", "--out"}, {});
  if (parsed.help) {
    out << kConvertUsage;
    const std::string data = defaultFemJawDataDir();
    out << "\ndefault --data for fem-jaw: " << (data.empty() ? std::string("none (give --data)") : data) << "\n";
    return kExitOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("give the data set to convert: fem-jaw", "convert");
  if (parsed.positional.front() != "fem-jaw") {
    throw UsageError("unknown data set '" + parsed.positional.front() + "' (known: fem-jaw)", "convert");
  }
  const std::string data = parsed.option("--data").value_or(defaultFemJawDataDir());
  if (data.empty()) throw UsageError("give the data set folder with --data DIR", "convert");
  const std::filesystem::path out_dir = parsed.option("--out").value_or("fem_jaw");
  const convert::FemJawConversionReport report = convert::convertFemJaw(data, out_dir);
  const Eigen::Vector3d moments = fem::calcPrincipalMoments(report.mandible.total.inertia_about_com);
  out << "wrote " << report.urdf_path.string() << ", " << report.rigid_urdf_path.string() << " and "
      << report.mesh_paths.size() << " meshes\n"
      << "muscles: " << report.num_muscles << ", groups: " << report.num_muscle_groups
      << ", markers: " << report.num_markers << ", ligaments: " << report.num_ligaments
      << ", bite planes: " << report.num_bite_planes << "\n"
      << "disk model: disks: " << report.num_disks << ", cartilage layers: " << report.num_cartilages
      << ", disk contacts: " << report.num_disk_contacts << ", disk ligaments: " << report.num_disk_ligaments
      << "; rigid-TMJ model: TMJ contacts: " << report.num_tmj_contacts << "\n"
      << "mandible (estimate): mass " << fixed(report.mandible.total.mass, 6) << " kg, centre of mass ("
      << fixed(report.p_mandible_com_m.x() * 1e3, 5) << ", " << fixed(report.p_mandible_com_m.y() * 1e3, 5) << ", "
      << fixed(report.p_mandible_com_m.z() * 1e3, 5) << ") mm in the mandible frame, principal moments "
      << fixed(moments(0), 5) << ", " << fixed(moments(1), 5) << ", " << fixed(moments(2), 5) << " kg mm^2\n"
      << "condyle radius (centre to articular surface): left " << fixed(report.condyle_radius_left_mm, 5)
      << " mm, right " << fixed(report.condyle_radius_right_mm, 5) << " mm\n";
  return kExitOk;
}

/// A number option of make-model: any finite number (the generator checks its range and names the option).
double parseNumberOption(const ParsedArgs& parsed, const std::string& name, double default_value) {
  const std::optional<std::string> text = parsed.option(name);
  if (!text) return default_value;
  const std::optional<double> value = xml::parseFiniteDouble(*text);
  if (!value) throw UsageError(name + " is '" + *text + "'; it needs a number", "make-model");
  return *value;
}

int runMakeModel(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedArgs parsed =
      parseArgs(args, "make-model",
                {"--out", "--eminence-slope-deg", "--eminence-height-mm", "--disk-posterior-band-mm",
                 "--disk-intermediate-mm", "--disk-anterior-band-mm", "--cartilage-thickness-mm", "--disk-max-edge-mm"},
                {});
  if (parsed.help) {
    out << kMakeModelUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1 || parsed.positional.front() != "parametric") {
    throw UsageError("give the model to make: parametric", "make-model");
  }
  make_model::ParametricJawOptions options;
  make_model::TmjShapeOptions& t = options.tmj;
  t.eminence_slope_deg = parseNumberOption(parsed, "--eminence-slope-deg", t.eminence_slope_deg);
  t.eminence_height_mm = parseNumberOption(parsed, "--eminence-height-mm", t.eminence_height_mm);
  t.disk_posterior_band_mm = parseNumberOption(parsed, "--disk-posterior-band-mm", t.disk_posterior_band_mm);
  t.disk_intermediate_mm = parseNumberOption(parsed, "--disk-intermediate-mm", t.disk_intermediate_mm);
  t.disk_anterior_band_mm = parseNumberOption(parsed, "--disk-anterior-band-mm", t.disk_anterior_band_mm);
  t.cartilage_thickness_mm = parseNumberOption(parsed, "--cartilage-thickness-mm", t.cartilage_thickness_mm);
  options.disk_max_edge_mm = parseNumberOption(parsed, "--disk-max-edge-mm", 0);
  if (parsed.option("--disk-max-edge-mm") && !(options.disk_max_edge_mm > 0)) {
    options.disk_max_edge_mm = -1;  // the generator names the option
  }
  const std::filesystem::path out_dir = parsed.option("--out").value_or("parametric_jaw");
  const make_model::ParametricJawReport report = make_model::generateParametricJaw(out_dir, options);
  out << "wrote " << report.urdf_path.string() << ", " << report.rigid_urdf_path.string() << " and "
      << report.mesh_paths.size() << " meshes; muscles: " << report.num_muscles << "\n";
  for (int s = 0; s < 2; ++s) {
    const make_model::TmjGeometry& g = report.joints[s];
    out << g.side << " TMJ: condyle top (" << fixed(g.origin_G_mm.x(), 5) << ", " << fixed(g.origin_G_mm.y(), 5) << ", "
        << fixed(g.origin_G_mm.z(), 5) << ") mm; disk " << g.disk_G_mm.numVertices() << " surface vertices, "
        << g.disk_G_mm.numTriangles() << " triangles; disk-condyle clearance " << fixed(g.min_vertical_gap_condyle_mm, 4)
        << " mm; rigid condyle sphere radius " << fixed(report.rigid_condyle_radius_mm[s], 5) << " mm\n";
  }
  return kExitOk;
}

}  // namespace

std::string usageText() {
  return std::string("jawsim ") + version() +
         " - a simulator of the human jaw with FEM TMJ disks\n"
         "\n"
         "usage: jawsim COMMAND [ARGS...]\n"
         "\n"
         "commands:\n"
         "  convert fem-jaw [--data DIR] [--out DIR]\n"
         "                                          convert the fem_jaw data set into a jaw model\n"
         "  make-model parametric [--out DIR] [--eminence-slope-deg A] ...\n"
         "                                          generate jawsim's own jaw model from figures\n"
         "  fem PROBLEM.(xml|feb) [--out DIR] [--quiet] [--threads N]\n"
         "                                          run a standalone FE problem (jawsim or FEBio)\n"
         "  run SCENARIO.xml [--out DIR] [--model MODEL.urdf]\n"
         "                                          run a forward-dynamics jaw experiment\n"
         "  sweep SWEEP.xml [--out DIR] [--jobs N] [--model MODEL.urdf]\n"
         "                                          run the variants of a scenario in parallel\n"
         "  report RUN_OR_SWEEP_DIR... [--out REPORT_DIR]\n"
         "                                          write report.md with pictures of runs and sweeps\n"
         "  mesh SURFACE -o OUT [--max-volume V] [--min-ratio Q] [--scale S]\n"
         "                                          tet-mesh a closed surface with tetgen\n"
         "  validate MODEL.urdf [--strict]          check a jaw model and print its summary\n"
         "  version                                 print the version\n"
         "  help                                    print this help\n"
         "\n"
         "'jawsim COMMAND --help' describes a command. Exit codes: 0 ok, 1 runtime failure\n"
         "(validate: an invalid model), 2 input or usage error. See docs/cli.md.\n";
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
           Terminal terminal) {
  const std::string prefix = "jawsim: error: ";
  try {
    if (args.empty()) {
      err << usageText();
      return kExitInputError;
    }
    const std::string& command = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "help" || command == "--help" || command == "-h") {
      out << usageText();
      return kExitOk;
    }
    if (command == "version" || command == "--version") {
      out << "jawsim " << version() << "\n";
      return kExitOk;
    }
    if (command == "mesh") return runMesh(rest, out);
    if (command == "fem") return runFem(rest, out);
    if (command == "run") return runRun(rest, out, terminal);
    if (command == "sweep") return runSweepCommand(rest, out, err);
    if (command == "validate") return runValidate(rest, out, err);
    if (command == "report") return runReport(rest, out);
    if (command == "convert") return runConvert(rest, out);
    if (command == "make-model") return runMakeModel(rest, out);
    err << prefix << "unknown command '" << command << "'. Run 'jawsim --help' for the commands.\n";
    return kExitInputError;
  } catch (const UsageError& error) {
    err << prefix << error.what() << ". Run 'jawsim " << error.command << " --help'.\n";
    return kExitInputError;
  } catch (const fem::InputError& error) {
    err << prefix << error.what() << "\n";
    return kExitInputError;
  } catch (const fem_problem::FemRunError& error) {
    err << prefix << error.what() << "\n";
    return kExitRuntimeFailure;
  } catch (const std::exception& error) {
    err << prefix << error.what() << "\n";
    return kExitRuntimeFailure;
  }
}

}  // namespace jawsim::plugin::cli
