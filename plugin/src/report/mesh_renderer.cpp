#include "jawsim/plugin/report/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "jawsim/plugin/report/triangle_raster.h"

namespace jawsim::plugin::report {

OrthographicView getOrthographicView(ViewDirection direction) {
  if (direction == ViewDirection::kSuperior) {
    return {-Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  }
  return {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
}

Eigen::Vector2d ViewportMapping::toPixel(const Eigen::Vector2d& uv) const {
  return {centre_px.x() + (uv.x() - centre_uv.x()) * px_per_m, centre_px.y() - (uv.y() - centre_uv.y()) * px_per_m};
}

Eigen::Matrix2d calcScreenBounds(const fem::TriMesh& mesh, const OrthographicView& view) {
  Eigen::Matrix2d bounds;
  bounds.col(0).setConstant(std::numeric_limits<double>::infinity());
  bounds.col(1).setConstant(-std::numeric_limits<double>::infinity());
  for (int k = 0; k < mesh.numVertices(); ++k) {
    const Eigen::Vector2d uv(mesh.vertices.col(k).dot(view.right), mesh.vertices.col(k).dot(view.up));
    bounds.col(0) = bounds.col(0).cwiseMin(uv);
    bounds.col(1) = bounds.col(1).cwiseMax(uv);
  }
  return bounds;
}

ViewportMapping calcCentredMapping(const Eigen::Matrix2d& bounds_uv, const PixelRect& viewport, double px_per_m) {
  ViewportMapping mapping;
  mapping.centre_uv = 0.5 * (bounds_uv.col(0) + bounds_uv.col(1));
  mapping.centre_px = {0.5 * (viewport.x0 + viewport.x1), 0.5 * (viewport.y0 + viewport.y1)};
  mapping.px_per_m = px_per_m;
  return mapping;
}

double calcFittingScale(const Eigen::Vector2d& size_uv, const PixelRect& viewport, int margin_px) {
  const double w = std::max(1, viewport.getWidth() - 2 * margin_px);
  const double h = std::max(1, viewport.getHeight() - 2 * margin_px);
  const double sx = size_uv.x() > 0 ? w / size_uv.x() : std::numeric_limits<double>::infinity();
  const double sy = size_uv.y() > 0 ? h / size_uv.y() : std::numeric_limits<double>::infinity();
  const double s = std::min(sx, sy);
  return std::isfinite(s) ? s : 1.0;
}

DepthBuffer::DepthBuffer(int width, int height)
    : width_(width), height_(height),
      depth_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
             -std::numeric_limits<double>::infinity()) {}

bool DepthBuffer::testAndSet(int x, int y, double depth) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
  double& stored = depth_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  if (!(depth > stored)) return false;
  stored = depth;
  return true;
}

double DepthBuffer::getDepth(int x, int y) const {
  return depth_.at(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
}

Eigen::Matrix3Xd calcVertexNormals(const fem::TriMesh& surface) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, surface.numVertices());
  for (int t = 0; t < surface.numTriangles(); ++t) {
    const Eigen::Vector3d a = surface.vertices.col(surface.triangles(0, t));
    const Eigen::Vector3d b = surface.vertices.col(surface.triangles(1, t));
    const Eigen::Vector3d c = surface.vertices.col(surface.triangles(2, t));
    const Eigen::Vector3d n = (b - a).cross(c - a);  // 2 × area × unit normal: area weighted
    for (int k = 0; k < 3; ++k) normals.col(surface.triangles(k, t)) += n;
  }
  for (int k = 0; k < surface.numVertices(); ++k) {
    const double length = normals.col(k).norm();
    if (length > 0) normals.col(k) /= length;
  }
  return normals;
}

void renderSurfaceField(Canvas* canvas, DepthBuffer* depth, const PixelRect& viewport, const ViewportMapping& mapping,
                        const OrthographicView& view, const fem::TriMesh& surface, const Eigen::VectorXd& values,
                        const ColourRange& range, const SurfaceShading& shading) {
  if (values.size() != surface.numVertices()) {
    throw std::invalid_argument("renderSurfaceField: " + std::to_string(values.size()) + " values for " +
                                std::to_string(surface.numVertices()) + " vertices");
  }
  const Eigen::Matrix3Xd normals = calcVertexNormals(surface);
  const Eigen::Vector3d light_view = shading.light_in_view.normalized();
  const Eigen::Vector3d light =
      light_view.x() * view.right + light_view.y() * view.up + light_view.z() * view.toward_viewer;
  const int n = surface.numVertices();
  std::vector<Eigen::Vector2d> pixel(static_cast<std::size_t>(n));
  std::vector<double> vertex_depth(static_cast<std::size_t>(n)), shade(static_cast<std::size_t>(n)),
      t_value(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p = surface.vertices.col(k);
    pixel[static_cast<std::size_t>(k)] = mapping.toPixel({p.dot(view.right), p.dot(view.up)});
    vertex_depth[static_cast<std::size_t>(k)] = p.dot(view.toward_viewer);
    shade[static_cast<std::size_t>(k)] = shading.ambient + (1 - shading.ambient) * std::abs(normals.col(k).dot(light));
    t_value[static_cast<std::size_t>(k)] = range.normalise(values(k));
  }
  canvas->setClip(viewport);
  for (int t = 0; t < surface.numTriangles(); ++t) {
    const std::size_t i0 = static_cast<std::size_t>(surface.triangles(0, t));
    const std::size_t i1 = static_cast<std::size_t>(surface.triangles(1, t));
    const std::size_t i2 = static_cast<std::size_t>(surface.triangles(2, t));
    rasterizeTriangle(pixel[i0], pixel[i1], pixel[i2], canvas->getWidth(), canvas->getHeight(),
                      [&](int x, int y, double w0, double w1, double w2) {
                        if (!viewport.contains(x, y)) return;
                        const double z = w0 * vertex_depth[i0] + w1 * vertex_depth[i1] + w2 * vertex_depth[i2];
                        if (!depth->testAndSet(x, y, z)) return;
                        const double tv = w0 * t_value[i0] + w1 * t_value[i1] + w2 * t_value[i2];
                        const double s = std::clamp(w0 * shade[i0] + w1 * shade[i1] + w2 * shade[i2], 0.0, 1.0);
                        const Rgb c = mapViridis(tv);
                        canvas->setPixel(x, y,
                                         {static_cast<std::uint8_t>(std::lround(c.r * s)),
                                          static_cast<std::uint8_t>(std::lround(c.g * s)),
                                          static_cast<std::uint8_t>(std::lround(c.b * s))});
                      });
  }
  canvas->resetClip();
}

}  // namespace jawsim::plugin::report
