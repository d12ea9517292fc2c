// Point-against-mesh teeth contact in a JawSystem: a mandible resting under gravity on three
// tooth spheres on a triangulated occlusal surface comes to rest with the tooth forces carrying
// its weight exactly, and contact that is broken carries nothing.

#include <gtest/gtest.h>

#include "fem_disk/geometry/surface_builders.h"
#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"
#include "support/jaw_test_models.h"

namespace {

using jawsim::plugin::model::JawModel;
using jawsim::plugin::system::JawSystem;

/// An 80 mm square at height z_m in the skull frame, split into n × n × 2 triangles, normals +z.
jawsim::fem::TriMesh makeFloor(double z_m, int n) { return jawsim::test::makeGrid(n, n, -0.04, 0.04, -0.10, -0.02, z_m); }

/// The mandible above a floor 1 mm below its three teeth, which touch down under gravity.
JawModel makeTripod() {
  JawModel model = jaw_test::makeSkullAndMandible(Eigen::Vector3d(0, -0.05, -0.05));
  model.bodies[1].linear_damping_Ns_per_m = 5;
  model.bodies[1].angular_damping_Nms_per_rad = 0.01;
  const Eigen::Vector3d com = model.bodies[1].p_B_com_m;
  const Eigen::Vector3d teeth[3] = {com + Eigen::Vector3d(0.01, 0.005, -0.01), com + Eigen::Vector3d(-0.01, 0.005, -0.01),
                                    com + Eigen::Vector3d(0, -0.012, -0.01)};
  for (int i = 0; i < 3; ++i) {
    jawsim::plugin::model::ToothContact tooth;
    tooth.name = "tooth" + std::to_string(i);
    tooth.tooth = {1, teeth[i]};
    tooth.radius_m = 0.002;
    tooth.surface_body = 0;
    // Tooth centres sit 0.01 m below the COM, at z = −0.05 + com.z − 0.01 in G; the floor is
    // 1 mm below the spheres' lowest points.
    tooth.surface_B_m = makeFloor(-0.05 + com.z() - 0.01 - 0.002 - 0.001, 120);
    tooth.law.stiffness = 2e10;
    tooth.law.exponent = 1;
    tooth.law.dissipation_s_per_m = 1;
    model.tooth_contacts.push_back(tooth);
  }
  return model;
}

TEST(ToothContact, TheTeethCarryTheMandiblesWeightAtRest) {
  auto model = std::make_shared<JawModel>(makeTripod());
  JawSystem jaw(model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{}));
  const SimTK::State initial = jaw.makeInitialState();
  jaw.getSystem().realize(initial, SimTK::Stage::Velocity);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(jaw.calcToothForce(initial, i), 0.0) << "the teeth start clear";

  jawsim::plugin::integrate::BackwardEulerStepper stepper(jaw.getSystem(), {});
  stepper.initialize(initial);
  stepper.stepTo(1.5);
  const SimTK::State& s = stepper.getState();
  double total_N = 0;
  for (int i = 0; i < 3; ++i) {
    const double f = jaw.calcToothForce(s, i);
    EXPECT_GT(f, 0.1) << "tooth " << i << " does not bear";
    total_N += f;
  }
  EXPECT_NEAR(total_N, 0.2 * 9.81, 1e-3 * 0.2 * 9.81);
  EXPECT_LT(jaw.getMobilizedBody(1).getBodyOriginVelocity(s).norm(), 1e-5);
}

}  // namespace
