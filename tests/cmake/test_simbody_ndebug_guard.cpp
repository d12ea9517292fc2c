// Guards the Debian Simbody 3.7 NDEBUG trap (see cmake/JawsimSimbody.cmake): this file is
// compiled in the Release configuration like the rest of jawsim, yet must see Simbody's
// memory layout. If NDEBUG leaked in, realizeTopology would crash or this check would fail.
#ifdef NDEBUG
#error "NDEBUG is defined in a translation unit that includes Simbody: link jawsim_simbody"
#endif

#include <Simbody.h>
#include <gtest/gtest.h>

TEST(SimbodyToolchain, RealizesAndIntegratesAFreeFallingBody) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const double g = 9.81;
  SimTK::Force::Gravity gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), g);
  SimTK::Body::Rigid body(SimTK::MassProperties(0.2, SimTK::Vec3(0), SimTK::UnitInertia(1e-4)));
  SimTK::MobilizedBody::Free mandible(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::State state = system.realizeTopology();
  system.realizeModel(state);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  const double t = 0.1;
  stepper.stepTo(t);
  const SimTK::Vec3 p = mandible.getBodyOriginLocation(integrator.getState());
  EXPECT_NEAR(p[2], -0.5 * g * t * t, 1e-9);  // ½gt²
  EXPECT_NEAR(p[0], 0, 1e-12);
}
