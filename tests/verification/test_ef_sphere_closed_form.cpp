// Closed-form study: a rigid sphere (and a paraboloid) pressed by δ into a flat elastic-foundation
// layer with the log law (Bei & Fregly 2004). The sphere's surface is sampled by the contact nodes
// (a polar grid lifted onto the sphere), each carrying the area of its patch projected on the
// layer — the EF model integrates p over the layer's area — and the layer is the plane z = 0 of
// thickness h. Σ A_i p(d_i) is then the nodal quadrature of F = ∫ p dA.
//
//   sphere:     F = 2πM{(R−δ)h[t + (1−t)ln(1−t)] − h²[((t²−1)/2)ln(1−t) − t²/4 − t/2]}
//   paraboloid: F = 2πMRh[t + (1−t)ln(1−t)],      M = (1−ν)E/((1+ν)(1−2ν)), t = δ/h.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "fem_disk/contact/contact_builders.h"
#include "jawsim/fem_disk/contact/ef_contact.h"

namespace jawsim::fem {
namespace {

constexpr double kE = 10, kNu = 0.4, kH = 1, kR = 20, kDelta = 0.5;

double calcSphereForce(double M, double R, double h, double delta) {
  const double t = delta / h, l = std::log(1 - t);
  return 2 * M_PI * M * ((R - delta) * h * (t + (1 - t) * l) - h * h * ((t * t - 1) / 2 * l - t * t / 4 - t / 2));
}
double calcParaboloidForce(double M, double R, double h, double delta) {
  const double t = delta / h;
  return 2 * M_PI * M * R * h * (t + (1 - t) * std::log(1 - t));
}

// Independent quadrature of F = ∫₀ᵃ 2πr p(d(r)) dr (composite Simpson in u = r², where the
// integrand is smooth up to the contact edge: the log singularity is not reached for t < 1).
double calcQuadratureForce(double M, double h, double delta, const std::function<double(double)>& gap, double a) {
  const int n = 20000;
  auto integrand = [&](double u) {
    const double d = delta - gap(std::sqrt(u));
    return d > 0 ? M_PI * (-M * std::log(1 - d / h)) : 0.0;
  };
  const double du = a * a / n;
  double sum = integrand(0) + integrand(a * a);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * integrand(i * du);
  return sum * du / 3;
}

struct Sample {
  double force;
  int contacts;
};
// Contact force of the lifted polar grid with `rings` rings pressed by δ into the plane layer.
Sample calcMeshForce(int rings, const std::function<double(double)>& gap, double radius, bool projected_areas) {
  ElasticFoundationParameters parameters;
  parameters.youngs_modulus_pa = kE;
  parameters.poissons_ratio = kNu;
  parameters.thickness_m = kH;
  parameters.damping_n_s_per_m = 0;
  const ElasticFoundationLaw law(parameters);
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(test::makeSquareGrid(3, 2 * radius, 0.0), kH, "plane");
  const TriMesh flat = test::makePolarGrid(radius, rings, [](double) { return 0.0; });
  const TriMesh lifted = test::makePolarGrid(radius, rings, [&](double r) { return gap(r) - kDelta; });
  EfNodeSurface nodes = makeEfNodeSurface(projected_areas ? flat : lifted);
  nodes.triangles = lifted.triangles;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(lifted.vertices.data(), lifted.vertices.size());
  EfContactData data;
  calcEfContact(layer, law, nodes, RigidPose(), x, Eigen::VectorXd(), RigidTwist(), EfContactOptions(), &data);
  return {-data.body_force.z(), data.num_contacts};
}

const double kM = (1 - kNu) * kE / ((1 + kNu) * (1 - 2 * kNu));

TEST(EfSphereClosedForm, FormulaAgreesWithIndependentQuadrature) {
  const double exact = calcSphereForce(kM, kR, kH, kDelta);
  EXPECT_NEAR(exact, 409.895, 5e-4);  // the figure
  const double a = std::sqrt(kR * kR - (kR - kDelta) * (kR - kDelta));
  auto sphere_gap = [](double r) { return kR - std::sqrt(kR * kR - r * r); };
  EXPECT_NEAR(calcQuadratureForce(kM, kH, kDelta, sphere_gap, a), exact, 1e-8 * exact);
  auto paraboloid_gap = [](double r) { return r * r / (2 * kR); };
  EXPECT_NEAR(calcQuadratureForce(kM, kH, kDelta, paraboloid_gap, std::sqrt(2 * kR * kDelta)),
              calcParaboloidForce(kM, kR, kH, kDelta), 1e-8 * exact);
}

TEST(EfSphereClosedForm, NodalForceConvergesToTheSphereFormula) {
  const double exact = calcSphereForce(kM, kR, kH, kDelta);
  const double a = std::sqrt(kR * kR - (kR - kDelta) * (kR - kDelta));
  auto gap = [](double r) { return kR - std::sqrt(kR * kR - r * r); };
  double previous = std::numeric_limits<double>::infinity();
  double last = 0;
  // The grid reaches 1.25 a, so that with 5·2ᵏ rings the contact edge r = a always lies on a ring
  // (ring 4·2ᵏ): the quadrature error is then free of the edge's position within a cell and
  // decreases steadily (second order).
  for (int rings : {5, 10, 20, 40, 80, 160}) {
    const Sample s = calcMeshForce(rings, gap, 1.25 * a, true);
    const double error = std::abs(s.force - exact) / exact;
    std::printf("sphere: rings %3d  contacts %6d  F %.6f  exact %.6f  relative error %.3e  (ratio %.2f)\n", rings,
                s.contacts, s.force, exact, error, previous / error);
    EXPECT_LT(error, previous) << "no convergence at " << rings << " rings";
    if (rings >= 20) {
      EXPECT_GT(previous / error, 3.0) << "slower than second order at " << rings << " rings";
    }
    previous = error;
    last = error;
  }
  EXPECT_LT(last, 1e-4);
  // A grid that does not conform to the contact edge converges too, less regularly: within 1 %
  // already at a few hundred nodes.
  for (int rings : {7, 13, 29, 61, 97}) {
    const Sample s = calcMeshForce(rings, gap, 1.25 * a, true);
    const double error = std::abs(s.force - exact) / exact;
    std::printf("sphere, non-conforming: rings %3d  contacts %6d  relative error %.3e\n", rings, s.contacts, error);
    EXPECT_LT(error, 1e-2);
  }
  // With the areas of the sphere's own surface (not projected on the layer) the sum converges to
  // ∫ p dS instead — 0.79 % more here (on a sphere ∫ p dS equals the paraboloid formula).
  const Sample surface = calcMeshForce(96, gap, 1.25 * a, false);
  std::printf("sphere, unprojected node areas: F %.6f (%.3f %% above the exact force)\n", surface.force,
              100 * (surface.force / exact - 1));
  EXPECT_NEAR(surface.force / exact - 1, calcParaboloidForce(kM, kR, kH, kDelta) / exact - 1, 1e-3);
}

TEST(EfSphereClosedForm, NodalForceConvergesToTheParaboloidFormula) {
  const double exact = calcParaboloidForce(kM, kR, kH, kDelta);
  EXPECT_NEAR(exact, 413.1457, 1e-3);
  const double a = std::sqrt(2 * kR * kDelta);
  auto gap = [](double r) { return r * r / (2 * kR); };
  double previous = std::numeric_limits<double>::infinity();
  double last = 0;
  for (int rings : {5, 10, 20, 40, 80, 160}) {
    const Sample s = calcMeshForce(rings, gap, 1.25 * a, true);
    const double error = std::abs(s.force - exact) / exact;
    std::printf("paraboloid: rings %3d  F %.6f  exact %.6f  relative error %.3e  (ratio %.2f)\n", rings, s.force,
                exact, error, previous / error);
    EXPECT_LT(error, previous);
    if (rings >= 20) {
      EXPECT_GT(previous / error, 3.0);
    }
    previous = error;
    last = error;
  }
  EXPECT_LT(last, 1e-4);
}

}  // namespace
}  // namespace jawsim::fem
