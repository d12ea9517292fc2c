#include "jawsim/plugin/report/report_builder.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <variant>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/plugin/report/display_units.h"
#include "jawsim/plugin/report/paper_comparison.h"
#include "jawsim/plugin/report/run_metrics.h"
#include "jawsim/plugin/report/sweep_pictures.h"
#include "jawsim/plugin/version.h"

namespace jawsim::plugin::report {

namespace fs = std::filesystem;

namespace {

const char* kInputFix =
    "give folders written by 'jawsim run' (with summary.json and states.sto) or 'jawsim sweep' (with sweep.json)";

using Input = std::variant<RunFolder, SweepFolder>;

Input readInput(const fs::path& path) {
  JAWSIM_THROW_UNLESS(fs::exists(path), path.string(), "does not exist", kInputFix);
  JAWSIM_THROW_UNLESS(fs::is_directory(path), path.string(), "is not a folder", kInputFix);
  if (looksLikeSweepFolder(path)) return readSweepFolder(path);
  if (looksLikeRunFolder(path)) return readRunFolder(path, true);
  throw fem::InputError(path.string(), "is neither a run folder (no summary.json) nor a sweep folder (no sweep.json)",
                        kInputFix);
}

/// Escapes a table cell (pipes) and keeps it on one line.
std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string code(const std::string& text) { return "`" + text + "`"; }

std::string withUnit(double value, const std::string& unit) {
  return std::isfinite(value) ? formatValue(value) + (unit.empty() ? "" : " " + unit) : "n/a";
}

/// "+22 %", "-40 %", "within 5 %", "30x the paper", for a jawsim / paper ratio.
std::string describeRatio(double ratio) {
  if (!std::isfinite(ratio)) return "";
  if (std::abs(ratio - 1) <= 0.05) return "within 5 %";
  char text[64];
  if (ratio >= 3 || ratio <= 1.0 / 3) {
    std::snprintf(text, sizeof text, "%.3gx the paper's", ratio);
  } else {
    std::snprintf(text, sizeof text, "%+.0f %%", 100 * (ratio - 1));
  }
  return text;
}

void writePicture(std::ostream& md, const Picture& picture) {
  md << "### " << picture.title << "\n\n![" << picture.title << "](" << picture.file << ")\n\n" << picture.caption
     << "\n\n";
}

void writePaperSection(std::ostream& md, const std::vector<LabelledMetrics>& runs, const std::vector<std::string>& notes) {
  md << "## jawsim beside the paper\n\n"
        "The figures of B. Sagl, M. Schmid-Schwap, E. Piehslinger, M. Kundi and I. Stavness (2019), *A Dynamic Jaw "
        "Model With a Finite-Element Temporomandibular Joint*, Front. Physiol. 10:1156, beside jawsim's from the "
        "runs of this report, each with the time it simulated (a run shorter than the paper's task is not its "
        "whole task). The task is the scenario's name (rest, open, protrude, clench); \"not run\": no run of that "
        "task was given.\n\n"
        "| figure | task | run | paper | jawsim | jawsim / paper | difference |\n"
        "|---|---|---|---|---|---|---|\n";
  // Each run named with how far it got: "`open` (0.75 s)", "`clench` (failed at 0.2 s)".
  auto runText = [&](const std::string& label) {
    if (label.empty()) return std::string();
    for (const LabelledMetrics& run : runs) {
      if (run.label != label) continue;
      return code(label) + " (" + (run.metrics.status == "failed" ? "failed at " : "") +
             formatValue(run.metrics.simulated_time_s) + " s)";
    }
    return code(label);
  };
  for (const PaperRow& row : comparePaperFigures(runs)) {
    const double ratio = row.getRatio();
    md << "| " << cell(row.figure) << " | " << cell(row.task) << " | " << runText(row.run)
       << " | " << cell(row.paper_text) << " | "
       << (row.jawsim_text.empty() ? formatValue(row.jawsim) : cell(row.jawsim_text)) << " | "
       << (std::isfinite(ratio) ? formatValue(ratio) : "") << " | " << describeRatio(ratio) << " |\n";
  }
  md << "\n"
        "- Peaks are over every recorded sample and element (summary.json). In a tetrahedral mesh they sit on a few "
        "sliver elements, so the peaks of the nodal averages (the rest-volume weighted means of the elements around "
        "each node: what a nodal colour map such as the paper's shows) and the 90th percentile (P90) of the element "
        "stresses at each disk's last frame are given too; the paper reports peaks only, so its peak is the "
        "reference for all three.\n"
        "- Contact pressure against principal stress: the paper finds the contact pressure about one order of "
        "magnitude above the maximum principal stress (a ratio of about 10). The P90 pressure is over the disk "
        "nodes in contact at the last frame.\n"
        "- Mesh quality is that of each disk's rest mesh (the first frame less its displacement). The paper gives "
        "2.25 and 1.85 (mean radius-edge ratio) and 113 and 110.9 deg (mean maximum dihedral angle) for its two "
        "disks; they are set beside jawsim's left and right disk in that order.\n"
        "- Wall time per simulated second is summary.json's wall_time_s / simulated_time_s (loading and any disk "
        "settle included) on the machine that ran it; the paper's 441 s is the ArtiSynth model's.\n";
  for (const std::string& note : notes) md << "- " << note << "\n";
  md << "\n";
}

void writeRunSection(std::ostream& md, const RunFolder& run, const RunMetrics& m, const std::vector<Picture>& pictures) {
  md << "## Run " << code(run.label) << "\n\n"
     << "Folder " << code(fs::absolute(run.dir).lexically_normal().string()) << ": scenario " << code(run.scenario)
     << " on model " << code(run.model.empty() ? "?" : run.model) << ", status **" << (run.status.empty() ? "?" : run.status)
     << "**" << (run.error.empty() ? "" : " (" + cell(run.error) + ")") << ". Simulated "
     << withUnit(m.simulated_time_s, "s") << " in " << withUnit(m.wall_time_s, "s") << " of wall time ("
     << withUnit(m.wall_per_simulated_s, "s") << " per simulated second); "
     << formatValue(getSummaryNumber(run, "steps")) << " steps, " << formatValue(getSummaryNumber(run, "step_cuts"))
     << " step cuts.\n\n"
     << "| figure | value |\n|---|---|\n"
     << "| max inter-incisal gap | " << withUnit(1e3 * m.max_gap_m, "mm") << " |\n"
     << "| final inter-incisal gap | " << withUnit(1e3 * m.final_gap_m, "mm") << " |\n"
     << "| max TMJ reaction, left / right | " << formatValue(getSummaryNumber(run, "max_tmj_reaction_n.left")) << " / "
     << formatValue(getSummaryNumber(run, "max_tmj_reaction_n.right")) << " N |\n"
     << "| max bite force | " << withUnit(getSummaryNumber(run, "max_bite_force_n"), "N") << " |\n";
  if (std::isfinite(m.peak_contact_pressure_pa)) {
    md << "| peak contact pressure | " << withUnit(1e-3 * m.peak_contact_pressure_pa, "kPa") << " |\n"
       << "| max disk penetration | " << withUnit(1e3 * getSummaryNumber(run, "max_disk_penetration_m"), "mm") << " |\n";
  }
  for (const DiskMetrics& d : m.disks) {
    md << "| " << d.side << " disk | " << d.tets << " tets, " << d.nodes << " nodes; peak von Mises "
       << withUnit(1e-3 * d.peak_von_mises_pa, "kPa") << ", peak max principal "
       << withUnit(1e-3 * d.peak_max_principal_pa, "kPa");
    if (d.has_frames) {
      md << "; at t = " << formatValue(d.last_time_s) << " s P90 von Mises " << withUnit(1e-3 * d.p90_von_mises_pa, "kPa")
         << ", P90 max principal " << withUnit(1e-3 * d.p90_max_principal_pa, "kPa") << ", P90 contact pressure "
         << withUnit(1e-3 * d.p90_contact_pressure_pa, "kPa") << "; rest mesh: mean radius-edge ratio "
         << formatValue(d.rest_quality.radius_edge_ratio.mean) << ", mean max dihedral "
         << formatValue(d.rest_quality.max_dihedral_deg.mean) << " deg";
    }
    md << " |\n";
  }
  md << "\n";
  if (pictures.empty()) md << "No pictures: the run folder has no states to draw.\n\n";
  for (const Picture& picture : pictures) writePicture(md, picture);
}

void writeSweepSection(std::ostream& md, const SweepFolder& sweep, const std::vector<Picture>& pictures) {
  int completed = 0;
  for (const SweepVariant& variant : sweep.variants) completed += variant.isCompleted();
  const std::string task = getSweepTask(sweep);
  md << "## Sweep " << code(sweep.name) << "\n\n"
     << "Folder " << code(fs::absolute(sweep.dir).lexically_normal().string()) << "; sweep file "
     << code(sweep.sweep_file) << ", scenario " << code(sweep.scenario_file) << (task.empty() ? "" : " (task " + task + ")")
     << ", model " << (sweep.model_file.empty() ? std::string("the scenario's") : code(sweep.model_file))
     << ", reference variant " << (sweep.reference.empty() ? std::string("none") : code(sweep.reference)) << ". "
     << sweep.variants.size() << " variants: " << completed << " completed, " << sweep.variants.size() - completed
     << " failed.\n\n";
  // The table: one row per variant, then the paper's values where it has them.
  md << "| variant | status |";
  for (const std::string& parameter : sweep.parameters) md << " " << cell(parameter) << " |";
  std::vector<DisplayUnit> units;
  for (const std::string& figure : sweep.figures) {
    units.push_back(getDisplayUnit(figure));
    md << " " << cell(figure) << (units.back().unit.empty() ? "" : " [" + units.back().unit + "]") << " |";
  }
  md << " wall time [s] | reason |\n|---|---|";
  for (std::size_t k = 0; k < sweep.parameters.size() + sweep.figures.size() + 2; ++k) md << "---|";
  md << "\n";
  for (const SweepVariant& variant : sweep.variants) {
    md << "| " << code(variant.name) << (variant.name == sweep.reference ? " (reference)" : "") << " | "
       << (variant.isCompleted() ? "completed" : "**failed**") << " |";
    for (const std::string& parameter : sweep.parameters) {
      std::string value;
      for (const auto& [name, text] : variant.parameters) {
        if (name == parameter) value = text;
      }
      md << " " << cell(value) << " |";
    }
    for (std::size_t f = 0; f < sweep.figures.size(); ++f) md << " " << formatValue(variant.figures[f] * units[f].per_si) << " |";
    md << " " << formatValue(variant.wall_time_s) << " | " << cell(variant.reason) << " |\n";
  }
  bool any_paper = false;
  std::ostringstream paper_row, ratio_row;
  paper_row << "| paper (Sagl et al. 2019) | |";
  ratio_row << "| reference / paper | |";
  const SweepVariant* reference = nullptr;
  for (const SweepVariant& variant : sweep.variants) {
    if (variant.name == sweep.reference) reference = &variant;
  }
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k) {
    paper_row << " |";
    ratio_row << " |";
  }
  for (std::size_t f = 0; f < sweep.figures.size(); ++f) {
    const double paper = getPaperValueForFigure(getFigureSource(sweep, f), task);
    any_paper = any_paper || std::isfinite(paper);
    paper_row << (std::isfinite(paper) ? " " + formatValue(paper) : "") << " |";
    const double ratio = reference != nullptr && std::isfinite(paper) ? reference->figures[f] * units[f].per_si / paper : NAN;
    ratio_row << (std::isfinite(ratio) ? " " + formatValue(ratio) : "") << " |";
  }
  paper_row << " | |\n";
  ratio_row << " | |\n";
  if (any_paper) md << paper_row.str() << (reference != nullptr ? ratio_row.str() : "");
  md << "\n";
  for (const SweepVariant& variant : sweep.variants) {
    if (!variant.run_problem.empty() && !variant.isCompleted()) {
      md << "- " << code(variant.name) << ": " << cell(variant.run_problem) << "\n";
    }
  }
  md << "\n";
  for (const Picture& picture : pictures) writePicture(md, picture);
}

/// A folder name for a section's pictures, unique in the report.
std::string makeUniqueFolder(const std::string& label, std::set<std::string>* used) {
  const std::string base = makeFileName(label);
  std::string name = base;
  for (int k = 2; used->count(name) != 0; ++k) name = base + "_" + std::to_string(k);
  used->insert(name);
  return name;
}

}  // namespace

ReportResult writeReport(const ReportOptions& options) {
  JAWSIM_THROW_UNLESS(!options.inputs.empty(), "jawsim report", "no run or sweep folder given", kInputFix);
  // Everything is read (and checked) before anything is written.
  std::vector<Input> inputs;
  for (const fs::path& path : options.inputs) inputs.push_back(readInput(path));
  std::vector<LabelledMetrics> paper_runs;
  std::vector<RunMetrics> run_metrics(inputs.size());
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (const RunFolder* run = std::get_if<RunFolder>(&inputs[i])) {
      run_metrics[i] = calcRunMetrics(*run);
      paper_runs.push_back({run->label, run_metrics[i]});
    } else {
      const SweepFolder& sweep = std::get<SweepFolder>(inputs[i]);
      for (const SweepVariant& variant : sweep.variants) {
        if (variant.name != sweep.reference || !variant.run) continue;
        paper_runs.push_back({variant.run->label, calcRunMetrics(*variant.run)});
        notes.push_back("Sweep " + code(sweep.name) + " is represented by its reference variant " + code(variant.name) + ".");
      }
    }
  }

  // Each input's pictures go to a folder of its own under out_dir; none may be an input's folder
  // or lie inside one (`--out results` beside results/open would write into the run itself).
  std::set<std::string> used_folders;
  std::vector<std::string> folders;
  for (const auto& input : inputs) {
    const RunFolder* run = std::get_if<RunFolder>(&input);
    folders.push_back(makeUniqueFolder(run ? run->label : "sweep_" + std::get<SweepFolder>(input).name, &used_folders));
  }
  for (const std::string& folder : folders) {
    const fs::path pictures_dir = fs::weakly_canonical(options.out_dir / folder);
    for (const auto& input : inputs) {
      const fs::path input_dir = fs::weakly_canonical(std::holds_alternative<RunFolder>(input)
                                                          ? std::get<RunFolder>(input).dir
                                                          : std::get<SweepFolder>(input).dir);
      const fs::path relative = pictures_dir.lexically_relative(input_dir);
      const bool inside = !relative.empty() && *relative.begin() != "..";
      JAWSIM_THROW_UNLESS(!inside, "jawsim report --out " + options.out_dir.string(),
                          "its picture folder " + pictures_dir.string() + " would be inside the input folder " +
                              input_dir.string(),
                          "give an --out folder that is not the parent of an input, e.g. --out results/report");
    }
  }
  fs::create_directories(options.out_dir);
  ReportResult result;
  result.report_file = options.out_dir / "report.md";
  std::ostringstream md;
  md << "# jawsim report\n\n"
     << "Written by `jawsim report` (jawsim " << version() << ") from:\n\n";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (const RunFolder* run = std::get_if<RunFolder>(&inputs[i])) {
      md << "- run " << code(run->label) << " (" << code(run->scenario) << "): "
         << code(fs::absolute(run->dir).lexically_normal().string()) << "\n";
    } else {
      const SweepFolder& sweep = std::get<SweepFolder>(inputs[i]);
      md << "- sweep " << code(sweep.name) << " (" << sweep.variants.size()
         << " variants): " << code(fs::absolute(sweep.dir).lexically_normal().string()) << "\n";
    }
  }
  md << "\nPictures: " << options.picture_size.width << " x " << options.picture_size.height
     << " PNG files in the folders beside this file.\n\n";
  writePaperSection(md, paper_runs, notes);

  for (std::size_t i = 0; i < inputs.size(); ++i) {
    std::vector<Picture> pictures;
    if (const RunFolder* run = std::get_if<RunFolder>(&inputs[i])) {
      pictures = writeRunPictures(*run, options.out_dir, folders[i], options.picture_size);
      writeRunSection(md, *run, run_metrics[i], pictures);
      ++result.num_runs;
    } else {
      const SweepFolder& sweep = std::get<SweepFolder>(inputs[i]);
      pictures = writeSweepPictures(sweep, options.out_dir, folders[i], options.picture_size);
      writeSweepSection(md, sweep, pictures);
      ++result.num_sweeps;
    }
    for (const Picture& picture : pictures) result.pictures.push_back(options.out_dir / picture.file);
  }
  fem::AtomicFileWriter writer(result.report_file.string());
  writer.stream() << md.str();
  writer.commit();
  return result;
}

}  // namespace jawsim::plugin::report
