#pragma once
/// @file
/// A headless renderer of a scalar field on a triangle surface: orthographic projection along
/// the skull's vertical axis (the model frame G: +x the subject's left, +y posterior, +z
/// superior; models/README.md), z-buffered triangles, the nodal value interpolated across each
/// triangle (Gouraud) and shown through the viridis colour map, lit by one directional light
/// (ambient plus |n·l| diffuse on area-weighted vertex normals, also interpolated).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "jawsim/fem_disk/mesh/tri_mesh.h"
#include "jawsim/plugin/report/canvas.h"
#include "jawsim/plugin/report/colour_map.h"

namespace jawsim::plugin::report {

/// Where the viewer stands.
enum class ViewDirection {
  kSuperior,  ///< above, looking down −z: anterior up, the subject's right to the right
  kInferior,  ///< below, looking up +z: anterior up, the subject's left to the right (mirrored)
};

/// The screen axes of an orthographic view, unit vectors in G: right × up = toward_viewer.
struct OrthographicView {
  Eigen::Vector3d right, up, toward_viewer;
};

/// The axes of `direction` (superior: right = −x, up = −y, toward = +z; inferior: right = +x,
/// up = −y, toward = −z).
OrthographicView getOrthographicView(ViewDirection direction);

/// How the screen coordinates (u, v) = (p·right, p·up) [m] map into a viewport: pixel
/// x = centre_px.x + (u − centre_uv.x)·px_per_m, y = centre_px.y − (v − centre_uv.y)·px_per_m.
struct ViewportMapping {
  Eigen::Vector2d centre_uv = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  ///< [px]
  double px_per_m = 1;
  Eigen::Vector2d toPixel(const Eigen::Vector2d& uv) const;
};

/// The bounding box [min, max] of `mesh`'s vertices in the screen axes of `view` [m].
Eigen::Matrix2d calcScreenBounds(const fem::TriMesh& mesh, const OrthographicView& view);

/// The mapping that centres a box of screen bounds (columns min, max) in `viewport` at the
/// given scale.
ViewportMapping calcCentredMapping(const Eigen::Matrix2d& bounds_uv, const PixelRect& viewport, double px_per_m);

/// The largest scale [px/m] at which a box `size_uv` [m] fits into `viewport` with
/// `margin_px` to spare on each side.
double calcFittingScale(const Eigen::Vector2d& size_uv, const PixelRect& viewport, int margin_px);

/// A depth buffer: per pixel the depth (p·toward_viewer [m], larger is nearer) drawn so far.
class DepthBuffer {
 public:
  DepthBuffer(int width, int height);
  /// Whether `depth` is nearer than what pixel (x, y) holds; if so it is stored.
  bool testAndSet(int x, int y, double depth);
  double getDepth(int x, int y) const;

 private:
  int width_, height_;
  std::vector<double> depth_;
};

/// The light and shading of renderSurfaceField.
struct SurfaceShading {
  /// The direction toward the light in the view's axes (right, up, toward viewer); normalised.
  Eigen::Vector3d light_in_view{-0.35, 0.45, 0.82};
  double ambient = 0.45;  ///< brightness of a surface edge-on to the light; 1 − ambient is diffuse
};

/// Draws `surface` (vertices in G [m]) into `viewport` of `canvas`, coloured by the vertex
/// values `values` (one per vertex, any unit, mapped by `range`; NaN grey), through the depth
/// buffer `depth` (of the canvas's size; shared by everything drawn into one picture). Only
/// pixels inside `viewport` are touched. Both faces of every triangle are drawn (surfaces may be
/// open); the z-buffer keeps the nearest. Colour = viridis(range(value)) × shade, shade =
/// ambient + (1 − ambient)·|n·l| ∈ [ambient, 1]. Throws std::invalid_argument when `values`
/// does not have one entry per vertex.
void renderSurfaceField(Canvas* canvas, DepthBuffer* depth, const PixelRect& viewport, const ViewportMapping& mapping,
                        const OrthographicView& view, const fem::TriMesh& surface, const Eigen::VectorXd& values,
                        const ColourRange& range, const SurfaceShading& shading = {});

/// Area-weighted vertex normals of `surface` (unit; zero for a vertex of no triangle).
Eigen::Matrix3Xd calcVertexNormals(const fem::TriMesh& surface);

}  // namespace jawsim::plugin::report
