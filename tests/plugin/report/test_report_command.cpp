// `jawsim report` end to end through the executable: on a short rigid run and a short FEM-disk
// run of scenarios/open.xml (the default jaw, no shared data needed) it writes report.md whose
// every picture link is a decodable, non-blank PNG (the stress map spanning several colour-map
// bins inside its panels), with the paper table's rows; a sweep folder (a hand-written
// sweep.json over real run folders) gives its pictures and table rows; a folder that is neither
// is an input error that writes nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "jawsim/plugin/output/json_reader.h"
#include "jawsim/plugin/report/bar_chart.h"
#include "jawsim/plugin/report/colour_map.h"
#include "jawsim/plugin/report/field_map_figure.h"
#include "jawsim/plugin/report/plot_axes.h"
#include "../model/model_test_support.h"
#include "plugin/report/png_test_decoder.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using jawsim::plugin::report::Rgb;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// scenarios/open.xml shortened to `duration_s` on `model` (relative to the source tree), run
/// into the scratch folder's `name`.
fs::path runShortOpening(const std::string& name, const std::string& model, const std::string& duration_s) {
  std::string scenario = test::readText(fs::path(JAWSIM_SOURCE_DIR) / "scenarios/open.xml");
  scenario = test::replaced(scenario, "duration_s=\"0.75\"", "duration_s=\"" + duration_s + "\"");
  scenario = test::replaced(scenario, "file=\"../models/parametric_jaw/parametric_jaw.urdf\"",
                            "file=\"" + (fs::path(JAWSIM_SOURCE_DIR) / model).string() + "\"");
  const fs::path file = test::writeText(name + ".xml", scenario);
  const fs::path out = test::scratchFolder() / name;
  const test::JawsimCommand result = test::runJawsimCommand("run " + file.string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(result.exit_code, 0) << result.output();
  return out;
}

/// The picture links ![alt](file) of a report, in order.
std::vector<std::string> findPictureLinks(const std::string& markdown) {
  std::vector<std::string> links;
  const std::regex link(R"(!\[[^\]]*\]\(([^)]+)\))");
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), link); it != std::sregex_iterator(); ++it) {
    links.push_back((*it)[1]);
  }
  return links;
}

/// Every PNG under `dir`, relative to it.
std::set<std::string> findPngFiles(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() == ".png") files.insert(fs::relative(entry.path(), dir).generic_string());
  }
  return files;
}

/// The number of pixels of `colour`.
int countPixels(const jaw_test::DecodedPng& image, Rgb colour) {
  const std::uint32_t packed = (std::uint32_t{colour.r} << 16) | (std::uint32_t{colour.g} << 8) | colour.b;
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += image.pixel(x, y) == packed;
  }
  return count;
}

/// Checks that every link of the report is a non-blank PNG and every PNG is linked; returns the
/// links. Non-blank: many colours and a part of the picture that is not background (an empty
/// chart, axes only, has about 1 % and a handful of colours).
std::vector<std::string> expectLinkedNonBlankPictures(const fs::path& report_dir) {
  const std::string markdown = test::readText(report_dir / "report.md");
  const std::vector<std::string> links = findPictureLinks(markdown);
  EXPECT_FALSE(links.empty());
  std::set<std::string> linked(links.begin(), links.end());
  EXPECT_EQ(linked, findPngFiles(report_dir)) << "every PNG is linked and every link is a PNG";
  for (const std::string& link : links) {
    const jaw_test::DecodedPng image = jaw_test::readPng(report_dir / link);
    if (!image.ok) {
      ADD_FAILURE() << link << " does not decode";
      continue;
    }
    EXPECT_EQ(image.width, 900) << link;
    EXPECT_EQ(image.height, 600) << link;
    EXPECT_GT(jaw_test::countColours(image), 15u) << link << " has too few colours";
    EXPECT_GT(jaw_test::calcNonBackgroundFraction(image), 0.02) << link << " is nearly blank";
  }
  return links;
}

/// The number of viridis bins (the 10 samples k/9) that at least `min_pixels` pixels inside the
/// panels of a field map fall into; a shaded pixel is s·c, so the bin is the sample whose colour
/// points in the most similar direction (largest cosine).
int countColourMapBins(const jaw_test::DecodedPng& image, int num_panels, int min_pixels) {
  const jawsim::plugin::report::FieldMapLayout layout =
      jawsim::plugin::report::calcFieldMapLayout(num_panels, 2, image.width, image.height);
  std::vector<int> counts(10, 0);
  for (const jawsim::plugin::report::PixelRect& panel : layout.panels) {
    for (int y = panel.y0; y < panel.y1; ++y) {
      for (int x = panel.x0; x < panel.x1; ++x) {
        const std::uint32_t p = image.pixel(x, y);
        const double r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
        if (std::abs(r - g) < 8 && std::abs(g - b) < 8) continue;  // background, text (greys)
        int best = -1;
        double best_cos = 0.995;  // a map pixel is within a few degrees of a sample's direction
        for (int k = 0; k < 10; ++k) {
          const Rgb c = jawsim::plugin::report::mapViridis(k / 9.0);
          const double cosine = (r * c.r + g * c.g + b * c.b) /
                                (std::sqrt(r * r + g * g + b * b) * std::sqrt(1.0 * c.r * c.r + 1.0 * c.g * c.g + 1.0 * c.b * c.b));
          if (cosine > best_cos) {
            best_cos = cosine;
            best = k;
          }
        }
        if (best >= 0) ++counts[static_cast<std::size_t>(best)];
      }
    }
  }
  int bins = 0;
  for (int count : counts) bins += count >= min_pixels;
  return bins;
}

std::string format4(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

TEST(ReportCommand, RigidAndDiskRunsGiveLinkedPicturesAndThePaperTable) {
  const fs::path rigid = runShortOpening("rigid_open", "models/parametric_jaw/parametric_jaw_rigid.urdf", "0.05");
  const fs::path disks = runShortOpening("disk_open", "models/parametric_jaw/parametric_jaw.urdf", "0.06");
  ASSERT_TRUE(fs::exists(disks / "disk_left.pvd"));
  const fs::path out = test::scratchFolder() / "report_runs";
  const test::JawsimCommand result = test::runJawsimCommand("report " + rigid.string() + " " + disks.string() + " --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output();
  EXPECT_NE(result.output().find("report.md"), std::string::npos) << result.output();

  const std::vector<std::string> links = expectLinkedNonBlankPictures(out);
  const std::set<std::string> linked(links.begin(), links.end());
  for (const std::string name : {"gap", "incisor_path", "condyle_paths", "muscle_forces"}) {
    EXPECT_EQ(linked.count("rigid_open/" + name + ".png"), 1u) << name;
    EXPECT_EQ(linked.count("disk_open/" + name + ".png"), 1u) << name;
  }
  for (const std::string name : {"disk_von_mises", "disk_max_principal", "disk_max_abs_principal", "contact_pressure"}) {
    EXPECT_EQ(linked.count("disk_open/" + name + ".png"), 1u) << name;
    EXPECT_EQ(linked.count("rigid_open/" + name + ".png"), 0u) << name << ": a rigid TMJ has no disks";
  }
  // The charts hold their data: the series' colours over hundreds of pixels.
  for (const std::string name : {"gap", "incisor_path", "condyle_paths", "muscle_forces"}) {
    for (const std::string run : {"rigid_open", "disk_open"}) {
      const jaw_test::DecodedPng chart = jaw_test::readPng(out / run / (name + ".png"));
      int series_pixels = 0;
      for (int k = 0; k < 6; ++k) series_pixels += countPixels(chart, jawsim::plugin::report::getSeriesColour(k));
      EXPECT_GT(series_pixels, 200) << run << "/" << name;
    }
  }
  // The stress maps show a field, not a flat colour: their panels span several colour-map bins.
  for (const std::string name : {"disk_von_mises", "disk_max_principal", "disk_max_abs_principal"}) {
    const jaw_test::DecodedPng map = jaw_test::readPng(out / "disk_open" / (name + ".png"));
    EXPECT_GE(countColourMapBins(map, 4, 30), 4) << name;
  }

  // The paper table: the opening's gap of both runs (as their summaries give it), the tasks not
  // run, the disk run's stresses and mesh quality (the rigid run is left out of those).
  const std::string markdown = test::readText(out / "report.md");
  for (const auto& [run, folder] : {std::pair{"rigid_open", rigid}, std::pair{"disk_open", disks}}) {
    const auto summary = jawsim::plugin::output::readJsonFile(folder / "summary.json");
    const double gap_mm = 1e3 * summary.find("max_interincisal_gap_m")->asNumber();
    const std::string row = "| max opening gap [mm] | open | `" + std::string(run) + "` (";
    const std::size_t at = markdown.find(row);
    ASSERT_NE(at, std::string::npos) << row << "\n" << markdown;
    const std::string line = markdown.substr(at, markdown.find('\n', at) - at);
    EXPECT_NE(line.find("| 30 (in vivo 44-51) | " + format4(gap_mm) + " | " + format4(gap_mm / 30) + " |"),
              std::string::npos)
        << line;
  }
  test::expectContains(markdown, {"| rest gap [mm] | rest |  | 5 | not run |",
                                  "| peak disk von Mises [kPa] | protrude |  | ~150 | not run |",
                                  "| peak disk von Mises [kPa] | clench |  | ~500 | not run |",
                                  "| mean radius-edge ratio, left disk | open | `disk_open`",
                                  "| mean max dihedral angle, right disk [deg] | open | `disk_open`",
                                  "| wall time per simulated second [s] | open | `disk_open`",
                                  "## Run `rigid_open`", "## Run `disk_open`", "P90 element von Mises"});
  const auto summary = jawsim::plugin::output::readJsonFile(disks / "summary.json");
  const double peak_kpa = 1e-3 * std::max(summary.find("disks")->find("left")->find("peak_von_mises_pa")->asNumber(),
                                          summary.find("disks")->find("right")->find("peak_von_mises_pa")->asNumber());
  EXPECT_NE(markdown.find("| peak disk von Mises [kPa] | open | `disk_open` (0.06 s) | ~250 | " + format4(peak_kpa) + " |"),
            std::string::npos)
      << markdown;
  EXPECT_EQ(markdown.find("| peak disk von Mises [kPa] | open | `rigid_open`"), std::string::npos);
}

TEST(ReportCommand, ASweepGivesItsFigurePicturesAndTableRows) {
  const fs::path run = runShortOpening("sweep_run", "models/parametric_jaw/parametric_jaw_rigid.urdf", "0.04");
  const fs::path sweep = test::scratchFolder() / "demo_sweep";
  fs::create_directories(sweep / "variants");
  fs::copy(run, sweep / "variants/slope_35", fs::copy_options::recursive);
  fs::copy(run, sweep / "variants/slope_45", fs::copy_options::recursive);
  const double gap = jawsim::plugin::output::readJsonFile(run / "summary.json").find("max_interincisal_gap_m")->asNumber();
  char figures[256];
  std::snprintf(figures, sizeof figures, "%.17g", gap);
  test::writeText("demo_sweep/sweep.json", std::string(R"({
  "name": "eminence",
  "sweep_file": "scenarios/sweeps/eminence.xml",
  "scenario_file": "scenarios/open.xml",
  "model_file": null,
  "reference": "slope_35",
  "parameters": ["eminence_slope_deg"],
  "figures": ["max_gap_m", "steps"],
  "figure_summary_paths": {"max_gap_m": "max_interincisal_gap_m"},
  "variants": [
    {"name": "slope_35", "dir": "variants/slope_35", "status": "completed", "reason": null, "wall_time_s": 1.5,
     "parameters": {"eminence_slope_deg": 35}, "figures": {"max_gap_m": )") + figures + R"(, "steps": 40}},
    {"name": "slope_45", "dir": "variants/slope_45", "status": "completed", "reason": null, "wall_time_s": 1.25,
     "parameters": {"eminence_slope_deg": 45}, "figures": {"max_gap_m": 0.02, "steps": 80}},
    {"name": "slope_60", "dir": "variants/slope_60", "status": "failed", "reason": "the model is invalid: the disk does not fit",
     "wall_time_s": 0.5, "parameters": {"eminence_slope_deg": 60}, "figures": {"max_gap_m": null, "steps": null}}
  ]
}
)");
  const fs::path out = test::scratchFolder() / "report_sweep";
  const test::JawsimCommand result = test::runJawsimCommand("report " + sweep.string() + " --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const std::vector<std::string> links = expectLinkedNonBlankPictures(out);
  const std::set<std::string> linked(links.begin(), links.end());
  for (const std::string picture :
       {"sweep_eminence/figure_max_gap_m.png", "sweep_eminence/figure_steps.png",
        "sweep_eminence/gap_variants.png"}) {
    EXPECT_EQ(linked.count(picture), 1u) << picture;
  }
  // The figure is named max_gap_m; its summary path (figure_summary_paths) gives it the paper's 30 mm.
  // The failed variant is marked in the figure's picture (the failure colour), and its bar is
  // absent: the two completed bars differ by their values (80 steps = 2 × 40).
  const jaw_test::DecodedPng bars = jaw_test::readPng(out / "sweep_eminence/figure_steps.png");
  int failed_pixels = 0;
  std::map<std::uint32_t, int> tallest;
  for (int x = 0; x < bars.width; ++x) {
    std::map<std::uint32_t, int> column;
    for (int y = 0; y < bars.height; ++y) {
      const std::uint32_t p = bars.pixel(x, y);
      failed_pixels += p == 0xC01010u;
      ++column[p];
    }
    for (const auto& [colour, count] : column) tallest[colour] = std::max(tallest[colour], count);
  }
  EXPECT_GT(failed_pixels, 100);
  const std::uint32_t plain = 0x0072B2u, reference = 0xE69F00u;  // kBarColour, kHighlightedBarColour
  ASSERT_GT(tallest[reference], 20);
  EXPECT_NEAR(static_cast<double>(tallest[plain]) / tallest[reference], 2.0, 0.05);

  const std::string markdown = test::readText(out / "report.md");
  test::expectContains(markdown, {"## Sweep `eminence`", "| variant | status | eminence_slope_deg | max_gap_m [mm] | steps |",
                                  "| `slope_35` (reference) | completed | 35 | " + format4(1e3 * gap) + " | 40 | 1.5 |",
                                  "| `slope_45` | completed | 45 | 20 | 80 | 1.25 |",
                                  "| `slope_60` | **failed** | 60 | n/a | n/a | 0.5 | the model is invalid: the disk does not fit |",
                                  "| paper (Sagl et al. 2019) | | | 30 | | | |",
                                  "| reference / paper | | | " + format4(1e3 * gap / 30) + " | | | |",
                                  "| max opening gap [mm] | open | `eminence/slope_35` ("});
}

TEST(ReportCommand, AFolderThatIsNeitherIsAnInputErrorAndNothingIsWritten) {
  const fs::path empty = test::scratchFolder() / "not_a_run";
  fs::create_directories(empty);
  test::writeText("not_a_run/notes.txt", "nothing here");
  const fs::path out = test::scratchFolder() / "report_bad";
  test::JawsimCommand result = test::runJawsimCommand("report " + empty.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  test::expectContains(result.output(), {"jawsim: error: ", empty.string(), "neither a run folder", "Fix:", "jawsim run"});
  EXPECT_FALSE(fs::exists(out));
  // A missing folder beside a good one: still nothing written.
  const fs::path good = test::scratchFolder() / "good_run";
  fs::create_directories(good);
  test::writeText("good_run/summary.json", "{\"scenario\": \"open\", \"status\": \"completed\"}\n");
  test::writeText("good_run/states.sto", "states\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tinterincisal_gap_m\n0\t0\n");
  result = test::runJawsimCommand("report " + good.string() + " " + (test::scratchFolder() / "missing").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  test::expectContains(result.output(), {"missing", "does not exist"});
  EXPECT_FALSE(fs::exists(out));
  // A summary that is not a run's (a `jawsim fem` result).
  test::writeText("fem_result/summary.json", "{\"status\": \"completed\", \"nodes\": 8}\n");
  result = test::runJawsimCommand("report " + (test::scratchFolder() / "fem_result").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  test::expectContains(result.output(), {"summary.json", "no \"scenario\""});
  EXPECT_FALSE(fs::exists(out));
  // A malformed sweep.json names its key.
  test::writeText("bad_sweep/sweep.json",
                  "{\"name\": \"s\", \"sweep_file\": null, \"scenario_file\": null, \"model_file\": null, \"reference\": null,"
                  " \"parameters\": [], \"figures\": [], \"variants\": [{\"name\": \"a\", \"dir\": \"variants/a\", \"status\": \"done\"}]}\n");
  result = test::runJawsimCommand("report " + (test::scratchFolder() / "bad_sweep").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  test::expectContains(result.output(), {"sweep.json: variants[0].status", "'done'"});
  EXPECT_FALSE(fs::exists(out));
  // No folder at all is a usage error.
  result = test::runJawsimCommand("report --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.output().find("jawsim report --help"), std::string::npos) << result.output();
}

TEST(ReportCommand, AnOutputFolderThatWouldPutPicturesInsideAnInputIsRefused) {
  const fs::path run = runShortOpening("nested/open_rigid", "models/parametric_jaw/parametric_jaw_rigid.urdf", "0.02");
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  std::size_t files_before = 0;
  for (const auto& entry : fs::recursive_directory_iterator(run)) files_before += entry.is_regular_file();
  // --out the run's parent: the run's pictures would go to parent/open_rigid, the run itself.
  const test::JawsimCommand result = test::runJawsimCommand("report " + run.string() + " --out " + run.parent_path().string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  test::expectContains(result.output(), {"jawsim: error: ", "inside the input folder", "Fix:"});
  EXPECT_FALSE(fs::exists(run.parent_path() / "report.md"));
  std::size_t files_after = 0;
  for (const auto& entry : fs::recursive_directory_iterator(run)) files_after += entry.is_regular_file();
  EXPECT_EQ(files_after, files_before) << "nothing was written into the run";
}

TEST(ReportCommand, HelpDescribesTheCommand) {
  test::JawsimCommand result = test::runJawsimCommand("report --help");
  EXPECT_EQ(result.exit_code, 0);
  test::expectContains(result.output(), {"usage: jawsim report RUN_OR_SWEEP_DIR... [--out REPORT_DIR]", "Sagl et al. (2019)"});
  result = test::runJawsimCommand("--help");
  EXPECT_NE(result.output().find("report RUN_OR_SWEEP_DIR..."), std::string::npos) << result.output();
}

}  // namespace
