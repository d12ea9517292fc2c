#include "jawsim/plugin/integrate/simbody_integrator.h"

#include <stdexcept>

namespace jawsim::plugin::integrate {

const std::vector<std::string>& simbodyIntegratorNames() {
  static const std::vector<std::string> names = {"rk-merson", "rk3", "rk-feldberg",
                                                 "cpodes", "verlet", "semi-explicit-euler2"};
  return names;
}

std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(const SimTK::System& system,
                                                         const std::string& name, double accuracy,
                                                         double max_step_s) {
  std::unique_ptr<SimTK::Integrator> integrator;
  if (name == "rk-merson") {
    integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  } else if (name == "rk3") {
    integrator = std::make_unique<SimTK::RungeKutta3Integrator>(system);
  } else if (name == "rk-feldberg") {
    integrator = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  } else if (name == "cpodes") {
    integrator = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                           SimTK::CPodes::Newton);
  } else if (name == "verlet") {
    integrator = std::make_unique<SimTK::VerletIntegrator>(system);
  } else if (name == "semi-explicit-euler2") {
    integrator = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  } else {
    throw std::invalid_argument("unknown integrator '" + name + "'");
  }
  integrator->setAccuracy(accuracy);
  integrator->setMaximumStepSize(max_step_s);
  // Joint and cable constraints are projected to this tolerance after every step.
  integrator->setConstraintTolerance(std::min(1e-6, accuracy));
  return integrator;
}

}  // namespace jawsim::plugin::integrate
