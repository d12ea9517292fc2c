#include "jawsim/plugin/sweep/sweep_run.h"

#include <cstdio>
#include <map>
#include <algorithm>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/plugin/sweep/process_pool.h"
#include "jawsim/plugin/sweep/run_outcome.h"
#include "jawsim/plugin/sweep/sweep_figures.h"
#include "jawsim/plugin/sweep/variant_expansion.h"
#include "jawsim/plugin/sweep/variant_scenario.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::sweep {

namespace fs = std::filesystem;

namespace {

bool hasSameText(const fs::path& path, const std::string& text) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return false;
  try {
    return xml::readTextFile(path) == text;
  } catch (const std::exception&) {
    return false;
  }
}

std::string formatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

fs::path findExecutable(const SweepOptions& options) {
  if (!options.executable.empty()) return fs::absolute(options.executable);
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path("/proc/self/exe") : self;
}

/// The model the variants run on: --model, else the sweep's, else the base scenario's.
fs::path findModel(const Sweep& sweep, const SweepOptions& options) {
  fs::path model = sweep.base_scenario.model_file;
  std::string named_by = sweep.scenario_file.string() + " <model>";
  if (sweep.model_file) {
    model = *sweep.model_file;
    named_by = sweep.source_file.string() + " <model>";
  }
  if (options.model_file) {
    model = fs::absolute(*options.model_file).lexically_normal();
    named_by = "--model";
  }
  std::error_code error;
  JAWSIM_THROW_UNLESS(fs::is_regular_file(model, error), named_by, "there is no model file " + model.string(),
                      "check the path (--model is relative to the working directory, the sweep's and the "
                      "scenario's <model> to their file's folder)");
  return model;
}

/// Fills in the figures of the completed variants (a failed run's figures stay empty) and warns
/// once per figure and problem.
void collectFigures(const Sweep& sweep, const std::vector<Variant>& variants, const SweepOptions& options,
                    SweepTable* table) {
  const int reference = sweep.reference ? findVariant(variants, *sweep.reference) : -1;
  const bool reference_completed = reference >= 0 && table->rows[reference].completed;
  const fs::path reference_dir = reference >= 0 ? options.out_dir / table->rows[reference].dir : fs::path();
  for (std::size_t f = 0; f < sweep.figures.size(); ++f) {
    std::map<std::string, int> problems;  // problem → how many variants
    for (SweepRow& row : table->rows) {
      if (!row.completed) continue;
      FigureValue value;
      if (needsReference(sweep.figures[f]) && !reference_completed) {
        value.problem = "the reference variant " + *sweep.reference + " failed";
      } else {
        value = calcFigure(sweep.figures[f], options.out_dir / row.dir, reference_completed ? &reference_dir : nullptr);
      }
      row.figures[f] = value.value;
      if (!value.problem.empty()) ++problems[value.problem];
    }
    if (options.warnings) {
      for (const auto& [problem, count] : problems) {
        *options.warnings << "jawsim: warning: figure " << sweep.figures[f].name << " (" << sweep.figures[f].source
                          << "): " << problem << " (" << count << " variant" << (count == 1 ? "" : "s") << ")\n";
      }
    }
  }
}

}  // namespace

SweepResult runSweep(const Sweep& sweep, const SweepOptions& options) {
  JAWSIM_ASSERT(options.jobs >= 1);
  const fs::path model_file = findModel(sweep, options);
  const fs::path executable = findExecutable(options);
  const std::vector<Variant> variants = expandVariants(sweep);
  const int num_variants = static_cast<int>(variants.size());

  // Every variant's scenario first: a base scenario that cannot be read stops the sweep before
  // anything is written.
  std::vector<std::string> scenario_texts;
  for (const Variant& variant : variants) {
    scenario_texts.push_back(makeVariantScenarioXml(
        sweep.scenario_file, model_file, sweep.duration_s, variant,
        "Written by jawsim sweep: variant " + variant.name + " of sweep " + sweep.name + " (base scenario " +
            sweep.scenario_file.filename().string() + ", the variant's overrides after its own)."));
  }

  SweepResult result;
  SweepTable& table = result.table;
  table.name = sweep.name;
  table.sweep_file = sweep.source_file;
  table.scenario_file = sweep.scenario_file;
  if (options.model_file || sweep.model_file) table.model_file = model_file;
  table.reference = sweep.reference;
  for (const SweepParameter& parameter : sweep.parameters) table.parameter_names.push_back(parameter.name);
  for (const FigureSpec& figure : sweep.figures) {
    table.figure_names.push_back(figure.name);
    table.figure_summary_paths.push_back(figure.source_kind == FigureSource::kSummary ? figure.summary_path : "");
  }
  for (const Variant& variant : variants) {
    SweepRow row;
    row.name = variant.name;
    row.dir = "variants/" + variant.name;
    row.parameter_values = variant.parameter_values;
    row.figures.assign(sweep.figures.size(), std::nullopt);
    table.rows.push_back(std::move(row));
  }

  if (options.progress) {
    *options.progress << "sweep " << sweep.name << ": " << num_variants << " variants, up to " << options.jobs
                      << " at a time, results in " << options.out_dir.string() << std::endl;
  }

  // Variants done before (same scenario.xml, a summary.json) are taken as they are; the others
  // start from an empty folder holding their scenario.xml.
  int finished = 0;
  std::vector<int> to_run;
  for (int v = 0; v < num_variants; ++v) {
    const fs::path dir = options.out_dir / table.rows[v].dir;
    const std::optional<RunRecord> earlier =
        hasSameText(dir / "scenario.xml", scenario_texts[v]) ? readFinishedRun(dir) : std::nullopt;
    if (earlier) {
      SweepRow& row = table.rows[v];
      row.completed = earlier->completed;
      row.reason = earlier->reason;
      row.wall_time_s = earlier->wall_time_s.value_or(0.0);
      ++result.num_reused;
      if (options.progress) {
        *options.progress << "[" << ++finished << "/" << num_variants << "] " << row.name
                          << (row.completed ? " completed earlier" : " failed earlier")
                          << ", not rerun (same scenario.xml, summary.json present)"
                          << (row.completed ? "" : ": " + row.reason) << std::endl;
      }
      continue;
    }
    fs::remove_all(dir);
    fs::create_directories(dir);
    fem::AtomicFileWriter writer((dir / "scenario.xml").string());
    writer.stream() << scenario_texts[v];
    writer.commit();
    to_run.push_back(v);
  }

  const int parallel = std::max(1, std::min(options.jobs, static_cast<int>(to_run.size())));
  std::vector<ProcessJob> jobs;
  for (int v : to_run) {
    const fs::path dir = options.out_dir / table.rows[v].dir;
    ProcessJob job;
    job.argv = {executable.string(), "run", (dir / "scenario.xml").string(), "--out", dir.string(), "--quiet"};
    job.log_file = dir / "run.log";
    // Parallel runs share the cores: one OpenMP thread each, unless the user chose otherwise.
    if (parallel > 1) job.environment_defaults.emplace_back("OMP_NUM_THREADS", "1");
    jobs.push_back(std::move(job));
  }
  runProcessPool(jobs, parallel, [&](const ProcessOutcome& outcome, const PoolState& state) {
    SweepRow& row = table.rows[to_run[outcome.job]];
    const RunRecord run = describeEndedRun(outcome, options.out_dir / row.dir);
    row.completed = run.completed;
    row.reason = run.reason;
    row.wall_time_s = run.wall_time_s.value_or(outcome.wall_time_s);
    if (options.progress) {
      *options.progress << "[" << ++finished << "/" << num_variants << "] " << row.name
                        << (row.completed ? " completed in " : " failed after ")
                        << formatSeconds(outcome.wall_time_s) << (row.completed ? "" : ": " + row.reason) << " ("
                        << state.running << " running, " << state.waiting << " left)" << std::endl;
    }
  });

  collectFigures(sweep, variants, options, &table);
  for (const SweepRow& row : table.rows) (row.completed ? result.num_completed : result.num_failed) += 1;
  writeSweepTable(table, options.out_dir);
  return result;
}

}  // namespace jawsim::plugin::sweep
