#pragma once
/// @file
/// The pictures `jawsim report` draws of one run: the inter-incisal gap over time, the incisor
/// and condyle paths in the sagittal plane, the largest muscle forces, the disks' von Mises and
/// maximum principal stress maps at the last frame (superior and inferior views, as Sagl et al.
/// 2019, figures 5 and 6) and the cartilage layers' contact pressure maps.

#include <filesystem>
#include <string>
#include <vector>

#include "jawsim/plugin/report/field_map_figure.h"
#include "jawsim/plugin/report/line_chart.h"
#include "jawsim/plugin/report/run_folder.h"

namespace jawsim::plugin::report {

/// A picture written for the report.
struct Picture {
  std::string title;    ///< the alt text and heading
  std::string file;     ///< relative to the report folder ("open/gap.png")
  std::string caption;  ///< one sentence under the picture
};

/// The picture size of the report [px].
struct PictureSize {
  int width = 900, height = 600;
};

/// The inter-incisal gap [mm] over time [s] (the paper's 30 mm opening or 5 mm rest as a dashed
/// line for those tasks). Empty series when states.sto lacks interincisal_gap_m.
LineChart makeGapChart(const RunFolder& run);
/// The incisor's path in the sagittal plane: anterior (−y) and superior (+z) displacement from
/// its first sample [mm], equal scales.
LineChart makeIncisorPathChart(const RunFolder& run);
/// Both condyles' paths, as the incisor's.
LineChart makeCondylePathChart(const RunFolder& run);
/// The forces [N] of the `count` muscles with the largest peak force, over time.
LineChart makeMuscleForceChart(const RunFolder& run, int count = 6);
/// The disks' nodal `field` [Pa] ("von_mises_pa", "max_principal_pa", "max_abs_principal_pa") at
/// their last frames on their boundary surfaces (current positions), each disk from above and
/// below; `what` names it in the title, `bar_title` on the colour bar (in kPa).
FieldMapFigure makeDiskStressFigure(const RunFolder& run, const std::string& field, const std::string& what,
                                    const std::string& bar_title);
/// The cartilage layers' contact_pressure_pa at their last frames: a mandible layer from above,
/// a skull layer from below (another body: from the side its mean normal faces).
FieldMapFigure makeCartilagePressureFigure(const RunFolder& run);

/// Draws every picture that `run`'s data allows into `report_dir / folder`, and returns them
/// (file names relative to report_dir) in the report's order.
std::vector<Picture> writeRunPictures(const RunFolder& run, const std::filesystem::path& report_dir,
                                      const std::string& folder, const PictureSize& size = {});

}  // namespace jawsim::plugin::report
