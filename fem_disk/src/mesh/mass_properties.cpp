#include "jawsim/fem_disk/mesh/mass_properties.h"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"

namespace jawsim::fem {

namespace {

/// Eberly's per-axis subexpressions for one triangle's coordinates w0, w1, w2 along one axis:
/// f1 = Σw, f2 = Σ_{i≤j} wi wj, f3 = Σ_{i≤j≤k} wi wj wk, and gi = f2 + wi (f1 + wi).
struct Subexpressions {
  double f1, f2, f3, g0, g1, g2;
};

Subexpressions calcSubexpressions(double w0, double w1, double w2) {
  Subexpressions s{};
  const double temp0 = w0 + w1;
  s.f1 = temp0 + w2;
  const double temp1 = w0 * w0;
  const double temp2 = temp1 + w1 * temp0;
  s.f2 = temp2 + w2 * s.f1;
  s.f3 = w0 * temp1 + w1 * temp2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

}  // namespace

SolidMassProperties calcSolidMassProperties(const TriMesh& closed_surface, const std::string& source) {
  requireClosedManifold(closed_surface, source);

  // Integrate about the vertex average: the result is translation invariant, and the cubic
  // terms stay of the size of the solid rather than of its distance from the origin.
  const Eigen::Vector3d reference = closed_surface.vertices.rowwise().mean();

  // integrals: 1, x, y, z, x², y², z², xy, yz, zx (times 6, 24, 24, 24, 60, 60, 60, 120, ...)
  double integral[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int t = 0; t < closed_surface.numTriangles(); ++t) {
    const Eigen::Vector3d p0 = closed_surface.vertices.col(closed_surface.triangles(0, t)) - reference;
    const Eigen::Vector3d p1 = closed_surface.vertices.col(closed_surface.triangles(1, t)) - reference;
    const Eigen::Vector3d p2 = closed_surface.vertices.col(closed_surface.triangles(2, t)) - reference;
    // d = (p1 − p0) × (p2 − p0): twice the area times the outward normal.
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);
    const Subexpressions x = calcSubexpressions(p0.x(), p1.x(), p2.x());
    const Subexpressions y = calcSubexpressions(p0.y(), p1.y(), p2.y());
    const Subexpressions z = calcSubexpressions(p0.z(), p1.z(), p2.z());
    integral[0] += d.x() * x.f1;
    integral[1] += d.x() * x.f2;
    integral[2] += d.y() * y.f2;
    integral[3] += d.z() * z.f2;
    integral[4] += d.x() * x.f3;
    integral[5] += d.y() * y.f3;
    integral[6] += d.z() * z.f3;
    integral[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    integral[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    integral[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const double scale[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                            1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int k = 0; k < 10; ++k) integral[k] *= scale[k];

  const double volume = integral[0];
  if (!(volume > 0) || !std::isfinite(volume)) {
    std::ostringstream problem;
    problem << "the enclosed volume is " << volume
            << " (not positive): the triangles are oriented inward (clockwise seen from outside)";
    throw InputError(source, problem.str(), "reverse the order of the vertices of every triangle");
  }
  const Eigen::Vector3d c(integral[1] / volume, integral[2] / volume, integral[3] / volume);

  // Second moments about the centroid: ∫(x − cx)² = ∫x² − V cx², ∫(x − cx)(y − cy) = ∫xy − V cx cy.
  const double xx = integral[4] - volume * c.x() * c.x();
  const double yy = integral[5] - volume * c.y() * c.y();
  const double zz = integral[6] - volume * c.z() * c.z();
  const double xy = integral[7] - volume * c.x() * c.y();
  const double yz = integral[8] - volume * c.y() * c.z();
  const double zx = integral[9] - volume * c.z() * c.x();

  SolidMassProperties result;
  result.volume = volume;
  result.centroid = c + reference;
  result.unit_density_inertia << yy + zz, -xy, -zx,  //
      -xy, xx + zz, -yz,                             //
      -zx, -yz, xx + yy;
  return result;
}

RigidMass makeRigidMass(const SolidMassProperties& solid, double mass) {
  RigidMass body;
  body.mass = mass;
  body.com = solid.centroid;
  body.inertia_about_com = solid.getInertiaForMass(mass);
  return body;
}

Eigen::Matrix3d calcInertiaAboutPoint(const RigidMass& body, const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = body.com - point;
  return body.inertia_about_com + body.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

RigidMass combineRigidMasses(const std::vector<RigidMass>& parts) {
  JAWSIM_THROW_UNLESS(!parts.empty(), "combineRigidMasses", "no parts to combine", "pass at least one part");
  RigidMass total;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    JAWSIM_THROW_UNLESS(std::isfinite(parts[k].mass) && parts[k].mass >= 0, "combineRigidMasses",
                        "part " + std::to_string(k) + " has mass " + std::to_string(parts[k].mass),
                        "give every part a finite, non-negative mass");
    total.mass += parts[k].mass;
    moment += parts[k].mass * parts[k].com;
  }
  JAWSIM_THROW_UNLESS(total.mass > 0, "combineRigidMasses", "the total mass is zero",
                      "give at least one part a positive mass");
  total.com = moment / total.mass;
  for (const RigidMass& part : parts) total.inertia_about_com += calcInertiaAboutPoint(part, total.com);
  return total;
}

Eigen::Vector3d calcPrincipalMoments(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (inertia + inertia.transpose()),
                                                              Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

TriMesh makeBoxSurface(const Eigen::Vector3d& center, const Eigen::Matrix3d& R,
                       const Eigen::Vector3d& half_extents) {
  JAWSIM_THROW_UNLESS(half_extents.allFinite() && (half_extents.array() > 0).all() && center.allFinite(),
                      "makeBoxSurface", "half extents must be positive and finite, the centre finite",
                      "pass positive half side lengths");
  JAWSIM_THROW_UNLESS(R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
                          R.determinant() > 0,
                      "makeBoxSurface", "R is not a proper rotation matrix", "pass an orthonormal R with det R = +1");
  TriMesh box;
  box.vertices.resize(3, 8);
  // Vertex k has local sign (±1) pattern bits (x: bit 0, y: bit 1, z: bit 2).
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    box.vertices.col(k) = center + R * sign.cwiseProduct(half_extents);
  }
  // Two counter-clockwise (seen from outside) triangles per face.
  box.triangles.resize(3, 12);
  box.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,                //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  return box;
}

}  // namespace jawsim::fem
