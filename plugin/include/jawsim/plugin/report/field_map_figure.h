#pragma once
/// @file
/// A picture of field maps in the manner of Sagl et al. (2019), figures 5 and 6: panels of a
/// surface seen from above or below (mesh_renderer.h), all at one scale, with one colour bar in
/// display units (kPa) and a footer naming the orientation.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"
#include "jawsim/plugin/report/canvas.h"
#include "jawsim/plugin/report/colour_map.h"
#include "jawsim/plugin/report/mesh_renderer.h"

namespace jawsim::plugin::report {

/// One view of one surface.
struct FieldMapPanel {
  std::string caption;      ///< under the panel: "left disk, superior view"
  fem::TriMesh surface_m;   ///< vertices in G [m]
  Eigen::VectorXd values;   ///< one per vertex, in the field's SI unit (Pa)
  ViewDirection view = ViewDirection::kSuperior;
  /// The screen box (columns min, max of (u, v) [m], mesh_renderer.h) to fit into the panel;
  /// all zero: the surface's own bounds. A cartilage layer is framed by its disk's box.
  Eigen::Matrix2d fit_bounds_uv = Eigen::Matrix2d::Zero();
};

struct FieldMapFigure {
  std::string title;
  std::string bar_title;         ///< "von Mises stress [kPa]"
  double display_per_si = 1e-3;  ///< colour-bar labels = value × this (Pa → kPa)
  std::vector<FieldMapPanel> panels;
  int columns = 2;
  std::string footer;            ///< under the panels (orientation)
};

/// Where the parts of a field-map picture go.
struct FieldMapLayout {
  std::vector<PixelRect> panels;  ///< the viewports, row by row
  PixelRect colour_bar;           ///< the gradient itself
};

/// The layout of `num_panels` panels in `columns` columns in a width × height picture, a colour
/// bar at the right.
FieldMapLayout calcFieldMapLayout(int num_panels, int columns, int width, int height);

/// The colour range of a figure's values (all panels together, NaN ignored): from
/// min(0, 1st percentile) to the 99th percentile, so that a few sliver-element peaks do not
/// wash out the map (values above show in the top colour; the bar names the maximum).
/// [0, 1] when there are no finite values; hi > lo always.
ColourRange calcFieldRange(const FieldMapFigure& figure);

/// Renders the figure (white background, title, panels with captions, colour bar with nice
/// ticks in display units, the maximum under it, the footer). Text that does not fit at the
/// usual size is drawn at half of it.
Canvas renderFieldMapFigure(const FieldMapFigure& figure, int width = 900, int height = 600);

}  // namespace jawsim::plugin::report
