#include "jawsim/plugin/convert/mandible_inertia.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::convert {

namespace {

const char* const kWhere = "mandible inertia estimate";

void requirePositive(double value, const char* name) {
  JAWSIM_THROW_UNLESS(std::isfinite(value) && value > 0, kWhere,
                      std::string(name) + " is " + std::to_string(value), "give a positive, finite value");
}

/// The centroid of the anterior body's cut face on one side (side = +1 left, −1 right).
Eigen::Vector3d calcCutFaceCentroid(const fem::TriMesh& body, double side, const MandibleInertiaAssumptions& a) {
  double max_y = -std::numeric_limits<double>::infinity();
  for (int v = 0; v < body.numVertices(); ++v) {
    if (side * (body.vertices(0, v) - a.midsagittal_x_mm) > 0) max_y = std::max(max_y, body.vertices(1, v));
  }
  JAWSIM_THROW_UNLESS(std::isfinite(max_y), kWhere,
                      std::string("the anterior body has no vertex on the ") + (side > 0 ? "left" : "right") +
                          " of x = " + std::to_string(a.midsagittal_x_mm) + " mm",
                      "check the mesh and the midsagittal plane");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int v = 0; v < body.numVertices(); ++v) {
    if (side * (body.vertices(0, v) - a.midsagittal_x_mm) > 0 && body.vertices(1, v) >= max_y - a.cut_face_depth_mm) {
      sum += body.vertices.col(v);
      ++count;
    }
  }
  return sum / count;
}

RamusPlate makeRamus(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, const MandibleInertiaAssumptions& a) {
  RamusPlate ramus;
  ramus.lower_end_mm = lower;
  ramus.upper_end_mm = upper;
  const Eigen::Vector3d span = upper - lower;
  const double length = span.norm();
  JAWSIM_THROW_UNLESS(length > a.ramus_width_mm, kWhere,
                      "the ramus would be " + std::to_string(length) + " mm long, not longer than its width",
                      "check the condyle points and the anterior body mesh");
  const Eigen::Vector3d e_length = span / length;
  // Thickness runs mediolaterally: world x made perpendicular to the long axis.
  Eigen::Vector3d e_thickness = Eigen::Vector3d::UnitX() - e_length.x() * e_length;
  JAWSIM_THROW_UNLESS(e_thickness.norm() > 0.1, kWhere, "the ramus long axis is nearly mediolateral",
                      "check the condyle points");
  e_thickness.normalize();
  const Eigen::Vector3d e_width = e_thickness.cross(e_length);  // makes (length, width, thickness) right-handed
  ramus.axes.col(0) = e_length;
  ramus.axes.col(1) = e_width;
  ramus.axes.col(2) = e_thickness;
  ramus.half_extents_mm = 0.5 * Eigen::Vector3d(length, a.ramus_width_mm, a.ramus_thickness_mm);
  return ramus;
}

}  // namespace

MandibleInertiaEstimate estimateMandibleInertia(const MandibleGeometry& geometry,
                                                const MandibleInertiaAssumptions& assumptions) {
  requirePositive(assumptions.total_mass_kg, "total_mass_kg");
  requirePositive(assumptions.ramus_width_mm, "ramus_width_mm");
  requirePositive(assumptions.ramus_thickness_mm, "ramus_thickness_mm");
  requirePositive(assumptions.ramus_density_ratio, "ramus_density_ratio");
  requirePositive(assumptions.cut_face_depth_mm, "cut_face_depth_mm");
  JAWSIM_THROW_UNLESS(std::isfinite(assumptions.midsagittal_x_mm) && geometry.condyle_left_mm.allFinite() &&
                          geometry.condyle_right_mm.allFinite(),
                      kWhere, "a non-finite midsagittal plane or condyle point", "give finite coordinates");

  const fem::SolidMassProperties body = fem::calcSolidMassProperties(geometry.anterior_body_mm, "anterior mandibular body");
  MandibleInertiaEstimate estimate;
  estimate.anterior_body_volume_mm3 = body.volume;
  estimate.ramus_left = makeRamus(calcCutFaceCentroid(geometry.anterior_body_mm, +1, assumptions),
                                  geometry.condyle_left_mm, assumptions);
  estimate.ramus_right = makeRamus(calcCutFaceCentroid(geometry.anterior_body_mm, -1, assumptions),
                                   geometry.condyle_right_mm, assumptions);

  // The plates' mass properties from their surfaces, so that both parts go through the same
  // integrator (the box closed form is its test).
  const auto plateSolid = [](const RamusPlate& ramus) {
    return fem::calcSolidMassProperties(
        fem::makeBoxSurface(0.5 * (ramus.lower_end_mm + ramus.upper_end_mm), ramus.axes, ramus.half_extents_mm),
        "ramus plate");
  };
  const fem::SolidMassProperties left = plateSolid(estimate.ramus_left);
  const fem::SolidMassProperties right = plateSolid(estimate.ramus_right);

  // Body density ρ, rami k·ρ; ρ (V_body + k (V_left + V_right)) = total mass.
  const double k = assumptions.ramus_density_ratio;
  const double density = assumptions.total_mass_kg / (body.volume + k * (left.volume + right.volume));
  estimate.anterior_body = fem::makeRigidMass(body, density * body.volume);
  estimate.ramus_left.mass = fem::makeRigidMass(left, k * density * left.volume);
  estimate.ramus_right.mass = fem::makeRigidMass(right, k * density * right.volume);
  estimate.total =
      fem::combineRigidMasses({estimate.anterior_body, estimate.ramus_left.mass, estimate.ramus_right.mass});
  estimate.ramus_mass_share = (estimate.ramus_left.mass.mass + estimate.ramus_right.mass.mass) / estimate.total.mass;
  return estimate;
}

}  // namespace jawsim::plugin::convert
